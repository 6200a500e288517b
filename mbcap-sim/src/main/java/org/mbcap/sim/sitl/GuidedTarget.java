package org.mbcap.sim.sitl;

import io.dronefleet.mavlink.common.SetPositionTargetGlobalInt;
import io.dronefleet.mavlink.common.SetPositionTargetLocalNed;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmPoint;

/**
 * What a SET_POSITION_TARGET_GLOBAL_INT or _LOCAL_NED asks of a GUIDED copter (mavlink-notes
 * §2.5, {@code handle_message_set_position_target_*}): a position to fly to, or a hold when the
 * target is one the virtual copter does not fly (velocity or acceleration only, an unknown
 * type mask) or an invalid one (bad frame, latitude or longitude), as ArduCopter stops for a
 * target it refuses. Position and velocity together fly to the position.
 */
public sealed interface GuidedTarget {

    /** POSITION_TARGET_TYPEMASK: the three position bits. */
    int POSITION_IGNORE = 1 | 2 | 4;
    /** The three velocity bits. */
    int VELOCITY_IGNORE = 8 | 16 | 32;
    /** The three acceleration bits. */
    int ACCELERATION_IGNORE = 64 | 128 | 256;

    /**
     * Fly to a point of the plane.
     *
     * @param point the target
     */
    record Position(UtmPoint point) implements GuidedTarget {
    }

    /**
     * Stop and hold where the copter stops.
     *
     * @param reason what was wrong with the target
     */
    record Hold(String reason) implements GuidedTarget {
    }

    /** Decodes a SET_POSITION_TARGET_GLOBAL_INT for {@code copter}. */
    static GuidedTarget of(SetPositionTargetGlobalInt m, SitlCopter copter) {
        GuidedTarget unflyable = positionOnly(value(m.typeMask()));
        if (unflyable != null) {
            return unflyable;
        }
        if (Math.abs((long) m.latInt()) > 900_000_000L
                || Math.abs((long) m.lonInt()) > 1_800_000_000L || !Float.isFinite(m.alt())) {
            return new Hold("invalid target position");
        }
        double z;
        switch (value(m.coordinateFrame())) {
            case 0, 5 -> z = copter.planeZOfAbsolute(m.alt());       // GLOBAL(_INT)
            case 3, 6, 10, 11 -> z = copter.planeZOfRelative(m.alt()); // RELATIVE_ALT, TERRAIN
            default -> {
                return new Hold("unsupported target frame " + value(m.coordinateFrame()));
            }
        }
        UtmPoint p = copter.geoFrame().toPlane(new GeoPoint(m.latInt() * 1e-7,
                m.lonInt() * 1e-7, 0));
        return new Position(new UtmPoint(p.x(), p.y(), z));
    }

    /** Decodes a SET_POSITION_TARGET_LOCAL_NED for {@code copter}. */
    static GuidedTarget of(SetPositionTargetLocalNed m, SitlCopter copter) {
        GuidedTarget unflyable = positionOnly(value(m.typeMask()));
        if (unflyable != null) {
            return unflyable;
        }
        if (!Float.isFinite(m.x()) || !Float.isFinite(m.y()) || !Float.isFinite(m.z())) {
            return new Hold("invalid target position");
        }
        LocalFrame frame = copter.localFrame();
        int f = value(m.coordinateFrame());
        double north = m.x();
        double east = m.y();
        if (f == 8 || f == 9) {                  // BODY_NED, BODY_OFFSET_NED: rotate by yaw
            double yaw = copter.state().heading();
            double n = north * Math.cos(yaw) - east * Math.sin(yaw);
            east = north * Math.sin(yaw) + east * Math.cos(yaw);
            north = n;
        }
        LocalFrame.Ned ned = new LocalFrame.Ned(north, east, m.z());
        return switch (f) {
            case 1 -> new Position(frame.fromNed(ned));                          // LOCAL_NED
            case 7, 8, 9 -> new Position(frame.offset(copter.truePosition(), ned)); // offsets
            default -> new Hold("unsupported target frame " + f);
        };
    }

    private static GuidedTarget positionOnly(int mask) {
        boolean pos = (mask & POSITION_IGNORE) != POSITION_IGNORE;
        boolean vel = (mask & VELOCITY_IGNORE) != VELOCITY_IGNORE;
        boolean acc = (mask & ACCELERATION_IGNORE) != ACCELERATION_IGNORE;
        if (pos && !acc) {
            return null;
        }
        if (!pos && (vel || acc)) {
            return new Hold("velocity and acceleration targets are not modelled");
        }
        if (pos && acc) {
            return new Hold("acceleration targets are not modelled");
        }
        return new Hold("a target with nothing to fly");
    }

    private static int value(io.dronefleet.mavlink.util.EnumValue<?> e) {
        return e == null ? 0 : e.value();
    }
}
