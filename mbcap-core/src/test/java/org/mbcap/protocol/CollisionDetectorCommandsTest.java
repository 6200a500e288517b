package org.mbcap.protocol;

import static org.assertj.core.api.Assertions.assertThat;
import static org.mbcap.protocol.Fixtures.SECOND;
import static org.mbcap.protocol.Fixtures.at;
import static org.mbcap.protocol.Fixtures.plan;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.OptionalDouble;
import org.junit.jupiter.api.Test;
import org.mbcap.beacon.Beacon;
import org.mbcap.beacon.BeaconTable;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.copter.FlightMode;
import org.mbcap.copter.Telemetry;
import org.mbcap.geo.UtmPoint;
import org.mbcap.mission.FlightPlan;
import org.mbcap.runtime.CollisionDetector;
import org.mbcap.testkit.ScriptedCopter;

/**
 * The commands the detector gives the copter and what it does when they are not taken. The
 * stop after a risk completes into Stand still, or, when the own last waypoint comes while
 * braking, into the resume that lands the UAV, asked again if refused. A resume the copter
 * accepted but never took (lost on the link, or given up unconfirmed by a MAVLink copter) is
 * asked again once per stopTimeout while the detector wants the mission flown, and never
 * while a hold is meant (the companion's hold, Stand still); the same for the emergency
 * landing, unless a pilot took the copter over. Driven sample by sample against a copter that
 * only records commands, telemetry at 4 Hz and a cycle every second, so the timing is exact.
 */
class CollisionDetectorCommandsTest {

    /** Flies east along y = 0 from x = 0 to its last waypoint at x = 55. */
    private static final FlightPlan PLAN = plan(at(0, 0), at(55, 0));
    private static final long STOP_TIMEOUT =
            MbcapParams.nanos(MbcapParams.MBCAP_E.stopTimeout());
    private static final String AGAIN = "resume again: still in BRAKE after the last resume";
    private static final long GLOBAL_TIMEOUT =
            MbcapParams.nanos(MbcapParams.MBCAP_E.globalTimeout());
    private static final String LAND_AGAIN = "land again: still in BRAKE in Emergency land";

    private final ScriptedCopter copter = new ScriptedCopter(PLAN, 10);
    private final MotionTracker motion = new MotionTracker();
    private final BeaconTable beacons = new BeaconTable(1,
            MbcapParams.nanos(MbcapParams.MBCAP_E.beaconExpiry()));
    private final List<String> issued = new ArrayList<>();
    private final CollisionDetector detector = new CollisionDetector(1,
            new Figure2(1, MbcapParams.MBCAP_E, PLAN), copter, e -> {
                if (e instanceof ProtocolEvent.CommandIssued c) {
                    issued.add(c.command());
                }
            });
    private long now;
    private int lastReached = 1;
    /** The UAV heard every second, or NO_UAV. */
    private long other = Beacon.NO_UAV;
    private boolean otherLanding;

    /** The own prediction from the latest sample: 12 points 5 m apart east, at 10 m/s. */
    private Optional<OwnPrediction> ownPrediction() {
        List<UtmPoint> pts = new ArrayList<>();
        for (int i = 0; i < 12; i++) {
            pts.add(at(5 * i, 0));
        }
        return Optional.of(new OwnPrediction(now, ProtocolState.NORMAL, 10, pts));
    }

    /** UAV {@code id} crossing x = 30 northward at 10 m/s, there when this UAV is: a risk. */
    private void hear(long id, boolean landing) {
        List<UtmPoint> pts = new ArrayList<>();
        for (int j = 0; j < 12; j++) {
            pts.add(at(30, -30 + 5 * j));
        }
        beacons.offer(new Beacon(id, 0, ProtocolState.NORMAL, landing, Beacon.NO_UAV, 10f, 10f,
                0, pts), now);
    }

    private void sample(long t, double speed) {
        now = t;
        motion.update(new Telemetry(t, at(0, 0), speed, 0, Math.PI / 2, copter.mode(), true,
                lastReached, OptionalDouble.empty()));
        detector.onTelemetry(t, motion.current().orElseThrow());
    }

    /** Runs one detector cycle at {@code t}, as a node does. */
    private void cycle(long t) {
        detector.step(new DetectorInput.Tick(t, motion.current(), ownPrediction(),
                copter.linkUp(), beacons.fresh(t)));
    }

    /** Hovers, sampling every 250 ms up to {@code until}, with a cycle every whole second. */
    private void hoverUntil(long until) {
        while (now + SECOND / 4 <= until) {
            sample(now + SECOND / 4, 0);
            if (now % SECOND == 0) {
                if (other != Beacon.NO_UAV) {
                    hear(other, otherLanding);
                }
                cycle(now);
            }
        }
    }

    /** Flying at 10 m/s at {@code t}, hears UAV {@code id} crossing and brakes. */
    private void brakeFor(long id, long t) {
        sample(t, 10);
        other = id;
        otherLanding = false;
        hear(id, false);
        cycle(t);
        assertThat(detector.state()).isEqualTo(ProtocolState.NORMAL);
        assertThat(copter.commands()).last().isEqualTo("brake");
    }

