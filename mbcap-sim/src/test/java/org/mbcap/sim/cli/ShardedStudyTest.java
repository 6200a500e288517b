package org.mbcap.sim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The studies sharded through the CLI, in process: {@code --list} gives the runs shards count,
 * N shards one after the other then {@code merge} write the unsharded study's bytes (paper
 * table1, robustness, the sweep example), {@code status} names the missing runs, and a shard
 * or a merge refuses what does not belong together.
 */
class ShardedStudyTest {

    private static final String SWEEP = Path.of("..", "scenarios", "examples",
            "sweep-loss.json").toString();

    /** Flies {@code study} unsharded into DIR/whole and in {@code n} shards into DIR/shards. */
    private static void checkShardsMergeToTheUnshardedBytes(Path dir, int n, String... study)
            throws IOException {
        CliRun whole = CliRun.run(with(study, "--out", dir.resolve("whole").toString()));
        assertThat(whole.code()).as(whole.err()).isZero();
        for (int k = 0; k < n; k++) {
            CliRun shard = CliRun.run(with(study, "--shard", k + "/" + n, "--out",
                    dir.resolve("shards").toString()));
            assertThat(shard.code()).as(shard.err()).isZero();
            assertThat(shard.out()).contains("shard " + k + "/" + n + " of `");
        }
        CliRun merge = CliRun.run("merge", dir.resolve("shards").toString());
        assertThat(merge.code()).as(merge.err()).isZero();
        Map<String, byte[]> a = outputs(dir.resolve("whole"));
        Map<String, byte[]> b = outputs(dir.resolve("shards"));
        assertThat(a).containsKey("study.json").hasSizeGreaterThan(2);
        assertThat(b.keySet()).isEqualTo(a.keySet());
        a.forEach((f, bytes) -> assertThat(b.get(f)).as(f).isEqualTo(bytes));
    }

    @Test
    void paperTable1InThreeShardsMergesToTheUnshardedBytes(@TempDir Path dir)
            throws IOException {
        checkShardsMergeToTheUnshardedBytes(dir, 3, "paper", "table1", "--reps", "1");
        assertThat(Files.readString(dir.resolve("shards/paper.md")))
                .contains("## Table 1. Flight time overhead");
        // The provenance (issue 18) is among the compared outputs: a merge in the checkout
        // that flew the shards writes the unsharded run's commit and fingerprint.
        assertThat(Files.readString(dir.resolve("shards/provenance.properties")))
                .contains("commit=", "fingerprint=");
    }

    @Test
    void paperListsTwelveRandomFleetsPerSizeAndThreeRepetitionsOfTheTwoUavExperiments() {
        // Issue 18: the fleet sections default to the paper's 12 fleets per size, the two-UAV
        // experiments keep 3 repetitions, and --reps sets both.
        List<String> fleets = CliRun.run("paper", "table4", "--list").out().lines().toList();
        assertThat(fleets).hasSize(4 * 12 * 3);
        assertThat(fleets).anyMatch(l -> l.startsWith("fleet.100.none.seed12\t"))
                .noneMatch(l -> l.contains(".seed13\t"));
        List<String> pairs = CliRun.run("paper", "table1", "--list").out().lines().toList();
        assertThat(pairs).hasSize(6 * 3 * 3);
        assertThat(pairs).anyMatch(l -> l.contains(".seed3\t"))
                .noneMatch(l -> l.contains(".seed4\t"));
        assertThat(CliRun.run("paper", "table1", "table4", "--reps", "2", "--list").out()
                .lines()).hasSize(6 * 3 * 2 + 4 * 2 * 3);
    }

    @Test
    void robustnessInFourShardsMergesToTheUnshardedBytes(@TempDir Path dir) throws IOException {
        checkShardsMergeToTheUnshardedBytes(dir, 4, "robustness", "--quick", "--reps", "1");
        assertThat(Files.readString(dir.resolve("shards/robustness.md")))
                .contains("**holds**");
    }

    @Test
    void theSweepExampleInFiveShardsMergesToTheUnshardedBytes(@TempDir Path dir)
            throws IOException {
        checkShardsMergeToTheUnshardedBytes(dir, 5, "sweep", SWEEP);
        List<String> csv = Files.readAllLines(dir.resolve("shards/sweep.csv"));
        assertThat(csv).hasSize(1 + 48);
        assertThat(csv.get(0)).startsWith("run,protocol,params.riskDistance,faults.beaconLoss,"
                + "uavs.1.speed,seed,uavs,");
    }

    @Test
    void listGivesOneLineARunInShardOrder() {
        CliRun list = CliRun.run("robustness", "--quick", "--reps", "2", "--list");
        assertThat(list.code()).isZero();
        List<String> lines = list.out().lines().toList();
        // 2 scenarios x (off + 9 levels) x 2 seeds.
        assertThat(lines).hasSize(40);
        assertThat(lines.get(0)).isEqualTo("s1-perpendicular.off.seed1\ts1-perpendicular "
                + "without protocol or faults, seed 1");
        assertThat(lines.get(2)).startsWith("s1-perpendicular.loss=0.seed1\t");
        assertThat(new HashSet<>(lines.stream().map(l -> l.split("\t")[0]).toList()))
                .hasSize(40);
        CliRun paper = CliRun.run("paper", "table4", "table5", "--reps", "2", "--list");
        // The fleets both tables use, listed once: 4 sizes x 2 seeds x 3 protocols.
        assertThat(paper.out().lines()).hasSize(24).first().asString()
                .startsWith("fleet.25.none.seed1\tfleet-25, none, seed 1, a random fleet of 25");
    }

