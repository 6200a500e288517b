package org.mbcap.protocol;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.function.BooleanSupplier;
import java.util.function.Supplier;
import org.mbcap.beacon.Beacon;
import org.mbcap.beacon.BeaconTable;
import org.mbcap.beacon.HeardBeacon;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.copter.Copter;
import org.mbcap.copter.FlightMode;
import org.mbcap.geo.UtmPoint;
import org.mbcap.mission.FlightPlan;

/**
 * The MBCAP-e state machine of paper Fig. 2 (§4.2, §4.5), as the reference runs it in its
 * CollisionDetector thread (reference §3), one instance per UAV.
 *
 * <p>Transitions, with the letters of Fig. 2 (as §4.2 and §5.4.2 use them) and the reference
 * step that takes them:
 *
 * <pre>
 *  a  Normal -> Stand still         risk detected, or adopted after the resume timeout (2.1, 3.1)
 *  b  Stand still (wait)            SStimeout; a third UAV keeps waiting (3.2, Decision 4)
 *  c  Stand still -> Go on please   low priority, off the other's path (3.2)
 *  d  Stand still -> Moving aside   low priority, on the other's path (3.2, §4.5)
 *  e  Moving aside -> Go on please  safe spot reached and stopped (3.4)
 *  f  Go on please -> Normal        the other's event went up (3.5); or Gtimeout, other gone
 *  g  any -> Emergency land         Gtimeout with the other still there: a deadlock (1c)
 *  h  Stand still -> Overtaking     high priority, the other grants "go on, please" (3.2)
 *  i  Overtaking -> Normal          Ptimeout, moving away, more than 20 m apart (3.3); Gtimeout
 *  j  Stand still -> Normal         the other is landing (1b, 3.2); or Gtimeout, other gone
 *  k  Moving aside -> Normal        the other is landing (1b); or Gtimeout, other gone (1a)
 * </pre>
 *
 * <p>Non-blocking (reference Decision 3): a command is issued once and {@link
 * #onTelemetry(long)} observes its effect; the stop after a risk (Normal -> Stand still)
 * completes when the UAV has slowed to {@code stabilizationSpeed}, the move aside when it is
 * within {@code safeSpotTolerance} of the safe spot and stopped. Timings are the paper's.
 * A resume the copter has not taken after {@code stopTimeout} is asked again ({@link
 * #watchResume}), and so are the move aside ({@link #watchMoveAside}) and the emergency
 * landing ({@link #watchLanding}).
 *
 * <p>The fleet companion can {@link #override} it (hold, land, RTL, recover) and {@link
 * #resumeFromHold} it; see {@link ProtocolActivity}.
 *
 * <p>Thread-safe: {@link #step} (every risk-check period) and {@link #onTelemetry} (every
 * sample) may run on different threads; {@link #status()} may be read from any.
 */
public final class CollisionDetector {

    /**
     * Counters for metrics (paper Table 4): risks that stopped the UAV, global timeouts that
     * resumed the mission ("deadlocks avoided", Fig. 2 f, i, j, k) and those that ended in a
     * landing ("deadlock failures"), and the event counter. The reference also counts a release
     * by a landing partner as a deadlock solved; the paper's Table 4 does not.
     */
    public record Stats(int risksDetected, int deadlocksSolved, int deadlocksFailed,
            int event) {
    }

    private final long myId;
    private final MbcapParams params;
    private final Copter copter;
    private final BeaconTable beacons;
    private final MotionTracker motion;
    private final Supplier<Optional<OwnPrediction>> ownPrediction;
    private final FlightPlan plan;
    private final ProtocolListener listener;
    private final RiskDetector riskDetector;
    private final SafeSpotPlanner safeSpotPlanner;

    private final long standStillNanos;
    private final long passingNanos;
    private final long resumeNanos;
    private final long recheckNanos;
    private final long globalNanos;
    private final long stopNanos;
    private final long stabilizationNanos;

