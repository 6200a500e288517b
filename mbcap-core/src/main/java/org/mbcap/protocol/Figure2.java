package org.mbcap.protocol;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.OptionalInt;
import java.util.OptionalLong;
import org.mbcap.beacon.Beacon;
import org.mbcap.beacon.HeardBeacon;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.copter.FlightMode;
import org.mbcap.geo.PlanarGeometry;
import org.mbcap.geo.UtmPoint;
import org.mbcap.mission.FlightPlan;
import org.mbcap.protocol.DetectorInput.Overridden;
import org.mbcap.protocol.DetectorInput.ResumeFromHold;
import org.mbcap.protocol.DetectorInput.Sample;
import org.mbcap.protocol.DetectorInput.Tick;
import org.mbcap.protocol.Stage.Braking;
import org.mbcap.protocol.Stage.EmergencyLand;
import org.mbcap.protocol.Stage.GoOnPlease;
import org.mbcap.protocol.Stage.Idle;
import org.mbcap.protocol.Stage.MovingAside;
import org.mbcap.protocol.Stage.Normal;
import org.mbcap.protocol.Stage.Overtaking;
import org.mbcap.protocol.Stage.StandStill;

/**
 * The MBCAP state machine of paper Fig. 2 (§4.2, §4.5) as the reference runs it in its
 * CollisionDetector thread (reference §3.4), for one UAV: the rules of the presets MBCAP-e and
 * MBCAP-i, which differ in their parameters only. MBCAP-e+ adds the rules of {@link PlusRules}
 * (docs/mbcap-e-plus.md), each in a method that says so, and each off in the paper's presets.
 *
 * <p>Transitions, with the letters of Fig. 2 (as §4.2 and §5.4.2 use them), what takes them
 * and the reference step:
 *
 * <pre>
 *  a  Normal -> Stand still         a risk: brake, then stopped (2.1, 3.1); or pulled in after
 *                                   the resume timeout by a UAV that avoids this one (2.1.4)
 *  b  Stand still (wait)            SStimeout, the other busy with a third UAV (3.2)
 *  c  Stand still -> Go on please   low priority, off the other's path (3.2)
 *  d  Stand still -> Moving aside   low priority, on the other's path (3.2, §4.5)
 *  e  Moving aside -> Go on please  safe spot reached and stopped (3.4)
 *  f  Go on please -> Normal        the other's event went up: overtaken (3.5)
 *  g  any -> Emergency land         Gtimeout with the other still heard: a deadlock (1c)
 *  h  Stand still -> Overtaking     high priority, the other grants "go on, please" (3.2)
 *  i  Overtaking -> Normal          Ptimeout, moving away, past the overtaken distance (3.3)
 *  j  Stand still -> Normal         the other is landing (1b, 3.2)
 *  k  Moving aside -> Normal        the other is landing (1b)
 * </pre>
 *
 * <p>MBCAP-e's resilience adds the same arrows for timeouts (§4.2): Gtimeout with the other
 * silent resumes the mission from any state but Normal (f, j, k; 1a), and so does Gtimeout
 * in Overtaking, the other heard or not (i; 1b); the other landing releases Go on please and
 * Overtaking too (f, i); and the own mission's last waypoint, reached in any state but
 * Normal, returns to it (f, i, j, k; paper §4.3, "land"). The table-driven {@code
 * Figure2TransitionsTest} holds a row for each.
 *
 * <p>A command is handed over once and later telemetry shows its effect (reference Decision 3):
 * the stop completes into Stand still once the UAV has slowed to {@code stabilizationSpeed},
 * the move aside once it rests within {@code safeSpotTolerance} of the safe spot. A resume the
 * copter has not taken after {@code stopTimeout} is asked again, and so are the move aside and
 * the emergency landing; a transition whose command the copter refuses is not taken (the node
 * takes the {@link Step.Effect.Attempt}'s state).
 */
public final class Figure2 implements CollisionRules {

    /** Largest climb rate [m/s] of a UAV that holds at its mission's end. */
    private static final double HOLD_VERTICAL_SPEED = 0.2;
    /** Largest distance [m] from the last waypoint's altitude of a UAV that holds there. */
    private static final double HOLD_ALTITUDE_ERROR = 1.0;

    private final long myId;
    private final MbcapParams params;
    private final FlightPlan plan;
    private final RiskDetector riskDetector;
    private final SafeSpotPlanner safeSpotPlanner;
    private final long standStillNanos;
    private final long passingNanos;
    private final long resumeNanos;
    private final long recheckNanos;
    private final long globalNanos;
    private final long stopNanos;
    private final long stabilizationNanos;
    private final PlusRules plus;

    /** Creates the rules of UAV {@code myId} flying {@code plan} with {@code params}. */
    public Figure2(long myId, MbcapParams params, FlightPlan plan) {
        this.myId = myId;
        this.params = params;
        this.plan = plan;
        this.riskDetector = new RiskDetector(params);
        this.safeSpotPlanner = new SafeSpotPlanner(params);
        this.standStillNanos = MbcapParams.nanos(params.standStillTimeout());
        this.passingNanos = MbcapParams.nanos(params.passingTimeout());
        this.resumeNanos = MbcapParams.nanos(params.resumeTimeout());
        this.recheckNanos = MbcapParams.nanos(params.recheckTimeout());
        this.globalNanos = MbcapParams.nanos(params.globalTimeout());
        this.stopNanos = MbcapParams.nanos(params.stopTimeout());
        this.stabilizationNanos = MbcapParams.nanos(params.stabilizationTimeout());
        this.plus = params.plus();
    }

