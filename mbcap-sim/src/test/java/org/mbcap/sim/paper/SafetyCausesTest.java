package org.mbcap.sim.paper;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.mbcap.sim.paper.SafetyCauses.Cause;

/**
 * The cause classifier of the safety study (issue 20) on crafted event logs, one per cause:
 * the lines are those events.jsonl holds ({@code state}, {@code risk}, {@code collision}).
 */
class SafetyCausesTest {

    private static final ObjectMapper JSON = new ObjectMapper();

    /** A log under construction. */
    private static final class Log {
        final List<JsonNode> lines = new ArrayList<>();

        Log state(double t, long uav, String from, String to, long other, String reason) {
            return line(String.format(java.util.Locale.ROOT, "{\"t\":%s,\"uav\":%d,\"event\":"
                    + "\"state\",\"from\":\"%s\",\"to\":\"%s\",\"other\":%d,\"reason\":\"%s\"}",
                    t, uav, from, to, other, reason));
        }

        Log risk(double t, long uav, long other) {
            return line(String.format(java.util.Locale.ROOT, "{\"t\":%s,\"uav\":%d,\"event\":"
                    + "\"risk\",\"other\":%d,\"x\":0,\"y\":0,\"z\":10}", t, uav, other));
        }

        Log hard(double start, long uav, long other, boolean landing) {
            // The soft event of the same encounter is not classified.
            line(String.format(java.util.Locale.ROOT, "{\"t\":%s,\"uav\":%d,\"event\":"
                    + "\"collision\",\"other\":%d,\"severity\":\"SOFT\",\"start\":%s,\"end\":%s,"
                    + "\"minDistance\":3.0,\"landing\":%s}", start + 3, uav, other, start - 1,
                    start + 3, landing));
            return line(String.format(java.util.Locale.ROOT, "{\"t\":%s,\"uav\":%d,\"event\":"
                    + "\"collision\",\"other\":%d,\"severity\":\"HARD\",\"start\":%s,\"end\":%s,"
                    + "\"minDistance\":2.0,\"landing\":%s}", start + 2, uav, other, start,
                    start + 2, landing));
        }

        Log line(String json) {
            try {
                lines.add(JSON.readTree(json));
            } catch (Exception e) {
                throw new IllegalArgumentException(json, e);
            }
            return this;
        }

        Cause only() {
            List<SafetyCauses.Classified> c = SafetyCauses.classify(lines, true);
            assertThat(c).hasSize(1);
            return c.get(0).cause();
        }
    }

    /** UAV 3 overtakes UAV 2 from t = 20 s (UAV 2 moved aside for it). */
    private static Log overtaking() {
        return new Log().risk(8, 3, 2).state(10, 3, "NORMAL", "STAND_STILL", 2, "stopped")
                .risk(8, 2, 3).state(10, 2, "NORMAL", "STAND_STILL", 3, "stopped")
                .state(14, 2, "STAND_STILL", "GO_ON_PLEASE", 3, "granting permission to go on")
                .state(20, 3, "STAND_STILL", "OVERTAKING", 2, "going on permission granted");
    }

    @Test
    void anOvertakerHittingAThirdUavStoppedForItIsThePapersCase() {
        Cause c = overtaking().state(18, 1, "NORMAL", "STAND_STILL", 3, "stopped")
                .hard(25, 1, 3, false).only();
        assertThat(c).isEqualTo(Cause.BLIND_STOPPED_FOR_OVERTAKER);
    }

    @Test
    void anOvertakerHittingAUavStoppedForTheOneBeingOvertaken() {
        assertThat(overtaking().state(18, 1, "NORMAL", "STAND_STILL", 2, "stopped")
                .hard(25, 3, 1, false).only()).isEqualTo(Cause.BLIND_STOPPED_FOR_SAME);
    }

    @Test
    void anOvertakerHittingAUavStoppedForAFourth() {
        assertThat(overtaking().state(18, 1, "NORMAL", "STAND_STILL", 4, "stopped")
                .hard(25, 3, 1, false).only()).isEqualTo(Cause.BLIND_STOPPED_FOR_FOURTH);
    }

    @Test
    void anOvertakerHittingAMovingThirdUavAlsoInTheTenSecondsAfterOvertaking() {
        assertThat(overtaking().hard(25, 1, 3, false).only()).isEqualTo(Cause.BLIND_MOVING);
        // Overtaking ended at 30 s; 8 s later the overtaker is still blind to UAV 1 braking
        // for it (a risk at 36 s, UAV 1 still in Normal: braking).
        Log after = overtaking().state(30, 3, "OVERTAKING", "NORMAL", 2, "overtaking finished")
                .risk(36, 1, 3).hard(38, 3, 1, false);
        assertThat(after.only()).isEqualTo(Cause.BLIND_STOPPED_FOR_OVERTAKER);
    }

