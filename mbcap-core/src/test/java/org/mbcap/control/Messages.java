package org.mbcap.control;

import java.util.Optional;
import java.util.OptionalDouble;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.copter.FlightMode;
import org.mbcap.geo.UtmPoint;
import org.mbcap.geo.UtmProjection;
import org.mbcap.protocol.ProtocolActivity;

/** Example messages and keys shared by the control tests. */
final class Messages {

    static final FleetKey KEY = FleetKey.of(bytes(1));
    static final FleetKey OTHER_KEY = FleetKey.of(bytes(2));
    static final long NOW = 1_760_000_000_000L;

    private Messages() {
    }

    static byte[] bytes(int seed) {
        byte[] b = new byte[FleetKey.BYTES];
        for (int i = 0; i < b.length; i++) {
            b[i] = (byte) (seed * 31 + i * 7);
        }
        return b;
    }

    static StatusReport status() {
        return new StatusReport(NodeState.FLYING, Optional.of(new ProtocolView(
                ProtocolActivity.ACTIVE, ProtocolState.STAND_STILL, 3, 2)), FlightMode.BRAKE,
                true, Optional.of(new UtmPoint(725_012.5, 4_372_001.25, 10)),
                Optional.of(UtmProjection.of(30, true)), 0.5, OptionalDouble.of(0.75), 2, 1, 0,
                "0.1.0", "MBCAP-e", false);
    }

    static Envelope statusFrom(long uav, long counter) {
        return new Envelope(uav, counter, NOW, status());
    }

    static Envelope command(long sender, long counter, long sentAt, Action action,
            Target target) {
        return new Envelope(sender, counter, sentAt, new Command(77, action, target));
    }

    static Envelope ack() {
        return new Envelope(2, 5, NOW, new Ack(99, 77, Action.LAND, Outcome.DONE,
                NodeState.FLYING, "landing; protocol stopped"));
    }
}
