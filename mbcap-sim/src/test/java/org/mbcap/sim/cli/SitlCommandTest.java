package org.mbcap.sim.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.mbcap.sim.cli.CliRun.run;

import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.ServerSocket;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code mbcap-sim sitl} in-process: it serves and stops, and bad input fails in one line. */
class SitlCommandTest {

    @Test
    void servesEveryCopterOnItsOwnPortAndStopsAfterTheDuration() {
        CliRun o = run("sitl", "--count", "3", "--home", "-35.0,149.0,584,90", "--spacing",
                "20", "--speedup", "5", "--base-port", "0", "--duration", "0.5");
        assertThat(o.code()).as(o.err()).isEqualTo(ExitCodes.OK);
        assertThat(o.out()).contains("3 virtual copters, speedup 5, arducopter-3.5 (MAVLink1), "
                + "armable 40.9 s after its first connection")
                .contains("copter 1: tcp:127.0.0.1:").contains("sysid 3 compid 1")
                .contains("home -35.0000000,149.0000000,584.00,90.0").contains("Stopped.");
        // Copters 2 and 3 stand 20 m and 40 m east of the first.
        assertThat(o.out()).doesNotContainPattern("copter 2: .*home -35.0000000,149.0000000,");
    }

    @Test
    void theVehicleAndItsStartUpAreChosen() {
        CliRun o = run("sitl", "--vehicle", "arducopter-4", "--boot-scale", "0.5",
                "--base-port", "0", "--duration", "0.3");
        assertThat(o.code()).as(o.err()).isEqualTo(ExitCodes.OK);
        assertThat(o.out()).contains("1 virtual copter, speedup 1, arducopter-4 (MAVLink2), "
                + "armable 21.2 s after its first connection");
        CliRun quick = run("sitl", "--boot-scale", "0", "--base-port", "0", "--duration",
                "0.3");
        assertThat(quick.out()).contains("arducopter-3.5 (MAVLink1), armable at once");
    }

    @Test
    void badOptionsFailInOneLine() {
        CliRun vehicle = run("sitl", "--vehicle", "arducopter-9");
        assertThat(vehicle.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(vehicle.err().strip()).isEqualTo("mbcap-sim sitl: --vehicle 'arducopter-9': "
                + "known vehicles are arducopter-3.5, arducopter-4");
        CliRun scale = run("sitl", "--boot-scale", "2");
        assertThat(scale.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(scale.err()).contains("--boot-scale must be in [0, 1]: 2.0");
        CliRun refusing = run("sitl", "--count", "2", "--unarmable", "3");
        assertThat(refusing.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(refusing.err()).contains("--unarmable 3: there are 2 copters");
        CliRun count = run("sitl", "--count", "0");
        assertThat(count.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(count.err()).contains("--count must be 1..254: 0");
        CliRun home = run("sitl", "--home", "-35,abc,584");
        assertThat(home.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(home.err()).contains("home field 2 is not a number: 'abc'");
        CliRun speed = run("sitl", "--speedup", "0");
        assertThat(speed.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(speed.err()).contains("--speedup");
    }

    /** SITL's --defaults: the three formats, a value the model refuses, a bad line. */
    @Test
    void defaultsSetsAParameterFileOnEveryCopter(@TempDir Path dir) throws Exception {
        Path parm = dir.resolve("copter.parm");
        Files.writeString(parm, """
                # ArduPilot / MAVProxy
                WPNAV_SPEED 500
                ATC_RAT_PIT_P,0.2
                1\t1\tBATT_CAPACITY\t5000\t9
                MY_OWN_PARAM 3   # unknown: stored
                ANGLE_MAX -5
                """);
        CliRun o = run("sitl", "--count", "2", "--base-port", "0", "--duration", "0.3",
                "--defaults", parm.toString());
        assertThat(o.code()).as(o.err()).isEqualTo(ExitCodes.OK);
        assertThat(o.out()).contains("defaults: 5 parameters from " + parm
                + ", refused: ANGLE_MAX -5.0 is outside what the virtual copter flies");
        Path bad = dir.resolve("bad.parm");
        Files.writeString(bad, "WPNAV_SPEED 500\nWPNAV_ACCEL fast\n");
        CliRun b = run("sitl", "--base-port", "0", "--duration", "0.3", "--defaults",
                bad.toString());
        assertThat(b.code()).isEqualTo(ExitCodes.BAD_INPUT);
        assertThat(b.err()).contains(bad + ":2: WPNAV_ACCEL: not a number: 'fast'");
    }

    @Test
    void aPortInUseIsReportedWithItsNumber() throws Exception {
        try (ServerSocket taken = new ServerSocket()) {
            taken.bind(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0));
            int port = taken.getLocalPort();
            CliRun o = run("sitl", "--base-port", Integer.toString(port), "--duration", "1");
            assertThat(o.code()).isEqualTo(ExitCodes.UNAVAILABLE);
            assertThat(o.err()).contains("cannot listen on 127.0.0.1:" + port + " for copter 1");
        }
    }
}
