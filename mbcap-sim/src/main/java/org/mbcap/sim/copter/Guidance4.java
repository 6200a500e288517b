package org.mbcap.sim.copter;

import org.mbcap.geo.PlanarGeometry;

/**
 * ArduCopter 4.x's navigation, written from its behaviour (AC_WPNav with SCurve, AC_PosControl,
 * AC_Loiter, ModeBrake, ModeGuided and ModeLand of 4.x): waypoints are flown by the {@link
 * SCurveTrack} (a waypoint is fast only when a waypoint follows it); GUIDED position targets by
 * the position controller's own shaping (WPNAV_ACCEL, PSC_JERK_XY); BRAKE shapes the velocity to
 * zero with 7.5 m/s² and PSC_JERK_XY; LOITER brakes as AC_Loiter does (a drag of
 * g·tan(⅔·ANGLE_MAX)·v/LOIT_SPEED plus LOIT_BRK_ACCEL, each jerk-limited), starting from the
 * acceleration the copter flies with; LAND holds LOITER's stopping point and descends.
 */
final class Guidance4 extends Guidance {

    /** BRAKE_MODE_DECEL_RATE [m/s²]. */
    private static final double BRAKE_DECEL = 7.5;
    /** The S-curves' jerk onset: 2·ATC_INPUT_TC (0.15 s) [s]. */
    private static final double JERK_ONSET = 0.3;
    /** ATC_INPUT_TC, the attitude input time constant LOITER predicts with [s]. */
    private static final double INPUT_TC = 0.15;
    /** LOITER_VEL_CORRECTION_MAX [m/s]. */
    private static final double LOITER_CORRECTION = 2.0;
    private static final double MIN_LOITER_SPEED = 0.2;

    private enum Mode { TRACK, GUIDED, BRAKE, LOITER, LAND, CIRCLE }

    private final PositionControl4 xy = new PositionControl4();
    private final VerticalControl z = new VerticalControl();
    private final SCurveTrack track = new SCurveTrack();
    private final double[] point = new double[2];
    private final double ground;
    private Mode mode = Mode.LOITER;
    private double guidedX;
    private double guidedY;
    private double predictedAx;
    private double predictedAy;
    private double brakeAccel;

    Guidance4(NavState state, CopterConfig config, double ground) {
        super(state, config);
        this.ground = ground;
        xy.init(state);
        xy.setCorrection(LOITER_CORRECTION, config.loiterAccel());
        z.hold(state.z);
    }

    @Override
    void waypoint(double x, double y, double tz, boolean noHold, double[] next) {
        if (mode == Mode.TRACK && track.handOver(x, y, tz, noHold, next, config, JERK_ONSET)) {
            return;
        }
        double fx;
        double fy;
        double fz;
        if (mode == Mode.TRACK && track.active()) {
            fx = track.destinationX();
            fy = track.destinationY();
            fz = track.destinationZ();
        } else {
            enter(Mode.TRACK);
            PositionControl4.stoppingPoint(state, config.wpAccel(), point);
            fx = point[0];
            fy = point[1];
            fz = VerticalControl.stoppingAltitude(state, config);
        }
        track.start(fx, fy, fz, x, y, tz, noHold, next, config, JERK_ONSET);
    }

    @Override
    boolean reached() {
        if (mode != Mode.TRACK || !track.finished()) {
            return false;
        }
        if (track.fast()) {
            return true;
        }
        double dx = state.x - track.destinationX();
        double dy = state.y - track.destinationY();
        double dz = state.z - track.destinationZ();
        return Math.sqrt(dx * dx + dy * dy + dz * dz) <= config.wpRadius();
    }

    @Override
    void goTo(double x, double y, double tz) {
        if (mode != Mode.GUIDED) {
            enter(Mode.GUIDED);
        }
        guidedX = x;
        guidedY = y;
        z.hold(tz);
    }

    @Override
    void climb(double tz) {
        PositionControl4.stoppingPoint(state, config.wpAccel(), point);
        waypoint(point[0], point[1], tz, false, null);
    }

    @Override
    double maxAccel(double leanAccel) {
        return leanAccel;
    }

    @Override
    boolean landing() {
        return mode == Mode.LAND;
    }

    @Override
    void brake() {
        double v = state.groundSpeed();
        enter(Mode.BRAKE);
        xy.setCorrection(Math.max(v, 0.5), BRAKE_DECEL);
        z.hold(VerticalControl.stoppingAltitude(state, config));
    }

    @Override
    void loiter() {
        enter(Mode.LOITER);
        // The predicted acceleration starts as the one the copter flies with (init_target).
        predictedAx = state.tx;
        predictedAy = state.ty;
        brakeAccel = 0;
        z.hold(VerticalControl.stoppingAltitude(state, config));
    }

    @Override
    void hold() {
        if (mode == Mode.TRACK && track.active()) {
            return;
        }
        PositionControl4.stoppingPoint(state, config.wpAccel(), point);
        waypoint(point[0], point[1], VerticalControl.stoppingAltitude(state, config), false,
                null);
    }

    @Override
    void keepTarget() {
        hold();
    }

