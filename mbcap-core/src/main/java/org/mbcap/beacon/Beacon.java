package org.mbcap.beacon;

import java.util.List;
import org.mbcap.geo.UtmPoint;

/**
 * One MBCAP beacon as sent on the air (paper Fig. 3, §4.3; reference §2.1).
 *
 * <p>Point {@code k} is the sender's predicted position {@code k} hops after the moment its
 * data was captured; the receiver dates that moment as its own receive time minus {@link
 * #ageNanos()}, so no clock synchronisation is needed.
 *
 * @param senderId unique UAV id; a higher id has right of way (§4.1)
 * @param event 16-bit counter of risk situations the sender has finished, 0..65535; compare
 *     with {@link #isNewerEvent(int, int)}, which handles wrap-around
 * @param state the sender's protocol state ({@code mode})
 * @param landing whether the sender has started landing ({@code land})
 * @param idAvoiding id of the UAV the sender is resolving a conflict with, or {@link #NO_UAV}
 * @param plannedSpeed planned mission ground speed [m/s] ({@code pspeed}), float32 on the wire
 * @param speed current ground speed [m/s], float32 on the wire
 * @param ageNanos time from the capture of the data to the sending of this beacon [ns] (Δt)
 * @param points current position followed by the predicted ones; at most {@link #MAX_POINTS}
 */
public record Beacon(long senderId, int event, ProtocolState state, boolean landing,
        long idAvoiding, float plannedSpeed, float speed, long ageNanos,
        List<UtmPoint> points) {

    /** The value of {@code idAvoiding} when the sender avoids no UAV (reference §1.2). */
    public static final long NO_UAV = -1;

    /** Most points one beacon can carry: 40 + 59 * 24 = 1456 bytes fits a 1472-byte datagram. */
    public static final int MAX_POINTS = 59;

    /** Checks the invariants that the wire format can express. */
    public Beacon {
        if (event < 0 || event > 0xFFFF) {
            throw new IllegalArgumentException("event is a 16-bit counter: " + event);
        }
        if (state == null) {
            throw new IllegalArgumentException("state is required");
        }
        if (!(plannedSpeed >= 0) || !(speed >= 0) || Float.isInfinite(plannedSpeed)
                || Float.isInfinite(speed)) {
            throw new IllegalArgumentException("speeds must be finite and >= 0: planned "
                    + plannedSpeed + ", current " + speed);
        }
        if (ageNanos < 0) {
            throw new IllegalArgumentException("age must be >= 0 ns: " + ageNanos);
        }
        points = List.copyOf(points);
        if (points.size() > MAX_POINTS) {
            throw new IllegalArgumentException("at most " + MAX_POINTS + " points: "
                    + points.size());
        }
    }

    /** Tells whether the sender resolves a conflict with {@code id}. */
    public boolean isAvoiding(long id) {
        return idAvoiding == id;
    }

    /** Returns the sender's current position (point 0). */
    public UtmPoint position() {
        if (points.isEmpty()) {
            throw new IllegalStateException("beacon of UAV " + senderId + " carries no point");
        }
        return points.get(0);
    }

    /**
     * Tells whether 16-bit event value {@code candidate} comes after {@code reference},
     * counting modulo 2^16 (reference Decision 4: "compared with wrap-around").
     */
    public static boolean isNewerEvent(int candidate, int reference) {
        return (short) (candidate - reference) > 0;
    }
}
