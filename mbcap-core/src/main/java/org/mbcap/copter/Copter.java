package org.mbcap.copter;

import java.util.Optional;
import java.util.function.Consumer;
import org.mbcap.geo.UtmPoint;

/**
 * A multicopter as MBCAP sees it: telemetry in, a handful of commands out. Implemented by the
 * simulator's virtual copter and by the MAVLink driver (ARCHITECTURE.md, "One idea").
 *
 * <p>Commands never block: each returns whether it could be handed to the flight controller
 * (false, for example, while the link is down) and its effect shows in later telemetry
 * (reference Decision 3). Implementations confirm and retry mode changes themselves.
 */
public interface Copter {

    /** Returns the newest telemetry, or empty before the first sample. */
    Optional<Telemetry> telemetry();

    /**
     * Registers {@code listener} to receive every new telemetry sample, on the thread that
     * produces it.
     */
    void addTelemetryListener(Consumer<Telemetry> listener);

    /** Stops as fast as possible and holds position (mode BRAKE; paper Fig. 2 "Stop"). */
    boolean brake();

    /**
     * Flies to {@code target} and holds there (GUIDED position target; paper Fig. 2 "Move
     * aside"); {@code target.z()} is the altitude above the run's reference.
     */
    boolean goTo(UtmPoint target);

    /** Resumes the mission toward its current target (mode AUTO; Fig. 2 "Resume"). */
    boolean resumeMission();

    /** Lands where it is (mode LAND; Fig. 2 "Land"). */
    boolean land();

    /** Returns to launch and lands (mode RTL). */
    boolean returnToLaunch();

    /** Holds position in LOITER, the mode a pilot takes over from. */
    boolean loiter();

    /**
     * Gives the sticks back to the pilot: cancels any RC override this side has sent (the
     * fleet companion's {@code recover}; reference §10, "recover control"). A copter that
     * never overrides the radio has nothing to release.
     */
    default boolean releaseRcOverrides() {
        return true;
    }

    /** Arms the motors. */
    boolean arm();

    /** Starts the loaded mission from its take-off item (mode AUTO while armed on the ground). */
    boolean startMission();

    /** Sets the planned horizontal speed [m/s] (DO_CHANGE_SPEED). */
    boolean setSpeed(double speed);

    /**
     * Tells whether commands can reach the flight controller now. A MAVLink copter says false
     * while its link is lost (no heartbeat for 3 s); the protocol then waits instead of
     * commanding. An in-process copter is always linked.
     */
    default boolean linkUp() {
        return true;
    }
}