    @Override
    public Step step(DetectorState state, DetectorInput input) {
        if (input instanceof Tick t) {
            return tick(state, t);
        }
        if (input instanceof Sample s) {
            return sample(state, s);
        }
        if (input instanceof ResumeFromHold r) {
            return resumeFromHold(state, r.now());
        }
        Overridden o = (Overridden) input;
        if (state.activity() == ProtocolActivity.STOPPED) {
            return Step.unchanged(state);  // stopped is final: a later hold keeps it stopped
        }
        Cycle c = new Cycle(state, o.now());
        c.activity = o.next();
        return c.build();
    }

    // ---- the cycle (reference §3.4) ---------------------------------------------------------

    private Step tick(DetectorState state, Tick in) {
        if (in.motion().isEmpty() || !in.motion().get().telemetry().armed()) {
            return Step.unchanged(state);  // nothing is done while not flying (reference §3.3)
        }
        if (state.activity() != ProtocolActivity.ACTIVE || !in.linkUp()) {
            // Held or stopped by the companion; or a lost flight-controller link: command
            // nothing until it returns.
            return Step.unchanged(state);
        }
        MotionState ms = in.motion().get();
        Cycle c = new Cycle(state, in.now());
        if (c.stage instanceof Idle) {
            c.stage = new Normal(c.now, Optional.empty());
        }
        if (c.stage instanceof EmergencyLand e) {
            watchLanding(c, e, ms);
            return c.build();
        }
        if (c.stage instanceof Braking) {
            return c.build();
        }
        watchResume(c, ms);
        watchMoveAside(c, ms);
        if (plus.avoidLanding() && c.stage instanceof Normal
                && plan.isFinished(ms.telemetry().lastReachedSeq())) {
            holdAside(c, ms, in.heard());
        } else if (plus.watchAll() && c.stage instanceof GoOnPlease g) {
            giveWayAside(c, g, ms, in.heard());
        }
        if (globalTimeout(c) || otherStartedLanding(c, in.own(), ms, in.heard())
                || ownMissionEnded(c, ms)) {
            return c.build();
        }
        if (in.own().isEmpty()) {
            return c.build();
        }
        OwnPrediction own = in.own().get();
        boolean overtaken = false;
        if (c.stage instanceof Normal n) {
            updateNormal(c, n, own, ms, in.heard());
        } else {
            overtaken = updateOther(c, ms, in.heard());
        }
        if (plus.watchAll() && c.stage instanceof Overtaking o
                && stopForThird(c, o, own, in.heard())) {
            return c.build();
        }
        if (c.stage.partner().isPresent()) {
            transition(c, ms, own, overtaken, in.heard());
        }
        return c.build();
    }

    // ---- MBCAP-e+ (docs/mbcap-e-plus.md) -----------------------------------------------------

    /**
     * MBCAP-e+, {@link PlusRules#watchAll}: while overtaking, checks every UAV but the partner
     * and stops for the highest-id one it would meet: the partner is released (the event goes
     * up, as at the end of an overtaking), and the UAV brakes for the third as for a risk in
     * Normal (Fig. 2 i, then a). Returns whether it did.
     */
    private boolean stopForThird(Cycle c, Overtaking o, OwnPrediction own,
            List<HeardBeacon> heard) {
        RiskDetector.Reach reach = riskDetector.reach(own);
        HeardBeacon risky = null;
        UtmPoint at = null;
        for (int k = 0; k < heard.size(); k++) {
            HeardBeacon h = heard.get(k);
            if (h.senderId() == o.partnerId() || ignoredNow(c, h)) {
                continue;
            }
            Optional<UtmPoint> risk = riskDetector.firstConflict(own, reach, h);
            if (risk.isPresent() && (risky == null || h.senderId() > risky.senderId())) {
                risky = h;
                at = risk.get();
            }
        }
        if (risky == null) {
            return false;
        }
        long partner = o.partnerId();
        c.risks.remove(partner);
        c.event++;
        c.changeState(new Normal(c.now, Optional.empty()), partner,
                "a third UAV ahead while overtaking");
        c.risksDetected++;
        c.risks.put(risky.senderId(), at);
        c.report(new ProtocolEvent.RiskDetected(c.now, myId, risky.senderId(), at));
        if (c.attempt(CopterCommand.BRAKE, "brake")) {
            c.stage = new Braking(c.now, risky, c.now);
        }
        return true;
    }

    /**
     * Tells whether {@code h} is the UAV just dealt with, ignored for the recheck timeout; the
     * ignore ends when it runs out. Under MBCAP-e+ a UAV that deals with this one again (its
     * beacon avoids it: it braked for it) is not ignored ({@link PlusRules#watchAll}): the two
     * met again inside the recheck window. Nor is a landing or holding UAV ({@link
     * PlusRules#avoidLanding}): it stays where it is, so it stays an obstacle.
     */
    private boolean ignoredNow(Cycle c, HeardBeacon h) {
        if (c.ignored.isEmpty() || c.ignored.get().uav() != h.senderId()) {
            return false;
        }
        if (c.now - c.ignored.get().since() >= recheckNanos) {
            c.ignored = Optional.empty();
            return false;
        }
        if (plus.watchAll() && h.beacon().isAvoiding(myId)) {
            return false;  // it deals with this UAV again: a new conflict, not the old one
        }
        return !(plus.avoidLanding() && h.beacon().landing());
    }

