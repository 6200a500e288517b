package org.mbcap.protocol;

import static org.assertj.core.api.Assertions.assertThat;
import static org.mbcap.protocol.Fixtures.at;
import static org.mbcap.protocol.Fixtures.plan;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.copter.FlightMode;
import org.mbcap.runtime.CollisionDetector;
import org.mbcap.testkit.TestFleet;

/**
 * The state machine of paper Fig. 2 driven by scripted copters on a test clock: the two-UAV
 * trace of reference §3.8 in the three basic geometries, and the resilience transitions.
 * UAV 2 has priority over UAV 1 throughout (§5.1).
 */
class CollisionDetectorScenarioTest {

    private static final List<String> GIVES_WAY = List.of("NORMAL>STAND_STILL",
            "STAND_STILL>GO_ON_PLEASE", "GO_ON_PLEASE>NORMAL");
    private static final List<String> MOVES_ASIDE = List.of("NORMAL>STAND_STILL",
            "STAND_STILL>MOVING_ASIDE", "MOVING_ASIDE>GO_ON_PLEASE", "GO_ON_PLEASE>NORMAL");
    private static final List<String> OVERTAKES = List.of("NORMAL>STAND_STILL",
            "STAND_STILL>OVERTAKING", "OVERTAKING>NORMAL");

    private static TestFleet faceToFace() {
        return faceToFace(MbcapParams.MBCAP_E);
    }

    private static TestFleet faceToFace(MbcapParams params) {
        TestFleet f = new TestFleet(params);
        f.add(1, plan(at(-500, 0), at(500, 0)), 10);
        f.add(2, plan(at(500, 0), at(-500, 0)), 10);
        return f;
    }

    @Test
    void perpendicularCrossingTheLowPriorityUavGivesWayWithoutMovingAside() {
        TestFleet f = new TestFleet(MbcapParams.MBCAP_E);
        f.add(1, plan(at(-500, 0), at(500, 0)), 10);
        f.add(2, plan(at(0, -500), at(0, 500)), 10);
        assertThat(f.runUntil(f::allLanded, 600)).isTrue();
        assertThat(f.transitions(1)).isEqualTo(GIVES_WAY);
        assertThat(f.transitions(2)).isEqualTo(OVERTAKES);
        assertTwoUavTrace(f);
        assertThat(f.minSeparation()).isGreaterThan(20);
    }

    @Test
    void faceToFaceTheLowPriorityUavMovesAsideThenGivesWay() {
        TestFleet f = faceToFace();
        assertThat(f.runUntil(f::allLanded, 600)).isTrue();
        assertThat(f.transitions(1)).isEqualTo(MOVES_ASIDE);
        assertThat(f.transitions(2)).isEqualTo(OVERTAKES);
        assertThat(f.uav(1).copter().commands()).containsExactly("brake", "goto", "resume");
        assertThat(f.uav(2).copter().commands()).containsExactly("brake", "resume");
        assertTwoUavTrace(f);
        // It steps ds + 0.1 = 7.6 m aside (Eq. 5), so that is how close they pass.
        assertThat(f.minSeparation()).isBetween(7.0, 10.0);
    }

    /**
     * The low-priority UAV waits at its safe spot in GUIDED until overtaken, and its resume
     * is lost on the link: it asks again, so it flies on and lands instead of hovering there.
     */
    @Test
    void aResumeLostAtTheSafeSpotIsAskedAgainSoTheUavFinishesItsMission() {
        TestFleet f = faceToFace();
        f.uav(1).copter().loseResumes(1);
        assertThat(f.runUntil(f::allLanded, 600)).isTrue();
        assertThat(f.transitions(1)).isEqualTo(MOVES_ASIDE);
        assertThat(commandsIssued(f, 1)).extracting(ProtocolEvent.CommandIssued::command)
                .containsExactly("brake", "goto", "resume",
                        "resume again: still in GUIDED after the last resume");
        assertThat(f.uav(2).copter().commands()).containsExactly("brake", "resume");
    }

