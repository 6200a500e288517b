package org.mbcap.sim.cli;

import java.util.Optional;
import org.mbcap.sim.study.Shard;
import picocli.CommandLine.ITypeConverter;
import picocli.CommandLine.Option;
import picocli.CommandLine.TypeConversionException;

/** The options every study command shares: list its runs, or fly one shard of them. */
public final class StudyOptions {

    @Option(names = "--list", description = "Print the study's runs, one a line (id, a tab, "
            + "what it flies), in the order shards count them, and fly nothing.")
    private boolean list;

    @Option(names = "--shard", paramLabel = "K/N", converter = ShardConverter.class,
            description = "Fly only the runs whose index is K modulo N (0 <= K < N; Slurm: "
                    + "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT), recording each in "
                    + "--out, skipping those already recorded; `merge` makes the outputs.")
    private Shard shard;

    /** Tells whether only the list of runs is wanted. */
    boolean list() {
        return list;
    }

    /** Returns the shard to fly, if one is asked for. */
    Optional<Shard> shard() {
        return Optional.ofNullable(shard);
    }

    /** Parses K/N. */
    static final class ShardConverter implements ITypeConverter<Shard> {
        @Override
        public Shard convert(String value) {
            try {
                return Shard.parse(value);
            } catch (IllegalArgumentException e) {
                throw new TypeConversionException(e.getMessage());
            }
        }
    }
}
