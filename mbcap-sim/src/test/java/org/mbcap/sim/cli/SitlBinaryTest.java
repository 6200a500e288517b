package org.mbcap.sim.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.mbcap.sim.cli.CliRun.run;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mbcap.sim.run.ViaMavlinkSimulation;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.scenario.ScenarioLoader;
import org.mbcap.sim.sitl.HomeLocation;
import org.mbcap.sim.sitl.SitlProcesses;

/**
 * {@code run --sitl-binary}: arducopter is not installed here, so a stand-in script records
 * the command line it got (in its instance folder) and execs {@code mbcap-sim sitl} on the
 * port instance k of a real SITL would take (5760 + 10·k). The instances start at 40 ({@code
 * --base-port 6160}), clear of a SITL on 5760. It proves the launcher's command lines
 * (ArduSim's), the wait for the ports, the flight over MAVLink, and that every process is
 * gone at the end, also when one fails to start and on SIGINT. Bad input: one line, exit 2.
 */
class SitlBinaryTest {

    private static final String SCENARIO = """
            {"name": "two-short", "seed": 1, "protocol": "mbcap-e", "altitude": 10,
             "timeLimit": 300, "uavs": [
              {"id": 1, "speed": 10, "waypoints": [{"east": 0, "north": 0},
                                                   {"east": 60, "north": 0}]},
              {"id": 2, "speed": 10, "waypoints": [{"east": 0, "north": 300},
                                                   {"east": -60, "north": 300}]}]}
            """;

    private static final String BASE_PORT = "6160";
    private static final int FIRST = 40;


    /** Writes the stand-in arducopter; {@code failing} instance exits 3 at once. */
    private static Path fakeArducopter(Path dir, int failing) throws Exception {
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        String script = "#!/bin/sh\n"
                + "echo \"$$ $*\" > args.txt\n"
                + "i=''; home=''; speed=''\n"
                + "while [ $# -gt 0 ]; do case \"$1\" in\n"
                + "  -I*) i=\"${1#-I}\";; --home) home=\"$2\"; shift;;\n"
                + "  --speedup) speed=\"$2\"; shift;; esac; shift; done\n"
                + "[ \"$i\" = '" + failing + "' ] && { echo 'no eeprom'; exit 3; }\n"
                + "exec '" + java + "' -cp '" + System.getProperty("java.class.path") + "' "
                + "org.mbcap.sim.cli.Main sitl --count 1 --base-port $((5760 + 10 * i)) "
                + "--home \"$home\" --speedup \"$speed\"\n";
        Path p = dir.resolve("arducopter");
        Files.writeString(p, script);
        Files.setPosixFilePermissions(p, PosixFilePermissions.fromString("rwxr-xr-x"));
        return p;
    }

    private static long pidOf(Path args) throws Exception {
        return Long.parseLong(Files.readString(args).split(" ", 2)[0]);
    }

    private static boolean alive(long pid) {
        return ProcessHandle.of(pid).map(ProcessHandle::isAlive).orElse(false);
    }

    @Test
    void flysThroughOneSitlProcessPerUavAndKillsThemAtTheEnd(@TempDir Path dir)
            throws Exception {
        Path scenario = dir.resolve("two.json");
        Files.writeString(scenario, SCENARIO);
        Path binary = fakeArducopter(dir, -1);
        Path out = dir.resolve("out");
        CliRun o = run("run", scenario.toString(), "--sitl-binary", binary.toString(),
                "--speedup", "10", "--base-port", BASE_PORT, "--out", out.toString());
        assertThat(o.code()).as(o.out() + o.err()).isEqualTo(ExitCodes.OK);
        assertThat(o.out()).contains("--via-mavlink runs in real time sped up 10.0x")
                .contains("arducopter SITL processes; UAV 1 on tcp:127.0.0.1:6160, UAV 2 on "
                        + "tcp:127.0.0.1:6170")
                .contains("All UAVs finished").contains("0 soft (< 5 m), 0 hard (< 4 m)");
        Scenario s = ScenarioLoader.load(scenario);
        List<HomeLocation> homes = ViaMavlinkSimulation.homes(s);
        for (int i = 0; i < 2; i++) {
            int k = FIRST + i;
            Path args = out.resolve("sitl").resolve("sitl-" + k).resolve("args.txt");
            String line = Files.readString(args).strip();
            String expected = String.join(" ", SitlProcesses.commandLine(binary, k, 10,
                    Optional.empty(), homes.get(i)).subList(1, 9));
            assertThat(line.substring(line.indexOf(' ') + 1)).isEqualTo(expected);
            assertThat(expected).startsWith("-S -I" + k + " --model + --speedup 10 --home ");
            assertThat(alive(pidOf(args))).as("SITL instance %d still running", i).isFalse();
        }
        assertThat(out.resolve("metrics.json")).isNotEmptyFile();
        assertThat(out.resolve("paths/1_path.csv")).isNotEmptyFile();
        assertThat(Files.readString(out.resolve("events.jsonl"))).contains("\"finished\"");
    }

