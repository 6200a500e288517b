package org.mbcap.uav.mavlink.gcs;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import io.dronefleet.mavlink.MavlinkConnection;
import io.dronefleet.mavlink.common.AdsbVehicle;
import io.dronefleet.mavlink.common.CommandLong;
import io.dronefleet.mavlink.common.MavCmd;
import io.dronefleet.mavlink.common.ParamRequestRead;
import io.dronefleet.mavlink.common.GlobalPositionInt;
import io.dronefleet.mavlink.common.MavSeverity;
import io.dronefleet.mavlink.common.Statustext;
import io.dronefleet.mavlink.minimal.Heartbeat;
import java.net.DatagramPacket;
import java.net.DatagramSocket;
import java.net.InetSocketAddress;
import java.net.SocketTimeoutException;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.InetAddress;
import java.nio.ByteBuffer;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.OptionalDouble;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.Consumer;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mbcap.beacon.Beacon;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.copter.Copter;
import org.mbcap.copter.FlightMode;
import org.mbcap.copter.Telemetry;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmPoint;
import org.mbcap.geo.UtmProjection;
import org.mbcap.protocol.ProtocolEvent;
import org.mbcap.protocol.ProtocolListener;
import org.mbcap.runtime.Clock;
import org.mbcap.uav.mavlink.Frames;
import org.mbcap.uav.mavlink.InboundMessage;
import org.mbcap.uav.mavlink.LinkSpecParser;
import org.mbcap.uav.mavlink.MavlinkCopter;
import org.mbcap.uav.mavlink.MavlinkCopterConfig;
import org.mbcap.uav.mavlink.TestVehicle;

/**
 * The parts of the live view that need no autopilot (issue 22): a simulated copter (the
 * {@code --realtime} run) shown as ArduCopter streams it, under its UAV id as system id; state
 * changes as STATUSTEXT from the companion component; a beacon as ADSB_VEHICLE; the
 * {@code --gcs} spelling; the .tlog of what was sent. Under a second.
 */
class LiveFleetTest {

    private static final GeoPoint HOME = new GeoPoint(39.482, -0.346, 12.0);
    private static final UtmProjection PLANE = UtmProjection.forHome(HOME);
    /** The UDP port the last datagram came from: the live port. */
    private static volatile int lastSender;

    @Test
    void aSimulatedCopterIsShownAsAnArduCopterWithItsStateTexts(@TempDir Path dir)
            throws Exception {
        try (DatagramSocket gcs = new DatagramSocket(new InetSocketAddress("127.0.0.1", 0))) {
            gcs.setSoTimeout(3000);
            FakeCopter copter = new FakeCopter();
            List<String> log = new CopyOnWriteArrayList<>();
            ProtocolListener events;
            try (LiveFleet live = LiveFleet.open(new LiveFleet.Settings(List.of(GcsEndpoint
                    .parse("udp:127.0.0.1:" + gcs.getLocalPort())), Optional.of(dir), ""),
                    log::add)) {
                live.addSimulated(7, copter, Geo.fixed(PLANE, HOME.altitude()), Clock.system());
                assertThat(live.systemId(7)).contains(7);
                List<ProtocolEvent> seen = new ArrayList<>();
                events = live.events(7, seen::add);
                UtmPoint home = PLANE.toUtm(HOME);
                UtmPoint at = new UtmPoint(home.x() + 30, home.y() + 40, 25);
                copter.push(new Telemetry(0, at, 5, 1, Math.PI / 2, FlightMode.AUTO, true, 2,
                        OptionalDouble.empty()));
                events.onEvent(new ProtocolEvent.StateChanged(1, 7, ProtocolState.NORMAL,
                        ProtocolState.STAND_STILL, 9, "risk"));
                assertThat(seen).hasSize(1);

                List<InboundMessage> got = receive(gcs, m -> m.payload() instanceof Statustext,
                        m -> m.payload() instanceof GlobalPositionInt,
                        // The first heartbeat may come before the first sample: wait for AUTO.
                        m -> m.payload() instanceof Heartbeat h && h.customMode() == 3);
                for (InboundMessage m : got) {
                    assertThat(m.systemId()).isEqualTo(7);
                    if (m.payload() instanceof GlobalPositionInt g) {
                        GeoPoint truth = PLANE.toGeo(at);
                        assertThat(m.componentId()).isEqualTo(1);
                        assertThat(g.lat() / 1e7).isCloseTo(truth.latitudeDeg(), within(1e-7));
                        assertThat(g.lon() / 1e7).isCloseTo(truth.longitudeDeg(), within(1e-7));
                        assertThat(g.alt()).isEqualTo(37_000);  // 12 m home + 25 m
                        assertThat(g.relativeAlt()).isEqualTo(25_000);
                        assertThat(g.hdg()).isEqualTo(9000);
                        assertThat(g.vy()).isEqualTo(500);  // east
                    } else if (m.payload() instanceof Heartbeat h) {
                        assertThat(h.customMode()).isEqualTo(FlightMode.AUTO.customMode());
                        assertThat(h.baseMode().value() & 128).isEqualTo(128);  // armed
                        assertThat(h.type().value()).isEqualTo(2);  // quadrotor
                    } else if (m.payload() instanceof Statustext t) {
                        assertThat(m.componentId()).isEqualTo(191);
                        assertThat(t.text()).isEqualTo("MBCAP: stand still, risk with UAV 9");
                        assertThat(t.severity().entry())
                                .isEqualTo(MavSeverity.MAV_SEVERITY_WARNING);
                    }
                }
                assertThat(live.tlog(7)).contains(dir.resolve("uav-7.tlog"));
            }
            assertThat(log).isEmpty();
            // The .tlog: stamped frames of what the ground station was sent.
            ByteBuffer b = ByteBuffer.wrap(Files.readAllBytes(dir.resolve("uav-7.tlog")));
            int frames = 0;
            while (b.hasRemaining()) {
                long micros = b.getLong();
                assertThat(micros).isGreaterThan(1_700_000_000_000_000L);
                assertThat(b.get(b.position()) & 0xFF).isEqualTo(0xFD);
                int len = b.get(b.position() + 1) & 0xFF;
                b.position(b.position() + 12 + len);
                frames++;
            }
            assertThat(frames).isGreaterThanOrEqualTo(6);
        }
    }

