package org.mbcap.testkit;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.BooleanSupplier;
import java.util.stream.Collectors;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.geo.UtmPoint;
import org.mbcap.mission.FlightPlan;
import org.mbcap.protocol.MbcapParams;
import org.mbcap.protocol.ProtocolEvent;
import org.mbcap.runtime.ManualClock;
import org.mbcap.runtime.UavNode;

/**
 * A few {@link UavNode}s on {@link ScriptedCopter}s, stepped on a {@link ManualClock}: physics
 * every 10 ms, telemetry at 4 Hz, beacons at 5 Hz, the state machine at 1 Hz (each UAV with
 * its own phase), beacons delivered at once to every UAV whose radio is on. Deterministic.
 */
public final class TestFleet {

    private static final long TICK = 10_000_000L;

    /** One UAV of the fleet. */
    public static final class Member {
        private final UavNode node;
        private final ScriptedCopter copter;
        private final long phase;
        private boolean transmitting = true;
        private boolean receiving = true;

        Member(UavNode node, ScriptedCopter copter, long phase) {
            this.node = node;
            this.copter = copter;
            this.phase = phase;
        }

        public UavNode node() {
            return node;
        }

        public ScriptedCopter copter() {
            return copter;
        }

        /** Turns this UAV's radio off both ways (it falls silent and deaf). */
        public void radioOff() {
            transmitting = false;
            receiving = false;
        }
    }

    private final MbcapParams params;
    private final ManualClock clock = new ManualClock(1_000_000_000_000L);
    private final Map<Long, Member> members = new LinkedHashMap<>();
    private final List<ProtocolEvent> events = new ArrayList<>();
    private double minSeparation = Double.POSITIVE_INFINITY;

    /** Creates an empty fleet flying {@code params}. */
    public TestFleet(MbcapParams params) {
        this.params = params;
    }

    /** Adds UAV {@code id} flying {@code plan} at {@code speed} and returns it. */
    public Member add(long id, FlightPlan plan, double speed) {
        ScriptedCopter copter = new ScriptedCopter(plan, speed);
        Member[] self = new Member[1];
        UavNode node = new UavNode(id, params, copter,
                (data, off, len) -> deliver(self[0], data, off, len), plan, speed,
                events::add);
        long phase = (members.size() * 70 + 30) * 1_000_000L;  // distinct phases, 10 ms steps
        self[0] = new Member(node, copter, phase);
        members.put(id, self[0]);
        return self[0];
    }

    /** Returns UAV {@code id}. */
    public Member uav(long id) {
        return members.get(id);
    }

    /** Returns the fleet's time [ns]. */
    public long now() {
        return clock.nanoTime();
    }

    /** Returns the seconds elapsed since the fleet was created. */
    public double elapsedSeconds() {
        return (clock.nanoTime() - 1_000_000_000_000L) / 1e9;
    }

    /** Runs until {@code done} holds or {@code maxSeconds} pass; returns whether it held. */
    public boolean runUntil(BooleanSupplier done, double maxSeconds) {
        long end = clock.nanoTime() + Math.round(maxSeconds * 1e9);
        while (clock.nanoTime() < end) {
            tick();
            if (done.getAsBoolean()) {
                return true;
            }
        }
        return false;
    }

    /** Runs for {@code seconds}. */
    public void run(double seconds) {
        runUntil(() -> false, seconds);
    }

    /** Tells whether every UAV has landed. */
    public boolean allLanded() {
        return members.values().stream().noneMatch(m -> m.copter.armed());
    }

    /** Returns the smallest horizontal distance seen between two flying UAVs [m]. */
    public double minSeparation() {
        return minSeparation;
    }

    /** Returns every event so far. */
    public List<ProtocolEvent> events() {
        return List.copyOf(events);
    }

    /** Returns the state changes of UAV {@code id} as "FROM>TO" strings, in order. */
    public List<String> transitions(long id) {
        return stateChanges(id).stream().map(e -> e.from() + ">" + e.to())
                .collect(Collectors.toList());
    }

    /** Returns the state changes of UAV {@code id}, in order. */
    public List<ProtocolEvent.StateChanged> stateChanges(long id) {
        return events.stream().filter(e -> e instanceof ProtocolEvent.StateChanged)
                .map(e -> (ProtocolEvent.StateChanged) e).filter(e -> e.uavId() == id)
                .collect(Collectors.toList());
    }

    /** Returns the current state of UAV {@code id}. */
    public ProtocolState state(long id) {
        return members.get(id).node.detector().state();
    }

    private void tick() {
        clock.advanceNanos(TICK);
        long now = clock.nanoTime();
        for (Member m : members.values()) {
            m.copter.step(TICK / 1e9);
        }
        for (Member m : members.values()) {
            long t = now - m.phase;
            if (t % 250_000_000L == 0) {
                m.copter.emitTelemetry(now);
            }
            if (t % params.beaconPeriodNanos() == 0) {
                m.node.stepBeaconing(now);
            }
            if (t % params.riskCheckPeriodNanos() == 0) {
                m.node.stepDetector(now);
            }
        }
        List<Member> list = new ArrayList<>(members.values());
        for (int i = 0; i < list.size(); i++) {
            for (int j = i + 1; j < list.size(); j++) {
                ScriptedCopter a = list.get(i).copter;
                ScriptedCopter b = list.get(j).copter;
                if (a.armed() && b.armed()) {
                    UtmPoint pa = a.position();
                    minSeparation = Math.min(minSeparation, pa.distance2d(b.position()));
                }
            }
        }
    }

    private void deliver(Member from, byte[] data, int off, int len) {
        if (!from.transmitting) {
            return;
        }
        long now = clock.nanoTime();
        for (Member to : members.values()) {
            if (to != from && to.receiving) {
                to.node.onDatagram(data.clone(), off, len, now);
            }
        }
    }
}
