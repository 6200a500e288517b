package org.mbcap.sim.run;

import com.fasterxml.jackson.annotation.JsonInclude;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.runtime.CollisionDetector;
import org.mbcap.runtime.Beaconing;
import org.mbcap.runtime.Listener;
import org.mbcap.sim.export.StateSpan;
import org.mbcap.sim.fleet.SimUav;
import org.mbcap.sim.radio.ChannelStats;
import org.mbcap.sim.world.CollisionMonitor;

/**
 * The numbers of one run ({@code metrics.json}): per UAV and for the fleet. Only simulated
 * quantities: the same scenario and seed give the same metrics to the bit; wall times go to
 * {@code run.json}.
 *
 * @param fleet the fleet's numbers
 * @param uavs each UAV's numbers, in order of id
 */
public record RunMetrics(Fleet fleet, List<Uav> uavs) {

    /**
     * One UAV's numbers.
     *
     * @param id UAV id
     * @param plannedSpeed [m/s]
     * @param takeoff take-off time [s]
     * @param flightTime from take-off to landed and disarmed [s]; null if it did not finish
     * @param finished whether it finished its mission
     * @param pathLength horizontal distance flown [m]
     * @param risksDetected times it stopped for a collision risk (paper Table 4)
     * @param events its event counter: situations it finished (reference §3.6)
     * @param deadlocksSolved global timeouts that resumed the mission (paper Table 4)
     * @param deadlocksFailed global timeouts that ended in a landing (paper Table 4)
     * @param emergencyLanded whether it ended in Emergency land
     * @param secondsInState time in each protocol state [s]
     * @param beaconsSent beacons broadcast
     * @param beaconMinBytes smallest beacon [B]
     * @param beaconMaxBytes largest beacon [B]
     * @param beaconsRejected malformed datagrams its listener dropped
     * @param minSeparation closest it came to another airborne UAV [m]; null if never near
     * @param failure why it could not fly as planned (a run over MAVLink: never armed, lost
     *     its autopilot, ...); left out when it could
     */
    public record Uav(long id, double plannedSpeed, double takeoff, Double flightTime,
            boolean finished, double pathLength, int risksDetected, int events,
            int deadlocksSolved, int deadlocksFailed, boolean emergencyLanded,
            Map<String, Double> secondsInState, long beaconsSent, int beaconMinBytes,
            int beaconMaxBytes, long beaconsRejected, Double minSeparation,
            @JsonInclude(JsonInclude.Include.NON_NULL) String failure) {
    }

    /**
     * The fleet's numbers.
     *
     * @param protocol the protocol flown
     * @param seed the run seed
     * @param uavs UAVs in the run
     * @param finished UAVs that finished their mission
     * @param softCollisions every collision event below 5 m, landing UAVs included
     * @param hardCollisions every collision event below 4 m, landing UAVs included
     * @param softCollisionsWithoutLanding soft events without a landing UAV: the paper's way
     *     of counting (Table 4, reference §7.5)
     * @param hardCollisionsWithoutLanding hard events without a landing UAV: the paper's way
     * @param softCollisionsLanding soft events that involve a landing UAV
     * @param hardCollisionsLanding hard events that involve a landing UAV
     * @param minSeparation smallest distance between two airborne UAVs [m]; null if none close
     * @param risksDetected sum over UAVs
     * @param deadlocksSolved sum over UAVs ("deadlocks avoided", Table 4)
     * @param deadlocksFailed sum over UAVs ("deadlock failures", Table 4)
     * @param emergencyLandings UAVs that ended in Emergency land
     * @param beaconsSent sum over UAVs
     * @param beaconMinBytes smallest beacon of the fleet [B]
     * @param beaconMaxBytes largest beacon of the fleet [B]
     * @param channel the channel's counters
     * @param simulatedSeconds simulated time [s]
     * @param interrupted whether the run was cut short
     * @param couldNotFly UAVs that could not fly as planned; left out when none did not
     */
    public record Fleet(String protocol, long seed, int uavs, int finished, long softCollisions,
            long hardCollisions, long softCollisionsWithoutLanding,
            long hardCollisionsWithoutLanding, long softCollisionsLanding,
            long hardCollisionsLanding,
            Double minSeparation, int risksDetected, int deadlocksSolved, int deadlocksFailed,
            int emergencyLandings, long beaconsSent, int beaconMinBytes, int beaconMaxBytes,
            ChannelStats channel, double simulatedSeconds, boolean interrupted,
            @JsonInclude(JsonInclude.Include.NON_NULL) Integer couldNotFly) {
    }

