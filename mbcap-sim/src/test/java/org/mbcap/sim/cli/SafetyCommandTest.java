package org.mbcap.sim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code mbcap-sim safety} (issue 20) as a study of issue 21: a stable list of runs with ids,
 * its quick form flown whole and as shards merging to the same bytes, {@code status}, and the
 * report's figures: every collision and the paper's count apart, the cause table, the targets.
 */
class SafetyCommandTest {

    @Test
    void theFullStudyListsEveryPartUnderFourProtocolsWithFleetSeedsThePaperDoesNotUse() {
        CliRun list = CliRun.run("safety", "--list");
        assertThat(list.code()).isZero();
        List<String> ids = list.out().lines().map(l -> l.split("\t")[0]).toList();
        assertThat(new HashSet<>(ids)).hasSameSizeAs(ids);
        // 16 fleets of 100 UAVs, 4 of 200 on each area, 264 convergences, 48 parked, 5
        // scenarios x 6 GPS levels x 3 seeds, 3 grids: each under four protocols.
        assertThat(ids).hasSize(4 * (16 + 4 + 4 + 264 + 48 + 90 + 3));
        assertThat(ids).filteredOn(i -> i.startsWith("fleet100.")).hasSize(64)
                .contains("fleet100.seed1001.none", "fleet100.seed1016.mbcap-e+")
                .noneMatch(i -> i.matches("fleet100\\.seed([1-9]|1[0-2])\\..*"));
        assertThat(ids).contains("converge.4x90.dt20.ids4321.mbcap-i",
                "gps.s3-face-to-face.bias5.seed303.mbcap-e", "grid.pairs100.none",
                "parked.cross.d100.lat5.parked-high.mbcap-e+", "fleet200-10km.seed2001.none");
        assertThat(CliRun.run("safety", "--list").out()).isEqualTo(list.out());
        assertThat(CliRun.run("safety", "--big-fleet-seeds", "5", "--list").out().lines())
                .hasSize(ids.size() + 2 * 4).contains("fleet200-5km.seed2005.mbcap-e\t"
                        + "fleet200-5km: 200 UAVs on 5.0 km square, seed 2005, mbcap-e");
        CliRun few = CliRun.run("safety", "--fleet-seeds", "15", "--list");
        assertThat(few.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(few.err()).contains("--fleet-seeds must be >= 16");
    }

    @Test
    void theQuickStudyFlownWholeOrAsShardsGivesTheSameBytes(@TempDir Path dir)
            throws IOException {
        Path whole = dir.resolve("whole");
        CliRun w = CliRun.run("safety", "--quick", "--out", whole.toString());
        // MBCAP-e+ misses targets while it flies MBCAP-e's rules: the study says so.
        assertThat(w.code()).as(w.err()).isIn(ExitCodes.OK, ExitCodes.CHECK_FAILED);
        assertThat(w.out()).contains("36 runs (36 flown", "of wall time");

        // Shards 0 and 2 of 3 recorded elsewhere (their records copied), shard 1 flown here.
        List<String> ids = CliRun.run("safety", "--quick", "--list").out().lines()
                .map(l -> l.split("\t")[0]).toList();
        assertThat(ids).hasSize(36);
        Path shards = dir.resolve("shards");
        Path records = shards.resolve("records/safety");
        Files.createDirectories(records);
        for (int i = 0; i < ids.size(); i++) {
            if (i % 3 != 1) {
                Path r = whole.resolve("records/safety/" + ids.get(i) + ".jsonl");
                Files.copy(r, records.resolve(r.getFileName()));
            }
        }
        CliRun shard = CliRun.run("safety", "--quick", "--shard", "1/3", "--out",
                shards.toString());
        assertThat(shard.code()).as(shard.err()).isZero();
        assertThat(shard.out()).contains("12 of its 36 runs; 12 flown, 0 recorded before");
        assertThat(CliRun.run("status", shards.toString()).out())
                .contains("36 runs: 36 done, 0 missing, 0 failed");
        CliRun merge = CliRun.run("merge", shards.toString());
        assertThat(merge.code()).as(merge.err()).isEqualTo(w.code());
        Map<String, byte[]> a = outputs(whole);
        Map<String, byte[]> b = outputs(shards);
        assertThat(a).containsKeys("safety.md", "safety.csv", "safety-causes.csv",
                "safety.svg");
        assertThat(b.keySet()).isEqualTo(a.keySet());
        a.forEach((f, bytes) -> assertThat(b.get(f)).as(f).isEqualTo(bytes));

        String md = Files.readString(whole.resolve("safety.md"));
        assertThat(md).contains("| part | protocol | runs | hard (all) | hard (w/o landing) |",
                "## Causes of the hard collisions", "## Targets for MBCAP-e+",
                "**Quick variant**");
        List<String> csv = Files.readAllLines(whole.resolve("safety.csv"));
        // 7 parts x 4 protocols.
        assertThat(csv).hasSize(1 + 28);
        // Without protocol the convergences collide, and every hard one is put down to that.
        String none = csv.stream().filter(l -> l.startsWith("converge,none,")).findFirst()
                .orElseThrow();
        long hard = Long.parseLong(none.split(",")[4]);
        assertThat(hard).isPositive();
        assertThat(Files.readAllLines(whole.resolve("safety-causes.csv")))
                .contains("converge,none,no-protocol," + hard);
    }

    private static Map<String, byte[]> outputs(Path dir) throws IOException {
        Map<String, byte[]> out = new TreeMap<>();
        try (Stream<Path> files = Files.list(dir)) {
            for (Path f : files.filter(Files::isRegularFile).toList()) {
                out.put(f.getFileName().toString(), Files.readAllBytes(f));
            }
        }
        return out;
    }
}
