package org.mbcap.protocol;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.mbcap.protocol.Fixtures.SECOND;
import static org.mbcap.protocol.Fixtures.at;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.OptionalInt;
import java.util.OptionalLong;
import org.junit.jupiter.api.Test;
import org.mbcap.beacon.Beacon;
import org.mbcap.beacon.HeardBeacon;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.geo.UtmPoint;
import org.mbcap.mission.FlightPlan;
import org.mbcap.protocol.Stage.GoOnPlease;
import org.mbcap.protocol.Stage.MovingAside;
import org.mbcap.protocol.Stage.Overtaking;

/**
 * The rules MBCAP-e+ adds (docs/mbcap-e-plus.md), one situation each, stepped under MBCAP-e
 * (the paper's answer) and MBCAP-e+ (the new one). The own UAV (id 3) flies east along y = 0
 * from x = -100 to 1000 at 10 m/s; its prediction is 12 points 5 m apart ahead of it.
 * The flights that show the collisions these rules remove are in mbcap-sim's
 * MbcapEPlusFlightTest.
 */
class PlusRulesTest {

    private static final long NOW = 100 * SECOND;
    private static final long ME = 3;
    private static final FlightPlan PLAN = Fixtures.plan(at(-100, 0), at(1000, 0));
    private static final MbcapParams E = MbcapParams.MBCAP_E;
    private static final MbcapParams PLUS = MbcapParams.MBCAP_E_PLUS;

    @Test
    void thePresetsSwitchTheRules() {
        assertThat(MbcapParams.MBCAP_E.plus().any()).isFalse();
        assertThat(MbcapParams.MBCAP_I.plus().any()).isFalse();
        assertThat(MbcapParams.MBCAP_E_PLUS.plus()).isEqualTo(PlusRules.ALL);
        // --protocol mbcap-e+ (the deployment jar, the simulator); the status names the preset.
        assertThat(MbcapParams.preset("mbcap-e+")).isSameAs(MbcapParams.MBCAP_E_PLUS);
        assertThat(MbcapParams.preset("mbcap-e+").name()).isEqualTo("MBCAP-e+");
        assertThat(MbcapParamsJson.fromJson(MbcapParamsJson.toJson(PLUS))).isEqualTo(PLUS);
    }

    @Test
    void onlyMbcapEPlusJittersItsBeacons() {
        assertThat(MbcapParams.MBCAP_E.beaconJitterNanos()).isZero();
        assertThat(MbcapParams.MBCAP_I.beaconJitterNanos()).isZero();
        assertThat(PLUS.beaconJitterNanos()).isEqualTo(20_000_000L);  // ±10 % of 200 ms
        assertThatThrownBy(() -> MbcapParamsJson.fromJson("{\"preset\": \"MBCAP-e+\", "
                + "\"plus\": {\"watchAll\": true, \"stoppedIsObstacle\": true, "
                + "\"signalForMe\": true, \"avoidLanding\": true, \"reacquire\": true, "
                + "\"landingClearance\": 15, \"beaconJitter\": 0.1}}"))
                .hasMessageContaining("plus.beaconJitter");
    }

    // ---- watchAll -------------------------------------------------------------------------

    @Test
    void anOvertakerStopsForAThirdUavStandingOnItsPath() {
        HeardBeacon partner = beacon(2, 0, ProtocolState.GO_ON_PLEASE, false, ME, at(40, 15));
        HeardBeacon third = beacon(1, 0, ProtocolState.STAND_STILL, false, 7, at(40, 3));
        DetectorState before = state(new Overtaking(NOW - 2 * SECOND, 2, Optional.of(partner)));

        Step paper = step(E, before, List.of(partner, third));
        assertThat(paper.next().stage()).isInstanceOf(Overtaking.class);
        assertThat(commands(paper)).isEmpty();

        Step plus = step(PLUS, before, List.of(partner, third));
        assertThat(plus.next().stage()).isInstanceOf(Stage.Braking.class);
        assertThat(plus.next().stage().partnerId()).isEqualTo(1);
        assertThat(plus.next().event()).isEqualTo(before.event() + 1);  // the partner's release
        assertThat(commands(plus)).containsExactly(CopterCommand.BRAKE);
    }

