package org.mbcap.sim.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.mbcap.sim.cli.CliRun.run;

import java.net.DatagramPacket;
import java.net.DatagramSocket;
import java.net.InetSocketAddress;
import java.net.SocketTimeoutException;
import java.nio.file.Path;
import java.util.Set;
import java.util.TreeSet;
import java.util.concurrent.CompletableFuture;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mbcap.beacon.BeaconCodec;
import org.mbcap.beacon.DecodeResult;
import org.mbcap.protocol.MbcapParams;
import org.mbcap.sim.run.RealTimeSimulation;

/**
 * {@code run --realtime --udp --udp-port}: the beacons of a real-time run go where the output
 * says, so that another tool (mbcap-companion beacons) can listen; a real socket hears them.
 */
class UdpPortTest {

    @Test
    void aListenerOnThePrintedPortHearsBothUavs(@TempDir Path dir) throws Exception {
        int port = RealTimeSimulation.freeUdpPort();
        BeaconCodec codec = new BeaconCodec(MbcapParams.MBCAP_E.pointEncoding());
        Set<Long> heard = new TreeSet<>();
        try (DatagramSocket listener = new DatagramSocket(null)) {
            listener.setReuseAddress(true);
            listener.bind(new InetSocketAddress(port));
            listener.setSoTimeout(500);
            CompletableFuture<CliRun> flight = CompletableFuture.supplyAsync(() -> run("run",
                    "../scenarios/examples/face-to-face.json", "--realtime", "--udp",
                    "--udp-port", Integer.toString(port), "--time-limit", "4", "--no-report",
                    "--out", dir.toString()));
            byte[] buffer = new byte[2048];
            long until = System.nanoTime() + 30_000_000_000L;
            while (heard.size() < 2 && System.nanoTime() < until && !flight.isDone()) {
                DatagramPacket p = new DatagramPacket(buffer, buffer.length);
                try {
                    listener.receive(p);
                } catch (SocketTimeoutException e) {
                    continue;
                }
                if (codec.decode(p.getData(), 0, p.getLength()) instanceof DecodeResult.Decoded d) {
                    heard.add(d.beacon().senderId());
                }
            }
            CliRun o = flight.get();
            assertThat(o.code()).as(o.err()).isEqualTo(ExitCodes.OK);
            assertThat(o.out()).contains("beacons: real UDP broadcast to 127.255.255.255:" + port
                    + " (mbcap-companion beacons --port " + port + " --zone 30N hears them)");
        }
        assertThat(heard).containsExactly(1L, 2L);
    }

    @Test
    void aUdpPortNeedsUdpAndARealPort() {
        CliRun alone = run("run", "--demo", "--udp-port", "15000");
        assertThat(alone.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(alone.err()).contains("--udp-port needs --udp");
        CliRun zero = run("run", "--demo", "--realtime", "--udp", "--udp-port", "0");
        assertThat(zero.code()).isEqualTo(ExitCodes.USAGE);
    }
}
