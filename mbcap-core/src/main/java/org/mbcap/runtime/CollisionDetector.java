package org.mbcap.runtime;

import java.util.function.BooleanSupplier;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.copter.Copter;
import org.mbcap.protocol.CollisionRules;
import org.mbcap.protocol.CopterCommand;
import org.mbcap.protocol.DetectorInput;
import org.mbcap.protocol.DetectorState;
import org.mbcap.protocol.MotionState;
import org.mbcap.protocol.ProtocolActivity;
import org.mbcap.protocol.ProtocolEvent;
import org.mbcap.protocol.ProtocolListener;
import org.mbcap.protocol.ProtocolStatus;
import org.mbcap.protocol.Step;

/**
 * The CollisionDetector task of paper §4.1 (reference §3): owns one UAV's {@link
 * DetectorState}, hands its rules ({@link org.mbcap.protocol.Figure2}) one input at a time,
 * gives the copter the commands each step asks for, reports the step's events and publishes
 * the state for the Beaconing task and for observers.
 *
 * <p>Its inputs ({@link #step}, {@link #onTelemetry}, {@link #override}, {@link
 * #resumeFromHold}) must come one at a time: its {@link UavNode} serialises them. The state
 * is an immutable value published by a volatile store, so {@link #state()}, {@link
 * #activity()}, {@link #status()} and {@link #stats()} may be read from any thread.
 */
public final class CollisionDetector {

    /**
     * Counters for metrics (paper Table 4): risks that stopped the UAV, global timeouts that
     * resumed the mission and those that ended in a landing, and the event counter.
     */
    public record Stats(int risksDetected, int deadlocksSolved, int deadlocksFailed,
            int event) {
    }

    private final long id;
    private final CollisionRules rules;
    private final Copter copter;
    private final ProtocolListener events;
    private volatile DetectorState state;
    private volatile ProtocolStatus status;

    /**
     * Creates the task of UAV {@code id}, stepping {@code rules}, commanding {@code copter}
     * and reporting every state change, risk and command to {@code events}.
     */
    public CollisionDetector(long id, CollisionRules rules, Copter copter,
            ProtocolListener events) {
        this.id = id;
        this.rules = rules;
        this.copter = copter;
        this.events = events;
        this.state = rules.initial();
        this.status = state.status();
    }

    /** Runs one cycle (reference §3.4): every risk-check period. */
    public void step(DetectorInput.Tick cycle) {
        apply(rules.step(state, cycle), cycle.now());
    }

    /** Completes pending commands from the telemetry sample that gave {@code motion}. */
    public void onTelemetry(long now, MotionState motion) {
        apply(rules.step(state, new DetectorInput.Sample(now, motion)), now);
    }

    /**
     * Takes the copter away from the state machine for the fleet companion: hands the copter
     * {@code command} (brake for a hold; land, RTL or loiter), and if the copter accepted it,
     * pauses ({@link ProtocolActivity#PAUSED}) or stops ({@link ProtocolActivity#STOPPED}) the
     * machine. The state and the beacon's fields stay as they were. Stopped is final.
     *
     * @param name the command's name for the event log
     * @return whether the copter accepted the command (if not, nothing changed)
     */
    public boolean override(long now, ProtocolActivity next, String name,
            BooleanSupplier command) {
        if (next == ProtocolActivity.ACTIVE) {
            throw new IllegalArgumentException("override pauses or stops; use resumeFromHold");
        }
        boolean ok = command.getAsBoolean();
        events.onEvent(new ProtocolEvent.CommandIssued(now, id, "companion " + name, ok));
        if (ok) {
            apply(rules.step(state, new DetectorInput.Overridden(now, next)), now);
        }
        return ok;
    }

    /**
     * Ends a hold: gives the copter back what the frozen state expects and restarts the
     * state's timers ({@link org.mbcap.protocol.Figure2}).
     *
     * @return whether the machine runs again (false if it was not on hold, or the copter
     *     refused the command)
     */
    public boolean resumeFromHold(long now) {
        boolean paused = state.activity() == ProtocolActivity.PAUSED;
        apply(rules.step(state, new DetectorInput.ResumeFromHold(now)), now);
        return paused && state.activity() == ProtocolActivity.ACTIVE;
    }

    /** Returns the whole state, as the last step left it. */
    public DetectorState detectorState() {
        return state;
    }

    /** Returns the state of Fig. 2 the beacon carries. */
    public ProtocolState state() {
        return state.stage().published();
    }

    /** Returns whether the state machine drives the copter, is on hold, or is stopped. */
    public ProtocolActivity activity() {
        return state.activity();
    }

    /** Returns what the beacon should say now. */
    public ProtocolStatus status() {
        return status;
    }

    /** Returns the counters. */
    public Stats stats() {
        DetectorState s = state;
        return new Stats(s.counts().risksDetected(), s.counts().deadlocksSolved(),
                s.counts().deadlocksFailed(), s.event());
    }

    /**
     * Does what {@code step} asks, in order: reports its events and hands its commands to the
     * copter; a refused attempt leaves the state its {@code ifRefused} says, without the
     * effects after it.
     */
    private void apply(Step step, long now) {
        DetectorState next = step.next();
        for (Step.Effect e : step.effects()) {
            if (e instanceof Step.Effect.Report r) {
                events.onEvent(r.event());
            } else if (e instanceof Step.Effect.Order o) {
                issue(now, o.command(), o.label());
            } else {
                Step.Effect.Attempt a = (Step.Effect.Attempt) e;
                if (!issue(now, a.command(), a.label())) {
                    next = a.ifRefused();
                    break;
                }
            }
        }
        if (next != state) {
            ProtocolStatus published = next.status();
            state = next;
            if (!published.equals(status)) {
                status = published;
            }
        }
    }

    private boolean issue(long now, CopterCommand command, String label) {
        boolean ok;
        if (command instanceof CopterCommand.Brake) {
            ok = copter.brake();
        } else if (command instanceof CopterCommand.Resume) {
            ok = copter.resumeMission();
        } else if (command instanceof CopterCommand.Land) {
            ok = copter.land();
        } else {
            ok = copter.goTo(((CopterCommand.GoTo) command).spot());
        }
        events.onEvent(new ProtocolEvent.CommandIssued(now, id, label, ok));
        return ok;
    }
}