    @Test
    void anOvertakerDoesNotStopForAUavThatYieldsToIt() {
        HeardBeacon partner = beacon(2, 0, ProtocolState.GO_ON_PLEASE, false, ME, at(40, 15));
        HeardBeacon yielding = beacon(1, 0, ProtocolState.GO_ON_PLEASE, false, ME, at(40, 8));
        DetectorState before = state(new Overtaking(NOW - 2 * SECOND, 2, Optional.of(partner)));
        assertThat(step(PLUS, before, List.of(partner, yielding)).next().stage())
                .isInstanceOf(Overtaking.class);
    }

    @Test
    void aUavGivingWayThatBlocksAThirdUavsRouteMovesOffIt() {
        // The partner deals with a third UAV for now.
        HeardBeacon partner = beacon(4, 0, ProtocolState.STAND_STILL, false, 8, at(0, 60));
        HeardBeacon waiting = new HeardBeacon(new Beacon(5, 1, ProtocolState.STAND_STILL, false,
                ME, 10f, 0f, 0, List.of(at(-50, 0), at(500, 0))), NOW, NOW);
        DetectorState before = state(new GoOnPlease(NOW - 3 * SECOND, 4, Optional.of(partner)));
        DetectorInput.Tick tick = new DetectorInput.Tick(NOW, Optional.of(Fixtures.motion(NOW,
                at(0, 0), 0, 0, 1, at(0, 0))), Optional.of(own(before)), true,
                List.of(partner, waiting));
        assertThat(commands(new Figure2(ME, E, PLAN).step(before, tick))).isEmpty();
        List<CopterCommand> plus = commands(new Figure2(ME, PLUS, PLAN).step(before, tick));
        assertThat(plus).hasSize(1);
        UtmPoint spot = ((CopterCommand.GoTo) plus.get(0)).spot();
        assertThat(Math.abs(spot.y() - Fixtures.Y0)).isGreaterThan(PLUS.safetyDistance());

        // It never moves while its partner passes it.
        HeardBeacon passing = beacon(4, 0, ProtocolState.OVERTAKING, false, ME, at(0, 60));
        DetectorInput.Tick whilePassed = new DetectorInput.Tick(NOW, tick.motion(), tick.own(),
                true, List.of(passing, waiting));
        assertThat(commands(new Figure2(ME, PLUS, PLAN).step(before, whilePassed))).isEmpty();
    }

    // ---- stoppedIsObstacle and avoidLanding (risk detection) -------------------------------

    @Test
    void aUavGivingWayToAThirdIsAnObstacleOfRadiusDs() {
        HeardBeacon tenOff = beacon(9, 0, ProtocolState.GO_ON_PLEASE, false, 7, at(30, 10));
        assertThat(new RiskDetector(E).firstConflict(own(), tenOff)).isPresent();
        assertThat(new RiskDetector(PLUS).firstConflict(own(), tenOff)).isEmpty();
        HeardBeacon fiveOff = beacon(9, 0, ProtocolState.GO_ON_PLEASE, false, 7, at(30, 5));
        assertThat(new RiskDetector(PLUS).firstConflict(own(), fiveOff)).isPresent();
    }

    @Test
    void aUavBrakingForAnotherIsCheckedWhereItIsNotWhereItPredictedItselfToBe() {
        // Its stale prediction crosses the own path 2.5 s after the own UAV gets there; it is
        // braking for UAV 7, so it will stop somewhere along it.
        HeardBeacon braking = crossing(ProtocolState.NORMAL, false, 7, -60, 30);
        assertThat(new RiskDetector(E).firstConflict(own(), braking)).isEmpty();
        assertThat(new RiskDetector(PLUS).firstConflict(own(), braking)).isPresent();
        HeardBeacon free = crossing(ProtocolState.NORMAL, false, Beacon.NO_UAV, -60, 30);
        assertThat(new RiskDetector(PLUS).firstConflict(own(), free)).isEmpty();
    }

