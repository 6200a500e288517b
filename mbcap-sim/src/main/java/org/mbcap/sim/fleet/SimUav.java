package org.mbcap.sim.fleet;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.function.LongToDoubleFunction;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.geo.UtmPoint;
import org.mbcap.protocol.OwnPrediction;
import org.mbcap.runtime.UavNode;
import org.mbcap.sim.copter.VirtualCopter;
import org.mbcap.sim.export.BuiltBeacon;
import org.mbcap.sim.export.StateSpan;
import org.mbcap.sim.export.TrackPoint;
import org.mbcap.sim.radio.Endpoint;
import org.mbcap.sim.world.UavSetup;

/**
 * One UAV of a simulated fleet: its setup, its virtual copter, its protocol node (absent when
 * the fleet flies without protocol), its radio, and what is recorded of it. The recording
 * methods are synchronized, for real-time runs where protocol threads report state changes.
 */
public final class SimUav {

    private final UavSetup setup;
    private final VirtualCopter copter;
    private final UavNode node;
    private Endpoint radio;
    private final List<TrackPoint> track = new ArrayList<>();
    private final List<StateSpan> states = new ArrayList<>();
    private final List<BuiltBeacon> beacons = new ArrayList<>();
    private final List<TrackPoint> reported = new ArrayList<>();
    private ProtocolState state = ProtocolState.NORMAL;
    private double stateSince = Double.NaN;
    private Optional<OwnPrediction> lastPrediction = Optional.empty();
    private double takeoffAt = Double.NaN;
    private double finishedAt = Double.NaN;
    private boolean emergencyLanded;
    private int samples;

    public SimUav(UavSetup setup, VirtualCopter copter, UavNode node) {
        this.setup = setup;
        this.copter = copter;
        this.node = node;
    }

    /** Returns the UAV id. */
    public long id() {
        return setup.id();
    }

    /** Returns how the UAV was set up. */
    public UavSetup setup() {
        return setup;
    }

    /**
     * Returns the virtual copter: null in a run against real SITL processes, where only the
     * telemetry tells where the copter is ({@link #pathLength()} then sums the track).
     */
    public VirtualCopter copter() {
        return copter;
    }

    /** Returns the length of the flown path [m]. */
    public double pathLength() {
        if (copter != null) {
            return copter.pathLength();
        }
        double sum = 0;
        synchronized (this) {
            for (int i = 1; i < track.size(); i++) {
                sum += track.get(i).position().distance3d(track.get(i - 1).position());
            }
        }
        return sum;
    }

    /** Returns the protocol node, if the fleet flies with a protocol. */
    public Optional<UavNode> node() {
        return Optional.ofNullable(node);
    }

    /** Returns the radio, if the fleet flies with a protocol. */
    public Optional<Endpoint> radio() {
        return Optional.ofNullable(radio);
    }

    public void attach(Endpoint endpoint) {
        this.radio = endpoint;
    }

    /** Returns the flown track, as recorded. */
    public List<TrackPoint> track() {
        return track;
    }

    /** Returns the protocol states over time, as closed spans. */
    public List<StateSpan> states() {
        return states;
    }

    /**
     * Returns the positions the telemetry reported (GPS error and latency included), recorded
     * with the beacons: the reference measures its prediction error against these (§8).
     */
    public List<TrackPoint> reportedTrack() {
        return reported;
    }

    /** Returns the beacons built (not the resends), if recorded. */
    public List<BuiltBeacon> beacons() {
        return beacons;
    }

    /** Returns when it took off [s], NaN before. */
    public double takeoffAt() {
        return takeoffAt;
    }

    /** Returns when it had landed and disarmed after its mission [s], NaN before. */
    public double finishedAt() {
        return finishedAt;
    }

    /** Tells whether it ended in the protocol's emergency landing. */
    public boolean emergencyLanded() {
        return emergencyLanded;
    }

    /** Returns its current protocol state. */
    public ProtocolState state() {
        return state;
    }

    public synchronized void tookOff(double t) {
        takeoffAt = t;
        stateSince = t;
    }

    public synchronized void finished(double t) {
        finishedAt = t;
    }

    synchronized void stateChanged(double t, ProtocolState to) {
        if (!Double.isNaN(stateSince) && t > stateSince) {
            states.add(new StateSpan(stateSince, t, state));
        }
        state = to;
        stateSince = t;
        if (to == ProtocolState.EMERGENCY_LAND) {
            emergencyLanded = true;
        }
    }

    public synchronized void closeStates(double t) {
        if (!Double.isNaN(stateSince) && t > stateSince) {
            states.add(new StateSpan(stateSince, t, state));
            stateSince = t;
        }
    }

    /** Records a telemetry sample every {@code every}-th call. */
    public synchronized void sample(double t, int every) {
        if (every <= 0 || samples++ % every != 0 || !copter.hasFlown() && !copter.armed()) {
            return;
        }
        UtmPoint p = copter.truePosition();
        track.add(new TrackPoint(t, p, copter.telemetry().map(x -> x.heading()).orElse(0.0),
                copter.trueGroundSpeed(), copter.trueVerticalSpeed()));
    }

    /** Records a track point measured elsewhere (the telemetry of a real SITL process). */
    public synchronized void addTrackPoint(TrackPoint p) {
        track.add(p);
    }

    /** Records the own prediction if a new one was built, with {@code toSeconds}. */
    public synchronized void recordPrediction(LongToDoubleFunction toSeconds) {
        if (node == null) {
            return;
        }
        copter.telemetry().ifPresent(t -> {
            double at = toSeconds.applyAsDouble(t.timeNanos());
            if (reported.isEmpty() || reported.get(reported.size() - 1).t() < at) {
                reported.add(new TrackPoint(at, t.position(), t.heading(), t.groundSpeed(),
                        t.verticalSpeed()));
            }
        });
        Optional<OwnPrediction> p = node.beaconing().ownPrediction();
        if (p.isPresent() && (lastPrediction.isEmpty() || p.get() != lastPrediction.get())) {
            beacons.add(new BuiltBeacon(id(), toSeconds.applyAsDouble(p.get().captureNanos()),
                    p.get().points()));
        }
        lastPrediction = p;
    }
}