    /**
     * MBCAP-e+, {@link PlusRules#avoidLanding}: a UAV hovering at its mission's end (the
     * mission done, in AUTO or GUIDED, neither climbing nor descending, at the last waypoint's
     * altitude) that a stopped UAV waits for moves off that UAV's path to a safe spot (§4.5),
     * as a low-priority UAV in Stand still does, and holds there.
     */
    private void holdAside(Cycle c, MotionState ms, List<HeardBeacon> heard) {
        FlightMode mode = ms.telemetry().mode();
        if ((mode != FlightMode.AUTO && mode != FlightMode.GUIDED)
                || Math.abs(ms.telemetry().verticalSpeed()) > HOLD_VERTICAL_SPEED
                || Math.abs(ms.position().z() - plan.lastPoint().z()) > HOLD_ALTITUDE_ERROR
                || ms.speed() > params.stabilizationSpeed()) {
            return;
        }
        for (int k = 0; k < heard.size(); k++) {
            Beacon b = heard.get(k).beacon();
            if (b.state() == ProtocolState.STAND_STILL && b.isAvoiding(myId) && !b.landing()) {
                Optional<UtmPoint> spot = safeSpotPlanner.safeSpot(ms.position(), b.points(),
                        b.plannedSpeed());
                if (spot.isPresent() && clearOfOthers(ms.position(), spot.get(), heard)) {
                    c.order(new CopterCommand.GoTo(spot.get()), "hold aside: off the path of UAV "
                            + b.senderId());
                    return;
                }
            }
        }
    }

    /**
     * MBCAP-e+, {@link PlusRules#watchAll}: a UAV in Go on please that a UAV waits for in
     * Stand still (its partner, or a third), closer than ds to that UAV's route, moves off the
     * route to a safe spot (§4.5) and gives way there: otherwise a third waits for it, it for
     * its partner, and its partner, perhaps, for the third, until the global timeout lands
     * them (a deadlock of three); and a partner that came back after dealing with a third
     * would overtake it on its route.
     */
    private void giveWayAside(Cycle c, GoOnPlease g, MotionState ms, List<HeardBeacon> heard) {
        if (ms.speed() > params.stabilizationSpeed()) {
            return;
        }
        for (int k = 0; k < heard.size(); k++) {
            Beacon b = heard.get(k).beacon();
            if (b.state() == ProtocolState.OVERTAKING && b.isAvoiding(myId)) {
                return;  // never move while a UAV passes this one
            }
        }
        for (int k = 0; k < heard.size(); k++) {
            Beacon b = heard.get(k).beacon();
            if (b.state() == ProtocolState.STAND_STILL && b.isAvoiding(myId) && !b.landing()) {
                Optional<UtmPoint> spot = safeSpotPlanner.safeSpot(ms.position(), b.points(),
                        b.plannedSpeed());
                if (spot.isPresent() && clearOfOthers(ms.position(), spot.get(), heard)) {
                    c.order(new CopterCommand.GoTo(spot.get()), "give way aside: off the path"
                            + " of UAV " + b.senderId());
                    return;
                }
            }
        }
    }

    /**
     * MBCAP-e+, {@link PlusRules#watchAll}: the safe spot {@code spot}, or, when the way to it
     * passes closer than ds to a third UAV and the spot as far on the other side of the
     * other's path is safe and clear, that one. The planner (§4.5) knows the other's path
     * only; a spot beside a third UAV that also gives way is a collision when either moves.
     */
    private UtmPoint clearSide(UtmPoint me, UtmPoint spot, Beacon other,
            List<HeardBeacon> heard) {
        if (clearOfOthers(me, spot, heard)) {
            return spot;
        }
        UtmPoint mirror = new UtmPoint(2 * me.x() - spot.x(), 2 * me.y() - spot.y(), spot.z());
        if (clearOfOthers(me, mirror, heard) && safeSpotPlanner.safeSpot(mirror,
                other.points(), other.plannedSpeed()).isEmpty()) {
            return mirror;
        }
        return spot;
    }

    /**
     * Tells whether the straight way from {@code me} to {@code spot} keeps ds from every heard
     * UAV's position: the safe-spot planner (§4.5) knows one path only, and a move aside into
     * a third UAV that waits nearby is a collision the rules above would have caused.
     */
    private boolean clearOfOthers(UtmPoint me, UtmPoint spot, List<HeardBeacon> heard) {
        for (int k = 0; k < heard.size(); k++) {
            UtmPoint p = heard.get(k).beacon().position();
            if (Math.abs(p.z() - me.z()) < params.riskAltitudeDifference()
                    && PlanarGeometry.distanceToSegment(p, me, spot) < params.safetyDistance()) {
                return false;
            }
        }
        return true;
    }

    /**
     * MBCAP-e+, {@link PlusRules#avoidLanding}: tells whether the landing UAV at {@code at}
     * still stands on the own remaining route (a Stand-still prediction: the position, then
     * the waypoints to fly), closer than ds and within the landing clearance in altitude.
     * Without such a prediction, whether it is within the risk distance.
     */
    private boolean blocksRoute(Optional<OwnPrediction> own, MotionState ms, UtmPoint at) {
        return blocksRoute(own.orElse(null), ms, at, plus.landingClearance());
    }