    /**
     * The low-priority UAV's GOTO to its safe spot is lost twice: it asks again once per
     * stopTimeout instead of holding in BRAKE until the global timeout lands both.
     */
    @Test
    void aLostMoveAsideIsAskedAgainSoBothFinishTheirMissions() {
        TestFleet f = faceToFace();
        f.uav(1).copter().loseGoTos(2);
        assertThat(f.runUntil(f::allLanded, 600)).isTrue();
        assertThat(f.transitions(1)).isEqualTo(MOVES_ASIDE);
        assertThat(f.transitions(2)).isEqualTo(OVERTAKES);
        String again = "move aside again: still in BRAKE away from the safe spot";
        List<ProtocolEvent.CommandIssued> own = commandsIssued(f, 1);
        assertThat(own).extracting(ProtocolEvent.CommandIssued::command)
                .containsExactly("brake", "goto", again, again, "resume");
        long stop = MbcapParams.nanos(MbcapParams.MBCAP_E.stopTimeout());
        for (int i = 2; i <= 3; i++) {  // once per stopTimeout, at the first cycle past it
            assertThat(own.get(i).timeNanos() - own.get(i - 1).timeNanos())
                    .isBetween(stop, stop + 1_000_000_000L);
        }
        assertThat(f.minSeparation()).isBetween(7.0, 10.0);
    }

    @Test
    void aUavWhoseFlightControllerLinkIsLostCommandsNothingUntilItReturns() {
        TestFleet f = faceToFace();
        f.uav(1).copter().linkUp(false);
        assertThat(f.runUntil(() -> f.state(2) != ProtocolState.NORMAL, 120))
                .as("UAV 2 sees the risk").isTrue();
        f.run(3);
        assertThat(f.uav(1).copter().commands()).isEmpty();
        assertThat(f.transitions(1)).isEmpty();
        f.uav(1).copter().linkUp(true);
        f.run(6);  // the next detector cycle (1 s) brakes; Stand still once stopped
        assertThat(f.uav(1).copter().commands()).containsExactly("brake");
        assertThat(f.transitions(1)).containsExactly("NORMAL>STAND_STILL");
    }

    @Test
    void takeoverTheSlowLowPriorityUavMovesAsideForTheFastOne() {
        TestFleet f = new TestFleet(MbcapParams.MBCAP_E);
        f.add(1, plan(at(-300, 0), at(1500, 0)), 5);
        f.add(2, plan(at(-700, 0), at(1500, 0)), 10);
        assertThat(f.runUntil(f::allLanded, 900)).isTrue();
        assertThat(f.transitions(1)).isEqualTo(MOVES_ASIDE);
        assertThat(f.transitions(2)).isEqualTo(OVERTAKES);
        assertTwoUavTrace(f);
        assertThat(f.minSeparation()).isBetween(7.0, 10.0);
    }

    /** Returns the commands UAV {@code id}'s detector issued, in order. */
    private static List<ProtocolEvent.CommandIssued> commandsIssued(TestFleet f, long id) {
        return f.events().stream()
                .filter(e -> e instanceof ProtocolEvent.CommandIssued c && c.uavId() == id)
                .map(e -> (ProtocolEvent.CommandIssued) e).toList();
    }

