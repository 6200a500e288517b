package org.mbcap.sim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.InstantSource;
import java.util.Set;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mbcap.control.Ack;
import org.mbcap.control.Action;
import org.mbcap.control.Command;
import org.mbcap.control.ControlCodec;
import org.mbcap.control.ControlInbox;
import org.mbcap.control.ControlProtocol;
import org.mbcap.control.ControlSecurity;
import org.mbcap.control.ControlSocket;
import org.mbcap.control.Envelope;
import org.mbcap.control.MessageCounter;
import org.mbcap.control.MessageType;
import org.mbcap.control.NodeState;
import org.mbcap.control.Outcome;
import org.mbcap.control.StatusReport;
import org.mbcap.control.Target;
import picocli.CommandLine;

/**
 * {@code mbcap-sim run --realtime} with the control protocol, in-process: the options are
 * checked, and a UAV told to wait for the companion stays on the ground until set up and
 * started over real UDP, then flies its mission and the run ends.
 */
class RunControlTest {

    private static final String HOP = "src/test/resources/scenarios/control-hop.json";

    private record Outcome2(int code, String out, String err) {
    }

    private static Outcome2 run(String... args) {
        CommandLine cmd = Main.commandLine();
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        cmd.setOut(new PrintWriter(out, true));
        cmd.setErr(new PrintWriter(err, true));
        int code = cmd.execute(args);
        return new Outcome2(code, out.toString(), err.toString());
    }

    @Test
    void controlOptionsAreCheckedBeforeAnythingFlies(@TempDir Path dir) throws Exception {
        Outcome2 fast = run("run", HOP, "--insecure", "--out", dir.toString());
        assertThat(fast.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(fast.err()).contains("needs --realtime");

        Outcome2 keyless = run("run", HOP, "--realtime", "--control-port", "14999", "--out",
                dir.toString());
        assertThat(keyless.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(keyless.err()).contains("needs --fleet-key FILE").contains("--insecure");

        Path junk = dir.resolve("junk.key");
        Files.writeString(junk, "not a key\n");
        Outcome2 badKey = run("run", HOP, "--realtime", "--fleet-key", junk.toString(),
                "--out", dir.toString());
        assertThat(badKey.code()).isEqualTo(ExitCodes.BAD_INPUT);
        assertThat(badKey.err()).contains(junk.toString()).contains("keygen");

        // With a key, --insecure only adds unsigned beacons (issue 23): the key is still read.
        Outcome2 both = run("run", HOP, "--realtime", "--fleet-key", junk.toString(),
                "--insecure", "--out", dir.toString());
        assertThat(both.code()).isEqualTo(ExitCodes.BAD_INPUT);
        assertThat(both.err()).contains(junk.toString());

        Outcome2 port = run("run", HOP, "--realtime", "--insecure", "--control-port", "70000",
                "--out", dir.toString());
        assertThat(port.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(port.err()).contains("--control-port must be 1-65535");
        assertThat(dir.resolve("run.json")).doesNotExist();
    }

    @Test
    void aUavWaitingForStartStaysDownUntilSetUpAndStarted(@TempDir Path dir) throws Exception {
        int port;
        try (DatagramSocket s = new DatagramSocket(0)) {
            port = s.getLocalPort();
        }
        ControlSecurity insecure = ControlSecurity.insecure();
        ControlCodec codec = new ControlCodec(insecure);
        MessageCounter counter = new MessageCounter(InstantSource.system());
        ControlInbox inbox = new ControlInbox("test", codec, Set.of(MessageType.STATUS,
                MessageType.ACK), InstantSource.system());
        try (ControlSocket companion = ControlSocket.open(InetAddress.getByName(
                "127.255.255.255"), port)) {
            CompletableFuture<Outcome2> flight = CompletableFuture.supplyAsync(() -> run("run",
                    HOP, "--realtime", "--insecure", "--wait-start", "--control-port",
                    String.valueOf(port), "--no-report", "--out", dir.toString()));
            byte[] buf = new byte[ControlProtocol.MAX_DATAGRAM_BYTES + 1];
            StatusReport waiting = null;
            long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(10);
            while (waiting == null && System.nanoTime() < end) {
                var got = companion.receive(buf, 200);
                if (got.isPresent()) {
                    var e = inbox.accept(buf, 0, got.get().length());
                    if (e.isPresent() && e.get().message() instanceof StatusReport s
                            && e.get().senderId() == 5) {
                        waiting = s;
                    }
                }
            }
            assertThat(waiting).as("a status from UAV 5").isNotNull();
            assertThat(waiting.state()).isEqualTo(NodeState.CONFIGURING);
            assertThat(waiting.armed()).isFalse();
            assertThat(waiting.protocolName()).isEqualTo("MBCAP-e");

            for (Action a : new Action[] {Action.SETUP, Action.START}) {
                // Sent again every second until acked, as the companion does: one datagram
                // may be lost on a loaded host, and a repeat is executed once, answered alike.
                Ack ack = null;
                long ackBy = System.nanoTime() + TimeUnit.SECONDS.toNanos(15);
                long sendAt = System.nanoTime();
                while (ack == null && System.nanoTime() < ackBy) {
                    if (System.nanoTime() >= sendAt) {
                        byte[] cmd = codec.encode(new Envelope(1, counter.next(),
                                System.currentTimeMillis(), new Command(a.code(), a,
                                        Target.everyUav())));
                        companion.broadcast(cmd, 0, cmd.length);
                        sendAt += TimeUnit.SECONDS.toNanos(1);
                    }
                    var got = companion.receive(buf, 200);
                    if (got.isPresent()) {
                        var e = inbox.accept(buf, 0, got.get().length());
                        if (e.isPresent() && e.get().message() instanceof Ack k
                                && k.requestId() == a.code()) {
                            ack = k;
                        }
                    }
                }
                assertThat(ack).as("the ack of " + a).isNotNull();
                assertThat(ack.outcome()).isEqualTo(Outcome.DONE);
            }
            Outcome2 o = flight.get(45, TimeUnit.SECONDS);
            assertThat(o.code()).as(o.err()).isEqualTo(ExitCodes.OK);
            assertThat(o.out()).contains("Control protocol on UDP port " + port)
                    .contains("INSECURE").contains("waiting for setup and start")
                    .contains("All UAVs finished");
        }
    }
}