    /** As above, for a UAV within {@code vertical} of the own altitude; {@code own} may be null. */
    private boolean blocksRoute(OwnPrediction own, MotionState ms, UtmPoint at,
            double vertical) {
        List<UtmPoint> route = own != null && own.builtIn() == ProtocolState.STAND_STILL
                ? own.points() : List.of();
        if (Math.abs(at.z() - ms.position().z()) >= vertical) {
            return false;
        }
        if (route.size() < 2) {
            return at.distance2d(ms.position()) < params.riskDistance();
        }
        for (int i = 0; i + 1 < route.size(); i++) {
            if (PlanarGeometry.distanceToSegment(at, route.get(i), route.get(i + 1))
                    < params.safetyDistance()) {
                return true;
            }
        }
        return false;
    }

    /**
     * Asks again for a resume the copter has not taken. In Normal and Overtaking the protocol
     * wants the mission flown (reference §3.1), but a resume lost on the link, or given up
     * unconfirmed by the copter, leaves it in the BRAKE or GUIDED hold it was resumed from,
     * and no transition would ever ask again: it would hover until its battery dies. The
     * watch starts at each resume handed over (not at any BRAKE or GUIDED: a deployed UAV
     * takes off in GUIDED) and ends at the first other mode a cycle sees (AUTO: taken; LAND,
     * RTL, LOITER: someone else flies it). It asks at most once per stopTimeout, the longest
     * this machine waits for a stop to show (reference §7.2 waits 5 s for a mode's
     * heartbeat), so a MAVLink copter's own tries, a second apart, are over first. The other
     * states hold on purpose.
     */
    private void watchResume(Cycle c, MotionState ms) {
        if (c.resumeAskedAt.isEmpty()) {
            return;
        }
        FlightMode mode = ms.telemetry().mode();
        if (mode != FlightMode.BRAKE && mode != FlightMode.GUIDED) {
            c.resumeAskedAt = OptionalLong.empty();
        } else if ((c.stage instanceof Normal || c.stage instanceof Overtaking)
                && c.now - c.resumeAskedAt.getAsLong() >= stopNanos) {
            c.order(CopterCommand.RESUME, "resume again: still in " + mode
                    + " after the last resume");
            c.resumeAskedAt = OptionalLong.of(c.now);
        }
    }

    /**
     * Asks again for the move aside while the copter stands still away from the safe spot in
     * a mode the protocol flies (BRAKE: the GUIDED switch was lost; GUIDED: its target was).
     * A lost GOTO would otherwise leave both UAVs waiting for each other until the global
     * timeout lands them (Fig. 2 g), for one lost message. Moving, or at the spot, is progress;
     * any other mode is someone else flying it, and ends the watch. At most once per
     * stopTimeout, as {@link #watchResume}: from rest, a copter that took the GOTO is moving
     * well within it (jerk-limited, 0.6 m/s after about 1.1 s).
     */
    private void watchMoveAside(Cycle c, MotionState ms) {
        if (!(c.stage instanceof MovingAside m) || m.goToAskedAt().isEmpty()) {
            return;
        }
        FlightMode mode = ms.telemetry().mode();
        if (mode != FlightMode.BRAKE && mode != FlightMode.GUIDED) {
            c.stage = withGoToAskedAt(m, OptionalLong.empty());
        } else if (c.now - m.goToAskedAt().getAsLong() >= stopNanos
                && ms.speed() <= params.stabilizationSpeed()
                && ms.position().distance2d(m.spot()) > params.safeSpotTolerance()) {
            c.order(new CopterCommand.GoTo(m.spot()), "move aside again: still in " + mode
                    + " away from the safe spot");
            c.stage = withGoToAskedAt(m, OptionalLong.of(c.now));
        }
    }

    /**
     * Asks again for the emergency landing while the copter has not taken it. Emergency land
     * is final (Fig. 2): a LAND lost on the link or given up unconfirmed, or refused while the
     * link was down, would leave the UAV hovering in the deadlock it was meant to end. Only
     * while the copter is still in a mode the protocol flies (AUTO, BRAKE, GUIDED): LAND ends
     * the watch, and so does any other mode, which a pilot or the companion chose. At most once
     * per stopTimeout, as {@link #watchResume}.
     */
    private void watchLanding(Cycle c, EmergencyLand e, MotionState ms) {
        if (e.landAskedAt().isEmpty()) {
            return;
        }
        FlightMode mode = ms.telemetry().mode();
        if (mode != FlightMode.AUTO && mode != FlightMode.BRAKE && mode != FlightMode.GUIDED) {
            c.stage = new EmergencyLand(e.since(), OptionalLong.empty());
        } else if (c.now - e.landAskedAt().getAsLong() >= stopNanos) {
            c.order(CopterCommand.LAND, "land again: still in " + mode + " in Emergency land");
            c.stage = new EmergencyLand(e.since(), OptionalLong.of(c.now));
        }
    }

    // ---- step 1: global timeout; step 1b: the other started landing; the own mission ended --

    private boolean globalTimeout(Cycle c) {
        if (c.stage instanceof Normal || c.now - since(c.stage) <= globalNanos) {
            return false;
        }
        boolean overtaking = c.stage instanceof Overtaking;
        if (c.stage.partner().isEmpty() && !overtaking) {
            // (a) The other fell silent: no risk left, resume (Fig. 2 f, j or k).
            if (resume(c, "resume")) {
                c.risks.clear();
                finishSituation(c, "global timeout, other UAV silent", true);
            }
        } else if (overtaking) {
            // (b) Overtaking needs no permission to go on (Fig. 2 i).
            finishSituation(c, "global timeout while overtaking", true);
        } else {
            // (c) A deadlock with the other still in range: land (Fig. 2 g). Emergency land
            // shows no partner.
            c.order(CopterCommand.LAND, "land");
            long other = c.stage.partnerId();
            c.ignored = Optional.of(new DetectorState.Ignored(other, c.now));
            c.event++;
            c.deadlocksFailed++;
            c.changeState(new EmergencyLand(c.now, OptionalLong.of(c.now)), other,
                    "global timeout, deadlock");
        }
        return true;
    }

