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
import org.mbcap.copter.Telemetry;
import org.mbcap.geo.UtmPoint;
import org.mbcap.mission.FlightPlan;

/**
 * The stop after a risk when the own last waypoint comes while braking (the branch of {@link
 * CollisionDetector#onTelemetry} that resumes the mission so the UAV lands): driven sample by
 * sample against a copter that only records commands, so the timing is exact.
 */
class CollisionDetectorStopTest {

    /** Flies east along y = 0 from x = 0 to its last waypoint at x = 55. */
    private static final FlightPlan PLAN = plan(at(0, 0), at(55, 0));

    private final RecordingCopter copter = new RecordingCopter();
    private final MotionTracker motion = new MotionTracker();
    private final BeaconTable beacons = new BeaconTable(1,
            MbcapParams.nanos(MbcapParams.MBCAP_E.beaconExpiry()));
    private final CollisionDetector detector = new CollisionDetector(1, MbcapParams.MBCAP_E,
            copter, beacons, motion, CollisionDetectorStopTest::ownPrediction, PLAN,
            ProtocolListener.IGNORE);

    /** The own prediction: 12 points 5 m apart east along y = 0, at 10 m/s. */
    private static Optional<OwnPrediction> ownPrediction() {
        List<UtmPoint> pts = new ArrayList<>();
        for (int i = 0; i < 12; i++) {
            pts.add(at(5 * i, 0));
        }
        return Optional.of(new OwnPrediction(10 * SECOND, ProtocolState.NORMAL, 10, pts));
    }

    /** UAV 9 crossing x = 30 northward at 10 m/s, there when this UAV is: a risk. */
    private void hearCrossingUav(long now) {
        List<UtmPoint> pts = new ArrayList<>();
        for (int j = 0; j < 12; j++) {
            pts.add(at(30, -30 + 5 * j));
        }
        beacons.offer(new Beacon(9, 0, ProtocolState.NORMAL, false, Beacon.NO_UAV, 10f, 10f,
                0, pts), now);
    }

    private void sample(long t, double speed, int lastReached) {
        motion.update(new Telemetry(t, at(0, 0), speed, 0, Math.PI / 2, copter.mode, true,
                lastReached, OptionalDouble.empty()));
        detector.onTelemetry(t);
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
        long t = 10 * SECOND;
        sample(t, 10, 1);
        hearCrossingUav(t);
        detector.step(t);
        assertThat(copter.commands).containsExactly("brake");

        copter.refusedResumes = 1;
        sample(t + SECOND / 4, 8, 2);  // MISSION_ITEM_REACHED 2, the last waypoint
        assertThat(copter.commands).containsExactly("brake", "resume refused");
        sample(t + SECOND / 2, 6, 2);
        assertThat(copter.commands).containsExactly("brake", "resume refused", "resume");

        // Resumed: the detector stays in Normal, done with the plan, and commands nothing more.
        for (int i = 3; i < 40; i++) {
            long now = t + i * SECOND / 4;
            sample(now, 1, 2);
            if (i % 4 == 0) {
                detector.step(now);
            }
        }
        assertThat(copter.commands).containsExactly("brake", "resume refused", "resume");
        assertThat(detector.state()).isEqualTo(ProtocolState.NORMAL);
    }

    /** Without the last waypoint the stop completes into Stand still, as before. */
    @Test
    void theStopCompletesIntoStandStillOnceSlowEnough() {
        long t = 10 * SECOND;
        sample(t, 10, 1);
        hearCrossingUav(t);
        detector.step(t);
        sample(t + SECOND, 5, 1);
        assertThat(detector.state()).isEqualTo(ProtocolState.NORMAL);
        sample(t + 3 * SECOND, MbcapParams.MBCAP_E.stabilizationSpeed(), 1);
        assertThat(detector.state()).isEqualTo(ProtocolState.STAND_STILL);
        assertThat(copter.commands).containsExactly("brake");
    }
}