    private ProtocolState state = ProtocolState.NORMAL;
    private long stateTime;
    private boolean started;
    private long idAvoiding = Beacon.NO_UAV;
    private int event;
    private HeardBeacon avoiding;
    private boolean hasBeenOvertaken;
    private long prevRiskId = Beacon.NO_UAV;
    private long prevSolvedTime;
    private final Map<Long, UtmPoint> impactLocation = new HashMap<>();
    private final List<HeardBeacon> scratch = new ArrayList<>();
    private UtmPoint safeSpot;
    private boolean projectPath = true;
    private int projectionOffSeq = -1;

    /** Set while braking after a risk: the UAV enters Stand still once it has stopped. */
    private boolean stopping;
    private long stopIssuedAt;
    private long stopFor = Beacon.NO_UAV;
    /** When the UAV first came within tolerance of the safe spot, or -1. */
    private long arrivedAt = -1;
    /** When the last resume was handed over, while no step has seen it taken; or -1. */
    private long resumedAt = -1;
    /** When the emergency landing was last asked for, while no step has seen LAND; or -1. */
    private long landAskedAt = -1;
    /** When the move aside was last handed over, while in Moving aside; or -1. */
    private long goToAskedAt = -1;

    /** Paused or stopped by the fleet companion: then neither step nor telemetry acts. */
    private ProtocolActivity activity = ProtocolActivity.ACTIVE;

    private int risksDetected;
    private int deadlocksSolved;
    private int deadlocksFailed;
    private volatile ProtocolStatus status = ProtocolStatus.INITIAL;

    /**
     * Creates the state machine of UAV {@code myId}.
     *
     * @param beacons the Listener's table of the others' beacons
     * @param motion the own motion, fed by telemetry
     * @param ownPrediction the prediction of the own last built beacon
     * @param plan the own mission
     * @param listener receives every state change, risk and command
     */
    public CollisionDetector(long myId, MbcapParams params, Copter copter, BeaconTable beacons,
            MotionTracker motion, Supplier<Optional<OwnPrediction>> ownPrediction,
            FlightPlan plan, ProtocolListener listener) {
        this.myId = myId;
        this.params = params;
        this.copter = copter;
        this.beacons = beacons;
        this.motion = motion;
        this.ownPrediction = ownPrediction;
        this.plan = plan;
        this.listener = listener;
        this.riskDetector = new RiskDetector(params);
        this.safeSpotPlanner = new SafeSpotPlanner(params);
        this.standStillNanos = MbcapParams.nanos(params.standStillTimeout());
        this.passingNanos = MbcapParams.nanos(params.passingTimeout());
        this.resumeNanos = MbcapParams.nanos(params.resumeTimeout());
        this.recheckNanos = MbcapParams.nanos(params.recheckTimeout());
        this.globalNanos = MbcapParams.nanos(params.globalTimeout());
        this.stopNanos = MbcapParams.nanos(params.stopTimeout());
        this.stabilizationNanos = MbcapParams.nanos(params.stabilizationTimeout());
    }

    /** Returns what the beacon should say now. */
    public ProtocolStatus status() {
        return status;
    }

    /** Returns the current state. */
    public synchronized ProtocolState state() {
        return state;
    }

    /** Returns whether the state machine drives the copter, is on hold, or is stopped. */
    public synchronized ProtocolActivity activity() {
        return activity;
    }

    /**
     * Takes the copter away from the state machine for the fleet companion: runs {@code
     * command} (brake for a hold; land, RTL or loiter) under this detector's lock, so no cycle
     * can command the copter in between, and if the copter accepted it, pauses ({@link
     * ProtocolActivity#PAUSED}) or stops ({@link ProtocolActivity#STOPPED}) the machine. The
     * state and the beacon's fields stay as they were. Stopped is final: a later hold keeps it
     * stopped.
     *
     * @param name the command's name for the event log
     * @return whether the copter accepted the command (if not, nothing changed)
     */
    public synchronized boolean override(long now, ProtocolActivity next, String name,
            BooleanSupplier command) {
        if (next == ProtocolActivity.ACTIVE) {
            throw new IllegalArgumentException("override pauses or stops; use resumeFromHold");
        }
        if (!command(now, "companion " + name, command)) {
            return false;
        }
        if (activity != ProtocolActivity.STOPPED) {
            activity = next;
        }
        return true;
    }