    private boolean otherStartedLanding(Cycle c, Optional<OwnPrediction> own, MotionState ms,
            List<HeardBeacon> heard) {
        Optional<HeardBeacon> partner = c.stage.partner();
        if (partner.isEmpty() || !partner.get().beacon().landing()
                || c.stage instanceof Normal) {
            return false;
        }
        if (plus.avoidLanding() && c.stage instanceof StandStill st) {
            // MBCAP-e+: wait while it is in the way (it may move aside, or land), following
            // its newest beacon.
            for (int k = 0; k < heard.size(); k++) {
                if (heard.get(k).senderId() == st.partnerId()) {
                    c.stage = new StandStill(st.since(), st.partnerId(),
                            Optional.of(heard.get(k)));
                    partner = c.stage.partner();
                }
            }
            if (blocksRoute(own, ms, partner.get().beacon().position())) {
                return true;
            }
        }
        if (c.stage instanceof Overtaking || resume(c, "resume")) {
            finishSituation(c, "other UAV is landing", false);
        }
        return true;
    }

    /**
     * Leaves the protocol when the own mission has reached its last waypoint: the UAV lands
     * (paper §4.3, "land"), and its beacons already tell the others it is landing, so no one
     * would ever negotiate with it again (the reference's quirk 11 otherwise leaves it hovering
     * in Stand still until the global timeout lands it).
     */
    private boolean ownMissionEnded(Cycle c, MotionState ms) {
        if (c.stage instanceof Normal || !plan.isFinished(ms.telemetry().lastReachedSeq())) {
            return false;
        }
        if (resume(c, "resume")) {
            finishSituation(c, "own mission finished: landing", false);
        }
        return true;
    }

    // ---- step 2: update knowledge -----------------------------------------------------------

    /**
     * Step 2.1: risk checks against every fresh beacon. The reference scans them highest id
     * first and keeps the first; keeping the highest-id match in any order is the same.
     */
    private void updateNormal(Cycle c, Normal n, OwnPrediction own, MotionState ms,
            List<HeardBeacon> heard) {
        if (own.builtIn() != ProtocolState.NORMAL
                || plan.isFinished(ms.telemetry().lastReachedSeq())) {
            return;
        }
        RiskDetector.Reach reach = riskDetector.reach(own);
        HeardBeacon risky = null;
        for (int k = 0; k < heard.size(); k++) {
            HeardBeacon h = heard.get(k);
            long id = h.senderId();
            if (ignoredNow(c, h)) {
                continue;
            }
            Optional<UtmPoint> risk = riskDetector.firstConflict(own, reach, h);
            if (risk.isPresent()) {
                c.risks.put(id, risk.get());
                if (risky == null || id > risky.senderId()) {
                    risky = h;
                }
            }
        }
        if (risky == null) {
            if (c.now - n.since() > resumeNanos && n.partner().isEmpty()) {
                // Pulled into a conflict only the other UAV detected (reference 2.1.4).
                HeardBeacon pulling = null;
                for (int k = 0; k < heard.size(); k++) {
                    HeardBeacon h = heard.get(k);
                    if (h.beacon().isAvoiding(myId)
                            && (pulling == null || h.senderId() > pulling.senderId())) {
                        pulling = h;
                    }
                }
                if (pulling != null) {
                    c.stage = new Normal(n.since(), Optional.of(pulling));
                }
            }
        } else if (n.partner().isEmpty() || n.partner().get().senderId() < risky.senderId()) {
            c.stage = new Normal(n.since(), Optional.of(risky));
        }
    }

    /**
     * Step 2.2: follow the UAV being dealt with, or switch to a higher one in Stand still.
     * Returns whether the partner, in Go on please, has been overtaken: its event went up.
     */
    private boolean updateOther(Cycle c, MotionState ms, List<HeardBeacon> heard) {
        Stage s = c.stage;
        Optional<HeardBeacon> partner = s.partner();
        if (s instanceof StandStill st && c.now - st.since() < standStillNanos) {
            // The highest-id UAV in Stand still that targets me and outranks my partner.
            HeardBeacon higher = null;
            for (int k = 0; k < heard.size(); k++) {
                HeardBeacon h = heard.get(k);
                Beacon b = h.beacon();
                if (b.state() == ProtocolState.STAND_STILL && !b.landing() && b.isAvoiding(myId)
                        && (partner.isEmpty() || h.senderId() > partner.get().senderId())
                        && (higher == null || h.senderId() > higher.senderId())) {
                    higher = h;
                }
            }
            if (higher != null) {
                c.stage = new StandStill(st.since(), higher.senderId(), Optional.of(higher));
                return false;
            }
        }
        if (partner.isEmpty() && !plus.reacquire()) {
            return false;  // the paper forgets a partner whose beacons expired
        }
        HeardBeacon newer = null;
        long id = s.partnerId();
        for (int k = 0; k < heard.size() && newer == null; k++) {
            if (heard.get(k).senderId() == id) {
                newer = heard.get(k);
            }
        }
        boolean overtaken = false;
        if (newer != null && !(s instanceof StandStill)) {
            if (s instanceof GoOnPlease && plus.signalForMe()) {
                overtaken = overtakenByPartner(partner, newer.beacon(), ms.position());
            } else {
                overtaken = s instanceof GoOnPlease && partner.isPresent()
                        && Beacon.isNewerEvent(newer.beacon().event(),
                                partner.get().beacon().event());
            }
            List<UtmPoint> pts = newer.beacon().points();
            if (!c.risks.containsKey(id)
                    && newer.beacon().state() == ProtocolState.GO_ON_PLEASE && pts.size() > 1) {
                c.risks.put(id, pts.get(1));
            }
        }
        c.stage = withPartner(s, Optional.ofNullable(newer));  // empty once silent past expiry
        return overtaken;
    }

