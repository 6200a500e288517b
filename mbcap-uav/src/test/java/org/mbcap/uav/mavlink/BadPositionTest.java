package org.mbcap.uav.mavlink;

import static org.assertj.core.api.Assertions.assertThat;

import io.dronefleet.mavlink.common.GlobalPositionInt;
import io.dronefleet.mavlink.minimal.Heartbeat;
import io.dronefleet.mavlink.minimal.MavAutopilot;
import io.dronefleet.mavlink.minimal.MavType;
import org.junit.jupiter.api.Test;
import org.mbcap.geo.UtmProjection;
import org.mbcap.runtime.ManualClock;

/**
 * A fix the run's UTM zone cannot hold (the input MavlinkMessageFuzzTest found) is dropped and
 * counted, and the copter keeps the last good position instead of throwing.
 */
class BadPositionTest {

    private static InboundMessage position(int latE7, int lonE7) {
        return new InboundMessage(1, 1, true, GlobalPositionInt.builder().lat(latE7)
                .lon(lonE7).alt(30_000).relativeAlt(30_000).hdg(0).build());
    }

    @Test
    void aFixOutsideTheZoneIsDroppedCountedAndTheLastGoodOneKept() {
        MavlinkCopter copter = new MavlinkCopter(LinkSpecParser.parse("udpin:0"),
                MavlinkCopterConfig.DEFAULTS.withProjection(UtmProjection.of(30, true)),
                new ManualClock(0));
        copter.receive(new InboundMessage(1, 1, true, Heartbeat.builder()
                .type(MavType.MAV_TYPE_QUADROTOR)
                .autopilot(MavAutopilot.MAV_AUTOPILOT_ARDUPILOTMEGA)
                .customMode(5).build()));  // the vehicle introduces itself first
        copter.receive(position(394_825_940, -3_462_650));  // Valencia, zone 30
        assertThat(copter.telemetry()).isPresent();
        double x = copter.telemetry().get().position().x();

        copter.receive(position(0, 900_000_000));  // 90° E on the equator: 93° off zone 30
        assertThat(copter.stats().badPositions()).isEqualTo(1);
        assertThat(copter.telemetry().get().position().x()).isEqualTo(x);
    }
}
