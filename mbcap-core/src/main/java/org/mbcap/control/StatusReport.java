package org.mbcap.control;

import java.util.Optional;
import java.util.OptionalDouble;
import org.mbcap.copter.FlightMode;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmPoint;
import org.mbcap.geo.UtmProjection;

/**
 * What a UAV tells the companion every second; its sender id is the UAV id.
 *
 * @param state where it is in the experiment
 * @param protocol the MBCAP state, or empty when it flies without the protocol
 * @param mode the flight mode
 * @param armed whether the motors are armed
 * @param position where it is, in the run's UTM plane (z above the reference altitude), or
 *     empty before the first telemetry
 * @param plane the UTM zone of that plane, which a person needs to read the position (as
 *     latitude and longitude, {@link #geoPosition()}), or empty when unknown
 * @param speed ground speed [m/s]
 * @param battery remaining battery fraction 0..1, if the flight controller reports it
 * @param peersHeard how many other UAVs' beacons are fresh in its table
 * @param missionSeq the last mission item reached (0 before any), at most 65535
 * @param dropped control messages it dropped so far (malformed, wrongly signed, replayed...)
 * @param software its software version (at most {@link #MAX_TEXT_BYTES} bytes)
 * @param protocolName the protocol preset it flies ("MBCAP-e", "MBCAP-i", "none")
 * @param logFailing whether it cannot write its logs now (the protocol flies on; issue 23)
 */
public record StatusReport(NodeState state, Optional<ProtocolView> protocol, FlightMode mode,
        boolean armed, Optional<UtmPoint> position, Optional<UtmProjection> plane, double speed,
        OptionalDouble battery, int peersHeard, int missionSeq, long dropped, String software,
        String protocolName, boolean logFailing) implements ControlMessage {

    /** Longest software version or protocol name on the wire [bytes of UTF-8]. */
    public static final int MAX_TEXT_BYTES = 32;

    /** Checks every field fits the wire format. */
    public StatusReport {
        if (state == null || protocol == null || mode == null || position == null
                || plane == null || battery == null || software == null
                || protocolName == null) {
            throw new IllegalArgumentException("every field of a status is required");
        }
        if (!(speed >= 0) || Double.isInfinite(speed)) {
            throw new IllegalArgumentException("speed must be finite and >= 0: " + speed);
        }
        if (battery.isPresent() && !(battery.getAsDouble() >= 0
                && battery.getAsDouble() <= 1)) {
            throw new IllegalArgumentException("battery is a fraction 0..1: " + battery);
        }
        if (peersHeard < 0 || peersHeard > 0xFFFF || missionSeq < 0 || missionSeq > 0xFFFF) {
            throw new IllegalArgumentException("peers and mission seq are 16-bit: "
                    + peersHeard + ", " + missionSeq);
        }
        if (dropped < 0 || dropped > 0xFFFF_FFFFL) {
            throw new IllegalArgumentException("dropped is a 32-bit counter: " + dropped);
        }
        WireText.check("software", software, MAX_TEXT_BYTES);
        WireText.check("protocolName", protocolName, MAX_TEXT_BYTES);
    }

    /** A status whose UTM zone is not known, of a UAV whose logs are written. */
    public StatusReport(NodeState state, Optional<ProtocolView> protocol, FlightMode mode,
            boolean armed, Optional<UtmPoint> position, double speed, OptionalDouble battery,
            int peersHeard, int missionSeq, long dropped, String software,
            String protocolName) {
        this(state, protocol, mode, armed, position, Optional.empty(), speed, battery,
                peersHeard, missionSeq, dropped, software, protocolName, false);
    }

    /**
     * Returns the position as latitude and longitude, with z (metres above the run's reference
     * altitude) as the altitude; empty unless both the position and its zone are known.
     */
    public Optional<GeoPoint> geoPosition() {
        if (position.isEmpty() || plane.isEmpty()) {
            return Optional.empty();
        }
        UtmPoint p = position.get();
        GeoPoint g = plane.get().toGeo(p);
        return Optional.of(new GeoPoint(g.latitudeDeg(), g.longitudeDeg(), p.z()));
    }

    @Override
    public MessageType type() {
        return MessageType.STATUS;
    }
}