    /**
     * Ends a hold: gives the copter back what the frozen state expects (the mission in Normal
     * and Overtaking, the safe spot in Moving aside, the landing in Emergency land; Stand still
     * and Go on please keep holding) and restarts the state's timers, so the hold's duration
     * counts toward no timeout.
     *
     * @return whether the machine runs again (false if it was not on hold, or the copter
     *     refused the command)
     */
    public synchronized boolean resumeFromHold(long now) {
        if (activity != ProtocolActivity.PAUSED) {
            return false;
        }
        boolean ok;
        if (stopping) {
            ok = command(now, "companion resume", copter::brake);
            stopIssuedAt = now;
        } else {
            ok = switch (state) {
                case NORMAL, OVERTAKING -> resume(now, "companion resume");
                case MOVING_ASIDE -> safeSpot == null
                        ? command(now, "companion resume", copter::brake)
                        : moveAside(now, "companion resume", safeSpot);
                case EMERGENCY_LAND -> land(now, "companion resume");
                case STAND_STILL, GO_ON_PLEASE -> command(now, "companion resume",
                        copter::brake);
            };
        }
        if (!ok) {
            return false;
        }
        activity = ProtocolActivity.ACTIVE;
        stateTime = now;
        arrivedAt = -1;
        return true;
    }

    /** Returns the counters. */
    public synchronized Stats stats() {
        return new Stats(risksDetected, deadlocksSolved, deadlocksFailed, event);
    }

    /**
     * Completes pending commands from the newest telemetry: entering Stand still once the UAV
     * has stopped after braking, and Go on please once it rests at the safe spot. Call on every
     * telemetry sample.
     */
    public synchronized void onTelemetry(long now) {
        Optional<MotionState> m = motion.current();
        if (m.isEmpty() || activity != ProtocolActivity.ACTIVE) {
            return;
        }
        MotionState ms = m.get();
        if (!projectPath && ms.telemetry().lastReachedSeq() > projectionOffSeq) {
            projectPath = true;  // a waypoint was reached since the move aside (reference 3.4)
            publish();
        }
        if (stopping && plan.isFinished(ms.telemetry().lastReachedSeq())) {
            // The last waypoint came while braking: land as the mission says, do not hover in
            // Stand still while the beacon tells the others this UAV is landing. Braking ends
            // only once the resume is handed over: in Normal with the plan finished nothing
            // else would ever ask again, and the UAV would hover in BRAKE.
            if (resume(now, "resume")) {
                stopping = false;
            }
        } else if (stopping) {
            if (ms.speed() <= params.stabilizationSpeed() || now - stopIssuedAt >= stopNanos) {
                stopping = false;
                idAvoiding = stopFor;
                changeState(now, ProtocolState.STAND_STILL, stopFor, "stopped");
            }
        } else if (state == ProtocolState.MOVING_ASIDE && avoiding != null && safeSpot != null) {
            if (ms.position().distance2d(safeSpot) <= params.safeSpotTolerance()) {
                if (arrivedAt < 0) {
                    arrivedAt = now;
                }
                if (ms.speed() <= params.stabilizationSpeed()
                        || now - arrivedAt >= stabilizationNanos) {
                    projectPath = false;
                    projectionOffSeq = ms.telemetry().lastReachedSeq();
                    safeSpot = null;
                    arrivedAt = -1;
                    changeState(now, ProtocolState.GO_ON_PLEASE, avoiding.senderId(),
                            "safe spot reached");
                }
            }
        }
    }

    /** Runs one cycle of the state machine (reference §3.4); call every risk-check period. */
    public synchronized void step(long now) {
        Optional<MotionState> m = motion.current();
        if (m.isEmpty() || !m.get().telemetry().armed()) {
            return;  // nothing is done while the UAV is not flying (reference §3.3)
        }
        if (activity != ProtocolActivity.ACTIVE) {
            return;  // held or stopped by the fleet companion
        }
        if (!copter.linkUp()) {
            return;  // a lost flight-controller link: command nothing until it returns
        }
        MotionState ms = m.get();
        if (!started) {
            started = true;
            stateTime = now;
        }
        if (state == ProtocolState.EMERGENCY_LAND) {
            watchLanding(now, ms);
            return;
        }
        if (stopping) {
            return;
        }
        watchResume(now, ms);
        watchMoveAside(now, ms);
        ProtocolState s = state;
        if (globalTimeout(now, s) || otherStartedLanding(now, s) || ownMissionEnded(now, s,
                ms)) {
            return;
        }
        Optional<OwnPrediction> own = ownPrediction.get();
        if (own.isEmpty()) {
            return;
        }
        if (s == ProtocolState.NORMAL) {
            updateNormal(now, own.get(), ms);
        } else {
            updateOther(now, s);
        }
        if (avoiding != null) {
            transition(now, s, ms, own.get());
        }
        publish();
    }

