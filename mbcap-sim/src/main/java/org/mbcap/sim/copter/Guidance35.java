package org.mbcap.sim.copter;

import org.mbcap.geo.PlanarGeometry;

/**
 * ArduCopter 3.5's navigation, written from its behaviour (AC_WPNav and AC_PosControl 3.5,
 * control_brake, control_loiter, control_land): every waypoint without a hold time is "fast";
 * waypoints, GUIDED targets and take-offs are flown by the {@link LeashTrack}; BRAKE holds the
 * stopping point computed with 7.5 m/s² and LOITER's limits; LOITER releases the copter's
 * velocity through its fake wind resistance (WPNAV_LOIT_MAXA·v/WPNAV_LOIT_SPEED, at least
 * WPNAV_LOIT_MINA); LAND holds LOITER's stopping point and descends at WPNAV_SPEED_DN above
 * 10 m, LAND_SPEED below.
 */
final class Guidance35 extends Guidance {

    /** BRAKE_MODE_DECEL_RATE: the deceleration BRAKE's stopping point assumes [m/s²]. */
    private static final double BRAKE_DECEL = 7.5;
    /** The smallest LOITER speed limit (WPNAV_LOITER_SPEED_MIN) [m/s]. */
    private static final double MIN_LOITER_SPEED = 0.2;

    private enum Mode { TRACK, BRAKE, LOITER, LAND, CIRCLE }

    private final PositionControl35 xy = new PositionControl35();
    private final VerticalControl z = new VerticalControl();
    private final LeashTrack track = new LeashTrack();
    private final double[] point = new double[2];
    private final double ground;
    private Mode mode = Mode.LOITER;
    private double loiterAx;
    private double loiterAy;

    Guidance35(NavState state, CopterConfig config, double ground) {
        super(state, config);
        this.ground = ground;
        xy.setLimits(config.loiterSpeed(), config.loiterAccel(), config.loiterJerk());
        xy.targetX = state.x;
        xy.targetY = state.y;
        z.hold(state.z);
    }

    @Override
    void waypoint(double x, double y, double tz, boolean noHold, double[] next) {
        // 3.5 flies every waypoint without a hold time as a fast one (do_nav_wp).
        startLeg(x, y, tz, noHold);
    }

    @Override
    boolean reached() {
        return mode == Mode.TRACK && track.reached();
    }

    @Override
    void goTo(double x, double y, double tz) {
        startLeg(x, y, tz, false);
    }

    @Override
    void climb(double tz) {
        if (mode != Mode.TRACK) {
            enterTrack();
        }
        xy.stoppingPoint(state, point);
        startLeg(point[0], point[1], tz, false);
    }

    @Override
    double maxAccel(double leanAccel) {
        return PositionControl35.maxAccel(leanAccel);
    }

    @Override
    boolean landing() {
        return mode == Mode.LAND;
    }

    @Override
    void hold() {
        if (mode != Mode.TRACK) {
            enterTrack();
        }
        xy.stoppingPoint(state, point);
        startLeg(point[0], point[1], VerticalControl.stoppingAltitude(state, config), false);
    }

    @Override
    void keepTarget() {
        if (mode == Mode.TRACK && track.active()) {
            return;
        }
        hold();
    }

    /**
     * 3.5's AC_Circle moves the position target around the circle and flies it with the
     * position-only controller at WPNAV_SPEED and WPNAV_ACCEL, as a waypoint's target.
     */
    @Override
    void followCircle(double tz) {
        mode = Mode.CIRCLE;
        track.deactivate();
        xy.init(state);
        xy.setLimits(config.wpSpeed(), config.wpAccel(), config.jerkXY());
        xy.targetX = circle.px;
        xy.targetY = circle.py;
        z.hold(tz);
    }

    private void startLeg(double x, double y, double tz, boolean fast) {
        double fx;
        double fy;
        double fz;
        if (mode == Mode.TRACK && track.active()) {
            // A leg that follows a leg starts at the intermediate target (set_wp_destination).
            fx = xy.targetX;
            fy = xy.targetY;
            fz = track.targetZ();
        } else {
            enterTrack();
            xy.stoppingPoint(state, point);
            fx = point[0];
            fy = point[1];
            fz = VerticalControl.stoppingAltitude(state, config);
        }
        track.start(fx, fy, fz, x, y, tz, fast, state, xy, config);
    }

    private void enterTrack() {
        mode = Mode.TRACK;
        xy.init(state);
        xy.setLimits(config.wpSpeed(), config.wpAccel(), config.jerkXY());
    }

