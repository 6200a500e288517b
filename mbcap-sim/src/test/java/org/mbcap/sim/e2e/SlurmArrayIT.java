package org.mbcap.sim.e2e;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.fail;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/**
 * The study of scenarios/examples/sweep-loss.json (48 runs) through a real single-node Slurm
 * ({@link LocalSlurm}), as docs/cluster.md tells a user to: tools/slurm/submit.sh submits it
 * as an array of 4 shards and the merge as a job that depends on the array (afterok); the
 * merged outputs must be the bytes of the unsharded study, flown by the same jar in one
 * process. Then the same study with GNU parallel, the docs' one-big-machine recipe, merges to
 * the same bytes too. Every daemon is stopped afterwards, also when the test fails. Needs root
 * (CI runs as root) and fails, never skips, without it.
 */
class SlurmArrayIT {

    private static final Path SIM_JAR = Path.of("target", "mbcap-sim.jar");
    private static final Path SWEEP = Path.of("..", "scenarios", "examples", "sweep-loss.json");
    private static final Path SUBMIT = Path.of("..", "tools", "slurm", "submit.sh");
    private static final int SHARDS = 4;

    @Test
    void aSweepShardedAsAJobArrayMergesToTheBytesOfTheUnshardedStudy() throws Exception {
        long start = System.nanoTime();
        Path jar = simJar();
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        String sweep = SWEEP.toAbsolutePath().normalize().toString();
        try (LocalSlurm slurm = LocalSlurm.start()) {
            double up = (System.nanoTime() - start) / 1e9;
            Path out = slurm.dir().resolve("sharded");
            // One CPU a task, so the node runs two tasks at once.
            String ids = slurm.run(List.of("bash", SUBMIT.toString(), Integer.toString(SHARDS),
                    out.toString(), "sweep", sweep), Map.of("MBCAP_JAR", jar.toString(),
                            "MBCAP_JAVA", java, "MBCAP_CPUS", "1")).trim();
            String[] w = ids.split("\\s+");
            assertThat(w).as("submit.sh printed " + ids).hasSize(4);
            String array = w[1];
            String merge = w[3];
            Map<String, LocalSlurm.Job> tasks = slurm.await(array, 120);
            Map<String, LocalSlurm.Job> merged = slurm.await(merge, 60);
            String logs = logs(out.resolve("logs"));
            assertThat(tasks).as(logs).hasSize(SHARDS);
            assertThat(tasks.values()).as(logs).allMatch(t -> t.state().equals("COMPLETED")
                    && t.exitCode().equals("0:0"));
            assertThat(merged.values()).as(logs).singleElement().matches(j -> j.state()
                    .equals("COMPLETED") && j.exitCode().equals("0:0"));
            for (int k = 0; k < SHARDS; k++) {
                // Each task flew its shard, 12 of the 48 runs, itself.
                assertThat(Files.readString(out.resolve("logs/study-" + array + "_" + k
                        + ".out"))).contains("shard " + k + "/" + SHARDS + " of `sweep "
                                + "sweep-loss.json`: 12 of its 48 runs; 12 flown");
            }
            double cluster = (System.nanoTime() - start) / 1e9 - up;

            Path whole = slurm.dir().resolve("unsharded");
            String one = slurm.run(List.of(java, "-jar", jar.toString(), "sweep", sweep,
                    "--out", whole.toString()));
            assertThat(one).contains("48 runs (48 flown, 0 recorded before)");
            assertSameOutputs(whole, out);

            Path par = slurm.dir().resolve("parallel");
            slurm.run(List.of("parallel", "-j", "2", java, "-jar", jar.toString(), "sweep",
                    sweep, "--shard", "{}/" + SHARDS, "--threads", "1", "--out",
                    par.toString(), ":::", "0", "1", "2", "3"), Map.of("PARALLEL_HOME",
                            slurm.dir().resolve("parallel-home").toString()));
            slurm.run(List.of(java, "-jar", jar.toString(), "merge", par.toString()));
            assertSameOutputs(whole, par);
            System.out.printf(Locale.ROOT, "Slurm array test: cluster up in %.1f s, %d-task "
                    + "array and merge job done in %.1f s, %.1f s in all%n", up, SHARDS,
                    cluster, (System.nanoTime() - start) / 1e9);
        }
    }

    /**
     * Asserts that {@code merged} holds the files of {@code unsharded} with the same bytes, the
     * record folder and the job logs aside (records carry wall times).
     */
    private static void assertSameOutputs(Path unsharded, Path merged) throws IOException {
        Map<String, byte[]> a = outputs(unsharded);
        Map<String, byte[]> b = outputs(merged);
        assertThat(a).containsKeys("sweep.csv", "sweep.md", "sweep.svg", "study.json");
        assertThat(b.keySet()).isEqualTo(a.keySet());
        for (String f : a.keySet()) {
            assertThat(b.get(f)).as(merged.resolve(f) + " against " + unsharded.resolve(f))
                    .isEqualTo(a.get(f));
        }
    }

    private static Map<String, byte[]> outputs(Path dir) throws IOException {
        Map<String, byte[]> files = new TreeMap<>();
        try (Stream<Path> s = Files.walk(dir)) {
            for (Path p : s.filter(Files::isRegularFile).toList()) {
                String rel = dir.relativize(p).toString();
                if (!rel.startsWith("records/") && !rel.startsWith("logs/")) {
                    files.put(rel, Files.readAllBytes(p));
                }
            }
        }
        return files;
    }

    private static String logs(Path dir) throws IOException {
        if (!Files.isDirectory(dir)) {
            return "(no job logs)";
        }
        List<String> out = new ArrayList<>();
        try (Stream<Path> s = Files.list(dir)) {
            for (Path p : s.sorted().toList()) {
                out.add("== " + p.getFileName() + "\n" + LocalSlurm.tail(p));
            }
        }
        return String.join("\n", out);
    }

    private static Path simJar() throws IOException, InterruptedException {
        Path jar = SIM_JAR.toAbsolutePath().normalize();
        if (!Files.isRegularFile(jar)) {
            fail("the simulator jar " + jar + " is missing: `./mvnw -B verify` packages it "
                    + "before the integration tests; alone, run `./mvnw -B -pl mbcap-sim -am "
                    + "verify -Dit.test=SlurmArrayIT`");
        }
        Process v = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java")
                .toString(), "-jar", jar.toString(), "--version").redirectErrorStream(true)
                .start();
        String out = new String(v.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertThat(v.waitFor(60, TimeUnit.SECONDS)).isTrue();
        assertThat(out).as("the jar runs").startsWith("mbcap-sim ");
        return jar;
    }
}