    /**
     * Asks again for a resume the copter has not taken. In Normal and Overtaking the protocol
     * wants the mission flown (reference §3.1), but a resume lost on the link, or given up
     * unconfirmed by the copter, leaves it in the BRAKE or GUIDED hold it was resumed from,
     * and no transition would ever ask again: it would hover until its battery dies. The
     * watch starts at each resume handed over (not at any BRAKE or GUIDED: a deployed UAV
     * takes off in GUIDED) and ends at the first other mode a step sees (AUTO: taken; LAND,
     * RTL, LOITER: someone else flies it). It asks at most once per stopTimeout, the longest
     * this machine waits for a stop to show (reference §7.2 waits 5 s for a mode's
     * heartbeat), so a MAVLink copter's own tries, a second apart, are over first. The other
     * states hold on purpose, and a companion hold or a braking stop returns from step before
     * this.
     */
    private void watchResume(long now, MotionState ms) {
        if (resumedAt < 0) {
            return;
        }
        FlightMode mode = ms.telemetry().mode();
        if (mode != FlightMode.BRAKE && mode != FlightMode.GUIDED) {
            resumedAt = -1;
        } else if ((state == ProtocolState.NORMAL || state == ProtocolState.OVERTAKING)
                && now - resumedAt >= stopNanos) {
            resume(now, "resume again: still in " + mode + " after the last resume");
        }
    }

    /**
     * Asks again for the move aside while the copter stands still away from the safe spot in
     * a mode the protocol flies (BRAKE: the GUIDED switch was lost; GUIDED: its target was).
     * A lost GOTO would otherwise leave both UAVs waiting for each other until the global
     * timeout lands them (Fig. 2 g), for one lost message. Moving, or at the spot, is progress;
     * any other mode is someone else flying it, and ends the watch, as does leaving Moving
     * aside. At most once per stopTimeout, as {@link #watchResume}: from rest, a copter that
     * took the GOTO is moving well within it (jerk-limited, 0.6 m/s after about 1.1 s).
     */
    private void watchMoveAside(long now, MotionState ms) {
        if (goToAskedAt < 0) {
            return;
        }
        FlightMode mode = ms.telemetry().mode();
        if (state != ProtocolState.MOVING_ASIDE || safeSpot == null
                || mode != FlightMode.BRAKE && mode != FlightMode.GUIDED) {
            goToAskedAt = -1;
        } else if (now - goToAskedAt >= stopNanos && ms.speed() <= params.stabilizationSpeed()
                && ms.position().distance2d(safeSpot) > params.safeSpotTolerance()) {
            moveAside(now, "move aside again: still in " + mode + " away from the safe spot",
                    safeSpot);
        }
    }

    /**
     * Asks again for the emergency landing while the copter has not taken it. Emergency land
     * is final (Fig. 2): a LAND lost on the link or given up unconfirmed, or refused while the
     * link was down, would leave the UAV hovering in the deadlock it was meant to end, with
     * nothing ever asking again. Only while the copter is still in a mode the protocol flies
     * (AUTO, BRAKE, GUIDED): LAND ends the watch, and so does any other mode, which a pilot or
     * the companion chose. At most once per stopTimeout, as {@link #watchResume}.
     */
    private void watchLanding(long now, MotionState ms) {
        if (landAskedAt < 0) {
            return;
        }
        FlightMode mode = ms.telemetry().mode();
        if (mode != FlightMode.AUTO && mode != FlightMode.BRAKE && mode != FlightMode.GUIDED) {
            landAskedAt = -1;
        } else if (now - landAskedAt >= stopNanos) {
            land(now, "land again: still in " + mode + " in Emergency land");
        }
    }