    /**
     * An autopilot that says system 1 shown as UAV 5 (SITL processes all say 1): its frames
     * re-encoded as system 5; a ground station's parameter read reaches it addressed to 1, its
     * arming command does not; the .tlog holds the link as it was (system 1).
     */
    @Test
    void anAutopilotIsShownUnderItsFleetIdAndTakesOnlyParameterReads(@TempDir Path dir)
            throws Exception {
        try (TestVehicle vehicle = new TestVehicle(HOME.latitudeDeg(), HOME.longitudeDeg(),
                HOME.altitude());
                DatagramSocket gcs = new DatagramSocket(new InetSocketAddress("127.0.0.1", 0))) {
            gcs.setSoTimeout(5000);
            MavlinkCopter copter = new MavlinkCopter(LinkSpecParser.parse(vehicle.spec()),
                    MavlinkCopterConfig.DEFAULTS, Clock.system());
            try (LiveFleet live = LiveFleet.open(new LiveFleet.Settings(List.of(GcsEndpoint
                    .parse("udp:127.0.0.1:" + gcs.getLocalPort())), Optional.of(dir), ""),
                    s -> { })) {
                live.addMavlink(5, copter, Geo.of(copter), false);
                copter.start();
                List<InboundMessage> got = receive(gcs, m -> m.payload() instanceof Heartbeat);
                assertThat(got.get(0).systemId()).isEqualTo(5);
                assertThat(got.get(0).componentId()).isEqualTo(1);
                // What a ground station sends back, from the address it heard the UAV on.
                MavlinkConnection back = MavlinkConnection.create(InputStream.nullInputStream(),
                        new DatagramTo(gcs, "127.0.0.1"));
                back.send2(255, 190, ParamRequestRead.builder().targetSystem(5)
                        .targetComponent(1).paramId("WPNAV_SPEED").paramIndex(-1).build());
                back.send2(255, 190, CommandLong.builder().targetSystem(5).targetComponent(1)
                        .command(MavCmd.MAV_CMD_COMPONENT_ARM_DISARM).param1(1).build());
                assertThat(TestVehicle.await(5, () -> !vehicle.received(
                        ParamRequestRead.class).isEmpty())).isTrue();
                ParamRequestRead relayed = vehicle.received(ParamRequestRead.class).get(0);
                assertThat(relayed.targetSystem()).isEqualTo(1);
                assertThat(relayed.paramId()).isEqualTo("WPNAV_SPEED");
                Thread.sleep(300);
                assertThat(vehicle.commands(400)).as("arming from the ground station").isEmpty();
                assertThat(vehicle.armed()).isFalse();
                assertThat(live.relayedRequests()).isEqualTo(1);
            } finally {
                copter.close();
            }
            ByteBuffer b = ByteBuffer.wrap(Files.readAllBytes(dir.resolve("uav-5.tlog")));
            int fromVehicle = 0;
            while (b.hasRemaining()) {
                b.getLong();
                int len = b.get(b.position() + 1) & 0xFF;
                int sysid = b.get(b.position() + 5) & 0xFF;
                fromVehicle += sysid == 1 ? 1 : 0;
                assertThat(sysid).as("the link's own ids: the vehicle's and ours").isIn(1, 255);
                b.position(b.position() + 12 + len);
            }
            assertThat(fromVehicle).isPositive();
        }
    }

