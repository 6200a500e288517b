package org.mbcap.uav;

import java.util.Locale;
import java.util.Optional;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import java.util.function.BooleanSupplier;
import java.util.function.Consumer;
import java.util.function.Supplier;
import org.mbcap.copter.FlightMode;
import org.mbcap.mission.FlightPlan;
import org.mbcap.mission.Mission;
import org.mbcap.runtime.Clock;
import org.mbcap.uav.mavlink.CommandResult;
import org.mbcap.uav.mavlink.MavlinkCopter;

/**
 * The flight steps a deployed UAV takes over MAVLink, shared by the deployment jar and by
 * {@code mbcap-sim run --via-mavlink} (docs/via-mavlink.md): wait for a condition or an
 * answer without outliving a stop; take off (GUIDED, arm, take off, AUTO); fly until landed
 * and disarmed, landing when a mission ends in the air. Timeouts count on {@code clock}, so a
 * sped-up vehicle clock keeps them in vehicle seconds; polls sleep 100 ms of wall time.
 */
public final class FlightSteps {

    private static final long POLL_MILLIS = 100;
    private static final long PROGRESS_NANOS = 5_000_000_000L;
    private static final long STEP_TIMEOUT_SECONDS = 10;

    private final Clock clock;
    private final Consumer<String> status;
    private final BooleanSupplier stopRequested;
    private final Supplier<String> stopReason;
    private final Consumer<String> onInterrupt;

    /**
     * Prepares the steps.
     *
     * @param clock the clock timeouts count on
     * @param status where one-line status reports go
     * @param stopRequested tells whether to give up waiting
     * @param stopReason why the stop was asked for, for messages
     * @param onInterrupt told when a waiting thread is interrupted (it should stop)
     */
    public FlightSteps(Clock clock, Consumer<String> status, BooleanSupplier stopRequested,
            Supplier<String> stopReason, Consumer<String> onInterrupt) {
        this.clock = clock;
        this.status = status;
        this.stopRequested = stopRequested;
        this.stopReason = stopReason;
        this.onInterrupt = onInterrupt;
    }

    /** Returns the take-off altitude: the mission's own, else {@code configured}, else WP1's. */
    public static double takeoffAltitude(Mission mission, FlightPlan plan,
            Optional<Double> configured) {
        if (mission.startsWithTakeoff()) {
            return plan.point(0).z();
        }
        return configured.orElse(plan.point(0).z());
    }

    /**
     * Takes off: planned speed, GUIDED, arm (confirmed by the heartbeat), take off to {@code
     * altitude} above home, climb to 90 % of it, AUTO.
     *
     * @return empty on success, else why it failed ("stopped" after a stop)
     */
    public Optional<String> takeOff(MavlinkCopter copter, double altitude, double speed) {
        copter.setSpeed(speed);
        Optional<String> failed = step("switch to GUIDED",
                () -> copter.changeMode(FlightMode.GUIDED));
        if (failed.isPresent()) {
            return failed;
        }
        failed = command("arm", copter.armDisarm(true));
        if (failed.isPresent()) {
            return failed;
        }
        if (!await(copter::armed, STEP_TIMEOUT_SECONDS, () -> { })) {
            return Optional.of(stopRequested.getAsBoolean() ? "stopped"
                    : "the heartbeat never said armed");
        }
        failed = command("take off", copter.takeoff(altitude));
        if (failed.isPresent()) {
            copter.armDisarm(false);
            return failed;
        }
        status.accept(String.format(Locale.ROOT, "taking off to %.1f m", altitude));
        double climbTimeout = 30 + 2 * altitude;
        if (!await(() -> copter.telemetry().map(t -> t.position().z() >= 0.9 * altitude)
                .orElse(false), climbTimeout, () -> { })) {
            copter.land();
            return Optional.of(stopRequested.getAsBoolean() ? "stopped"
                    : "did not reach the take-off altitude");
        }
        return step("switch to AUTO", () -> copter.changeMode(FlightMode.AUTO));
    }