    /**
     * MBCAP-e+, {@link PlusRules#signalForMe}: whether a UAV in Go on please has been passed.
     * The partner must be back in Normal dealing with no one; then either its event went up
     * while it was overtaking this UAV, or it is farther than the overtaken distance and its
     * prediction leads away from {@code me}. An event that went up because the partner
     * finished with a third UAV, or stopped for one while overtaking, is not the signal.
     */
    private boolean overtakenByPartner(Optional<HeardBeacon> was, Beacon now, UtmPoint me) {
        if (now.state() != ProtocolState.NORMAL || now.idAvoiding() != Beacon.NO_UAV) {
            return false;  // still dealing with someone: with a third, it has not passed yet
        }
        if (was.isPresent() && Beacon.isNewerEvent(now.event(), was.get().beacon().event())
                && was.get().beacon().state() == ProtocolState.OVERTAKING
                && was.get().beacon().isAvoiding(myId)) {
            return true;
        }
        List<UtmPoint> pts = now.points();
        return pts.size() > 1 && pts.get(0).distance2d(me) > params.overtakenDistance()
                && pts.get(pts.size() - 1).distance2d(me) > pts.get(0).distance2d(me);
    }

    // ---- step 3: transitions ----------------------------------------------------------------

    private void transition(Cycle c, MotionState ms, OwnPrediction own, boolean overtaken,
            List<HeardBeacon> heard) {
        Beacon other = c.stage.partner().orElseThrow().beacon();
        long otherId = other.senderId();
        if (c.stage instanceof Normal n) {
            if (!plan.isFinished(ms.telemetry().lastReachedSeq())
                    && ms.telemetry().mode() != FlightMode.LAND) {
                c.risksDetected++;
                UtmPoint at = c.risks.get(otherId);
                c.report(new ProtocolEvent.RiskDetected(c.now, myId, otherId,
                        at != null ? at : ms.position()));
                if (c.attempt(CopterCommand.BRAKE, "brake")) {
                    c.stage = new Braking(n.since(), n.partner().orElseThrow(), c.now);
                }
            }
        } else if (c.stage instanceof StandStill s) {
            standStill(c, s, ms, own, other, heard);
        } else if (c.stage instanceof Overtaking o) {
            if (myId > otherId && c.now - o.since() > passingNanos && overtaken(c, ms, own,
                    other)) {
                finishSituation(c, "overtaking finished", false);  // Fig. 2 i
            }
        } else if (c.stage instanceof GoOnPlease && overtaken) {
            if (resume(c, "resume")) {
                finishSituation(c, "overtaken", false);  // Fig. 2 f
            }
        }
        // Moving aside completes on a telemetry sample; Emergency land is final.
    }

    /** Step 3.2: after SStimeout, negotiate (Fig. 2 b, c, d, h, j). */
    private void standStill(Cycle c, StandStill s, MotionState ms, OwnPrediction own,
            Beacon other, List<HeardBeacon> heard) {
        if (c.now - s.since() < standStillNanos) {
            return;
        }
        long otherId = other.senderId();
        if (other.landing()) {
            if (resume(c, "resume")) {
                finishSituation(c, "other UAV is landing", false);  // Fig. 2 j
            }
            return;
        }
        boolean mutual = other.isAvoiding(myId) && s.partnerId() == otherId;
        if (!mutual && plus.watchAll() && other.state() == ProtocolState.GO_ON_PLEASE
                && other.idAvoiding() != Beacon.NO_UAV
                && !blocksRoute(own, ms, other.position(), params.riskAltitudeDifference())) {
            // MBCAP-e+: it gives way to a third UAV, holding off the own route: pass it.
            if (resume(c, "resume")) {
                finishSituation(c, "other UAV gives way to a third, off the route", false);
            }
            return;
        }
        if (!mutual) {
            if (other.idAvoiding() != Beacon.NO_UAV && !other.isAvoiding(myId)) {
                // The other is busy with a third UAV: wait in Stand still until it is done
                // (Fig. 2 b; paper §4.2; the reference's branch for this is unreachable,
                // Decision 4).
                c.stage = new StandStill(c.now, s.partnerId(), s.partner());
            }
            return;
        }
        if (myId > otherId && other.state() == ProtocolState.GO_ON_PLEASE) {
            if (plus.watchAll() && c.now - s.since() < standStillNanos + 2 * stopNanos
                    && blocksRoute(own, ms, other.position(), params.riskAltitudeDifference())) {
                // MBCAP-e+: it gives way on the own route, and moves off it first; if it does
                // not within two stop timeouts, go on as the paper does.
                return;
            }
            if (resume(c, "resume")) {
                c.changeState(new Overtaking(c.now, otherId, s.partner()), otherId,
                        "going on permission granted");  // Fig. 2 h
            }
        } else if (myId < otherId && other.state() == ProtocolState.STAND_STILL) {
            Optional<UtmPoint> spot = safeSpotPlanner.safeSpot(ms.position(), other.points(),
                    other.plannedSpeed());
            if (spot.isPresent() && plus.watchAll()) {
                spot = Optional.of(clearSide(ms.position(), spot.get(), other, heard));
            }
            if (spot.isPresent()) {
                if (c.attempt(new CopterCommand.GoTo(spot.get()), "goto")) {
                    c.changeState(new MovingAside(c.now, otherId, s.partner(), spot.get(),
                            OptionalLong.empty(), OptionalLong.of(c.now)), otherId,
                            "on the other's path");  // Fig. 2 d
                }
            } else {
                c.changeState(new GoOnPlease(c.now, otherId, s.partner()), otherId,
                        "granting permission to go on");  // Fig. 2 c
            }
        }
    }

