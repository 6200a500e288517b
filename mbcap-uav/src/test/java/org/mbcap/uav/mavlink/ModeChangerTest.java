package org.mbcap.uav.mavlink;

import static org.assertj.core.api.Assertions.assertThat;

import io.dronefleet.mavlink.common.CommandLong;
import io.dronefleet.mavlink.common.SetMode;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import org.junit.jupiter.api.Test;
import org.mbcap.copter.FlightMode;

/**
 * ModeChanger against what a flight controller does between two heartbeats: it may already
 * have taken a mode the last heartbeat does not show yet.
 */
class ModeChangerTest {

    private static final VehicleId FC = new VehicleId(1, 1);
    private static final long SECOND = 1_000_000_000L;

    private final List<Object> sent = new ArrayList<>();
    private final ModeChanger modes = new ModeChanger(sent::add, SECOND, 5);

    /** The custom modes asked for so far, by DO_SET_MODE or SET_MODE, in order. */
    private List<Long> modesAskedFor() {
        List<Long> asked = new ArrayList<>();
        for (Object o : sent) {
            if (o instanceof CommandLong c && c.command().value() == 176) {
                asked.add((long) c.param2());
            } else if (o instanceof SetMode m) {
                asked.add(m.customMode());
            }
        }
        return asked;
    }

    @Test
    void askingForTheHeartbeatsModeWithNothingPendingSucceedsAtOnce() {
        List<ModeChanger.Outcome> done = new ArrayList<>();
        CompletableFuture<FlightMode> auto = new CompletableFuture<>();
        assertThat(modes.request(FC, FlightMode.AUTO, FlightMode.AUTO, 0, auto, done)).isTrue();
        done.forEach(ModeChanger.Outcome::complete);
        assertThat(auto).isCompletedWithValue(FlightMode.AUTO);
        assertThat(sent).isEmpty();
        assertThat(modes.wanted()).isNull();
    }

    /**
     * The NetnsEndToEndIT hover: the detector brakes in AUTO (DO_SET_MODE BRAKE goes out), the
     * last waypoint's MISSION_ITEM_REACHED comes before the heartbeat that shows BRAKE, and the
     * detector resumes AUTO. The last heartbeat still says AUTO, but the vehicle is (or is about
     * to be) in BRAKE: AUTO must be sent and confirmed like any other mode, or the copter holds
     * in BRAKE for good with nobody asking again.
     */
    @Test
    void askingBackForTheHeartbeatsModeWhileAnotherIsUnconfirmedSendsIt() {
        List<ModeChanger.Outcome> done = new ArrayList<>();
        CompletableFuture<FlightMode> brake = new CompletableFuture<>();
        assertThat(modes.request(FC, FlightMode.BRAKE, FlightMode.AUTO, 0, brake, done))
                .isTrue();
        assertThat(modesAskedFor()).containsExactly(17L);

        CompletableFuture<FlightMode> auto = new CompletableFuture<>();
        assertThat(modes.request(FC, FlightMode.AUTO, FlightMode.AUTO, SECOND / 4, auto, done))
                .isTrue();
        done.forEach(ModeChanger.Outcome::complete);
        done.clear();
        assertThat(brake).isCompletedExceptionally();  // replaced by AUTO
        assertThat(modesAskedFor()).as("AUTO is sent after BRAKE").containsExactly(17L, 3L);
        assertThat(auto).as("not confirmed by the stale heartbeat").isNotDone();
        assertThat(modes.wanted()).isEqualTo(FlightMode.AUTO);

        // The vehicle took BRAKE first: its heartbeat does not confirm AUTO, the retry asks again.
        modes.onHeartbeat(FlightMode.BRAKE, done);
        assertThat(done).isEmpty();
        modes.tick(FC, SECOND / 4 + SECOND, done);
        assertThat(modesAskedFor()).containsExactly(17L, 3L, 3L);
        modes.onHeartbeat(FlightMode.AUTO, done);
        done.forEach(ModeChanger.Outcome::complete);
        assertThat(auto).isCompletedWithValue(FlightMode.AUTO);
        assertThat(modes.wanted()).isNull();
    }
}