    /**
     * Waits until the copter has landed and disarmed with its link up; once the plan is
     * finished, a mission that does not end on the ground itself lands or returns home as
     * {@code end} says, or holds there (HOLD: until the pilot takes over or a stop).
     *
     * @return true once landed, false on a stop
     */
    public boolean flyUntilLanded(MavlinkCopter copter, Mission mission, FlightPlan plan,
            FlightEnd end) {
        boolean act = !mission.endsOnGround() && end != FlightEnd.HOLD;
        boolean[] commanded = {false};
        return await(() -> {
            if (act && !commanded[0] && plan.isFinished(copter.lastReachedSeq())) {
                // the mission ends in the air
                commanded[0] = end == FlightEnd.RTL ? copter.returnToLaunch() : copter.land();
                if (commanded[0]) {
                    status.accept("mission finished: " + (end == FlightEnd.RTL
                            ? "returning home" : "landing"));
                }
            }
            return !copter.armed() && copter.linkUp();
        }, 0, () -> { });
    }

    private Optional<String> step(String what, Supplier<Future<FlightMode>> action) {
        try {
            get(action.get(), STEP_TIMEOUT_SECONDS);
            return stopRequested.getAsBoolean() ? Optional.of("stopped") : Optional.empty();
        } catch (ExecutionException | TimeoutException e) {
            String outcome = "cannot " + what + ": " + reason(e);
            status.accept(outcome);
            return Optional.of(outcome);
        }
    }

    private Optional<String> command(String what, Future<CommandResult> result) {
        CommandResult r;
        try {
            r = get(result, STEP_TIMEOUT_SECONDS);
        } catch (ExecutionException | TimeoutException e) {
            r = CommandResult.NO_ACK;
        }
        if (r != CommandResult.ACCEPTED) {
            String outcome = "cannot " + what + ": the flight controller answered " + r
                    + " (see its status texts in events.jsonl)";
            status.accept(outcome);
            return Optional.of(outcome);
        }
        return stopRequested.getAsBoolean() ? Optional.of("stopped") : Optional.empty();
    }

    /** Waits for {@code condition}; false on a timeout (0 = none) or a stop. */
    public boolean await(BooleanSupplier condition, double timeoutSeconds, Runnable progress) {
        long start = clock.nanoTime();
        long nextProgress = start + PROGRESS_NANOS;
        while (!stopRequested.getAsBoolean()) {
            if (condition.getAsBoolean()) {
                return true;
            }
            long now = clock.nanoTime();
            if (timeoutSeconds > 0 && now - start > timeoutSeconds * 1e9) {
                return false;
            }
            if (now >= nextProgress) {
                nextProgress += PROGRESS_NANOS;
                progress.run();
            }
            try {
                Thread.sleep(POLL_MILLIS);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                onInterrupt.accept("interrupt");
            }
        }
        return false;
    }

    /** Waits for {@code f}, but no longer than a stop. */
    public <T> T get(Future<T> f, long timeoutSeconds) throws ExecutionException,
            TimeoutException {
        long deadline = clock.nanoTime() + TimeUnit.SECONDS.toNanos(timeoutSeconds);
        while (!stopRequested.getAsBoolean() && clock.nanoTime() < deadline) {
            try {
                return f.get(POLL_MILLIS, TimeUnit.MILLISECONDS);
            } catch (TimeoutException e) {
                // poll again
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                onInterrupt.accept("interrupt");
            }
        }
        throw new TimeoutException(stopRequested.getAsBoolean() ? "stopped by "
                + stopReason.get() : "no answer in " + timeoutSeconds + " s");
    }

    /** Returns the message of {@code e} (its cause's for an ExecutionException). */
    public static String reason(Exception e) {
        Throwable c = e instanceof ExecutionException && e.getCause() != null ? e.getCause() : e;
        return c.getMessage() == null ? c.toString() : c.getMessage();
    }
}