    /** Reference §3.8 steps 1-6, as timings between the two UAVs' transitions. */
    private static void assertTwoUavTrace(TestFleet f) {
        double ss = MbcapParams.MBCAP_E.standStillTimeout();
        double passing = MbcapParams.MBCAP_E.passingTimeout();
        var low = f.stateChanges(1);
        var high = f.stateChanges(2);
        // 1. Both stop and stand still, each naming the other.
        assertThat(low.get(0).otherId()).isEqualTo(2);
        assertThat(high.get(0).otherId()).isEqualTo(1);
        // 2. The low-priority UAV decides only after SStimeout in Stand still.
        assertThat(seconds(low.get(1).timeNanos() - low.get(0).timeNanos()))
                .isGreaterThanOrEqualTo(ss);
        var granted = low.get(low.size() - 2);
        assertThat(granted.to()).isEqualTo(ProtocolState.GO_ON_PLEASE);
        // 3. The high-priority UAV goes on only once it is granted.
        assertThat(high.get(1).timeNanos()).isGreaterThan(granted.timeNanos());
        // 4. It overtakes for at least Ptimeout, then returns to Normal.
        assertThat(seconds(high.get(2).timeNanos() - high.get(1).timeNanos()))
                .isGreaterThan(passing);
        // 5. The low-priority UAV resumes when it sees the other's event go up.
        long resumed = low.get(low.size() - 1).timeNanos();
        assertThat(resumed).isGreaterThan(high.get(2).timeNanos());
        assertThat(seconds(resumed - high.get(2).timeNanos())).isLessThanOrEqualTo(2.0);
        // 6. Each situation counts once: no new risk with the same UAV afterwards.
        for (long id : new long[] {1, 2}) {
            CollisionDetector.Stats s = f.uav(id).node().detector().stats();
            assertThat(s.risksDetected()).isEqualTo(1);
            assertThat(s.event()).isEqualTo(1);
            assertThat(s.deadlocksSolved()).isZero();
            assertThat(s.deadlocksFailed()).isZero();
            assertThat(f.uav(id).copter().finished()).isTrue();
        }
    }

    @Test
    void aPartnerThatFallsSilentIsLeftAfterTheGlobalTimeout() {
        TestFleet f = faceToFace();
        // UAV 2 falls silent while braking, before UAV 1 hears it stand still.
        assertThat(f.runUntil(() -> f.uav(2).copter().mode() == FlightMode.BRAKE, 120))
                .isTrue();
        f.uav(2).radioOff();
        assertThat(f.runUntil(() -> f.state(1) == ProtocolState.STAND_STILL, 10)).isTrue();
        assertThat(f.runUntil(() -> f.state(1) != ProtocolState.STAND_STILL, 200)).isTrue();
        var low = f.stateChanges(1);
        assertThat(f.transitions(1)).containsExactly("NORMAL>STAND_STILL",
                "STAND_STILL>NORMAL");
        assertThat(low.get(1).reason()).contains("silent");
        assertThat(seconds(low.get(1).timeNanos() - low.get(0).timeNanos()))
                .isBetween(120.0, 122.0);
        assertThat(f.uav(1).copter().mode()).isEqualTo(FlightMode.AUTO);
        assertThat(f.uav(1).node().detector().stats().deadlocksSolved()).isEqualTo(1);
    }

    @Test
    void aPartnerSilentAfterTheGrantIsLeftAfterTheGlobalTimeoutToo() {
        TestFleet f = faceToFace();
        assertThat(f.runUntil(() -> f.state(1) == ProtocolState.GO_ON_PLEASE, 120)).isTrue();
        f.uav(2).radioOff();
        assertThat(f.runUntil(() -> f.state(1) == ProtocolState.NORMAL, 200)).isTrue();
        var low = f.stateChanges(1);
        var back = low.get(low.size() - 1);
        assertThat(back.from()).isEqualTo(ProtocolState.GO_ON_PLEASE);
        assertThat(back.reason()).contains("silent");
        assertThat(seconds(back.timeNanos() - low.get(low.size() - 2).timeNanos()))
                .isBetween(120.0, 122.0);
    }