    // ---- Step 1: global timeout, and step 1b: the other UAV started landing ----------------

    private boolean globalTimeout(long now, ProtocolState s) {
        if (s == ProtocolState.NORMAL || now - stateTime <= globalNanos) {
            return false;
        }
        if (avoiding == null && s != ProtocolState.OVERTAKING) {
            // (a) The other fell silent: no risk left, resume (Fig. 2 j).
            if (resume(now, "resume")) {
                impactLocation.clear();
                finishSituation(now, "global timeout, other UAV silent", true);
            }
        } else if (s == ProtocolState.OVERTAKING) {
            // (b) Overtaking needs no permission to go on (Fig. 2 k).
            finishSituation(now, "global timeout while overtaking", true);
        } else {
            // (c) A deadlock with the other still in range: land (Fig. 2, Emergency land).
            land(now, "land");
            long other = avoiding.senderId();
            prevRiskId = other;
            prevSolvedTime = now;
            avoiding = null;
            idAvoiding = Beacon.NO_UAV;
            event++;
            deadlocksFailed++;
            changeState(now, ProtocolState.EMERGENCY_LAND, other, "global timeout, deadlock");
        }
        publish();
        return true;
    }

    private boolean otherStartedLanding(long now, ProtocolState s) {
        if (avoiding == null || !avoiding.beacon().landing() || s == ProtocolState.NORMAL) {
            return false;
        }
        if (s == ProtocolState.OVERTAKING || resume(now, "resume")) {
            finishSituation(now, "other UAV is landing", false);
        }
        publish();
        return true;
    }

    /**
     * Leaves the protocol when the own mission has reached its last waypoint: the UAV lands
     * (paper §4.3, "land"), and its beacons already tell the others it is landing, so no one
     * would ever negotiate with it again (the reference's quirk 11 otherwise leaves it hovering
     * in Stand still until the global timeout lands it).
     */
    private boolean ownMissionEnded(long now, ProtocolState s, MotionState ms) {
        if (s == ProtocolState.NORMAL || !plan.isFinished(ms.telemetry().lastReachedSeq())) {
            return false;
        }
        if (resume(now, "resume")) {
            finishSituation(now, "own mission finished: landing", false);
        }
        publish();
        return true;
    }

    // ---- Step 2: update knowledge -----------------------------------------------------------

    /**
     * Step 2.1: risk checks against every fresh beacon. The reference scans them highest id
     * first and keeps the first; keeping the highest-id match in any order is the same.
     */
    private void updateNormal(long now, OwnPrediction own, MotionState ms) {
        if (own.builtIn() != ProtocolState.NORMAL
                || plan.isFinished(ms.telemetry().lastReachedSeq())) {
            return;
        }
        List<HeardBeacon> fresh = freshBeacons(now);
        RiskDetector.Reach reach = riskDetector.reach(own);
        HeardBeacon risky = null;
        for (HeardBeacon h : fresh) {
            long id = h.senderId();
            if (id == prevRiskId) {
                if (now - prevSolvedTime < recheckNanos) {
                    continue;
                }
                prevRiskId = Beacon.NO_UAV;
            }
            Optional<UtmPoint> risk = riskDetector.firstConflict(own, reach, h);
            if (risk.isPresent()) {
                impactLocation.put(id, risk.get());
                if (risky == null || id > risky.senderId()) {
                    risky = h;
                }
            }
        }
        if (risky == null) {
            if (now - stateTime > resumeNanos && avoiding == null) {
                // Pulled into a conflict only the other UAV detected (reference 2.1.4).
                HeardBeacon pulling = null;
                for (HeardBeacon h : fresh) {
                    if (h.beacon().isAvoiding(myId)
                            && (pulling == null || h.senderId() > pulling.senderId())) {
                        pulling = h;
                    }
                }
                if (pulling != null) {
                    avoiding = pulling;
                    idAvoiding = pulling.senderId();
                }
            }
        } else if (avoiding == null || avoiding.senderId() < risky.senderId()) {
            avoiding = risky;
            idAvoiding = risky.senderId();
        }
    }