    @Test
    void aLandingOrHoldingUavNearTheOwnAltitudeIsARisk() {
        HeardBeacon holding = beacon(9, 0, ProtocolState.NORMAL, true, Beacon.NO_UAV,
                at(30, 3, 30));
        assertThat(new RiskDetector(E).firstConflict(own(), holding)).isEmpty();
        assertThat(new RiskDetector(PLUS).firstConflict(own(), holding)).isPresent();
        HeardBeacon below = beacon(9, 0, ProtocolState.NORMAL, true, Beacon.NO_UAV,
                at(30, 3, 10));
        assertThat(new RiskDetector(PLUS).firstConflict(own(), below)).isEmpty();
        HeardBeacon aside = beacon(9, 0, ProtocolState.NORMAL, true, Beacon.NO_UAV,
                at(30, 8, 30));  // beyond ds = 7.5 m: it moved aside
        assertThat(new RiskDetector(PLUS).firstConflict(own(), aside)).isEmpty();
    }

    @Test
    void aUavHoldingAtItsMissionEndMovesOffThePathOfAUavWaitingForIt() {
        FlightPlan done = Fixtures.plan(at(0, -60), at(0, 0));
        List<UtmPoint> waitingPath = List.of(at(-50, 0), at(500, 0));
        HeardBeacon waiting = new HeardBeacon(new Beacon(5, 1, ProtocolState.STAND_STILL, false,
                ME, 10f, 0f, 0, waitingPath), NOW, NOW);
        DetectorState before = state(new Stage.Normal(NOW - 30 * SECOND, Optional.empty()));
        DetectorInput.Tick tick = new DetectorInput.Tick(NOW, Optional.of(Fixtures.motion(NOW,
                at(0, 0), 0, 0, 2, at(0, 0))), Optional.empty(), true, List.of(waiting));
        assertThat(commands(new Figure2(ME, E, done).step(before, tick))).isEmpty();
        List<CopterCommand> plus = commands(new Figure2(ME, PLUS, done).step(before, tick));
        assertThat(plus).hasSize(1);
        UtmPoint spot = ((CopterCommand.GoTo) plus.get(0)).spot();
        assertThat(Math.abs(spot.y() - Fixtures.Y0)).isGreaterThan(PLUS.safetyDistance());
    }

    // ---- signalForMe ----------------------------------------------------------------------

    @Test
    void aUavGivingWayResumesOnlyWhenItsPartnerIsDoneWithIt() {
        // The partner was waiting for a third UAV; its event goes up as it finishes with it,
        // and it flies back toward the own UAV.
        HeardBeacon was = beacon(4, 5, ProtocolState.STAND_STILL, false, 8, at(60, 0));
        HeardBeacon now = towardMe(4, 6, Beacon.NO_UAV);
        DetectorState before = state(new GoOnPlease(NOW - 3 * SECOND, 4, Optional.of(was)));
        assertThat(step(E, before, List.of(now)).next().stage())
                .isInstanceOf(Stage.Normal.class);  // the paper's false "overtaken"
        assertThat(step(PLUS, before, List.of(now)).next().stage())
                .isInstanceOf(GoOnPlease.class);

        // The partner stopped for a third UAV while overtaking the own one.
        HeardBeacon overtaking = beacon(4, 5, ProtocolState.OVERTAKING, false, ME, at(60, 0));
        HeardBeacon stopped = towardMe(4, 6, 8);
        DetectorState waiting = state(new GoOnPlease(NOW - 3 * SECOND, 4,
                Optional.of(overtaking)));
        assertThat(step(E, waiting, List.of(stopped)).next().stage())
                .isInstanceOf(Stage.Normal.class);
        assertThat(step(PLUS, waiting, List.of(stopped)).next().stage())
                .isInstanceOf(GoOnPlease.class);

        // The partner finished overtaking the own UAV: both resume.
        HeardBeacon done = towardMe(4, 6, Beacon.NO_UAV);
        assertThat(step(PLUS, waiting, List.of(done)).next().stage())
                .isInstanceOf(Stage.Normal.class);
    }