    @Test
    void aDeadlockEndsInAnEmergencyLandingOfBoth() {
        TestFleet f = faceToFace();
        f.uav(1).copter().refuseGoTo();  // it can never move aside
        assertThat(f.runUntil(() -> f.state(1) == ProtocolState.EMERGENCY_LAND
                && f.state(2) == ProtocolState.EMERGENCY_LAND, 300)).isTrue();
        for (long id : new long[] {1, 2}) {
            var changes = f.stateChanges(id);
            var last = changes.get(changes.size() - 1);
            assertThat(last.from()).isEqualTo(ProtocolState.STAND_STILL);
            assertThat(last.reason()).contains("deadlock");
            assertThat(seconds(last.timeNanos() - changes.get(0).timeNanos()))
                    .isBetween(120.0, 122.0);
            assertThat(f.uav(id).copter().mode()).isEqualTo(FlightMode.LAND);
            assertThat(f.uav(id).node().detector().stats().deadlocksFailed()).isEqualTo(1);
        }
        assertThat(f.runUntil(f::allLanded, 60)).isTrue();
        assertThat(f.state(1)).isEqualTo(ProtocolState.EMERGENCY_LAND);  // terminal
    }

    @Test
    void aPartnerThatStartsLandingReleasesTheOther() {
        TestFleet f = faceToFace();
        assertThat(f.runUntil(() -> f.state(1) == ProtocolState.STAND_STILL
                && f.state(2) == ProtocolState.STAND_STILL, 120)).isTrue();
        f.uav(2).copter().land();
        assertThat(f.runUntil(() -> f.state(1) == ProtocolState.NORMAL, 10)).isTrue();
        var back = f.stateChanges(1).get(1);
        assertThat(back.reason()).contains("landing");
        assertThat(f.uav(1).copter().mode()).isEqualTo(FlightMode.AUTO);
        // A partner that lands did not resolve anything by the protocol: not a solved deadlock.
        assertThat(f.uav(1).node().detector().stats().deadlocksSolved()).isZero();
        assertThat(f.uav(1).node().detector().stats().deadlocksFailed()).isZero();
        assertThat(f.runUntil(() -> f.uav(1).copter().finished(), 300)).isTrue();
    }

    @Test
    void aThirdUavWaitsInStandStillAndIsServedAfterTheFirstPair() {
        // A 20 s global timeout: shorter than the third UAV's wait, longer than any state of
        // the first pair. Without the wait of paper §4.2 the third UAV would land.
        TestFleet f = faceToFace(MbcapParamsJson.fromJson(
                "{\"preset\": \"MBCAP-e\", \"globalTimeout\": 20}"));
        // UAV 0 follows UAV 2 and reaches it while it negotiates with UAV 1.
        f.add(0, plan(at(600, 0), at(-500, 0)), 10);
        assertThat(f.runUntil(f::allLanded, 900)).isTrue();

        var third = f.stateChanges(0);
        var high = f.stateChanges(2);
        assertThat(third.get(0).to()).isEqualTo(ProtocolState.STAND_STILL);
        assertThat(third.get(0).otherId()).isEqualTo(2);
        // UAV 2 was busy with UAV 1 when UAV 0 stopped...
        assertThat(high.get(0).otherId()).isEqualTo(1);
        assertThat(third.get(0).timeNanos()).isBetween(high.get(0).timeNanos(),
                high.get(2).timeNanos());
        // ...so UAV 0 waited, past SStimeout, until that pair was done...
        assertThat(third.get(1).timeNanos()).isGreaterThan(high.get(2).timeNanos());
        assertThat(third.get(1).from()).isEqualTo(ProtocolState.STAND_STILL);
        assertThat(seconds(third.get(1).timeNanos() - third.get(0).timeNanos()))
                .isGreaterThan(20);
        // ...and was then served by UAV 2.
        assertThat(high.get(3).otherId()).isZero();
        assertThat(third.get(1).otherId()).isEqualTo(2);
        assertThat(f.transitions(2)).containsSubsequence("STAND_STILL>OVERTAKING",
                "OVERTAKING>NORMAL", "STAND_STILL>OVERTAKING", "OVERTAKING>NORMAL");
        for (long id : new long[] {0, 1, 2}) {
            assertThat(f.uav(id).copter().finished()).isTrue();
            assertThat(f.uav(id).node().detector().stats().deadlocksFailed()).isZero();
        }
        assertThat(f.minSeparation()).isGreaterThan(7.0);
    }

    private static double seconds(long nanos) {
        return nanos / 1e9;
    }
}