    @Override
    void brake() {
        mode = Mode.BRAKE;
        track.deactivate();
        xy.init(state);
        xy.setLimits(state.groundSpeed(), BRAKE_DECEL, config.loiterJerk());
        xy.stoppingPoint(state, point);
        xy.targetX = point[0];
        xy.targetY = point[1];
        loiterLimits();
        xy.desiredVx = 0;
        xy.desiredVy = 0;
        z.hold(VerticalControl.stoppingAltitude(state, config));
    }

    @Override
    void loiter() {
        mode = Mode.LOITER;
        track.deactivate();
        xy.init(state);
        loiterLimits();
        xy.targetX = state.x;
        xy.targetY = state.y;
        xy.desiredVx = state.vx;
        xy.desiredVy = state.vy;
        // The "fake wind" LOITER starts with, so the copter is not jerked to a stop.
        double speed = loiterSpeed();
        loiterAx = config.loiterAccel() * state.vx / speed;
        loiterAy = config.loiterAccel() * state.vy / speed;
        z.hold(VerticalControl.stoppingAltitude(state, config));
    }

    @Override
    void land() {
        mode = Mode.LAND;
        track.deactivate();
        // The stopping point with the limits of the mode LAND interrupts (land_start).
        xy.stoppingPoint(state, point);
        xy.init(state);
        loiterLimits();
        xy.targetX = point[0];
        xy.targetY = point[1];
        xy.desiredVx = 0;
        xy.desiredVy = 0;
        loiterAx = 0;
        loiterAy = 0;
        z.descend(descentRate());
    }

    @Override
    void speedChanged() {
        if (mode == Mode.TRACK) {
            track.limits(xy, config);
        }
    }

    @Override
    double targetZ() {
        return mode == Mode.TRACK ? track.targetZ() : z.targetZ();
    }

    @Override
    void step(double dt, double[] out) {
        double lean = config.leanAccel();
        switch (mode) {
            case TRACK -> {
                xy.setLimits(config.wpSpeed(), config.wpAccel(), config.jerkXY());
                track.advance(state, dt, xy, z, config);
                xy.updatePositionOnly(state, dt, lean, out);
            }
            case BRAKE -> xy.updateLimitedWithFeedForward(state, dt, lean, out);
            case CIRCLE -> {
                circle.advance(dt);
                xy.targetX = circle.px;
                xy.targetY = circle.py;
                xy.updatePositionOnly(state, dt, lean, out);
            }
            case LOITER -> {
                releaseVelocity(dt);
                xy.updateLimitedWithFeedForward(state, dt, lean, out);
            }
            case LAND -> {
                releaseVelocity(dt);
                xy.updateLimitedWithFeedForward(state, dt, lean, out);
                z.descend(descentRate());
            }
            default -> throw new IllegalStateException("unknown mode " + mode);
        }
        out[2] = z.accel(state, config);
    }

    private void loiterLimits() {
        xy.setLimits(loiterSpeed(), config.loiterAccel(), config.loiterJerk());
    }

    private double loiterSpeed() {
        return Math.max(MIN_LOITER_SPEED, config.loiterSpeed());
    }

    private double descentRate() {
        return state.z - ground > config.landAltLow() ? config.descentSpeed()
                : config.landSpeed();
    }

    /**
     * LOITER's desired velocity with the sticks centred (3.5 {@code
     * calc_loiter_desired_velocity}): the initial fake wind fades at WPNAV_LOIT_JERK and a
     * drag of WPNAV_LOIT_MAXA·v/WPNAV_LOIT_SPEED, at least WPNAV_LOIT_MINA, slows it.
     */
    private void releaseVelocity(double dt) {
        double limit = loiterSpeed();
        double dax = -loiterAx;
        double day = -loiterAy;
        double n = PlanarGeometry.hypot(dax, day);
        double most = config.loiterJerk() * dt;
        if (n > most) {
            dax *= most / n;
            day *= most / n;
        }
        loiterAx += dax;
        loiterAy += day;
        double vx = xy.desiredVx + loiterAx * dt;
        double vy = xy.desiredVy + loiterAy * dt;
        double v = PlanarGeometry.hypot(vx, vy);
        if (v > 0) {
            double drag = -config.loiterAccel() * dt * v / limit;
            drag = Math.min(drag, Math.max(-config.loiterMinAccel() * dt, -2 * v * dt));
            double nv = Math.max(v + drag, 0);
            vx *= nv / v;
            vy *= nv / v;
            v = nv;
        }
        if (v > limit) {
            vx *= limit / v;
            vy *= limit / v;
        }
        xy.desiredVx = vx;
        xy.desiredVy = vy;
    }
}
