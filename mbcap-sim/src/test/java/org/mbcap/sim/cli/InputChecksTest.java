package org.mbcap.sim.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.mbcap.sim.cli.CliRun.run;

import java.io.RandomAccessFile;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Issue 23, item 10, in the simulator: a file as {@code --out} gave a stack trace and exit 1
 * after the whole run ({@code robustness} flew all 420 runs first), {@code run /dev/zero}
 * crashed and a 200 MB scenario took 6.5 GB of heap. Each is now one line and the documented
 * exit code, before anything flies.
 */
class InputChecksTest {

    @Test
    void aFileAsTheOutputFolderIsRefusedBeforeAnythingFlies(@TempDir Path dir)
            throws Exception {
        Path file = Files.writeString(dir.resolve("not-a-folder"), "x");
        String[][] commands = {
            {"run", "--demo", "--out", file.toString()},
            {"robustness", "--quick", "--out", file.toString()},
            {"brake-test", "--out", file.toString()},
        };
        for (String[] args : commands) {
            long t0 = System.nanoTime();
            CliRun o = run(args);
            assertThat(o.code()).as(String.join(" ", args)).isEqualTo(ExitCodes.UNAVAILABLE);
            assertThat(o.err()).isEqualTo("mbcap-sim: --out " + file + " is a file, not a "
                    + "folder" + System.lineSeparator());
            assertThat((System.nanoTime() - t0) / 1e9).as("refused before flying [s]")
                    .isLessThan(5);
        }
        Path inside = file.resolve("sub");
        CliRun o = run("run", "--demo", "--out", inside.toString());
        assertThat(o.code()).isEqualTo(ExitCodes.UNAVAILABLE);
        assertThat(o.err()).startsWith("mbcap-sim: --out " + inside + " cannot take the "
                + "outputs: ");
        assertThat(o.err().strip().lines().count()).isEqualTo(1);
    }

    @Test
    void aDeviceOrAHugeScenarioIsRefusedUnread(@TempDir Path dir) throws Exception {
        CliRun zero = run("run", "/dev/zero", "--out", dir.resolve("o").toString());
        assertThat(zero.code()).isEqualTo(ExitCodes.BAD_INPUT);
        assertThat(zero.err()).startsWith("mbcap-sim: ").contains("/dev/zero")
                .contains("not a regular file").doesNotContain("Exception");
        Path huge = dir.resolve("huge.json");
        try (RandomAccessFile f = new RandomAccessFile(huge.toFile(), "rw")) {
            f.setLength(200L << 20);  // sparse: 200 MB without writing them
        }
        CliRun big = run("run", huge.toString(), "--out", dir.resolve("o").toString());
        assertThat(big.code()).isEqualTo(ExitCodes.BAD_INPUT);
        assertThat(big.err()).contains("209715200 bytes, more than the 16777216 a scenario "
                + "may have");
    }

    @Test
    void aGroundStationNeedsARealTimeRunAndAUdpAddress(@TempDir Path dir) throws Exception {
        CliRun fast = run("run", "--demo", "--gcs", "udp:127.0.0.1:14550", "--out",
                dir.toString());
        assertThat(fast.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(fast.err()).isEqualTo("mbcap-sim: --gcs and --tlog need --realtime or "
                + "--via-mavlink (a fast-time run is over before a ground station sees it)"
                + System.lineSeparator());
        CliRun tcp = run("run", "--demo", "--realtime", "--gcs", "tcp:127.0.0.1:5760",
                "--out", dir.toString());
        assertThat(tcp.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(tcp.err()).contains("--gcs tcp:127.0.0.1:5760: expected udp:HOST:PORT");
    }

    @Test
    void theBeaconPortMayNotBeTheControlPort(@TempDir Path dir) throws Exception {
        int port = org.mbcap.sim.run.RealTimeSimulation.freeUdpPort();
        CliRun o = run("run", "--demo", "--realtime", "--udp", "--udp-port",
                Integer.toString(port), "--insecure", "--control-port",
                Integer.toString(port), "--out", dir.toString());
        assertThat(o.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(o.err()).contains("--udp-port " + port + " is the control port");
    }
}