    /** Step 2.2: follow the UAV being dealt with, or switch to a higher one in Stand still. */
    private void updateOther(long now, ProtocolState s) {
        if (s == ProtocolState.STAND_STILL && now - stateTime < standStillNanos) {
            // The highest-id UAV in Stand still that targets me and outranks my partner.
            HeardBeacon higher = null;
            for (HeardBeacon h : freshBeacons(now)) {
                Beacon b = h.beacon();
                if (b.state() == ProtocolState.STAND_STILL && !b.landing() && b.isAvoiding(myId)
                        && (avoiding == null || h.senderId() > avoiding.senderId())
                        && (higher == null || h.senderId() > higher.senderId())) {
                    higher = h;
                }
            }
            if (higher != null) {
                avoiding = higher;
                idAvoiding = higher.senderId();
                return;
            }
        }
        if (avoiding == null) {
            return;
        }
        HeardBeacon newer = beacons.latest(avoiding.senderId())
                .filter(h -> now - h.dataTimeNanos() <= MbcapParams.nanos(params.beaconExpiry()))
                .orElse(null);
        if (newer != null && s != ProtocolState.STAND_STILL) {
            hasBeenOvertaken = s == ProtocolState.GO_ON_PLEASE
                    && Beacon.isNewerEvent(newer.beacon().event(), avoiding.beacon().event());
            long id = newer.senderId();
            List<UtmPoint> pts = newer.beacon().points();
            if (!impactLocation.containsKey(id)
                    && newer.beacon().state() == ProtocolState.GO_ON_PLEASE && pts.size() > 1) {
                impactLocation.put(id, pts.get(1));
            }
        }
        avoiding = newer;  // null once the other has been silent past the expiry
    }

    // ---- Step 3: transitions ----------------------------------------------------------------

    private void transition(long now, ProtocolState s, MotionState ms, OwnPrediction own) {
        Beacon other = avoiding.beacon();
        long otherId = other.senderId();
        switch (s) {
            case NORMAL -> {
                if (!plan.isFinished(ms.telemetry().lastReachedSeq())
                        && ms.telemetry().mode() != FlightMode.LAND) {
                    risksDetected++;
                    UtmPoint at = impactLocation.get(otherId);
                    listener.onEvent(new ProtocolEvent.RiskDetected(now, myId, otherId,
                            at != null ? at : ms.position()));
                    if (command(now, "brake", copter::brake)) {
                        stopping = true;
                        stopIssuedAt = now;
                        stopFor = otherId;
                    }
                }
            }
            case STAND_STILL -> standStill(now, ms, other);
            case OVERTAKING -> {
                if (myId > otherId && now - stateTime > passingNanos && overtaken(ms, own,
                        other)) {
                    finishSituation(now, "overtaking finished", false);
                }
            }
            case GO_ON_PLEASE -> {
                if (hasBeenOvertaken) {
                    hasBeenOvertaken = false;
                    if (resume(now, "resume")) {
                        finishSituation(now, "overtaken", false);
                    }
                }
            }
            default -> {
                // MOVING_ASIDE completes in onTelemetry; EMERGENCY_LAND is terminal.
            }
        }
    }

    /** Step 3.2: after SStimeout, negotiate (Fig. 2 b, c, d, g, h). */
    private void standStill(long now, MotionState ms, Beacon other) {
        if (now - stateTime < standStillNanos) {
            return;
        }
        long otherId = other.senderId();
        if (other.landing()) {
            if (resume(now, "resume")) {
                finishSituation(now, "other UAV is landing", false);
            }
            return;
        }
        boolean mutual = other.isAvoiding(myId) && idAvoiding == otherId;
        if (!mutual) {
            if (other.idAvoiding() != Beacon.NO_UAV && !other.isAvoiding(myId)) {
                // The other is busy with a third UAV: wait in Stand still until it is done
                // (paper §4.2; the reference's branch for this is unreachable, Decision 4).
                stateTime = now;
            }
            return;
        }
        if (myId > otherId && other.state() == ProtocolState.GO_ON_PLEASE) {
            if (resume(now, "resume")) {
                changeState(now, ProtocolState.OVERTAKING, otherId,
                        "going on permission granted");
            }
        } else if (myId < otherId && other.state() == ProtocolState.STAND_STILL) {
            Optional<UtmPoint> spot = safeSpotPlanner.safeSpot(ms.position(), other.points(),
                    other.plannedSpeed());
            if (spot.isPresent()) {
                if (moveAside(now, "goto", spot.get())) {
                    safeSpot = spot.get();
                    arrivedAt = -1;
                    changeState(now, ProtocolState.MOVING_ASIDE, otherId, "on the other's path");
                }
            } else {
                changeState(now, ProtocolState.GO_ON_PLEASE, otherId,
                        "granting permission to go on");
            }
        }
    }

