package org.mbcap.sim.faults;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.random.RandomGenerator;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.protocol.ProtocolEvent;
import org.mbcap.sim.engine.RandomStreams;
import org.mbcap.sim.fleet.SimUav;
import org.mbcap.sim.scenario.FaultSpec;

/**
 * Applies a scenario's {@link FaultSpec} to one fast-time run: decides which deliveries are
 * lost or delayed, whose radio is dead, whose flight-controller link is down and whose clock
 * is off, and keeps what the faults did. Its randomness comes from its own streams, so a run
 * without faults draws exactly what it drew before faults existed.
 *
 * <p>Single-threaded, like the scheduler.
 */
public final class FaultInjector {

    private static final long NOT_YET = Long.MAX_VALUE;

    private final FaultSpec spec;
    private final long[] ids;
    private final Map<Long, Integer> indexOf = new HashMap<>();
    private final RandomGenerator lossRandom;
    private final RandomGenerator burstRandom;
    private final RandomGenerator latencyRandom;
    private final boolean[] bad;
    private final List<String> notes = new ArrayList<>();
    private long firstRisk = NOT_YET;
    private long lostInjected;
    private long lostRadioDead;
    private long silencedFrames;
    private long globalTimeouts;
    private long delayed;

    /** Prepares {@code spec} for UAVs {@code ids} (in fleet order). */
    public FaultInjector(FaultSpec spec, long[] ids, RandomStreams streams) {
        this.spec = spec;
        this.ids = ids.clone();
        for (int i = 0; i < ids.length; i++) {
            indexOf.put(ids[i], i);
        }
        this.lossRandom = streams.stream("fault-loss");
        this.burstRandom = streams.stream("fault-burst");
        this.latencyRandom = streams.stream("fault-latency");
        this.bad = spec.burstLoss().isPresent() ? new boolean[ids.length * ids.length]
                : new boolean[0];
    }

    /** Returns the faults injected. */
    public FaultSpec spec() {
        return spec;
    }

    /** Tells whether UAV {@code id} flies without the protocol. */
    public boolean nonCooperative(long id) {
        return spec.nonCooperative().contains(id);
    }

    /** Watches the protocol states (every monitor period) to start faults mid-encounter. */
    public void observe(long now, List<SimUav> uavs) {
        if (firstRisk != NOT_YET) {
            return;
        }
        for (SimUav u : uavs) {
            if (u.state() != ProtocolState.NORMAL) {
                markFirstRisk(now, u.id());
                return;
            }
        }
    }

    /** Notes that UAV {@code uavId} left NORMAL at {@code now}, the first to do so. */
    void markFirstRisk(long now, long uavId) {
        firstRisk = now;
        notes.add(String.format(Locale.ROOT, "%.1f s: UAV %d left NORMAL (first risk)",
                now / 1e9, uavId));
    }

    /** Keeps the global timeouts (paper Fig. 2) that resolved a fault's consequences. */
    public void onProtocolEvent(ProtocolEvent e) {
        if (e instanceof ProtocolEvent.StateChanged c && c.reason().contains("global timeout")) {
            globalTimeouts++;
            notes.add(String.format(Locale.ROOT, "%.1f s: UAV %d %s -> %s (%s)",
                    c.timeNanos() / 1e9, c.uavId(), c.from(), c.to(), c.reason()));
        }
    }

    private long start(FaultSpec.Trigger t) {
        long delay = Math.round(t.seconds() * 1e9);
        if (!t.afterFirstRisk()) {
            return delay;
        }
        return firstRisk == NOT_YET ? NOT_YET : firstRisk + delay;
    }

    /** Tells whether UAV {@code index}'s radio is dead at {@code now}. */
    boolean radioDead(int index, long now) {
        if (spec.radioDeath().isEmpty()) {
            return false;
        }
        FaultSpec.Outage o = spec.radioDeath().get();
        return ids[index] == o.uav() && now >= start(o.trigger());
    }

    /** Tells whether UAV {@code index} may send at {@code now}; counts the frames it may not. */
    public boolean maySend(int index, long now) {
        if (radioDead(index, now)) {
            silencedFrames++;
            return false;
        }
        return true;
    }

    /** Tells whether UAV {@code id}'s flight-controller link is up at {@code now}. */
    public boolean linkUp(long id, long now) {
        if (spec.linkDrop().isEmpty() || spec.linkDrop().get().uav() != id) {
            return true;
        }
        FaultSpec.Outage o = spec.linkDrop().get();
        long from = start(o.trigger());
        return now < from || now - from >= Math.round(o.duration() * 1e9);
    }

    /** Returns how far UAV {@code index}'s clock is off at {@code now} [ns]. */
    public long clockOffset(int index, long now) {
        if (spec.clockJump().isEmpty()) {
            return 0;
        }
        FaultSpec.ClockJump j = spec.clockJump().get();
        return ids[index] == j.uav() && now >= start(j.trigger())
                ? Math.round(j.jump() * 1e9) : 0;
    }

    /**
     * Tells whether the frame from {@code senderId} to UAV {@code receiver} is lost to an
     * injected fault: a dead radio, independent loss, or the pair's Gilbert-Elliott state.
     */
    public boolean lost(int receiver, long senderId, long now) {
        if (radioDead(receiver, now)) {
            lostRadioDead++;
            return true;
        }
        if (spec.beaconLoss() > 0 && lossRandom.nextDouble() < spec.beaconLoss()) {
            lostInjected++;
            return true;
        }
        Integer sender = bad.length == 0 ? null : indexOf.get(senderId);
        if (sender != null) {  // a stranger (the spoofer) is not a pair of the fleet
            FaultSpec.BurstLoss b = spec.burstLoss().orElseThrow();
            int pair = receiver * ids.length + sender;
            double u = burstRandom.nextDouble();
            bad[pair] = bad[pair] ? u >= b.badToGood() : u < b.goodToBad();
            if (bad[pair]) {
                lostInjected++;
                return true;
            }
        }
        return false;
    }

    /** Returns the extra delay of the next delivery [ns], 0 without latency. */
    public long deliveryDelay() {
        if (spec.latency().isEmpty()) {
            return 0;
        }
        FaultSpec.Latency l = spec.latency().get();
        double d = l.extra() + (l.jitter() > 0 ? (latencyRandom.nextDouble() * 2 - 1) * l.jitter()
                : 0);
        long nanos = Math.max(0, Math.round(d * 1e9));
        if (nanos > 0) {
            delayed++;
        }
        return nanos;
    }

    /** Returns what the faults did, for the run's outputs. */
    public Report report() {
        return new Report(firstRisk == NOT_YET ? Double.NaN : firstRisk / 1e9, lostInjected,
                lostRadioDead, silencedFrames, delayed, globalTimeouts, List.copyOf(notes));
    }

    /**
     * What the faults did in a run.
     *
     * @param firstRiskSeconds when a UAV first left NORMAL [s], NaN if none did
     * @param lostInjected deliveries lost to injected loss (independent or bursty)
     * @param lostRadioDead deliveries lost because the receiver's radio was dead
     * @param silencedFrames frames a dead radio did not send
     * @param delayed deliveries delayed by injected latency
     * @param globalTimeouts global timeouts (paper Fig. 2) taken by any UAV
     * @param notes the moments worth telling: the first risk, each global timeout
     */
    public record Report(double firstRiskSeconds, long lostInjected, long lostRadioDead,
            long silencedFrames, long delayed, long globalTimeouts, List<String> notes) {
    }
}
