package org.mbcap.sim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A shard killed mid-flight (SIGKILL, as Slurm does at a time limit's end) and flown again:
 * only its missing runs fly, the records of the runs that had ended are left as they were, and
 * the merge still gives the unsharded study's bytes.
 */
class KilledShardTest {

    private static final String[] STUDY = {"robustness", "--quick", "--reps", "2"};
    private static final int KILL_AFTER = 5;

    @Test
    void aKilledShardFlownAgainFliesOnlyItsMissingRuns(@TempDir Path dir) throws Exception {
        Path out = dir.resolve("shards");
        Path records = out.resolve("records/robustness");
        List<String> ids = CliRun.run(args("--list")).out().lines()
                .map(l -> l.split("\t")[0]).toList();
        assertThat(ids).hasSize(40);

        Process shard = start(dir.resolve("killed.log"), args("--shard", "1/2", "--threads",
                "1", "--out", out.toString()));
        try {
            long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(60);
            while (count(records) < KILL_AFTER && shard.isAlive()
                    && System.nanoTime() < deadline) {
                Thread.sleep(10);
            }
        } finally {
            shard.destroyForcibly();
        }
        assertThat(shard.waitFor(30, TimeUnit.SECONDS)).isTrue();
        Map<String, byte[]> before = records(records);
        int mine = ids.size() / 2;
        assertThat(before.size()).as("records when killed (of the shard's %d)", mine)
                .isBetween(KILL_AFTER, mine - 1);

        CliRun again = CliRun.run(args("--shard", "1/2", "--out", out.toString()));
        assertThat(again.code()).as(again.err()).isZero();
        assertThat(again.out()).contains(mine + " of its " + ids.size() + " runs; "
                + (mine - before.size()) + " flown, " + before.size() + " recorded before, 0 "
                + "failed");
        Map<String, byte[]> after = records(records);
        Set<String> expected = new HashSet<>();
        for (int i = 1; i < ids.size(); i += 2) {
            expected.add(ids.get(i));
        }
        assertThat(after.keySet()).isEqualTo(expected);
        // The runs recorded before the kill were not flown again: their records (wall times
        // included) are the same bytes.
        before.forEach((id, bytes) -> assertThat(after.get(id)).as(id).isEqualTo(bytes));

        assertThat(CliRun.run(args("--shard", "0/2", "--out", out.toString())).code()).isZero();
        assertThat(CliRun.run("merge", out.toString()).code()).isZero();
        assertThat(CliRun.run(args("--out", dir.resolve("whole").toString())).code()).isZero();
        Map<String, byte[]> whole = ShardedStudyTest.outputs(dir.resolve("whole"));
        Map<String, byte[]> merged = ShardedStudyTest.outputs(out);
        assertThat(merged.keySet()).isEqualTo(whole.keySet());
        whole.forEach((f, bytes) -> assertThat(merged.get(f)).as(f).isEqualTo(bytes));
    }

    private static String[] args(String... more) {
        List<String> all = new ArrayList<>(List.of(STUDY));
        all.addAll(List.of(more));
        return all.toArray(String[]::new);
    }

    /** Starts {@code mbcap-sim args...} as a process on this test's class path. */
    private static Process start(Path log, String... args) throws IOException {
        List<String> command = new ArrayList<>(List.of(Path.of(System.getProperty(
                "java.home"), "bin", "java").toString(), "-cp",
                System.getProperty("java.class.path"), Main.class.getName()));
        command.addAll(List.of(args));
        return new ProcessBuilder(command).redirectErrorStream(true)
                .redirectOutput(log.toFile()).start();
    }

    private static long count(Path records) throws IOException {
        if (!Files.isDirectory(records)) {
            return 0;
        }
        try (Stream<Path> s = Files.list(records)) {
            return s.filter(p -> p.toString().endsWith(".jsonl")).count();
        }
    }

    /** Returns the complete records by run id (temporary files of the killed run left out). */
    private static Map<String, byte[]> records(Path records) throws IOException {
        Map<String, byte[]> out = new TreeMap<>();
        try (Stream<Path> s = Files.list(records)) {
            for (Path p : s.toList()) {
                String name = p.getFileName().toString();
                if (name.endsWith(".jsonl")) {
                    out.put(name.substring(0, name.length() - ".jsonl".length()),
                            Files.readAllBytes(p));
                }
            }
        }
        return out;
    }
}