    /**
     * Tells whether the overtaking has ended (reference 3.3): moving away from the other and
     * from the risk point, and more than {@code overtakenDistance} from the other.
     */
    private boolean overtaken(Cycle c, MotionState ms, OwnPrediction own, Beacon other) {
        UtmPoint otherPos = other.position();
        if (!ms.isMovingAwayFrom(otherPos)) {
            return false;
        }
        UtmPoint risk = c.risks.get(other.senderId());
        if (risk != null && !ms.isMovingAwayFrom(risk)) {
            return false;
        }
        return otherPos.distance2d(own.points().get(0)) > params.overtakenDistance();
    }

    /**
     * Ends the situation with the UAV being dealt with and returns to Normal; the other is
     * ignored for the recheck timeout, and the event counter goes up (reference §3.6).
     */
    private void finishSituation(Cycle c, String reason, boolean deadlockSolved) {
        long other = c.stage.partnerId();
        if (other != Beacon.NO_UAV) {
            c.ignored = Optional.of(new DetectorState.Ignored(other, c.now));
            c.risks.remove(other);
        }
        c.event++;
        if (deadlockSolved) {
            c.deadlocksSolved++;
        }
        c.changeState(new Normal(c.now, Optional.empty()), other, reason);
    }

    // ---- telemetry: the stop and the move aside complete (reference Decision 3) -------------

    private Step sample(DetectorState state, Sample in) {
        if (state.activity() != ProtocolActivity.ACTIVE) {
            return Step.unchanged(state);
        }
        MotionState ms = in.motion();
        Cycle c = new Cycle(state, in.now());
        int reached = ms.telemetry().lastReachedSeq();
        if (c.pathHiddenAt.isPresent() && reached > c.pathHiddenAt.getAsInt()) {
            c.pathHiddenAt = OptionalInt.empty();  // a waypoint was reached (3.4)
        }
        if (c.stage instanceof Braking b && plan.isFinished(reached)) {
            // The last waypoint came while braking: land as the mission says, do not hover in
            // Stand still while the beacon tells the others this UAV is landing. Braking ends
            // only once the resume is handed over: in Normal with the plan finished nothing
            // else would ever ask again, and the UAV would hover in BRAKE.
            if (resume(c, "resume")) {
                c.stage = new Normal(b.normalSince(), Optional.of(b.risky()));
            }
        } else if (c.stage instanceof Braking b) {
            if (ms.speed() <= params.stabilizationSpeed() || c.now - b.since() >= stopNanos) {
                long other = b.risky().senderId();
                c.changeState(new StandStill(c.now, other, Optional.of(b.risky())), other,
                        "stopped");  // Fig. 2 a
            }
        } else if (c.stage instanceof MovingAside m && m.partner().isPresent()
                && ms.position().distance2d(m.spot()) <= params.safeSpotTolerance()) {
            long arrived = m.arrivedAt().orElse(c.now);
            if (ms.speed() <= params.stabilizationSpeed()
                    || c.now - arrived >= stabilizationNanos) {
                c.pathHiddenAt = OptionalInt.of(reached);
                c.changeState(new GoOnPlease(c.now, m.partnerId(), m.partner()),
                        m.partnerId(), "safe spot reached");  // Fig. 2 e
            } else {
                c.stage = new MovingAside(m.since(), m.partnerId(), m.partner(), m.spot(),
                        OptionalLong.of(arrived), m.goToAskedAt());
            }
        }
        return c.build();
    }

    // ---- the companion ends a hold ----------------------------------------------------------

    /**
     * Gives the copter back what the frozen state expects (the mission in Normal and
     * Overtaking, the safe spot in Moving aside, the landing in Emergency land; braking,
     * Stand still and Go on please hold) and restarts the state's timers, so the hold's
     * duration counts toward no timeout. Without the copter's consent the hold goes on.
     */
    private Step resumeFromHold(DetectorState state, long now) {
        if (state.activity() != ProtocolActivity.PAUSED) {
            return Step.unchanged(state);
        }
        Cycle c = new Cycle(state, now);
        String label = "companion resume";
        Stage s = c.stage;
        Stage resumed;
        if (s instanceof Braking b) {
            c.attempt(CopterCommand.BRAKE, label);
            resumed = new Braking(now, b.risky(), now);
        } else if (s instanceof Idle || s instanceof Normal || s instanceof Overtaking) {
            resume(c, label);
            resumed = restarted(s, now);
        } else if (s instanceof MovingAside m) {
            c.attempt(new CopterCommand.GoTo(m.spot()), label);
            resumed = new MovingAside(now, m.partnerId(), m.partner(), m.spot(),
                    OptionalLong.empty(), OptionalLong.of(now));
        } else if (s instanceof EmergencyLand) {
            c.attempt(CopterCommand.LAND, label);
            resumed = new EmergencyLand(now, OptionalLong.of(now));
        } else {
            c.attempt(CopterCommand.BRAKE, label);  // Stand still, Go on please
            resumed = restarted(s, now);
        }
        c.stage = resumed;
        c.activity = ProtocolActivity.ACTIVE;
        return c.build();
    }

