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
import org.mbcap.copter.Telemetry;
import org.mbcap.mission.FlightPlan;
import org.mbcap.mission.Mission;
import org.mbcap.runtime.Clock;
import org.mbcap.uav.mavlink.CommandResult;
import org.mbcap.uav.mavlink.MavlinkCopter;

/**
 * The flight steps a deployed UAV takes over MAVLink, shared by the deployment jar and by
 * {@code mbcap-sim run --via-mavlink} (docs/via-mavlink.md): wait for the flight controller,
 * then for it to say it can fly; take off (GUIDED, arm, take off, AUTO, planned speed); fly
 * until landed and disarmed, landing or returning home when a mission ends in the air (its
 * {@link FlightEnd}).
 *
 * <p>A real autopilot is not ready when it first answers: ArduCopter 3.5.7 refuses to arm for
 * about 41 s after it starts ("PreArm: Need 3D Fix", arducopter-measured.md §7). So arming, a
 * take-off and a mode change refused on the ground are tried again every {@link
 * #RETRY_SECONDS} until the start-up timeout, and the autopilot's latest reason is shown at
 * most every {@link #REPORT_SECONDS}: "waiting for the autopilot: PreArm: Need 3D Fix (26 s)".
 * Commands whose refusal would make the protocol predict wrongly (the planned speed) are
 * checked; in the air a failure lands the copter, and no disarm is ever sent to a copter that
 * is not on the ground. Timeouts count on {@code clock}, so a sped-up vehicle clock keeps them
 * in vehicle seconds; polls sleep 100 ms of wall time.
 */
public final class FlightSteps {

    /** How often a refused arm, take-off or mode change is tried again [s]. */
    public static final double RETRY_SECONDS = 2;
    /** How often the autopilot's reason is shown while waiting for it [s]. */
    public static final double REPORT_SECONDS = 5;
    /** The default start-up timeout [s of vehicle time]. */
    public static final double STARTUP_TIMEOUT = 120;
    /** How long after the streams an autopilot without EKF_STATUS_REPORT is assumed [s]. */
    static final double EKF_REPORT_WAIT = 10;
    /** Landed: disarmed with the link up, and no reboot, for this long [s]. */
    static final double LANDED_HOLD = 3;
    /** Above this height above home [m] a copter is in the air. */
    static final double ON_GROUND_BELOW = 1.0;
    /** A disarmed copter this high above home [m] did not land. */
    static final double IN_THE_AIR_ABOVE = 2.0;

    private static final long POLL_MILLIS = 100;
    private static final long STEP_TIMEOUT_SECONDS = 10;
    private static final int AIR_TRIES = 3;

    private final Clock clock;
    private final Consumer<String> status;
    private final BooleanSupplier stopRequested;
    private final Supplier<String> stopReason;
    private final Consumer<String> onInterrupt;

    /** How a flight that took off ended. */
    public enum End {
        /** Landed and disarmed, by its mission or a LAND. */
        LANDED,
        /** A stop was asked for in flight (the flight controller goes on by itself). */
        STOPPED,
        /** The flight controller rebooted or disarmed in the air, or came back disarmed. */
        FAILED
    }

    /**
     * How a flight ended, and why.
     *
     * @param end the kind of end
     * @param reason what happened, one line
     * @param timeNanos when: the disarm of a landing, else when it was seen [ns on the clock]
     */
    public record Outcome(End end, String reason, long timeNanos) {
    }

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
     * Waits for the flight controller's heartbeat, home, 3-D fix and a first position.
     *
     * @param timeoutSeconds how long [s], 0 for ever
     * @return empty once there, else why not ("stopped" after a stop)
     */
    public Optional<String> awaitConnected(MavlinkCopter copter, double timeoutSeconds) {
        if (await(() -> copter.linkUp() && copter.home().isPresent() && copter.gpsFix()
                && copter.telemetry().isPresent(), timeoutSeconds, () -> status.accept(
                "waiting for the flight controller: " + missing(copter)))) {
            return Optional.empty();
        }
        return Optional.of(stopRequested.getAsBoolean() ? "stopped" : String.format(
                Locale.ROOT, "the flight controller was not ready within %.0f s: %s",
                timeoutSeconds, missing(copter)));
    }

