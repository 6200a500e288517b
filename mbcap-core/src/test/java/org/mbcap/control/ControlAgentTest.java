package org.mbcap.control;

import static org.assertj.core.api.Assertions.assertThat;
import static org.mbcap.control.AgentBench.UAV;
import static org.mbcap.control.AgentBench.awaitTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.copter.FlightMode;
import org.mbcap.protocol.ProtocolActivity;

/**
 * The UAV side of the control protocol over real UDP on loopback: status every second, each
 * command executed once and acknowledged, and the protocol held, resumed and stopped.
 */
class ControlAgentTest {

    private static final ControlSecurity KEYED = ControlSecurity.signed(Messages.KEY);

    @Test
    void messagesSentFromTwoThreadsAtOnceAllArriveInCounterOrder() throws Exception {
        // The endpoint's thread sends acks while the timer sends statuses; a counter taken by
        // one and sent after the other's higher one was dropped as a replay by the companion.
        try (AgentBench b = new AgentBench(KEYED)) {
            int each = 300;
            Thread[] senders = new Thread[2];
            for (int t = 0; t < senders.length; t++) {
                senders[t] = new Thread(() -> {
                    for (int i = 0; i < each; i++) {
                        b.agent.sendStatus();
                    }
                });
            }
            for (Thread t : senders) {
                t.start();
            }
            for (Thread t : senders) {
                t.join();
            }
            // Loopback UDP may drop a burst's tail when the host is loaded (a CI run lost some),
            // so wait until arrivals stop; what did arrive must all be accepted, in order.
            int arrived = b.awaitArrivalsSettle(2 * each);
            assertThat(arrived).as("statuses through a loaded loopback").isGreaterThan(each / 2);
            assertThat(b.companionInbox.stats().dropped(DropReason.REPLAYED)).isZero();
            for (int i = 1; i < b.received.size(); i++) {
                assertThat(b.received.get(i).counter())
                        .isGreaterThan(b.received.get(i - 1).counter());
            }
        }
    }

    @Test
    void theStatusGoesOutEverySecondWithWhatThePilotNeeds() throws Exception {
        try (AgentBench b = new AgentBench(KEYED)) {
            Envelope first = b.await(e -> e.message() instanceof StatusReport);
            Envelope second = b.await(e -> e.message() instanceof StatusReport
                    && e.counter() > first.counter());
            assertThat(first.senderId()).isEqualTo(UAV);
            assertThat(second.sentAtMillis() - first.sentAtMillis()).isBetween(500L, 3000L);
            StatusReport s = (StatusReport) second.message();
            assertThat(s.state()).isEqualTo(NodeState.FLYING);
            assertThat(s.protocol()).hasValueSatisfying(p -> {
                assertThat(p.activity()).isEqualTo(ProtocolActivity.ACTIVE);
                assertThat(p.state()).isEqualTo(ProtocolState.NORMAL);
                assertThat(p.idAvoiding()).isEqualTo(-1);
            });
            assertThat(s.mode()).isEqualTo(FlightMode.AUTO);
            assertThat(s.armed()).isTrue();
            assertThat(s.position()).contains(b.copter.position());
            assertThat(s.software()).isEqualTo("test-1");
            assertThat(s.protocolName()).isEqualTo("MBCAP-e");
            assertThat(s.dropped()).isZero();
        }
    }

    @Test
    void holdResumeRecoverDriveTheCopterAndPauseThenStopTheProtocol() throws Exception {
        try (AgentBench b = new AgentBench(KEYED)) {
            Ack hold = b.order(1, Action.HOLD);
            assertThat(hold.outcome()).isEqualTo(Outcome.DONE);
            assertThat(hold.commanderId()).isEqualTo(AgentBench.COMPANION);
            assertThat(b.copter.mode()).isEqualTo(FlightMode.BRAKE);
            assertThat(b.node.detector().activity()).isEqualTo(ProtocolActivity.PAUSED);
            b.copter.emit(b.clock.nanoTime());
            b.awaitStatus(s -> s.mode() == FlightMode.BRAKE && s.protocol().orElseThrow()
                    .activity() == ProtocolActivity.PAUSED);

            assertThat(b.order(2, Action.RESUME).outcome()).isEqualTo(Outcome.DONE);
            assertThat(b.copter.mode()).isEqualTo(FlightMode.AUTO);
            assertThat(b.node.detector().activity()).isEqualTo(ProtocolActivity.ACTIVE);
            Ack again = b.order(3, Action.RESUME);
            assertThat(again.outcome()).isEqualTo(Outcome.REFUSED);
            assertThat(again.detail()).isEqualTo("not on hold");

            Ack recover = b.order(4, Action.RECOVER);
            assertThat(recover.outcome()).isEqualTo(Outcome.DONE);
            assertThat(recover.detail()).contains("LOITER").contains("protocol stopped");
            assertThat(b.copter.mode()).isEqualTo(FlightMode.LOITER);
            assertThat(b.node.detector().activity()).isEqualTo(ProtocolActivity.STOPPED);
            assertThat(b.order(5, Action.RESUME).outcome()).isEqualTo(Outcome.REFUSED);
            assertThat(b.order(6, Action.LAND).outcome()).isEqualTo(Outcome.DONE);
            assertThat(b.copter.mode()).isEqualTo(FlightMode.LAND);
            assertThat(b.copter.commands()).containsExactly("brake", "resume", "loiter", "land");
            assertThat(b.agent.stats().commandsExecuted()).isEqualTo(6);
        }
    }

