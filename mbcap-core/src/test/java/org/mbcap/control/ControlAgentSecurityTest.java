package org.mbcap.control;

import static org.assertj.core.api.Assertions.assertThat;
import static org.mbcap.control.AgentBench.UAV;
import static org.mbcap.control.AgentBench.awaitTrue;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.time.Duration;
import org.junit.jupiter.api.Test;
import org.mbcap.copter.FlightMode;
import org.mbcap.protocol.ProtocolActivity;

/**
 * Only the holder of the fleet key commands the fleet (docs/protocol.md, "Authentication"): a
 * command signed with another key, a replay of a captured valid command, a command older than
 * the time window, and every kind of malformed datagram are dropped, counted, and change
 * nothing; the agent goes on obeying valid commands. Real UDP on loopback.
 */
class ControlAgentSecurityTest {

    private static final ControlSecurity KEYED = ControlSecurity.signed(Messages.KEY,
            Duration.ofSeconds(30));

    private static void assertUntouched(AgentBench b) {
        assertThat(b.copter.mode()).isEqualTo(FlightMode.AUTO);
        assertThat(b.copter.commands()).isEmpty();
        assertThat(b.node.detector().activity()).isEqualTo(ProtocolActivity.ACTIVE);
        assertThat(b.agent.stats().commandsExecuted()).isZero();
        assertThat(b.received).noneMatch(e -> e.message() instanceof Ack);
    }

    @Test
    void aCommandSignedWithTheWrongKeyIsDroppedAndChangesNothing() throws Exception {
        try (AgentBench b = new AgentBench(KEYED, ControlSecurity.signed(Messages.OTHER_KEY),
                CountingHooks.always(), true)) {
            b.send(b.command(1, Action.LAND, Target.everyUav()));
            awaitTrue(() -> b.agent.inboxStats().dropped(DropReason.WRONG_KEY) == 1,
                    "the wrong key is counted");
            assertUntouched(b);
            assertThat(b.agent.inboxStats().accepted()).isZero();
        }
    }

    @Test
    void aReplayOfACapturedValidCommandIsDroppedAndChangesNothing() throws Exception {
        try (AgentBench b = new AgentBench(KEYED)) {
            byte[] captured = b.command(1, Action.HOLD, Target.uav(UAV));
            b.send(captured);
            assertThat(b.awaitAck(1).outcome()).isEqualTo(Outcome.DONE);
            assertThat(b.order(2, Action.RESUME).outcome()).isEqualTo(Outcome.DONE);
            assertThat(b.copter.mode()).isEqualTo(FlightMode.AUTO);

            b.send(captured);
            awaitTrue(() -> b.agent.inboxStats().dropped(DropReason.REPLAYED) == 1,
                    "the replay is counted");
            assertThat(b.copter.mode()).isEqualTo(FlightMode.AUTO);
            assertThat(b.copter.commands()).containsExactly("brake", "resume");
            assertThat(b.node.detector().activity()).isEqualTo(ProtocolActivity.ACTIVE);
            assertThat(b.agent.stats().commandsExecuted()).isEqualTo(2);
            assertThat(b.agent.stats().repeats()).isZero();
        }
    }

    @Test
    void aCommandOlderThanTheTimeWindowIsDroppedAndChangesNothing() throws Exception {
        try (AgentBench b = new AgentBench(KEYED)) {
            long sentAt = System.currentTimeMillis() - KEYED.window().toMillis() - 5_000;
            byte[] old = b.codec.encode(new Envelope(AgentBench.COMPANION, b.counter.next(),
                    sentAt, new Command(1, Action.LAND, Target.uav(UAV))));
            b.send(old);
            awaitTrue(() -> b.agent.inboxStats().dropped(DropReason.STALE) == 1,
                    "the stale command is counted");
            assertUntouched(b);
        }
    }

