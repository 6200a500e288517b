package org.mbcap.uav;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/**
 * Issue 23, item 10: inputs checked at the edge, before anything is opened, each with one line
 * and the documented exit code (before: {@code --control-port 70000} or {@code -1} failed with
 * "internal error" after the mission upload, {@code 0} and the beacon port were accepted,
 * {@code --fleet-key /dev/zero} crashed, a waypoint at -50 m was uploaded).
 */
class UavMainInputTest {

    @TempDir
    Path dir;

    private record Result(int code, String err) {
    }

    private Result run(String... args) {
        StringWriter err = new StringWriter();
        CommandLine cmd = UavMain.commandLine();
        cmd.setErr(new PrintWriter(err, true));
        cmd.setOut(new PrintWriter(new StringWriter(), true));
        int code = cmd.execute(args);
        return new Result(code, err.toString());
    }

    private String[] with(Path mission, String... more) {
        List<String> a = new ArrayList<>(List.of("--fc", "tcp:127.0.0.1:1", "--mission",
                mission.toString(), "--id", "7", "--log", dir.resolve("logs").toString()));
        a.addAll(List.of(more));
        return a.toArray(String[]::new);
    }

    private Path mission(double altitude) throws Exception {
        Path m = dir.resolve("m" + altitude + ".waypoints");
        Files.writeString(m, "QGC WPL 110\n"
                + "0\t1\t0\t16\t0\t0\t0\t0\t39.482594\t-0.346265\t20\t1\n"
                + "1\t0\t3\t22\t0\t0\t0\t0\t0\t0\t10\t1\n"
                + "2\t0\t3\t16\t0\t0\t0\t0\t39.4830\t-0.3460\t" + altitude + "\t1\n");
        return m;
    }

    private void refused(Result r, int code, String message) {
        assertThat(r.code()).as(r.err()).isEqualTo(code);
        assertThat(r.err()).startsWith("mbcap-uav: ").contains(message);
        assertThat(r.err().strip().lines().count()).as(r.err()).isEqualTo(1);
    }

    @Test
    void portsOutOfRangeOrSharedWithTheBeaconsAreACommandLineError() throws Exception {
        Path m = mission(10);
        for (String port : List.of("70000", "-1", "0")) {
            refused(run(with(m, "--insecure", "--control-port", port)), ExitCodes.USAGE,
                    "--control-port " + port + ": expected a UDP port 1-65535");
        }
        refused(run(with(m, "--insecure", "--control-port", "14650")), ExitCodes.USAGE,
                "--control-port 14650 is the beacon port");
        refused(run(with(m, "--insecure", "--broadcast", "127.255.255.255:15000",
                "--control-port", "15000")), ExitCodes.USAGE, "is the beacon port");
        refused(run(with(m, "--insecure", "--require-auth")), ExitCodes.USAGE,
                "--require-auth needs --fleet-key");
    }

    @Test
    void aDeviceAsKeyOrMissionAndAWaypointUnderGroundAreBadInput() throws Exception {
        refused(run(with(mission(10), "--fleet-key", "/dev/zero")), ExitCodes.BAD_INPUT,
                "--fleet-key /dev/zero is not a fleet key: not a regular file");
        refused(run(with(Path.of("/dev/zero"), "--insecure")), ExitCodes.BAD_INPUT,
                "--mission /dev/zero:0: not a regular file");
        refused(run(with(mission(-50), "--insecure")), ExitCodes.BAD_INPUT,
                "item 2: -50.0 m, below the ground");
        Path plain = Files.writeString(dir.resolve("a-file"), "x");
        refused(run("--fc", "tcp:127.0.0.1:1", "--mission", mission(10).toString(), "--id",
                "7", "--insecure", "--log", plain.toString()), ExitCodes.USAGE,
                "--log " + plain + " is a file, not a folder");
    }
}
