package org.mbcap.companion;

import static org.assertj.core.api.Assertions.assertThat;

import java.net.DatagramSocket;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermission;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mbcap.control.FleetKey;
import picocli.CommandLine;

/**
 * The CLI in-process without a fleet: keygen, --help everywhere, bad command lines and key
 * files with their exit codes, and what the commands say when no UAV is on the air.
 */
class CompanionCliTest {

    private static String freePort() throws Exception {
        try (DatagramSocket s = new DatagramSocket(0)) {
            return String.valueOf(s.getLocalPort());
        }
    }

    @Test
    void keygenWritesAnOwnerOnlyKeyAndNeverOverwritesWithoutForce(@TempDir Path dir)
            throws Exception {
        Path key = dir.resolve("keys/fleet.key");
        Cli.Result r = Cli.run("keygen", key.toString());
        assertThat(r.code()).as(r.toString()).isZero();
        FleetKey k = FleetKey.read(key);
        assertThat(r.out()).contains("Wrote fleet key " + k.idHex());
        assertThat(Files.getPosixFilePermissions(key)).containsExactlyInAnyOrder(
                PosixFilePermission.OWNER_READ, PosixFilePermission.OWNER_WRITE);

        Cli.Result again = Cli.run("keygen", key.toString());
        assertThat(again.code()).isEqualTo(ExitCodes.BAD_INPUT);
        assertThat(again.err()).contains("exists").contains("--force");
        assertThat(FleetKey.read(key)).isEqualTo(k);

        Cli.Result forced = Cli.run("keygen", key.toString(), "--force", "--json");
        assertThat(forced.code()).isZero();
        FleetKey k2 = FleetKey.read(key);
        assertThat(k2).isNotEqualTo(k);
        assertThat(forced.json().get("keyId").asText()).isEqualTo(k2.idHex());
    }

    @Test
    void everyCommandHasHelpAndExitCodes() {
        CommandLine top = Main.commandLine();
        assertThat(top.getSubcommands().keySet()).containsExactlyInAnyOrder("keygen",
                "discover", "status", "setup", "start", "hold", "resume", "land", "rtl",
                "recover", "beacons");
        Cli.Result topHelp = Cli.run("--help");
        assertThat(topHelp.code()).isZero();
        for (String name : top.getSubcommands().keySet()) {
            Cli.Result help = Cli.run(name, "--help");
            assertThat(help.code()).as(name).isZero();
            assertThat(help.out()).as(name).contains("Usage: mbcap-companion " + name)
                    .contains("Exit codes:");
        }
        assertThat(Cli.run("--version").out()).contains("mbcap-companion");
        assertThat(Cli.run().code()).isEqualTo(ExitCodes.USAGE);
    }

    @Test
    void badCommandLinesAndKeyFilesAreRefusedWithTheirCodes(@TempDir Path dir)
            throws Exception {
        Cli.Result noTarget = Cli.run("land", "--insecure");
        assertThat(noTarget.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(noTarget.err()).contains("--id=N | --all");
        Cli.Result both = Cli.run("land", "--all", "--id", "2", "--insecure");
        assertThat(both.code()).isEqualTo(ExitCodes.USAGE);
        Cli.Result keyless = Cli.run("land", "--all");
        assertThat(keyless.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(keyless.err()).contains("--fleet-key FILE").contains("--insecure");

        Path junk = dir.resolve("junk.key");
        Files.writeString(junk, "not a key\n");
        Cli.Result bad = Cli.run("discover", "--fleet-key", junk.toString());
        assertThat(bad.code()).isEqualTo(ExitCodes.BAD_INPUT);
        assertThat(bad.err()).contains(junk.toString()).contains("keygen");
        Cli.Result missing = Cli.run("status", "--fleet-key", dir.resolve("none").toString());
        assertThat(missing.code()).isEqualTo(ExitCodes.BAD_INPUT);

        Cli.Result port = Cli.run("status", "--insecure", "--port", "70000");
        assertThat(port.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(port.err()).contains("--port must be 1-65535");
    }

    /**
     * Issue 23, item 10: {@code --timeout 1e308} overflowed the deadline and sent nothing,
     * {@code --broadcast ::1} and {@code --id -3} were accepted. Each is now one line, exit 2,
     * before anything is sent.
     */
    @Test
    void durationsOutOfBoundsAnIpv6BroadcastAndANegativeIdAreRefusedInOneLine() {
        java.util.Map<String[], String> bad = new java.util.LinkedHashMap<>();
        bad.put(new String[] {"land", "--all", "--insecure", "--timeout", "1e308"},
                "--timeout must be more than 0 and at most 3600 seconds, was 1.0E308");
        bad.put(new String[] {"land", "--all", "--insecure", "--retry", "9", "--timeout", "5"},
                "--retry must be more than 0 and at most 5 seconds, was 9.0");
        bad.put(new String[] {"land", "--id", "-3", "--insecure"},
                "--id -3: UAV ids are positive");
        bad.put(new String[] {"status", "--insecure", "--broadcast", "::1"},
                "--broadcast ::1: an IPv4 broadcast address is needed");
        bad.put(new String[] {"discover", "--insecure", "--listen", "NaN"},
                "--listen must be more than 0");
        bad.put(new String[] {"status", "--insecure", "--watch", "--for", "-1"},
                "--for must be more than 0");
        bad.put(new String[] {"beacons", "--for", "1e300"}, "--for must be more than 0");
        bad.put(new String[] {"beacons", "--id", "0"}, "--id 0: UAV ids are positive");
        for (java.util.Map.Entry<String[], String> e : bad.entrySet()) {
            Cli.Result r = Cli.run(e.getKey());
            String what = String.join(" ", e.getKey());
            assertThat(r.code()).as(what).isEqualTo(ExitCodes.USAGE);
            assertThat(r.err()).as(what).startsWith("mbcap-companion: " + e.getValue());
            assertThat(r.err().strip().lines().count()).as(what).isEqualTo(1);
        }
    }

    @Test
    void withNoUavOnTheAirCommandsSayWhoDidNotAnswer(@TempDir Path dir) throws Exception {
        Path key = dir.resolve("fleet.key");
        Cli.run("keygen", key.toString());
        String port = freePort();
        Cli.Result discover = Cli.run("discover", "--fleet-key", key.toString(), "--port", port,
                "--listen", "0.5");
        assertThat(discover.code()).isEqualTo(ExitCodes.NO_ANSWER);
        assertThat(discover.out()).contains("No UAV heard");

        Cli.Result land = Cli.run("land", "--id", "7", "--fleet-key", key.toString(), "--port",
                port, "--timeout", "1.2", "--retry", "0.3");
        assertThat(land.code()).isEqualTo(ExitCodes.NO_ANSWER);
        assertThat(land.out()).contains("land UAV 7: 0 done, 0 refused, 1 did not answer")
                .containsPattern("sent [3-5] time")
                .contains("UAV 7").contains("NO ACK");

        Cli.Result all = Cli.run("rtl", "--all", "--json", "--insecure", "--port", port,
                "--timeout", "1");
        assertThat(all.code()).isEqualTo(ExitCodes.NO_ANSWER);
        assertThat(all.json().get("acks")).isEmpty();
        assertThat(all.err()).contains("INSECURE");
    }
}