    /**
     * 4.x's AC_Circle hands the position controller the circle's position, velocity and
     * acceleration (input_pos_vel_accel_xy), with WPNAV_SPEED and WPNAV_ACCEL for the correction.
     */
    @Override
    void followCircle(double tz) {
        enter(Mode.CIRCLE);
        setCircleTarget();
        z.hold(tz);
    }

    private void setCircleTarget() {
        xy.px = circle.px;
        xy.py = circle.py;
        xy.vx = circle.vx;
        xy.vy = circle.vy;
        xy.ax = circle.ax;
        xy.ay = circle.ay;
    }

    @Override
    void land() {
        PositionControl4.stoppingPoint(state, config.loiterAccel(), point);
        enter(Mode.LAND);
        xy.px = point[0];
        xy.py = point[1];
        xy.vx = 0;
        xy.vy = 0;
        predictedAx = 0;
        predictedAy = 0;
        brakeAccel = 0;
        z.descend(descentRate());
    }

    private void enter(Mode m) {
        mode = m;
        xy.init(state);
        if (m != Mode.TRACK) {
            track.clear();
        }
        switch (m) {
            case TRACK, GUIDED, CIRCLE -> xy.setCorrection(config.wpSpeed(), config.wpAccel());
            case LOITER, LAND -> xy.setCorrection(LOITER_CORRECTION, config.loiterAccel());
            default -> {
                // BRAKE sets its own.
            }
        }
    }

    @Override
    void speedChanged() {
        if (mode == Mode.TRACK) {
            track.replan(config, JERK_ONSET);
        }
    }

    @Override
    double targetZ() {
        return mode == Mode.TRACK ? track.pz : z.targetZ();
    }

    @Override
    void step(double dt, double[] out) {
        double lean = config.leanAccel();
        switch (mode) {
            case TRACK -> {
                track.advance(dt, xy.errorX(state), xy.errorY(state), z.targetZ() - state.z,
                        state, config);
                xy.px = track.px;
                xy.py = track.py;
                xy.vx = track.vx;
                xy.vy = track.vy;
                xy.ax = track.ax;
                xy.ay = track.ay;
                z.track(track.pz, track.vz, track.az);
            }
            case GUIDED -> {
                Shaper4.integrate(xy, dt);
                Shaper4.towards(xy, guidedX, guidedY, config.wpSpeed(), config.wpAccel(),
                        config.jerkXY(), dt);
            }
            case BRAKE -> {
                double bx = xy.vx;
                double by = xy.vy;
                Shaper4.integrate(xy, dt);
                if (xy.vx * bx + xy.vy * by <= 0) {
                    xy.vx = 0;
                    xy.vy = 0;
                }
                Shaper4.velocity(xy, 0, 0, BRAKE_DECEL, config.jerkXY(), dt);
            }
            case CIRCLE -> {
                circle.advance(dt);
                setCircleTarget();
            }
            case LOITER -> releaseVelocity(dt);
            case LAND -> {
                releaseVelocity(dt);
                z.descend(descentRate());
            }
            default -> throw new IllegalStateException("unknown mode " + mode);
        }
        xy.update(state, dt, lean, out);
        out[2] = z.accel(state, config);
    }

    private double descentRate() {
        return state.z - ground > config.landAltLow() ? config.descentSpeed()
                : config.landSpeed();
    }

    /**
     * AC_Loiter's desired velocity with the sticks centred (4.x {@code calc_desired_velocity}):
     * the predicted acceleration fades with the attitude's time constant; a drag proportional to
     * the speed and the braking deceleration (sqrt-shaped, jerk-limited) slow the desired
     * velocity, which moves the target.
     */
    private void releaseVelocity(double dt) {
        double limit = Math.max(MIN_LOITER_SPEED, config.loiterSpeed());
        double fade = 1 - Math.exp(-dt / INPUT_TC);
        predictedAx -= predictedAx * fade;
        predictedAy -= predictedAy * fade;
        xy.px += xy.vx * dt;
        xy.py += xy.vy * dt;
        double vx = xy.vx + predictedAx * dt;
        double vy = xy.vy + predictedAy * dt;
        double v = PlanarGeometry.hypot(vx, vy);
        double bx = 0;
        double by = 0;
        if (v > 0) {
            double pilotMax = CopterConfig.GRAVITY
                    * Math.tan(Math.toRadians(config.angleMaxDeg() * 2 / 3));
            double drag = pilotMax * v / limit;
            double wanted = Math.max(0, Math.min(config.loiterBrakeAccel(),
                    SqrtController.output(v, 1.0, config.loiterJerk(), dt)));
            double j = config.loiterJerk() * dt;
            brakeAccel += Math.max(-j, Math.min(j, wanted - brakeAccel));
            bx = vx / v * brakeAccel;
            by = vy / v * brakeAccel;
            double nv = Math.max(v - (drag + brakeAccel) * dt, 0);
            vx *= nv / v;
            vy *= nv / v;
            v = nv;
        }
        if (v > limit) {
            vx *= limit / v;
            vy *= limit / v;
        }
        xy.vx = vx;
        xy.vy = vy;
        xy.ax = -bx;
        xy.ay = -by;
    }
}