    /**
     * Tells whether the overtaking has ended (reference 3.3): moving away from the other and
     * from the risk point, and more than the risk distance from the other.
     */
    private boolean overtaken(MotionState ms, OwnPrediction own, Beacon other) {
        UtmPoint otherPos = other.position();
        if (!ms.isMovingAwayFrom(otherPos)) {
            return false;
        }
        UtmPoint risk = impactLocation.get(other.senderId());
        if (risk != null && !ms.isMovingAwayFrom(risk)) {
            return false;
        }
        return otherPos.distance2d(own.points().get(0)) > params.riskDistance();
    }

    // ---- helpers ----------------------------------------------------------------------------

    /** Returns the fresh beacons in a scratch list this detector reuses every cycle. */
    private List<HeardBeacon> freshBeacons(long now) {
        scratch.clear();
        beacons.collectFresh(now, scratch);
        return scratch;
    }

    /**
     * Ends the situation with the UAV being dealt with and returns to Normal; the other is
     * ignored for the recheck timeout, and the event counter goes up (reference §3.6).
     */
    private void finishSituation(long now, String reason, boolean deadlockSolved) {
        long other = avoiding != null ? avoiding.senderId() : idAvoiding;
        if (other != Beacon.NO_UAV) {
            prevRiskId = other;
            prevSolvedTime = now;
            impactLocation.remove(other);
        }
        avoiding = null;
        idAvoiding = Beacon.NO_UAV;
        hasBeenOvertaken = false;
        safeSpot = null;
        event++;
        if (deadlockSolved) {
            deadlocksSolved++;
        }
        changeState(now, ProtocolState.NORMAL, other, reason);
    }

    private void changeState(long now, ProtocolState to, long otherId, String reason) {
        ProtocolState from = state;
        state = to;
        stateTime = now;
        listener.onEvent(new ProtocolEvent.StateChanged(now, myId, from, to, otherId, reason));
        publish();
    }

    /**
     * Asks for the emergency landing; {@link #watchLanding} checks that it is taken, and asks
     * again even if the copter refused this time (a link down: step waits for it to return).
     */
    private boolean land(long now, String name) {
        boolean ok = command(now, name, copter::land);
        landAskedAt = now;
        return ok;
    }

    /** Flies to the safe spot; if handed over, {@link #watchMoveAside} checks it is taken. */
    private boolean moveAside(long now, String name, UtmPoint spot) {
        if (!command(now, name, () -> copter.goTo(spot))) {
            return false;
        }
        goToAskedAt = now;
        return true;
    }

    /** Resumes the mission; if handed over, {@link #watchResume} checks that it is taken. */
    private boolean resume(long now, String name) {
        if (!command(now, name, copter::resumeMission)) {
            return false;
        }
        resumedAt = now;
        return true;
    }

    private boolean command(long now, String name, BooleanSupplier action) {
        boolean ok = action.getAsBoolean();
        listener.onEvent(new ProtocolEvent.CommandIssued(now, myId, name, ok));
        return ok;
    }

    private void publish() {
        UtmPoint risk = idAvoiding == Beacon.NO_UAV ? null : impactLocation.get(idAvoiding);
        ProtocolStatus next = new ProtocolStatus(state, event & 0xFFFF, idAvoiding,
                Optional.ofNullable(risk), Optional.ofNullable(safeSpot), projectPath);
        if (!next.equals(status)) {
            status = next;
        }
    }

    /** Returns the ids of the UAVs with a stored risk point, for tests and logs. */
    synchronized List<Long> markedUavs() {
        return new ArrayList<>(impactLocation.keySet());
    }
}
