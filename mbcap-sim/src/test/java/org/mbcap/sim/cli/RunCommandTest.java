package org.mbcap.sim.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.mbcap.sim.cli.CliRun.run;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The CLI in-process (picocli's setOut/execute), with real files. */
class RunCommandTest {

    private static final ObjectMapper JSON = new ObjectMapper();


    @Test
    void theDemoFliesAndWritesEveryOutput(@TempDir Path dir) throws Exception {
        CliRun o = run("run", "--demo", "--out", dir.toString(), "--outputs", "all");
        assertThat(o.code()).isEqualTo(ExitCodes.OK);
        assertThat(o.out()).contains("seed 1").contains("All UAVs finished")
                .contains("0 soft (< 5 m), 0 hard (< 4 m)").contains("Moving aside");
        for (String f : new String[] {"run.json", "metrics.json", "events.jsonl", "report.html",
            "demo-face-to-face.kmz", "demo-face-to-face.geojson", "paths/1_path.csv",
            "paths/2_path.csv", "mobility/1_mobility_NS2.txt", "mobility/2_mobility_NS2_3D.txt",
            "mobility/mobility_OMNeT-INET-BonnMotion.txt", "beacons/1_beacons.csv",
            "beacons/1_error_per_beacon.csv", "beacons/2_error_per_time.csv"}) {
            assertThat(dir.resolve(f)).as(f).isNotEmptyFile();
        }
        JsonNode manifest = JSON.readTree(dir.resolve("run.json").toFile());
        // The command line as given, which pastes back after "java -jar mbcap-sim.jar".
        assertThat(manifest.get("commandLine")).extracting(JsonNode::asText)
                .containsExactly("run", "--demo", "--out", dir.toString(), "--outputs", "all");
        assertThat(manifest.get("seed").asLong()).isEqualTo(1);
        assertThat(manifest.get("params").get("name").asText()).isEqualTo("MBCAP-e");
        assertThat(manifest.get("run").get("wallSeconds").asDouble()).isPositive();
        JsonNode metrics = JSON.readTree(dir.resolve("metrics.json").toFile());
        assertThat(metrics.get("fleet").get("finished").asInt()).isEqualTo(2);
        for (String line : Files.readAllLines(dir.resolve("events.jsonl"))) {
            assertThat(JSON.readTree(line).has("event")).isTrue();
        }
    }

    /** By default a run writes no mobility traces, the largest files; --outputs chooses. */
    @Test
    void outputsChoosesWhatARunWritesAndTheDefaultLeavesOutTheTraces(@TempDir Path dir)
            throws Exception {
        Path byDefault = dir.resolve("default");
        assertThat(run("run", "--demo", "--out", byDefault.toString()).code()).isZero();
        assertThat(byDefault.resolve("report.html")).isNotEmptyFile();
        assertThat(byDefault.resolve("paths/1_path.csv")).isNotEmptyFile();
        assertThat(byDefault.resolve("mobility")).doesNotExist();
        Path some = dir.resolve("some");
        CliRun o = run("run", "--demo", "--out", some.toString(), "--outputs", "mobility,kmz");
        assertThat(o.code()).isZero();
        assertThat(some.resolve("mobility/1_mobility_NS2.txt")).isNotEmptyFile();
        assertThat(some.resolve("demo-face-to-face.kmz")).isNotEmptyFile();
        assertThat(some.resolve("report.html")).doesNotExist();
        assertThat(some.resolve("paths")).doesNotExist();
        assertThat(some.resolve("metrics.json")).isNotEmptyFile();
        assertThat(o.out()).doesNotContain("open report.html");
        CliRun bad = run("run", "--demo", "--out", some.toString(), "--outputs", "report,ns3");
        assertThat(bad.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(bad.err()).contains("--outputs: unknown output 'ns3'; choose from report,"
                + " kmz, geojson, paths, mobility, beacons, all, none");
    }

    /** Plain "run" flies the demo, and says so. */
    @Test
    void runWithoutAScenarioSaysItFliesTheDemo(@TempDir Path dir) throws Exception {
        CliRun o = run("run", "--out", dir.toString(), "--outputs", "none");
        assertThat(o.code()).isZero();
        assertThat(o.err()).contains("no SCENARIO.json given: flying the built-in demo");
        assertThat(run("--help").out()).doesNotContain("no SCENARIO.json given");
    }

    /** The KMZ is written on a thread of its own; its failure still fails the run, named. */
    @Test
    void aKmzThatCannotBeWrittenFailsTheRunAfterTheOtherOutputs(@TempDir Path dir)
            throws Exception {
        Files.createDirectories(dir.resolve("demo-face-to-face.kmz"));  // in the file's way
        CliRun o = run("run", "--demo", "--out", dir.toString());
        assertThat(o.code()).isEqualTo(ExitCodes.UNAVAILABLE);
        assertThat(o.err()).contains("cannot write the outputs: ").contains(
                "demo-face-to-face.kmz").doesNotContain("internal error");
        for (String f : new String[] {"metrics.json", "events.jsonl", "report.html",
            "demo-face-to-face.geojson", "paths/1_path.csv"}) {
            assertThat(dir.resolve(f)).as(f).isNotEmptyFile();
        }
    }

    /** A large fleet's outputs take seconds to write: the run says so below its progress. */
    @Test
    void aLargeFleetSaysItIsWritingItsOutputs(@TempDir Path dir) throws Exception {
        Path scenario = dir.resolve("big.json");
        Files.writeString(scenario, """
                {"name": "big", "seed": 3, "protocol": "mbcap-e", "timeLimit": 3,
                 "channel": {"model": "fixed-range", "range": 800},
                 "randomFleet": {"uavs": %d, "areaSide": 5000, "minDistance": 100,
                   "segmentMin": 250, "segmentMax": 500, "alpha": 0.75, "waypoints": 5,
                   "altitude": 30, "speed": 10}}
                """.formatted(RunCommand.WRITING_NOTE_FROM));
        CliRun o = run("run", scenario.toString(), "--out", dir.resolve("out").toString());
        assertThat(o.code()).as(o.err()).isEqualTo(ExitCodes.OK);
        // What is written is named: a fleet this large writes the report and the KMZ only.
        assertThat(o.err()).contains("  writing report, kmz to " + dir.resolve("out") + " ...");
        assertThat(dir.resolve("out/big.kmz")).isNotEmptyFile();
        assertThat(dir.resolve("out/paths")).doesNotExist();
        CliRun small = run("run", "--demo", "--out", dir.resolve("demo").toString());
        assertThat(small.err()).doesNotContain("  writing ");
    }

    @Test
    void theSameSeedWritesIdenticalMetricsAndEvents(@TempDir Path dir) throws Exception {
        String scenario = "../scenarios/examples/perpendicular.json";
        Path a = dir.resolve("a");
        Path b = dir.resolve("b");
        Path c = dir.resolve("c");
        assertThat(run("run", scenario, "--seed", "7", "--no-report", "--out", a.toString())
                .code()).isZero();
        assertThat(run("run", scenario, "--seed", "7", "--no-report", "--out", b.toString())
                .code()).isZero();
        assertThat(run("run", scenario, "--seed", "8", "--no-report", "--out", c.toString())
                .code()).isZero();
        for (String f : new String[] {"metrics.json", "events.jsonl"}) {
            assertThat(Files.readAllBytes(a.resolve(f))).as(f)
                    .isEqualTo(Files.readAllBytes(b.resolve(f)));
        }
        assertThat(Files.readAllBytes(c.resolve("events.jsonl")))
                .isNotEqualTo(Files.readAllBytes(a.resolve("events.jsonl")));
    }

    @Test
    void withoutTheProtocolTheDemoPairCollides(@TempDir Path dir) {
        CliRun o = run("run", "--demo", "--protocol", "none", "--no-report", "--out",
                dir.toString());
        assertThat(o.code()).isZero();
        assertThat(o.out()).contains("protocol none").containsPattern("Collisions: [1-9]");
    }

    @Test
    void aBadScenarioExitsWithThree(@TempDir Path dir) throws Exception {
        Path bad = dir.resolve("bad.json");
        Files.writeString(bad, "{\"name\": \"x\", \"uavs\": [{\"id\": 1, \"speed\": 20, "
                + "\"waypoints\": [{\"east\": 0, \"north\": 0}, {\"east\": 9, \"north\": 0}]}]}");
        CliRun o = run("run", bad.toString(), "--out", dir.resolve("o").toString());
        assertThat(o.code()).isEqualTo(ExitCodes.BAD_INPUT);
        assertThat(o.err()).contains("bad.json: uavs[0].speed: must be within 0-15 m/s, was 20")
                .contains("scenarios/README.md");
        assertThat(dir.resolve("o")).doesNotExist();
    }

    private static String[] concat(String[] a, String[] b) {
        String[] all = java.util.Arrays.copyOf(a, a.length + b.length);
        System.arraycopy(b, 0, all, a.length, b.length);
        return all;
    }

    @Test
    void aBadProtocolIsAUsageError(@TempDir Path dir) {
        CliRun o = run("run", "--demo", "--protocol", "tcas", "--out", dir.toString());
        assertThat(o.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(o.err()).contains("mbcap-e, mbcap-i or none");
    }

    @Test
    void brakeTestWritesFigure4(@TempDir Path dir) throws Exception {
        CliRun o = run("brake-test", "--out", dir.toString());
        assertThat(o.code()).isEqualTo(ExitCodes.OK);
        // The copter stops like ArduCopter 3.5.7, not like the preset's fit (reference
        // Decision 2 as revised): brake-test measures it against the fit and says how far off.
        assertThat(o.out()).contains("arducopter-3.5 stops").contains("off MBCAP-e's fit on "
                + "average");
        assertThat(Files.readAllLines(dir.resolve("brake-test.csv")).get(0))
                .isEqualTo("speed_ms,measured_m,fit_m,error_pct");
        assertThat(Files.readString(dir.resolve("brake-test.svg"))).contains("<svg")
                .contains("MBCAP-e fit").contains("Measured distance")
                .contains("Fit of the measurements");
    }

    @Test
    void everyCommandHasHelp() {
        for (String c : new String[] {"run", "brake-test", "bench"}) {
            CliRun o = run(c, "--help");
            assertThat(o.code()).as(c).isZero();
            assertThat(o.out()).as(c).contains("Usage: mbcap-sim " + c);
        }
        assertThat(run("--help").out()).contains("Exit codes:");
    }
}
