package org.mbcap.uav.mavlink;

import static org.assertj.core.api.Assertions.assertThat;

import com.code_intelligence.jazzer.api.FuzzedDataProvider;
import com.code_intelligence.jazzer.junit.FuzzTest;
import io.dronefleet.mavlink.common.CommandAck;
import io.dronefleet.mavlink.common.GlobalPositionInt;
import io.dronefleet.mavlink.common.GpsRawInt;
import io.dronefleet.mavlink.common.HomePosition;
import io.dronefleet.mavlink.common.MavCmd;
import io.dronefleet.mavlink.common.MavMissionResult;
import io.dronefleet.mavlink.common.MavResult;
import io.dronefleet.mavlink.common.MavSeverity;
import io.dronefleet.mavlink.common.MissionAck;
import io.dronefleet.mavlink.common.MissionCount;
import io.dronefleet.mavlink.common.MissionCurrent;
import io.dronefleet.mavlink.common.MissionItemReached;
import io.dronefleet.mavlink.common.MissionRequest;
import io.dronefleet.mavlink.common.MissionRequestInt;
import io.dronefleet.mavlink.common.Statustext;
import io.dronefleet.mavlink.common.SysStatus;
import io.dronefleet.mavlink.minimal.Heartbeat;
import io.dronefleet.mavlink.minimal.MavAutopilot;
import io.dronefleet.mavlink.minimal.MavModeFlag;
import io.dronefleet.mavlink.minimal.MavType;
import io.dronefleet.mavlink.util.EnumValue;
import org.mbcap.runtime.ManualClock;

/**
 * Structure-aware fuzzing of how {@link MavlinkCopter} handles what the flight controller
 * says (issue 7): any sequence of heartbeats, positions, acknowledgements, mission messages and
 * status texts, with any field values and from any system id, is handled without an exception,
 * and the telemetry it derives never holds a non-finite position.
 */
class MavlinkMessageFuzzTest {

    @FuzzTest
    void anyMessageTheFlightControllerSendsIsHandled(FuzzedDataProvider data) {
        ManualClock clock = new ManualClock(0);
        MavlinkCopter copter = new MavlinkCopter(LinkSpecParser.parse("udpin:0"),
                MavlinkCopterConfig.DEFAULTS, clock);
        int messages = data.consumeInt(1, 40);
        for (int i = 0; i < messages && data.remainingBytes() > 0; i++) {
            clock.advanceNanos(data.consumeLong(0, 2_000_000_000L));
            int sys = data.consumeInt(0, 255);
            copter.receive(new InboundMessage(sys, data.consumeInt(0, 255), data.consumeBoolean(),
                    message(data)));
        }
        copter.telemetry().ifPresent(t -> assertThat(Double.isFinite(t.position().x())
                && Double.isFinite(t.position().y()) && Double.isFinite(t.position().z()))
                .as(t.toString()).isTrue());
    }

    private static Object message(FuzzedDataProvider d) {
        switch (d.consumeInt(0, 12)) {
            case 0:
                return Heartbeat.builder().type(MavType.MAV_TYPE_QUADROTOR)
                        .autopilot(MavAutopilot.MAV_AUTOPILOT_ARDUPILOTMEGA)
                        .baseMode(EnumValue.create(MavModeFlag.class, d.consumeInt(0, 255)))
                        .customMode(d.consumeLong(0, 0xFFFF_FFFFL)).build();
            case 1:
                return GlobalPositionInt.builder().lat(d.consumeInt()).lon(d.consumeInt())
                        .alt(d.consumeInt()).relativeAlt(d.consumeInt())
                        .vx(d.consumeShort()).vy(d.consumeShort()).vz(d.consumeShort())
                        .hdg(d.consumeInt(0, 65535)).timeBootMs(d.consumeLong(0, 0xFFFF_FFFFL))
                        .build();
            case 2:
                return GpsRawInt.builder().lat(d.consumeInt()).lon(d.consumeInt())
                        .alt(d.consumeInt()).satellitesVisible(d.consumeInt(0, 255)).build();
            case 3:
                return SysStatus.builder().voltageBattery(d.consumeInt(0, 65535))
                        .batteryRemaining(d.consumeInt(-128, 127)).build();
            case 4:
                return HomePosition.builder().latitude(d.consumeInt()).longitude(d.consumeInt())
                        .altitude(d.consumeInt()).build();
            case 5:
                return CommandAck.builder().command(EnumValue.create(MavCmd.class,
                        d.consumeInt(0, 65535))).result(EnumValue.create(MavResult.class,
                        d.consumeInt(0, 255))).build();
            case 6:
                return MissionCurrent.builder().seq(d.consumeInt(0, 65535)).build();
            case 7:
                return MissionItemReached.builder().seq(d.consumeInt(0, 65535)).build();
            case 8:
                return Statustext.builder().severity(EnumValue.create(MavSeverity.class,
                        d.consumeInt(0, 255))).text(d.consumeString(60)).build();
            case 9:
                return MissionRequest.builder().seq(d.consumeInt(0, 65535)).build();
            case 10:
                return MissionRequestInt.builder().seq(d.consumeInt(0, 65535)).build();
            case 11:
                return MissionAck.builder().type(EnumValue.create(MavMissionResult.class,
                        d.consumeInt(0, 255))).build();
            default:
                return MissionCount.builder().count(d.consumeInt(0, 65535)).build();
        }
    }
}
