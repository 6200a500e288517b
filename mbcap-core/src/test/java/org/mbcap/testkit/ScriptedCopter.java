package org.mbcap.testkit;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.OptionalDouble;
import java.util.function.Consumer;
import org.mbcap.copter.Copter;
import org.mbcap.copter.FlightMode;
import org.mbcap.copter.Telemetry;
import org.mbcap.geo.UtmPoint;
import org.mbcap.mission.FlightPlan;

/**
 * A kinematic stand-in for a multicopter, for protocol tests: it flies its plan in AUTO with
 * limited acceleration, stops in BRAKE, flies to a target in GUIDED, holds in LOITER, and
 * lands and disarms in LAND. It starts airborne at the take-off point, AUTO, take-off reached.
 * Not the simulator's copter model (mbcap-sim); just enough motion for the state machine.
 */
public final class ScriptedCopter implements Copter {

    /** Horizontal acceleration limit [m/s²] (WPNAV_ACCEL 2.5 m/s²). */
    public static final double ACCEL = 2.5;
    /** Guided-mode speed [m/s]. */
    public static final double GUIDED_SPEED = 3.0;
    /** Waypoint radius [m] (WPNAV_RADIUS 2 m). */
    public static final double WP_RADIUS = 2.0;
    private static final double DESCENT = 1.5;

    private final FlightPlan plan;
    private final double plannedSpeed;
    private final List<Consumer<Telemetry>> listeners = new ArrayList<>();
    private double x;
    private double y;
    private double z;
    private double vx;
    private double vy;
    private double vz;
    private FlightMode mode = FlightMode.AUTO;
    private boolean armed = true;
    private int target = 1;
    private int lastReachedSeq;
    private UtmPoint guidedTarget;
    private Telemetry last;
    private boolean refuseGoTo;
    private boolean linkUp = true;
    private int lostResumes;
    private int refusedResumes;
    private int lostLandings;
    private int lostGoTos;
    private final List<String> commands = new ArrayList<>();

    /** Creates a copter hovering at the plan's take-off point, about to fly it at a speed. */
    public ScriptedCopter(FlightPlan plan, double plannedSpeed) {
        this.plan = plan;
        this.plannedSpeed = plannedSpeed;
        UtmPoint start = plan.point(0);
        this.x = start.x();
        this.y = start.y();
        this.z = start.z();
        this.lastReachedSeq = plan.waypoints().get(0).seq();
    }

    /** Makes every later goTo fail, as a flight controller that refuses GUIDED would. */
    public void refuseGoTo() {
        this.refuseGoTo = true;
    }

    /**
     * Loses the next {@code n} resumes: accepted, but the mode stays, as a request lost on the
     * link or given up unconfirmed by a MAVLink copter would be.
     */
    public void loseResumes(int n) {
        this.lostResumes = n;
    }

    /** Refuses the next {@code n} resumes (false, recorded as "resume refused"). */
    public void refuseResumes(int n) {
        this.refusedResumes = n;
    }

    /** Loses the next {@code n} landings: accepted, but the mode stays, as for resumes. */
    public void loseLandings(int n) {
        this.lostLandings = n;
    }

    /** Loses the next {@code n} goTos: accepted, but the mode stays, as for resumes. */
    public void loseGoTos(int n) {
        this.lostGoTos = n;
    }

    /** Switches to {@code m} as a pilot would with the RC: no command, nothing recorded. */
    public void takenOverIn(FlightMode m) {
        this.mode = m;
    }

    /** Sets what {@link #linkUp()} says, as a MAVLink copter whose heartbeat stopped would. */
    public void linkUp(boolean up) {
        this.linkUp = up;
    }

    @Override
    public boolean linkUp() {
        return linkUp;
    }

    /** Returns every command received, in order. */
    public List<String> commands() {
        return List.copyOf(commands);
    }

    /** Returns the current mode. */
    public FlightMode mode() {
        return mode;
    }

    /** Tells whether the motors are armed. */
    public boolean armed() {
        return armed;
    }

    /** Returns the true position. */
    public UtmPoint position() {
        return new UtmPoint(x, y, z);
    }

    /** Tells whether the last waypoint was reached. */
    public boolean finished() {
        return plan.isFinished(lastReachedSeq);
    }