    @Test
    void theUavJustDealtWithIsCheckedAgainOnceItDealsWithThisOneAgain() {
        // Just resumed after a situation with UAV 4, which is ignored for the recheck timeout;
        // UAV 4 came back and brakes for this UAV, 30 m ahead on its path.
        HeardBeacon braking = beacon(4, 7, ProtocolState.NORMAL, false, ME, at(30, 0));
        DetectorState before = new DetectorState(new Stage.Normal(NOW - SECOND,
                Optional.empty()), 1, Optional.of(new DetectorState.Ignored(4, NOW - SECOND)),
                Map.of(), OptionalInt.empty(), OptionalLong.empty(), ProtocolActivity.ACTIVE,
                new DetectorState.Counts(0, 0, 0));
        assertThat(commands(step(E, before, List.of(braking)))).isEmpty();
        assertThat(commands(step(PLUS, before, List.of(braking))))
                .containsExactly(CopterCommand.BRAKE);
    }

    // ---- reacquire ------------------------------------------------------------------------

    @Test
    void aPartnerWhoseBeaconsExpiredIsFollowedAgainWhenHeard() {
        DetectorState before = state(new MovingAside(NOW - 3 * SECOND, 4, Optional.empty(),
                at(0, 8), OptionalLong.empty(), OptionalLong.empty()));
        HeardBeacon back = beacon(4, 2, ProtocolState.STAND_STILL, false, ME, at(60, 0));
        assertThat(step(E, before, List.of(back)).next().stage().partner()).isEmpty();
        assertThat(step(PLUS, before, List.of(back)).next().stage().partner()).contains(back);
    }

    // ---- helpers --------------------------------------------------------------------------

    private static Step step(MbcapParams p, DetectorState before, List<HeardBeacon> heard) {
        DetectorInput.Tick tick = new DetectorInput.Tick(NOW, Optional.of(Fixtures.motion(NOW,
                at(0, 0), 10, 0, 1, at(-10, 0), at(-5, 0))), Optional.of(own(before)), true,
                heard);
        return new Figure2(ME, p, PLAN).step(before, tick);
    }

    private static DetectorState state(Stage stage) {
        return new DetectorState(stage, 0, Optional.empty(), Map.of(), OptionalInt.empty(),
                OptionalLong.empty(), ProtocolActivity.ACTIVE, new DetectorState.Counts(0, 0, 0));
    }

    private static OwnPrediction own() {
        return own(ProtocolState.NORMAL);
    }

    private static OwnPrediction own(DetectorState s) {
        return own(s.stage().published());
    }

    private static OwnPrediction own(ProtocolState builtIn) {
        List<UtmPoint> pts = new ArrayList<>();
        for (int k = 0; k < 12; k++) {
            pts.add(at(5 * k, 0));
        }
        return new OwnPrediction(NOW, builtIn, 10, pts);
    }

    /** A one-point beacon of UAV {@code id} at {@code p}, captured now. */
    private static HeardBeacon beacon(long id, int event, ProtocolState state, boolean landing,
            long avoiding, UtmPoint p) {
        return new HeardBeacon(new Beacon(id, event, state, landing, avoiding, 10f, 0f, 0,
                List.of(p)), NOW, NOW);
    }

    /** Twelve points 5 m apart going north along x = 30 from y = {@code y0}, at 10 m/s. */
    private static HeardBeacon crossing(ProtocolState state, boolean landing, long avoiding,
            double y0, double z) {
        List<UtmPoint> pts = new ArrayList<>();
        for (int j = 0; j < 12; j++) {
            pts.add(at(30, y0 + 5 * j, z));
        }
        return new HeardBeacon(new Beacon(6, 0, state, landing, avoiding, 10f, 10f, 0, pts),
                NOW, NOW);
    }

    /** UAV {@code id} in Normal 60 m east, flying west toward the own UAV at 10 m/s. */
    private static HeardBeacon towardMe(long id, int event, long avoiding) {
        List<UtmPoint> pts = new ArrayList<>();
        for (int j = 0; j < 8; j++) {
            pts.add(at(60 - 5 * j, 0));
        }
        return new HeardBeacon(new Beacon(id, event, ProtocolState.NORMAL, false, avoiding,
                10f, 10f, 0, pts), NOW, NOW);
    }

    private static List<CopterCommand> commands(Step s) {
        List<CopterCommand> out = new ArrayList<>();
        for (Step.Effect e : s.effects()) {
            if (e instanceof Step.Effect.Order o) {
                out.add(o.command());
            } else if (e instanceof Step.Effect.Attempt a) {
                out.add(a.command());
            }
        }
        return out;
    }
}