    /**
     * Waits until the autopilot says it can navigate: its EKF_STATUS_REPORT has an absolute
     * horizontal position and is out of constant-position mode (what ArduCopter's arming
     * needs in GUIDED and AUTO). An autopilot that sends no EKF_STATUS_REPORT within {@link
     * #EKF_REPORT_WAIT} s is taken as ready: the arm attempts then tell.
     *
     * @param timeoutSeconds how long [s], 0 for ever
     * @return empty once it can, else why not
     */
    public Optional<String> awaitCanFly(MavlinkCopter copter, double timeoutSeconds) {
        long start = clock.nanoTime();
        Reporter reporter = new Reporter(start, REPORT_SECONDS);
        boolean ok = await(() -> {
            if (copter.ekfPositionOk()) {
                return true;
            }
            if (copter.ekfFlags().isEmpty() && seconds(clock.nanoTime() - start)
                    >= EKF_REPORT_WAIT) {
                return true;  // no EKF report: the arm attempts decide
            }
            reporter.report(copter, "no position estimate yet");
            return false;
        }, timeoutSeconds, () -> { });
        if (ok) {
            return Optional.empty();
        }
        return Optional.of(stopRequested.getAsBoolean() ? "stopped" : String.format(
                Locale.ROOT, "the autopilot had no position estimate within %.0f s%s",
                timeoutSeconds, because(copter)));
    }

    /**
     * Takes off: plans the speed, then GUIDED, arm (confirmed by the heartbeat) and take off
     * to {@code altitude} above home, each tried again every {@link #RETRY_SECONDS} while the
     * autopilot refuses, for up to {@code startupTimeout} [s]; climbs to 90 % of it, AUTO, and
     * checks that the autopilot took the planned speed.
     *
     * @param startupTimeout how long a refusing autopilot is waited for [s], 0 for ever
     * @return empty on success, else why it failed ("stopped" after a stop)
     */
    public Optional<String> takeOff(MavlinkCopter copter, double altitude, double speed,
            double startupTimeout) {
        long start = clock.nanoTime();
        long deadline = startupTimeout > 0 ? start + nanos(startupTimeout) : Long.MAX_VALUE;
        copter.setSpeed(speed);  // planned; sent once AUTO has started (MavlinkCopter)
        // The first refusal is shown at once: a person sees why nothing happens.
        Reporter reporter = new Reporter(start, 0);
        while (true) {
            long attempt = clock.nanoTime();
            Optional<String> refusal = armedAndTakingOff(copter, altitude);
            if (refusal.isEmpty()) {
                break;
            }
            if (stopRequested.getAsBoolean()) {
                return Optional.of("stopped");
            }
            if (clock.nanoTime() >= deadline) {
                if (copter.armed() && onGround(copter)) {
                    copter.armDisarm(false);
                }
                String failed = String.format(Locale.ROOT, "the autopilot did not take off "
                        + "within %.0f s: %s%s", startupTimeout, refusal.get(),
                        because(copter));
                status.accept(failed);
                return Optional.of(failed);
            }
            reporter.report(copter, refusal.get());
            if (!await(() -> clock.nanoTime() - attempt >= nanos(RETRY_SECONDS), 0,
                    () -> { })) {
                return Optional.of("stopped");
            }
        }
        status.accept(String.format(Locale.ROOT, "taking off to %.1f m", altitude));
        double climbTimeout = 30 + 2 * altitude;
        if (!await(() -> copter.telemetry().map(t -> t.position().z() >= 0.9 * altitude)
                .orElse(false), climbTimeout, () -> { })) {
            copter.land();
            return Optional.of(stopRequested.getAsBoolean() ? "stopped"
                    : "did not reach the take-off altitude");
        }
        Optional<String> auto = inTheAir("switch to AUTO", () -> copter.changeMode(
                FlightMode.AUTO));
        if (auto.isPresent()) {
            copter.land();
            return auto;
        }
        return checkSpeed(copter, speed);
    }