    /** Advances the motion by {@code dt} seconds. */
    public void step(double dt) {
        if (!armed) {
            return;
        }
        switch (mode) {
            case AUTO -> flyMission(dt);
            case GUIDED -> {
                if (guidedTarget != null) {
                    flyTo(guidedTarget, GUIDED_SPEED, true, dt);
                } else {
                    brake(dt);
                }
            }
            case LAND -> {
                brake(dt);
                vz = -DESCENT;
            }
            default -> brake(dt);  // BRAKE, LOITER: stop and hold
        }
        x += vx * dt;
        y += vy * dt;
        z += vz * dt;
        if (mode != FlightMode.LAND) {
            vz = 0;
        }
        if (z <= 0) {
            z = 0;
            vz = 0;
            armed = false;  // landed: disarm
        }
    }

    /** Samples the telemetry at {@code now} and hands it to the listeners. */
    public void emitTelemetry(long now) {
        last = new Telemetry(now, position(), Math.hypot(vx, vy), vz,
                Math.atan2(vx, vy) < 0 ? Math.atan2(vx, vy) + 2 * Math.PI : Math.atan2(vx, vy),
                mode, armed, lastReachedSeq, OptionalDouble.empty());
        for (Consumer<Telemetry> l : listeners) {
            l.accept(last);
        }
    }

    private void flyMission(double dt) {
        if (target >= plan.size()) {
            mode = FlightMode.LAND;  // the missions of these tests end with a landing
            return;
        }
        UtmPoint wp = plan.point(target);
        boolean last = target == plan.size() - 1;
        flyTo(wp, plannedSpeed, last, dt);
        if (Math.hypot(wp.x() - x, wp.y() - y) <= WP_RADIUS) {
            lastReachedSeq = plan.waypoints().get(target).seq();
            target++;
        }
    }

    /** Accelerates toward {@code p} at up to {@code speed}, slowing to stop there if asked. */
    private void flyTo(UtmPoint p, double speed, boolean stopThere, double dt) {
        double dx = p.x() - x;
        double dy = p.y() - y;
        double dist = Math.hypot(dx, dy);
        double want = speed;
        if (stopThere) {
            want = Math.min(speed, Math.sqrt(2 * ACCEL * 0.8 * dist));
        }
        double wx = dist > 1e-9 ? dx / dist * want : 0;
        double wy = dist > 1e-9 ? dy / dist * want : 0;
        if (stopThere && dist < 0.05) {
            wx = 0;
            wy = 0;
        }
        accelerateToward(wx, wy, dt);
    }

    private void brake(double dt) {
        accelerateToward(0, 0, dt);
    }

    private void accelerateToward(double wx, double wy, double dt) {
        double ax = wx - vx;
        double ay = wy - vy;
        double dv = Math.hypot(ax, ay);
        double max = ACCEL * dt;
        if (dv > max) {
            ax = ax / dv * max;
            ay = ay / dv * max;
        }
        vx += ax;
        vy += ay;
    }

    // ---- Copter -------------------------------------------------------------------------

    @Override
    public Optional<Telemetry> telemetry() {
        return Optional.ofNullable(last);
    }

    @Override
    public void addTelemetryListener(Consumer<Telemetry> listener) {
        listeners.add(listener);
    }

    @Override
    public boolean brake() {
        commands.add("brake");
        mode = FlightMode.BRAKE;
        return true;
    }

    @Override
    public boolean goTo(UtmPoint target) {
        commands.add("goto");
        if (refuseGoTo) {
            return false;
        }
        if (lostGoTos > 0) {
            lostGoTos--;
            return true;
        }
        mode = FlightMode.GUIDED;
        guidedTarget = target;
        return true;
    }

    @Override
    public boolean resumeMission() {
        if (refusedResumes > 0) {
            refusedResumes--;
            commands.add("resume refused");
            return false;
        }
        commands.add("resume");
        if (lostResumes > 0) {
            lostResumes--;
            return true;
        }
        mode = FlightMode.AUTO;
        return true;
    }

    @Override
    public boolean land() {
        commands.add("land");
        if (lostLandings > 0) {
            lostLandings--;
            return true;
        }
        mode = FlightMode.LAND;
        return true;
    }

    @Override
    public boolean returnToLaunch() {
        commands.add("rtl");
        mode = FlightMode.RTL;
        return true;
    }

    @Override
    public boolean loiter() {
        commands.add("loiter");
        mode = FlightMode.LOITER;
        return true;
    }

    @Override
    public boolean arm() {
        armed = true;
        return true;
    }

    @Override
    public boolean startMission() {
        mode = FlightMode.AUTO;
        return true;
    }

    @Override
    public boolean setSpeed(double speed) {
        return true;
    }
}
