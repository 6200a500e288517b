package org.mbcap.protocol;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.mbcap.protocol.Fixtures.at;
import static org.mbcap.protocol.Fixtures.plan;

import org.junit.jupiter.api.Test;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.copter.FlightMode;
import org.mbcap.runtime.UavNode;
import org.mbcap.testkit.TestFleet;

/**
 * The fleet companion's hold, resume and stop on the state machine (docs/protocol.md): a hold
 * freezes the machine and its timers, a resume hands the copter back where it was, a stop is
 * final, and while held or stopped the machine commands nothing.
 */
class CollisionDetectorOverrideTest {

    private static TestFleet faceToFace() {
        TestFleet f = new TestFleet(MbcapParams.MBCAP_E);
        f.add(1, plan(at(-500, 0), at(500, 0)), 10);
        f.add(2, plan(at(500, 0), at(-500, 0)), 10);
        return f;
    }

    @Test
    void aHoldInNormalBrakesAndCommandsNothingUntilResumed() {
        TestFleet f = new TestFleet(MbcapParams.MBCAP_E);
        f.add(1, plan(at(-300, 0), at(300, 0)), 10);
        f.run(5);
        UavNode d = f.uav(1).node();
        assertThat(d.override(f.now(), ProtocolActivity.PAUSED, "hold",
                f.uav(1).copter()::brake)).isTrue();
        assertThat(d.detector().activity()).isEqualTo(ProtocolActivity.PAUSED);
        f.run(30);
        assertThat(f.uav(1).copter().mode()).isEqualTo(FlightMode.BRAKE);
        assertThat(f.uav(1).copter().commands()).containsExactly("brake");
        assertThat(f.uav(1).copter().position().x()).isLessThan(at(0, 0).x());

        assertThat(d.resumeFromHold(f.now())).isTrue();
        assertThat(d.detector().activity()).isEqualTo(ProtocolActivity.ACTIVE);
        assertThat(f.uav(1).copter().commands()).containsExactly("brake", "resume");
        assertThat(f.runUntil(f::allLanded, 120)).isTrue();
        assertThat(f.uav(1).copter().finished()).isTrue();
    }

    @Test
    void aHoldLongerThanTheGlobalTimeoutDoesNotEndTheEncounterInALanding() {
        TestFleet f = faceToFace();
        assertThat(f.runUntil(() -> f.state(1) == ProtocolState.STAND_STILL
                && f.state(2) == ProtocolState.STAND_STILL, 120)).isTrue();
        UavNode low = f.uav(1).node();
        UavNode high = f.uav(2).node();
        assertThat(low.override(f.now(), ProtocolActivity.PAUSED, "hold",
                f.uav(1).copter()::brake)).isTrue();
        assertThat(high.override(f.now(), ProtocolActivity.PAUSED, "hold",
                f.uav(2).copter()::brake)).isTrue();
        double held = MbcapParams.MBCAP_E.globalTimeout() + 30;
        f.run(held);
        assertThat(f.state(1)).isEqualTo(ProtocolState.STAND_STILL);
        assertThat(f.state(2)).isEqualTo(ProtocolState.STAND_STILL);

        assertThat(low.resumeFromHold(f.now())).isTrue();
        assertThat(high.resumeFromHold(f.now())).isTrue();
        assertThat(f.runUntil(f::allLanded, 600)).isTrue();
        assertThat(f.transitions(1)).containsExactly("NORMAL>STAND_STILL",
                "STAND_STILL>MOVING_ASIDE", "MOVING_ASIDE>GO_ON_PLEASE", "GO_ON_PLEASE>NORMAL");
        assertThat(f.transitions(2)).containsExactly("NORMAL>STAND_STILL",
                "STAND_STILL>OVERTAKING", "OVERTAKING>NORMAL");
        assertThat(low.detector().stats().deadlocksFailed()).isZero();
        assertThat(f.minSeparation()).isGreaterThan(7.0);
    }

    @Test
    void aStoppedMachineStaysFrozenCommandsNothingAndCannotBeResumed() {
        TestFleet f = faceToFace();
        assertThat(f.runUntil(() -> f.state(1) == ProtocolState.STAND_STILL, 120)).isTrue();
        UavNode d = f.uav(1).node();
        int commandsBefore = f.uav(1).copter().commands().size();
        assertThat(d.override(f.now(), ProtocolActivity.STOPPED, "recover",
                f.uav(1).copter()::loiter)).isTrue();
        f.run(200);
        assertThat(f.uav(1).copter().commands()).hasSize(commandsBefore + 1).last()
                .isEqualTo("loiter");
        assertThat(f.uav(1).copter().mode()).isEqualTo(FlightMode.LOITER);
        assertThat(f.state(1)).isEqualTo(ProtocolState.STAND_STILL);
        assertThat(d.resumeFromHold(f.now())).isFalse();
        // A later hold keeps it stopped.
        assertThat(d.override(f.now(), ProtocolActivity.PAUSED, "hold",
                f.uav(1).copter()::brake)).isTrue();
        assertThat(d.detector().activity()).isEqualTo(ProtocolActivity.STOPPED);
    }

    @Test
    void aRefusedCommandLeavesTheMachineRunning() {
        TestFleet f = faceToFace();
        f.run(3);
        UavNode d = f.uav(1).node();
        assertThat(d.override(f.now(), ProtocolActivity.STOPPED, "rtl", () -> false)).isFalse();
        assertThat(d.detector().activity()).isEqualTo(ProtocolActivity.ACTIVE);
        assertThat(d.resumeFromHold(f.now())).isFalse();  // not on hold
        assertThatThrownBy(() -> d.override(f.now(), ProtocolActivity.ACTIVE, "x", () -> true))
                .isInstanceOf(IllegalArgumentException.class);
    }
}