    /**
     * One try of the ground steps: GUIDED unless there, armed unless so, then NAV_TAKEOFF.
     * Returns empty once the take-off was accepted, else the refusal.
     */
    private Optional<String> armedAndTakingOff(MavlinkCopter copter, double altitude) {
        if (copter.mode() != FlightMode.GUIDED) {
            Optional<String> failed = quietly(() -> copter.changeMode(FlightMode.GUIDED));
            if (failed.isPresent()) {
                return Optional.of("GUIDED not taken (" + failed.get() + ")");
            }
        }
        if (!copter.armed()) {
            CommandResult r = result(copter.armDisarm(true));
            if (r != CommandResult.ACCEPTED) {
                return Optional.of("arming refused (" + r + ")");
            }
            if (!await(copter::armed, STEP_TIMEOUT_SECONDS, () -> { })) {
                return Optional.of("the heartbeat never said armed");
            }
        }
        CommandResult r = result(copter.takeoff(altitude));
        return r == CommandResult.ACCEPTED ? Optional.empty()
                : Optional.of("take-off refused (" + r + ")");
    }

    /**
     * After AUTO has started, waits for the planned speed's DO_CHANGE_SPEED to be taken, and
     * lands if the autopilot refuses it: its beacons would predict a speed it does not fly.
     */
    private Optional<String> checkSpeed(MavlinkCopter copter, double speed) {
        await(() -> copter.speedOutcome().isPresent(), STEP_TIMEOUT_SECONDS, () -> { });
        CommandResult r = copter.speedOutcome().orElse(null);
        if (r == null && !stopRequested.getAsBoolean()) {
            r = result(copter.applySpeed(speed));  // AUTO was on already: send it here
        }
        if (stopRequested.getAsBoolean()) {
            return Optional.of("stopped");
        }
        if (r != CommandResult.ACCEPTED) {
            copter.land();
            String failed = String.format(Locale.ROOT, "the flight controller refused the "
                    + "planned speed %.1f m/s (DO_CHANGE_SPEED: %s): landing", speed, r);
            status.accept(failed);
            return Optional.of(failed);
        }
        return Optional.empty();
    }

    /**
     * Waits until the copter has landed and disarmed with its link up; once the plan is
     * finished, a mission that does not end on the ground itself lands or returns home as
     * {@code end} says, or holds there (HOLD: until the pilot takes over or a stop). A flight
     * controller that rebooted, disarmed in the air, or came back disarmed after losing its
     * link in flight has not landed: that ends as {@link End#FAILED}.
     */
    public Outcome flyUntilLanded(MavlinkCopter copter, Mission mission, FlightPlan plan,
            FlightEnd end) {
        boolean endsOnGround = mission.endsOnGround();
        boolean act = !endsOnGround && end != FlightEnd.HOLD;
        boolean[] commanded = {false};
        long reboots = copter.stats().reboots();
        long losses = copter.stats().linkLosses();
        String[] failure = {null};
        long[] landedSince = {Long.MIN_VALUE};
        boolean done = await(() -> {
            if (act && !commanded[0] && plan.isFinished(copter.lastReachedSeq())) {
                // the mission ends in the air
                commanded[0] = end == FlightEnd.RTL ? copter.returnToLaunch() : copter.land();
                if (commanded[0]) {
                    status.accept("mission finished: " + (end == FlightEnd.RTL
                            ? "returning home" : "landing"));
                }
            }
            if (copter.stats().reboots() > reboots) {
                failure[0] = "the flight controller rebooted in flight";
                return true;
            }
            if (copter.armed() || !copter.linkUp()) {
                landedSince[0] = Long.MIN_VALUE;
                return false;
            }
            long now = clock.nanoTime();
            if (landedSince[0] == Long.MIN_VALUE) {
                landedSince[0] = now;
            }
            // Disarmed: held a moment, so that a rebooted autopilot's clock (SYSTEM_TIME,
            // asked for again once its telemetry stops) can tell a reboot from a landing.
            if (now - landedSince[0] < nanos(LANDED_HOLD)) {
                return false;
            }
            if (height(copter) >= IN_THE_AIR_ABOVE) {
                failure[0] = String.format(Locale.ROOT, "the flight controller disarmed in "
                        + "the air (%.1f m above home)", height(copter));
            }
            return true;
        }, 0, () -> { });
        long at = landedSince[0] == Long.MIN_VALUE ? clock.nanoTime() : landedSince[0];
        if (!done) {
            return new Outcome(End.STOPPED, "stopped in flight", clock.nanoTime());
        }
        if (failure[0] == null && copter.stats().linkLosses() > losses
                && !commanded[0] && !endsOnGround && !plan.isFinished(
                        copter.lastReachedSeq())) {
            failure[0] = "the link to the flight controller was lost in flight and it came "
                    + "back disarmed before the mission's end (rebooted?)";
        }
        return failure[0] == null ? new Outcome(End.LANDED, "landed and disarmed", at)
                : new Outcome(End.FAILED, failure[0], at);
    }