    /** Without the last waypoint the stop completes into Stand still once slow enough. */
    @Test
    void theStopCompletesIntoStandStillOnceSlowEnough() {
        brakeFor(9, 10 * SECOND);
        other = Beacon.NO_UAV;
        sample(11 * SECOND, 5);
        assertThat(detector.state()).isEqualTo(ProtocolState.NORMAL);
        sample(13 * SECOND, MbcapParams.MBCAP_E.stabilizationSpeed());
        assertThat(detector.state()).isEqualTo(ProtocolState.STAND_STILL);
        assertThat(copter.commands()).containsExactly("brake");
    }

    /**
     * The risk check ran on a sample from before the last waypoint (telemetry comes at 4 Hz,
     * MISSION_ITEM_REACHED in between), so it braked; the next sample says the waypoint is
     * reached. If the copter refuses that resume (a MAVLink link that just dropped), the
     * detector must ask again: in Normal with its plan finished nothing else ever would, and
     * the UAV would hover in BRAKE instead of landing.
     */
    @Test
    void aRefusedResumeAfterTheLastWaypointCameWhileBrakingIsRetried() {
        brakeFor(9, 10 * SECOND);
        assertThat(copter.commands()).containsExactly("brake");
        other = Beacon.NO_UAV;
        copter.refuseResumes(1);
        lastReached = 2;  // MISSION_ITEM_REACHED 2, the last waypoint
        sample(10 * SECOND + SECOND / 4, 8);
        assertThat(copter.commands()).containsExactly("brake", "resume refused");
        sample(10 * SECOND + SECOND / 2, 6);
        assertThat(copter.commands()).containsExactly("brake", "resume refused", "resume");

        // Resumed: the detector stays in Normal, done with the plan, and commands nothing more.
        hoverUntil(20 * SECOND);
        assertThat(copter.commands()).containsExactly("brake", "resume refused", "resume");
        assertThat(detector.state()).isEqualTo(ProtocolState.NORMAL);
    }

    /**
     * The route above, but the resume is handed over at 10.25 s and lost: the machine is in
     * Normal with its plan finished, the copter hovers in BRAKE, and no transition would ever
     * ask again.
     */
    private void loseTheResumeAfterTheLastWaypoint() {
        brakeFor(9, 10 * SECOND);
        other = Beacon.NO_UAV;
        lastReached = 2;
        sample(10 * SECOND + SECOND / 4, 8);
        assertThat(copter.commands()).containsExactly("brake", "resume");
        assertThat(detector.state()).isEqualTo(ProtocolState.NORMAL);
    }

    @Test
    void aResumeTheCopterDidNotTakeIsAskedAgainOncePerStopTimeout() {
        copter.loseResumes(2);
        loseTheResumeAfterTheLastWaypoint();
        long resumed = now;

        hoverUntil(resumed + STOP_TIMEOUT);  // cycles at 11 to 15 s: too early
        assertThat(copter.commands()).containsExactly("brake", "resume");
        hoverUntil(16 * SECOND);  // 5.75 s after the resume: ask again (lost too)
        assertThat(copter.commands()).containsExactly("brake", "resume", "resume");
        long again = now;

        hoverUntil(again + STOP_TIMEOUT - 1);  // asking again is itself rate limited
        assertThat(copter.commands()).containsExactly("brake", "resume", "resume");
        hoverUntil(again + STOP_TIMEOUT);  // the copter takes this one: AUTO
        assertThat(copter.commands()).containsExactly("brake", "resume", "resume", "resume");

        hoverUntil(60 * SECOND);  // AUTO ends the watch
        assertThat(copter.commands()).containsExactly("brake", "resume", "resume", "resume");
        assertThat(issued).containsExactly("brake", "resume", AGAIN, AGAIN);
        assertThat(detector.state()).isEqualTo(ProtocolState.NORMAL);
    }

    /**
     * The companion holds the UAV while the lost resume is being watched: however long it
     * holds, nothing asks for AUTO; its own resume, lost too, is asked again one stopTimeout
     * after it, not after the first one.
     */
    @Test
    void aCompanionHoldIsNotFoughtAndTheWatchRestartsAtTheCompanionsResume() {
        copter.loseResumes(2);
        loseTheResumeAfterTheLastWaypoint();
        hoverUntil(12 * SECOND);
        assertThat(detector.override(now, ProtocolActivity.PAUSED, "hold", copter::brake))
                .isTrue();

        hoverUntil(60 * SECOND);
        assertThat(copter.commands()).containsExactly("brake", "resume", "brake");
        assertThat(detector.resumeFromHold(now)).isTrue();
        long resumed = now;
        assertThat(copter.commands()).containsExactly("brake", "resume", "brake", "resume");

        hoverUntil(resumed + STOP_TIMEOUT - 1);
        assertThat(copter.commands()).hasSize(4);
        hoverUntil(resumed + STOP_TIMEOUT);
        assertThat(issued).containsExactly("brake", "resume", "companion hold",
                "companion resume", AGAIN);
        hoverUntil(90 * SECOND);
        assertThat(copter.commands()).hasSize(5);
    }