    @Test
    void junkOfEveryKindIsDroppedCountedAndTheAgentGoesOn() throws Exception {
        try (AgentBench b = new AgentBench(KEYED)) {
            ControlCodec insecure = new ControlCodec(ControlSecurity.insecure());
            byte[] valid = b.command(9, Action.LAND, Target.uav(UAV));
            byte[] unsigned = insecure.encode(new Envelope(1, 1, System.currentTimeMillis(),
                    new Command(1, Action.LAND, Target.uav(UAV))));
            byte[] forged = valid.clone();
            forged[43] = (byte) Action.RECOVER.code();
            byte[] version1 = valid.clone();
            version1[2] = 1;  // before the status carried its UTM zone
            byte[] badLength = valid.clone();
            ByteBuffer.wrap(badLength).order(ByteOrder.LITTLE_ENDIAN).putShort(33, (short) 3);
            b.send(unsigned);
            b.send(forged);
            b.send(version1);
            b.send(badLength);
            b.send("this is not a control message, just some text".getBytes(
                    java.nio.charset.StandardCharsets.US_ASCII));
            b.send(new byte[ControlProtocol.MAX_DATAGRAM_BYTES + 100]);
            b.send(new byte[3]);
            awaitTrue(() -> b.agent.inboxStats().droppedTotal() == 7, "seven drops");
            InboxStats s = b.agent.inboxStats();
            assertThat(s.dropped(DropReason.UNSIGNED)).isEqualTo(1);
            assertThat(s.dropped(DropReason.BAD_SIGNATURE)).isEqualTo(1);
            assertThat(s.dropped(DropReason.UNKNOWN_VERSION)).isEqualTo(1);
            assertThat(s.dropped(DropReason.BAD_HEADER)).isEqualTo(1);
            assertThat(s.dropped(DropReason.BAD_MAGIC)).isEqualTo(1);
            assertThat(s.dropped(DropReason.OVERSIZED)).isEqualTo(1);
            assertThat(s.dropped(DropReason.TOO_SHORT)).isEqualTo(1);
            assertUntouched(b);
            assertThat(b.endpoint.failures()).isZero();

            b.send(valid);
            assertThat(b.awaitAck(9).outcome()).isEqualTo(Outcome.DONE);
            assertThat(b.copter.mode()).isEqualTo(FlightMode.LAND);
            b.awaitStatus(st -> st.dropped() == 7);
        }
    }

    /**
     * Attack 6 of issue 23: a captured land, replayed after the UAV restarted, was obeyed
     * (the counters lived in memory). A restarted agent that restores what it accepted
     * refuses it; one that does not (as before) obeys it.
     */
    @Test
    void aCommandCapturedBeforeARestartIsRefusedByTheRestartedUav() throws Exception {
        byte[] captured;
        java.util.Map<Long, Long> saved;
        try (AgentBench b = new AgentBench(KEYED)) {
            captured = b.command(5, Action.LAND, Target.uav(UAV));
            b.send(captured);
            assertThat(b.awaitAck(5).outcome()).isEqualTo(Outcome.DONE);
            saved = b.agent.replaySnapshot();
            assertThat(saved).containsKey(AgentBench.COMPANION);
        }
        try (AgentBench forgetful = new AgentBench(KEYED)) {
            forgetful.send(captured);
            assertThat(forgetful.awaitAck(5).outcome()).as("without the saved state")
                    .isEqualTo(Outcome.DONE);
        }
        try (AgentBench restarted = new AgentBench(KEYED)) {
            restarted.agent.restoreReplayState(saved);
            restarted.send(captured);
            awaitTrue(() -> restarted.agent.inboxStats().dropped(DropReason.REPLAYED) == 1,
                    "the replay after the restart is counted");
            assertUntouched(restarted);
            // The companion's next command, with a fresh counter, is obeyed.
            assertThat(restarted.order(6, Action.HOLD).outcome()).isEqualTo(Outcome.DONE);
        }
    }

    /**
     * Attack 6 of issue 23, second half: land on the ground stopped the protocol for good, and
     * the pilot's later setup and start flew the mission without avoidance.
     */
    @Test
    void afterALandStoppedTheProtocolSetupAndStartAreRefused() throws Exception {
        CountingHooks x = CountingHooks.always();
        try (AgentBench b = new AgentBench(KEYED, KEYED, x, false)) {
            assertThat(b.order(1, Action.SETUP).outcome()).isEqualTo(Outcome.DONE);
            assertThat(b.order(2, Action.LAND).outcome()).isEqualTo(Outcome.DONE);
            assertThat(b.node.detector().activity()).isEqualTo(ProtocolActivity.STOPPED);
            Ack start = b.order(3, Action.START);
            assertThat(start.outcome()).isEqualTo(Outcome.REFUSED);
            assertThat(start.detail()).contains("protocol was stopped").contains("restart");
            assertThat(b.order(4, Action.SETUP).outcome()).isEqualTo(Outcome.REFUSED);
            assertThat(x.starts.get()).isZero();
        }
    }
}