    @Test
    void aLandingUavComesFirst() {
        assertThat(overtaking().hard(25, 1, 3, true).only()).isEqualTo(Cause.LANDING);
    }

    @Test
    void aMovedAsideUavHitByItsOvertakerHadTooCloseASpot() {
        Log log = new Log().risk(8, 1, 2).state(10, 1, "NORMAL", "STAND_STILL", 2, "stopped")
                .state(10, 2, "NORMAL", "STAND_STILL", 1, "stopped")
                .state(14, 1, "STAND_STILL", "MOVING_ASIDE", 2, "on the other's path")
                .state(19, 1, "MOVING_ASIDE", "GO_ON_PLEASE", 2, "safe spot reached")
                .state(20, 2, "STAND_STILL", "OVERTAKING", 1, "going on permission granted")
                .hard(24, 1, 2, false);
        assertThat(log.only()).isEqualTo(Cause.MOVE_ASIDE_TOO_CLOSE);
    }

    @Test
    void aUavResumingOnItsPartnersFinishWithAThirdIsAFalseOvertaken() {
        // UAV 2 grants UAV 3 the way, but UAV 3's last word is about UAV 5: it finished with
        // UAV 5, and UAV 2 takes that for "overtaken" and flies into UAV 3.
        Log log = new Log().state(10, 2, "NORMAL", "STAND_STILL", 3, "stopped")
                .state(14, 2, "STAND_STILL", "GO_ON_PLEASE", 3, "granting permission to go on")
                .state(12, 3, "STAND_STILL", "OVERTAKING", 5, "going on permission granted")
                .state(29.5, 3, "OVERTAKING", "NORMAL", 5, "overtaking finished")
                .state(30, 2, "GO_ON_PLEASE", "NORMAL", 3, "overtaken")
                .hard(33, 2, 3, false);
        assertThat(log.only()).isEqualTo(Cause.FALSE_OVERTAKEN);
    }

    @Test
    void twoUavsMeetingAgainInsideTheRecheckWindow() {
        Log log = overtaking().state(40, 3, "OVERTAKING", "NORMAL", 2, "overtaking finished")
                .state(40.5, 2, "GO_ON_PLEASE", "NORMAL", 3, "overtaken")
                .hard(44, 2, 3, false);
        assertThat(log.only()).isEqualTo(Cause.MET_AGAIN);
        Log later = overtaking().state(40, 3, "OVERTAKING", "NORMAL", 2, "overtaking finished")
                .state(40.5, 2, "GO_ON_PLEASE", "NORMAL", 3, "overtaken")
                .risk(70, 2, 3).hard(72, 2, 3, false);
        assertThat(later.only()).isEqualTo(Cause.DETECTED_TOO_LATE);
    }

    @Test
    void aResumingUavRunningIntoAThirdStoppedNearby() {
        Log log = overtaking().state(40, 3, "OVERTAKING", "NORMAL", 2, "overtaking finished")
                .state(40.5, 2, "GO_ON_PLEASE", "NORMAL", 3, "overtaken")
                .state(35, 1, "NORMAL", "STAND_STILL", 4, "stopped")
                .hard(48, 2, 1, false);
        assertThat(log.only()).isEqualTo(Cause.RESUMING_INTO_STOPPED);
    }

    @Test
    void aRiskDetectedJustBeforeIsTooLateAndNoneIsNotDetected() {
        assertThat(new Log().risk(50, 1, 2).hard(51, 2, 1, false).only())
                .isEqualTo(Cause.DETECTED_TOO_LATE);
        assertThat(new Log().risk(10, 1, 2).hard(51, 2, 1, false).only())
                .isEqualTo(Cause.NOT_DETECTED);
        assertThat(new Log().hard(51, 2, 1, false).only()).isEqualTo(Cause.NOT_DETECTED);
    }

    @Test
    void withoutProtocolEveryHardCollisionIsNoProtocolAndSoftOnesAreNotClassified() {
        Log log = overtaking().hard(25, 1, 3, false).hard(60, 1, 2, true);
        List<SafetyCauses.Classified> c = SafetyCauses.classify(log.lines, false);
        assertThat(c).extracting(SafetyCauses.Classified::cause)
                .containsExactly(Cause.NO_PROTOCOL, Cause.NO_PROTOCOL);
        assertThat(c).extracting(SafetyCauses.Classified::start).containsExactly(25.0, 60.0);
    }
}