    // ---- helpers ----------------------------------------------------------------------------

    /**
     * Asks for the mission to be resumed; if the copter takes it, {@link #watchResume} checks
     * from now on that it flies it. Returns true, as {@link Cycle#attempt} does.
     */
    private static boolean resume(Cycle c, String label) {
        c.attempt(CopterCommand.RESUME, label);
        c.resumeAskedAt = OptionalLong.of(c.now);
        return true;
    }

    /** Returns when {@code s} began; Idle and Normal count from the first cycle. */
    private static long since(Stage s) {
        if (s instanceof Normal n) {
            return n.since();
        }
        if (s instanceof StandStill x) {
            return x.since();
        }
        if (s instanceof MovingAside x) {
            return x.since();
        }
        if (s instanceof GoOnPlease x) {
            return x.since();
        }
        if (s instanceof Overtaking x) {
            return x.since();
        }
        if (s instanceof EmergencyLand x) {
            return x.since();
        }
        throw new IllegalStateException("no timer in " + s);
    }

    /** Returns {@code s} as if it had begun at {@code now}. */
    private static Stage restarted(Stage s, long now) {
        if (s instanceof Normal n) {
            return new Normal(now, n.partner());
        }
        if (s instanceof StandStill x) {
            return new StandStill(now, x.partnerId(), x.partner());
        }
        if (s instanceof GoOnPlease x) {
            return new GoOnPlease(now, x.partnerId(), x.partner());
        }
        if (s instanceof Overtaking x) {
            return new Overtaking(now, x.partnerId(), x.partner());
        }
        return s;  // Idle: its timers start at the first cycle
    }

    /** Returns {@code s}, a stage with a partner, with the partner's newest beacon. */
    private static Stage withPartner(Stage s, Optional<HeardBeacon> partner) {
        if (s instanceof StandStill x) {
            return new StandStill(x.since(), x.partnerId(), partner);
        }
        if (s instanceof MovingAside x) {
            return new MovingAside(x.since(), x.partnerId(), partner, x.spot(), x.arrivedAt(),
                    x.goToAskedAt());
        }
        if (s instanceof GoOnPlease x) {
            return new GoOnPlease(x.since(), x.partnerId(), partner);
        }
        if (s instanceof Overtaking x) {
            return new Overtaking(x.since(), x.partnerId(), partner);
        }
        throw new IllegalStateException("no partner in " + s);
    }

    private static MovingAside withGoToAskedAt(MovingAside m, OptionalLong at) {
        return new MovingAside(m.since(), m.partnerId(), m.partner(), m.spot(), m.arrivedAt(),
                at);
    }

    /** One step under way: the state it is making, and the effects so far. */
    private final class Cycle {
        final long now;
        Stage stage;
        int event;
        Optional<DetectorState.Ignored> ignored;
        final RiskMarks risks;
        OptionalInt pathHiddenAt;
        OptionalLong resumeAskedAt;
        ProtocolActivity activity;
        int risksDetected;
        int deadlocksSolved;
        int deadlocksFailed;
        private final DetectorState from;
        private List<Step.Effect> effects = List.of();

        Cycle(DetectorState s, long now) {
            this.now = now;
            this.from = s;
            this.stage = s.stage();
            this.event = s.event();
            this.ignored = s.ignored();
            this.risks = new RiskMarks(s.risks());
            this.pathHiddenAt = s.pathHiddenAt();
            this.resumeAskedAt = s.resumeAskedAt();
            this.activity = s.activity();
            this.risksDetected = s.counts().risksDetected();
            this.deadlocksSolved = s.counts().deadlocksSolved();
            this.deadlocksFailed = s.counts().deadlocksFailed();
        }

        void report(ProtocolEvent e) {
            add(new Step.Effect.Report(e));
        }

        void order(CopterCommand command, String label) {
            add(new Step.Effect.Order(command, label));
        }

        /**
         * Asks for {@code command} and returns true: what follows is what happens if the
         * copter takes it; if it refuses, the node keeps the state as it is here.
         */
        boolean attempt(CopterCommand command, String label) {
            add(new Step.Effect.Attempt(command, label, state()));
            return true;
        }

        /** Moves to {@code to}, reporting the change (with {@code otherId}, and why). */
        void changeState(Stage to, long otherId, String reason) {
            report(new ProtocolEvent.StateChanged(now, myId, stage.published(), to.published(),
                    otherId, reason));
            stage = to;
        }

        DetectorState state() {
            DetectorState.Counts counts = new DetectorState.Counts(risksDetected,
                    deadlocksSolved, deadlocksFailed);
            if (stage == from.stage() && event == from.event() && ignored == from.ignored()
                    && !risks.changed() && pathHiddenAt == from.pathHiddenAt()
                    && resumeAskedAt == from.resumeAskedAt() && activity == from.activity()
                    && counts.equals(from.counts())) {
                return from;
            }
            return new DetectorState(stage, event, ignored, risks.value(), pathHiddenAt,
                    resumeAskedAt, activity, counts);
        }

        Step build() {
            return new Step(state(), effects);
        }

        private void add(Step.Effect e) {
            if (effects.isEmpty()) {
                effects = new ArrayList<>(4);
            }
            effects.add(e);
        }
    }
}