    /**
     * A resume is lost as UAV 9 lands, and UAV 8 brings the UAV back to Stand still before
     * the watch would ask again: Stand still holds in BRAKE on purpose, so nothing asks for
     * AUTO there, however long it waits; the resume when UAV 8 lands, lost too, is.
     */
    @Test
    void standStillIsNotFoughtAfterALostResume() {
        copter.loseResumes(2);
        brakeFor(9, 10 * SECOND);
        sample(10 * SECOND + SECOND / 4, MbcapParams.MBCAP_E.stabilizationSpeed());
        assertThat(detector.state()).isEqualTo(ProtocolState.STAND_STILL);
        hoverUntil(20 * SECOND);  // UAV 9 does not answer: wait
        otherLanding = true;
        hoverUntil(21 * SECOND);
        assertThat(detector.state()).isEqualTo(ProtocolState.NORMAL);
        assertThat(copter.commands()).containsExactly("brake", "resume");

        hoverUntil(22 * SECOND);
        brakeFor(8, 23 * SECOND);
        hoverUntil(23 * SECOND + SECOND / 4);
        assertThat(detector.state()).isEqualTo(ProtocolState.STAND_STILL);
        hoverUntil(60 * SECOND);  // UAV 8 does not answer: wait, in BRAKE
        assertThat(detector.state()).isEqualTo(ProtocolState.STAND_STILL);
        assertThat(copter.commands()).containsExactly("brake", "resume", "brake");

        otherLanding = true;
        hoverUntil(61 * SECOND);
        assertThat(detector.state()).isEqualTo(ProtocolState.NORMAL);
        assertThat(copter.commands()).containsExactly("brake", "resume", "brake", "resume");
        hoverUntil(61 * SECOND + STOP_TIMEOUT - 1);
        assertThat(copter.commands()).hasSize(4);
        hoverUntil(61 * SECOND + STOP_TIMEOUT);
        assertThat(issued).containsExactly("brake", "resume", "brake", "resume", AGAIN);
    }

    /**
     * Brakes for UAV 9 at 10 s, which keeps flying Normal across this UAV's path without ever
     * answering: Stand still until the global timeout, then Emergency land (Fig. 2). Returns
     * when the landing was asked for.
     */
    private long deadlockUntilEmergencyLanding() {
        brakeFor(9, 10 * SECOND);
        sample(10 * SECOND + SECOND / 4, MbcapParams.MBCAP_E.stabilizationSpeed());
        assertThat(detector.state()).isEqualTo(ProtocolState.STAND_STILL);
        long stood = now;
        hoverUntil(stood + GLOBAL_TIMEOUT + 2 * SECOND);
        assertThat(detector.state()).isEqualTo(ProtocolState.EMERGENCY_LAND);
        assertThat(copter.commands()).containsExactly("brake", "land");
        return ((stood + GLOBAL_TIMEOUT) / SECOND + 1) * SECOND;  // the first cycle past it
    }

    @Test
    void aLostEmergencyLandingIsAskedAgainOncePerStopTimeout() {
        copter.loseLandings(2);
        long landed = deadlockUntilEmergencyLanding();
        assertThat(issued).containsExactly("brake", "land");

        hoverUntil(landed + STOP_TIMEOUT - 1);  // still hovering in BRAKE, but too early
        assertThat(copter.commands()).containsExactly("brake", "land");
        hoverUntil(landed + STOP_TIMEOUT);  // lost again
        assertThat(copter.commands()).containsExactly("brake", "land", "land");
        hoverUntil(landed + 2 * STOP_TIMEOUT - 1);
        assertThat(copter.commands()).hasSize(3);
        hoverUntil(landed + 2 * STOP_TIMEOUT);  // taken: LAND
        assertThat(copter.mode()).isEqualTo(FlightMode.LAND);

        hoverUntil(landed + 60 * SECOND);  // LAND ends the watch
        assertThat(issued).containsExactly("brake", "land", LAND_AGAIN, LAND_AGAIN);
        assertThat(detector.state()).isEqualTo(ProtocolState.EMERGENCY_LAND);
    }

    /** A pilot who takes the copter over in LOITER after a lost landing is not fought. */
    @Test
    void aPilotsModeAfterALostEmergencyLandingIsNotFought() {
        copter.loseLandings(1);
        long landed = deadlockUntilEmergencyLanding();
        hoverUntil(landed + SECOND);
        copter.takenOverIn(FlightMode.LOITER);

        hoverUntil(landed + 60 * SECOND);
        assertThat(copter.commands()).containsExactly("brake", "land");
        assertThat(copter.mode()).isEqualTo(FlightMode.LOITER);
    }
}