    /** Tells whether the copter stands on the ground: below 1 m above home, or unknown. */
    public static boolean onGround(MavlinkCopter copter) {
        return copter.telemetry().map(t -> t.position().z() < ON_GROUND_BELOW
                && Math.abs(t.verticalSpeed()) < 0.5).orElse(true);
    }

    private static double height(MavlinkCopter copter) {
        return copter.telemetry().map(Telemetry::position).map(p -> p.z()).orElse(0.0);
    }

    /** A mode change in the air: tried up to three times, two seconds apart. */
    private Optional<String> inTheAir(String what, Supplier<Future<FlightMode>> action) {
        Optional<String> failed = Optional.empty();
        for (int i = 0; i < AIR_TRIES; i++) {
            failed = quietly(action);
            if (failed.isEmpty() || stopRequested.getAsBoolean()) {
                return stopRequested.getAsBoolean() ? Optional.of("stopped") : failed;
            }
            long at = clock.nanoTime();
            await(() -> clock.nanoTime() - at >= nanos(RETRY_SECONDS), 0, () -> { });
        }
        String outcome = "cannot " + what + ": " + failed.orElse("?");
        status.accept(outcome);
        return Optional.of(outcome);
    }

    private Optional<String> quietly(Supplier<Future<FlightMode>> action) {
        try {
            get(action.get(), STEP_TIMEOUT_SECONDS);
            return Optional.empty();
        } catch (ExecutionException | TimeoutException e) {
            return Optional.of(reason(e));
        }
    }

    private CommandResult result(Future<CommandResult> f) {
        try {
            return get(f, STEP_TIMEOUT_SECONDS);
        } catch (ExecutionException | TimeoutException e) {
            return CommandResult.NO_ACK;
        }
    }

    /** Says what the autopilot is waiting for, at most every {@link #REPORT_SECONDS}. */
    private final class Reporter {
        private final long start;
        private long next;

        /** Reports from {@code firstAfter} s after {@code start} on. */
        Reporter(long start, double firstAfter) {
            this.start = start;
            this.next = start + nanos(firstAfter);
        }

        void report(MavlinkCopter copter, String fallback) {
            long now = clock.nanoTime();
            if (now < next) {
                return;
            }
            next = now + nanos(REPORT_SECONDS);
            String text = copter.lastArmingText();
            status.accept(String.format(Locale.ROOT, "waiting for the autopilot: %s (%.0f s)",
                    text.isEmpty() ? fallback : text, seconds(now - start)));
        }
    }

    private static String because(MavlinkCopter copter) {
        String text = copter.lastArmingText();
        return text.isEmpty() ? "" : "; its last word: \"" + text + "\"";
    }

    /** Says what the copter still lacks to be ready. */
    public static String missing(MavlinkCopter copter) {
        if (!copter.linkUp()) {
            String err = copter.lastLinkError();
            return "no heartbeat yet" + (err.isEmpty() ? "" : " (" + err + ")");
        }
        if (copter.home().isEmpty()) {
            return "no home position yet";
        }
        if (!copter.gpsFix()) {
            return "no 3-D GPS fix yet";
        }
        return "no position yet";
    }

    /** Waits for {@code condition}; false on a timeout (0 = none) or a stop. */
    public boolean await(BooleanSupplier condition, double timeoutSeconds, Runnable progress) {
        long start = clock.nanoTime();
        long every = nanos(REPORT_SECONDS);
        long nextProgress = start + every;
        while (!stopRequested.getAsBoolean()) {
            if (condition.getAsBoolean()) {
                return true;
            }
            long now = clock.nanoTime();
            if (timeoutSeconds > 0 && now - start > timeoutSeconds * 1e9) {
                return false;
            }
            if (now >= nextProgress) {
                nextProgress += every;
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

    private static long nanos(double seconds) {
        return Math.round(seconds * 1e9);
    }

    private static double seconds(long nanos) {
        return nanos / 1e9;
    }
}