    @Test
    void aBeaconIsAdsbTrafficWithItsPositionHeadingSpeedAndCallsign() {
        UtmPoint p0 = PLANE.toUtm(HOME).withZ(20);
        UtmPoint p1 = new UtmPoint(p0.x() - 3, p0.y() + 3, 20);  // north-west
        Beacon b = new Beacon(3, 0, ProtocolState.NORMAL, false, Beacon.NO_UAV, 5, 4.2f, 0,
                List.of(p0, p1));
        AdsbVehicle a = GcsMessages.adsb(b, new GeoPoint(HOME.latitudeDeg(),
                HOME.longitudeDeg(), 32), 0.4);
        assertThat(a.icaoAddress()).isEqualTo(3);
        assertThat(a.callsign()).isEqualTo("UAV3");
        assertThat(a.lat()).isEqualTo((int) Math.round(HOME.latitudeDeg() * 1e7));
        assertThat(a.lon()).isEqualTo((int) Math.round(HOME.longitudeDeg() * 1e7));
        assertThat(a.altitude()).isEqualTo(32_000);
        assertThat(a.heading()).isEqualTo(31_500);
        assertThat(a.horVelocity()).isEqualTo(420);
        assertThat(a.flags().value() & 0b11111).isEqualTo(0b11111);
        assertThat(a.emitterType().value()).isEqualTo(14);  // UAV
        assertThat(GcsMessages.callsign(0x0000_B827_EB12_3456L)).isEqualTo("EB123456");
        // A hovering neighbour: no heading claimed.
        Beacon still = new Beacon(3, 0, ProtocolState.NORMAL, false, Beacon.NO_UAV, 5, 0, 0,
                List.of(p0, p0));
        assertThat(GcsMessages.adsb(still, HOME, 0).flags().value() & 4).isZero();
    }

    @Test
    void theGcsOptionSaysWhatItExpects() {
        assertThat(GcsEndpoint.parse("udp:127.0.0.1:14550").address().getPort())
                .isEqualTo(14550);
        assertThat(GcsEndpoint.parse("udpout:127.0.0.1:14551").text())
                .isEqualTo("udp:127.0.0.1:14551");
        assertThatThrownBy(() -> GcsEndpoint.parse("tcp:127.0.0.1:5760"))
                .hasMessage("--gcs tcp:127.0.0.1:5760: expected udp:HOST:PORT, e.g. "
                        + "udp:127.0.0.1:14550");
        assertThatThrownBy(() -> GcsEndpoint.parse("udp:127.0.0.1:99999"))
                .hasMessageContaining("the port must be 1-65535");
        assertThat(LiveFleet.NONE.enabled()).isFalse();
        assertThat(LiveFleet.NONE.events(1, ProtocolListener.IGNORE))
                .isSameAs(ProtocolListener.IGNORE);
    }

    /** Receives until each of {@code wanted} has matched one message; returns the matches. */
    @SafeVarargs
    private static List<InboundMessage> receive(DatagramSocket s,
            java.util.function.Predicate<InboundMessage>... wanted) throws Exception {
        List<InboundMessage> got = new ArrayList<>();
        boolean[] done = new boolean[wanted.length];
        byte[] buf = new byte[512];
        int left = wanted.length;
        while (left > 0) {
            DatagramPacket p = new DatagramPacket(buf, buf.length);
            try {
                s.receive(p);
            } catch (SocketTimeoutException e) {
                throw new AssertionError("missing " + left + " of the messages; got " + got);
            }
            lastSender = p.getPort();
            for (InboundMessage m : Frames.decode(buf, p.getLength())) {
                for (int i = 0; i < wanted.length; i++) {
                    if (!done[i] && wanted[i].test(m)) {
                        done[i] = true;
                        left--;
                        got.add(m);
                    }
                }
            }
        }
        return got;
    }

    /** One datagram per frame to where the last datagram came from (the live port). */
    private static final class DatagramTo extends OutputStream {
        private final DatagramSocket socket;
        private final InetSocketAddress to;
        private final ByteArrayOutputStream frame = new ByteArrayOutputStream();

        DatagramTo(DatagramSocket socket, String host) throws IOException {
            this.socket = socket;
            this.to = new InetSocketAddress(InetAddress.getByName(host), lastSender);
        }

        @Override
        public void write(int b) {
            frame.write(b);
        }

        @Override
        public void flush() throws IOException {
            byte[] f = frame.toByteArray();
            frame.reset();
            socket.send(new DatagramPacket(f, f.length, to));
        }
    }

    /** A copter whose telemetry the test pushes. */
    private static final class FakeCopter implements Copter {
        private final List<Consumer<Telemetry>> listeners = new CopyOnWriteArrayList<>();

        void push(Telemetry t) {
            listeners.forEach(l -> l.accept(t));
        }

        @Override
        public Optional<Telemetry> telemetry() {
            return Optional.empty();
        }

        @Override
        public void addTelemetryListener(Consumer<Telemetry> listener) {
            listeners.add(listener);
        }

        @Override
        public boolean brake() {
            return false;
        }

        @Override
        public boolean goTo(UtmPoint target) {
            return false;
        }

        @Override
        public boolean resumeMission() {
            return false;
        }

        @Override
        public boolean land() {
            return false;
        }

        @Override
        public boolean returnToLaunch() {
            return false;
        }

        @Override
        public boolean loiter() {
            return false;
        }

        @Override
        public boolean arm() {
            return false;
        }

        @Override
        public boolean startMission() {
            return false;
        }

        @Override
        public boolean setSpeed(double speed) {
            return false;
        }
    }
}