    /** Computes the metrics of {@code result}. */
    public static RunMetrics of(SimulationResult result) {
        List<Uav> uavs = new ArrayList<>();
        int risks = 0;
        int solved = 0;
        int failed = 0;
        int emergency = 0;
        long sent = 0;
        int minBytes = Integer.MAX_VALUE;
        int maxBytes = 0;
        int finished = 0;
        for (int i = 0; i < result.uavs().size(); i++) {
            SimUav u = result.uavs().get(i);
            CollisionDetector.Stats s = u.node().map(n -> n.detector().stats())
                    .orElse(new CollisionDetector.Stats(0, 0, 0, 0));
            Beaconing.Stats b = u.node().map(n -> n.beaconing().stats())
                    .orElse(new Beaconing.Stats(0, 0, 0, 0, 0, 0));
            long rejected = u.node().map(n -> n.listener().stats())
                    .map(Listener.Stats::rejectedTotal).orElse(0L);
            boolean done = !Double.isNaN(u.finishedAt());
            Double flight = done ? u.finishedAt() - u.takeoffAt() : null;
            uavs.add(new Uav(u.id(), u.setup().speed(), u.takeoffAt(), flight, done,
                    u.pathLength(), s.risksDetected(), s.event(), s.deadlocksSolved(),
                    s.deadlocksFailed(), u.emergencyLanded(), secondsInState(u.states()),
                    b.sent(), b.minBytes(), b.maxBytes(), rejected,
                    finite(minSeparationOf(result, i)), u.failure().orElse(null)));
            risks += s.risksDetected();
            solved += s.deadlocksSolved();
            failed += s.deadlocksFailed();
            emergency += u.emergencyLanded() ? 1 : 0;
            sent += b.sent();
            if (b.sent() > 0) {
                minBytes = Math.min(minBytes, b.minBytes());
                maxBytes = Math.max(maxBytes, b.maxBytes());
            }
            finished += done ? 1 : 0;
        }
        List<CollisionMonitor.Event> c = result.collisions();
        Fleet fleet = new Fleet(result.scenario().protocol().label(), result.scenario().seed(),
                uavs.size(), finished, count(c, CollisionMonitor.Severity.SOFT, false)
                        + count(c, CollisionMonitor.Severity.SOFT, true),
                count(c, CollisionMonitor.Severity.HARD, false)
                        + count(c, CollisionMonitor.Severity.HARD, true),
                count(c, CollisionMonitor.Severity.SOFT, false),
                count(c, CollisionMonitor.Severity.HARD, false),
                count(c, CollisionMonitor.Severity.SOFT, true),
                count(c, CollisionMonitor.Severity.HARD, true), finite(result.minSeparation()),
                risks, solved, failed, emergency, sent,
                minBytes == Integer.MAX_VALUE ? 0 : minBytes, maxBytes, result.channel(),
                result.simulatedSeconds(), result.interrupted(),
                result.failures().isEmpty() ? null : result.failures().size());
        return new RunMetrics(fleet, uavs);
    }

    private static double minSeparationOf(SimulationResult r, int index) {
        double min = Double.POSITIVE_INFINITY;
        for (CollisionMonitor.Event e : r.collisions()) {
            long id = r.uavs().get(index).id();
            if (e.uavA() == id || e.uavB() == id) {
                min = Math.min(min, e.minDistance());
            }
        }
        return Math.min(min, r.uavMinSeparation(index));
    }

    private static long count(List<CollisionMonitor.Event> events,
            CollisionMonitor.Severity severity, boolean landing) {
        return events.stream().filter(e -> e.severity() == severity
                && e.involvesLanding() == landing).count();
    }

    private static Map<String, Double> secondsInState(List<StateSpan> spans) {
        Map<String, Double> out = new LinkedHashMap<>();
        for (ProtocolState s : ProtocolState.values()) {
            out.put(s.name(), 0.0);
        }
        for (StateSpan span : spans) {
            out.merge(span.state().name(), span.to() - span.from(), Double::sum);
        }
        return out;
    }

    private static Double finite(double v) {
        return Double.isFinite(v) ? v : null;
    }
}