    @Test
    void aProcessThatDiesAtStartIsReportedAndTheOthersAreKilled(@TempDir Path dir)
            throws Exception {
        Path scenario = dir.resolve("two.json");
        Files.writeString(scenario, SCENARIO);
        Path binary = fakeArducopter(dir, FIRST + 1);
        Path out = dir.resolve("out");
        CliRun o = run("run", scenario.toString(), "--sitl-binary", binary.toString(),
                "--base-port", BASE_PORT, "--out", out.toString());
        assertThat(o.code()).isEqualTo(ExitCodes.UNAVAILABLE);
        assertThat(o.err()).contains("SITL instance 41 exited with code 3 before listening on "
                + "6170: no eeprom");
        long first = pidOf(out.resolve("sitl").resolve("sitl-40").resolve("args.txt"));
        assertThat(alive(first)).as("instance 0 killed").isFalse();
    }

    @Test
    void ctrlCStopsTheRunAndLeavesNoSitlProcessBehind(@TempDir Path dir) throws Exception {
        Path scenario = dir.resolve("two.json");
        Files.writeString(scenario, SCENARIO);
        Path binary = fakeArducopter(dir, -1);
        Path out = dir.resolve("out");
        Path log = dir.resolve("log.txt");
        Process p = SignallableSim.start(log, "run", scenario.toString(), "--sitl-binary",
                binary.toString(), "--base-port", BASE_PORT, "--out", out.toString());
        try {
            long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(90);
            while (!Files.readString(log).contains("taking off")
                    && p.isAlive() && System.nanoTime() < deadline) {
                Thread.sleep(100);
            }
            assertThat(p.isAlive()).as("still running: " + Files.readString(log)).isTrue();
            new ProcessBuilder("kill", "-INT", Long.toString(p.pid())).start().waitFor();
            assertThat(p.waitFor(60, TimeUnit.SECONDS)).as("exited").isTrue();
        } finally {
            p.destroyForcibly();
        }
        assertThat(p.exitValue()).isEqualTo(130);
        for (int i = FIRST; i < FIRST + 2; i++) {
            long pid = pidOf(out.resolve("sitl").resolve("sitl-" + i).resolve("args.txt"));
            assertThat(alive(pid)).as("SITL instance %d still running", i).isFalse();
        }
        assertThat(Files.readString(out.resolve("metrics.json"))).contains("\"interrupted\"");
        assertThat(Files.readString(log)).contains("Interrupted after");
    }

    @Test
    void aMissingOrNonExecutableBinaryIsOneLineAndExitTwo(@TempDir Path dir) throws Exception {
        Path scenario = dir.resolve("two.json");
        Files.writeString(scenario, SCENARIO);
        CliRun missing = run("run", scenario.toString(), "--via-mavlink", "--sitl-binary",
                dir.resolve("nope").toString(), "--out", dir.resolve("o1").toString());
        assertThat(missing.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(missing.err().strip()).isEqualTo("mbcap-sim: --sitl-binary "
                + dir.resolve("nope") + ": no such file");
        assertThat(dir.resolve("o1")).doesNotExist();

        Path plain = dir.resolve("arducopter");
        Files.writeString(plain, "#!/bin/sh\n");
        CliRun notExecutable = run("run", scenario.toString(), "--sitl-binary",
                plain.toString());
        assertThat(notExecutable.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(notExecutable.err().strip()).isEqualTo("mbcap-sim: --sitl-binary " + plain
                + ": not executable (chmod +x it)");

        Files.setPosixFilePermissions(plain, PosixFilePermissions.fromString("rwxr-xr-x"));
        CliRun badPort = run("run", scenario.toString(), "--sitl-binary", plain.toString(),
                "--base-port", "6165");
        assertThat(badPort.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(badPort.err().strip()).isEqualTo("mbcap-sim: --base-port 6165: arducopter "
                + "instance k listens on 5760 + 10*k (-I<k>), so give 5760, 5770, ...");

        CliRun both = run("run", scenario.toString(), "--via-mavlink", "--realtime");
        assertThat(both.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(both.err()).contains("not both");
        CliRun speedupAlone = run("run", scenario.toString(), "--speedup", "4");
        assertThat(speedupAlone.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(speedupAlone.err()).contains("need --via-mavlink");
    }
}