    @Test
    void theRetriesOfOneRequestAreExecutedOnceAndAnsweredAlike() throws Exception {
        try (AgentBench b = new AgentBench(KEYED)) {
            for (int i = 0; i < 3; i++) {
                b.send(b.command(11, Action.RTL, Target.everyUav()));
            }
            awaitTrue(() -> b.received.stream().filter(e -> e.message() instanceof Ack)
                    .count() == 3, "three acks");
            List<Ack> acks = b.received.stream().filter(e -> e.message() instanceof Ack)
                    .map(e -> (Ack) e.message()).toList();
            assertThat(acks).allSatisfy(a -> assertThat(a).isEqualTo(acks.get(0)));
            assertThat(acks.get(0).outcome()).isEqualTo(Outcome.DONE);
            assertThat(b.copter.commands()).containsExactly("rtl");
            assertThat(b.agent.stats().repeats()).isEqualTo(2);
            assertThat(b.agent.stats().commandsExecuted()).isEqualTo(1);
        }
    }

    @Test
    void commandsForAnotherUavAreNotAnswered() throws Exception {
        try (AgentBench b = new AgentBench(KEYED)) {
            b.send(b.command(21, Action.LAND, Target.uav(UAV + 1)));
            awaitTrue(() -> b.agent.stats().notForMe() == 1, "the command was seen");
            assertThat(b.received).noneMatch(e -> e.message() instanceof Ack);
            assertThat(b.copter.mode()).isEqualTo(FlightMode.AUTO);
        }
    }

    @Test
    void setupThenStartFollowTheExperimentAndRefuseOutOfOrder() throws Exception {
        CountingHooks x = CountingHooks.always();
        try (AgentBench b = new AgentBench(KEYED, KEYED, x, false)) {
            b.awaitStatus(s -> s.state() == NodeState.CONFIGURING);
            Ack early = b.order(1, Action.START);
            assertThat(early.outcome()).isEqualTo(Outcome.REFUSED);
            assertThat(early.detail()).contains("send setup first");
            assertThat(x.starts.get()).isZero();
            Ack setup = b.order(2, Action.SETUP);
            assertThat(setup.outcome()).isEqualTo(Outcome.DONE);
            assertThat(setup.state()).isEqualTo(NodeState.READY);
            assertThat(b.order(3, Action.SETUP).detail()).isEqualTo("set up already");
            Ack start = b.order(4, Action.START);
            assertThat(start.outcome()).isEqualTo(Outcome.DONE);
            assertThat(start.state()).isEqualTo(NodeState.FLYING);
            assertThat(b.order(5, Action.START).detail()).isEqualTo("started already");
            assertThat(b.order(6, Action.SETUP).outcome()).isEqualTo(Outcome.REFUSED);
            assertThat(x.setups.get()).isEqualTo(1);
            assertThat(x.starts.get()).isEqualTo(1);
        }
    }

    @Test
    void aFailedSetupLeavesTheUavConfiguring() throws Exception {
        try (AgentBench b = new AgentBench(KEYED, KEYED, CountingHooks.failingSetup(), false)) {
            Ack a = b.order(1, Action.SETUP);
            assertThat(a.outcome()).isEqualTo(Outcome.REFUSED);
            assertThat(a.detail()).isEqualTo("no mission");
            assertThat(a.state()).isEqualTo(NodeState.CONFIGURING);
        }
    }

    @Test
    void aUavWithoutFreshTelemetryReportsLinkLost() throws Exception {
        try (AgentBench b = new AgentBench(KEYED)) {
            b.awaitStatus(s -> s.state() == NodeState.FLYING);
            b.clock.advance(ControlProtocol.LINK_LOST_AFTER.plusMillis(1));
            b.awaitStatus(s -> s.state() == NodeState.LINK_LOST);
            b.copter.emit(b.clock.nanoTime());
            assertThat(b.agent.nodeState()).isEqualTo(NodeState.FLYING);
        }
    }

    @Test
    void anInsecureUavObeysUnsignedCommands() throws Exception {
        try (AgentBench b = new AgentBench(ControlSecurity.insecure())) {
            assertThat(b.order(1, Action.HOLD).outcome()).isEqualTo(Outcome.DONE);
            assertThat(b.copter.mode()).isEqualTo(FlightMode.BRAKE);
        }
    }
}