    @Test
    void statusNamesTheRunsOfTheShardNotYetFlown(@TempDir Path dir) {
        String out = dir.toString();
        for (int k = 0; k < 3; k++) {
            assertThat(CliRun.run("sweep", SWEEP, "--shard", k + "/4", "--out", out).code())
                    .isZero();
        }
        CliRun status = CliRun.run("status", out);
        assertThat(status.code()).isEqualTo(ExitCodes.INCOMPLETE);
        assertThat(status.out()).contains("48 runs: 36 done, 12 missing, 0 failed");
        List<String> ids = CliRun.run("sweep", SWEEP, "--list").out().lines()
                .map(l -> l.split("\t")[0]).toList();
        List<String> shard3 = new ArrayList<>();
        for (int i = 3; i < ids.size(); i += 4) {
            shard3.add("missing: " + ids.get(i));
        }
        assertThat(status.out().lines().filter(l -> l.startsWith("missing: ")))
                .containsExactlyElementsOf(shard3);
        CliRun merge = CliRun.run("merge", out);
        assertThat(merge.code()).isEqualTo(ExitCodes.INCOMPLETE);
        assertThat(merge.err()).contains("12 have no record").contains("status DIR");
        assertThat(Path.of(out, "sweep.csv")).doesNotExist();
        assertThat(CliRun.run("sweep", SWEEP, "--shard", "3/4", "--out", out).code()).isZero();
        CliRun done = CliRun.run("status", out);
        assertThat(done.code()).as(done.out()).isZero();
        assertThat(done.out()).contains("48 runs: 48 done, 0 missing");
    }

    @Test
    void aShardRefusesAFolderOfAnotherStudy(@TempDir Path dir) {
        String out = dir.toString();
        assertThat(CliRun.run("robustness", "--quick", "--reps", "1", "--shard", "0/9",
                "--out", out).code()).isZero();
        CliRun other = CliRun.run("robustness", "--quick", "--reps", "2", "--shard", "1/9",
                "--out", out);
        assertThat(other.code()).isEqualTo(ExitCodes.INCOMPLETE);
        assertThat(other.err()).contains("holds the records of `robustness --reps 1 --seed 1 "
                + "--quick`").contains("this shard is of `robustness --reps 2 --seed 1 --quick`")
                .hasLineCount(1);
    }

    @Test
    void aBadShardOrAFolderWithoutAStudyIsSaidInOneLine(@TempDir Path dir) {
        CliRun bad = CliRun.run("robustness", "--shard", "4/4", "--out", dir.toString());
        assertThat(bad.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(bad.err()).contains("0 <= K < N, was '4/4' (Slurm: --array=0-3)");
        CliRun none = CliRun.run("merge", dir.toString());
        assertThat(none.code()).isEqualTo(ExitCodes.INCOMPLETE);
        assertThat(none.err()).contains("no study.json").hasLineCount(1);
        CliRun sweep = CliRun.run("sweep", dir.resolve("nope.json").toString());
        assertThat(sweep.code()).isEqualTo(ExitCodes.BAD_INPUT);
        assertThat(sweep.err()).isEqualTo("mbcap-sim: sweep: " + dir.resolve("nope.json")
                + ": no such file\n");
    }

    @Test
    void aStudyJsonWhoseArgumentsMakeNoStudyIsSaidInOneLine(@TempDir Path dir)
            throws IOException {
        String out = dir.toString();
        assertThat(CliRun.run("robustness", "--quick", "--reps", "1", "--shard", "0/9",
                "--out", out).code()).isZero();
        Path manifest = dir.resolve("study.json");
        String json = Files.readString(manifest);
        assertThat(json).contains("\"reps\" : 1,");
        Files.writeString(manifest, json.replace("\"reps\" : 1,", "\"reps\" : 0,"));
        for (String command : List.of("status", "merge")) {
            CliRun r = CliRun.run(command, out);
            assertThat(r.code()).as(command).isEqualTo(ExitCodes.INCOMPLETE);
            assertThat(r.err()).as(command).contains("study.json: the arguments of `robustness "
                    + "--reps 1 --seed 1 --quick` do not make a study: --reps must be >= 1")
                    .hasLineCount(1);
        }
    }

    private static String[] with(String[] study, String... more) {
        List<String> all = new ArrayList<>(List.of(study));
        all.addAll(List.of(more));
        return all.toArray(String[]::new);
    }

    /** Returns every file below {@code dir} but the records, by relative path. */
    static Map<String, byte[]> outputs(Path dir) throws IOException {
        Map<String, byte[]> files = new TreeMap<>();
        try (Stream<Path> s = Files.walk(dir)) {
            for (Path p : s.filter(Files::isRegularFile).toList()) {
                String rel = dir.relativize(p).toString();
                if (!rel.startsWith("records/")) {
                    files.put(rel, Files.readAllBytes(p));
                }
            }
        }
        return files;
    }
}
