package org.mbcap.runtime;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.function.BooleanSupplier;
import java.util.function.Consumer;
import org.mbcap.beacon.BeaconCodec;
import org.mbcap.beacon.BeaconSecurity;
import org.mbcap.beacon.BeaconTable;
import org.mbcap.beacon.HeardBeacon;
import org.mbcap.copter.Copter;
import org.mbcap.copter.Telemetry;
import org.mbcap.mission.FlightPlan;
import org.mbcap.net.Radio;
import org.mbcap.protocol.CollisionRules;
import org.mbcap.protocol.DetectorInput;
import org.mbcap.protocol.Figure2;
import org.mbcap.protocol.MbcapParams;
import org.mbcap.protocol.MotionState;
import org.mbcap.protocol.MotionTracker;
import org.mbcap.protocol.ProtocolActivity;
import org.mbcap.protocol.ProtocolListener;

/**
 * One UAV's MBCAP, wired: its copter, its radio, the three tasks of paper §4.1 and what they
 * share (the beacon table, the own motion, the own prediction and the protocol status). The
 * same node runs under the fast-time engine and under {@link ThreadedRunner}.
 *
 * <p>The node is where one UAV's inputs meet, and it serialises them: a datagram, a telemetry
 * sample, a detector cycle, and the companion's hold and resume each run under the node's
 * lock, one after another, so the protocol's own code ({@code org.mbcap.protocol}) is plain
 * single-threaded values and functions. In a real-time run these come from four threads (the
 * Listener's, the copter's, the detector's and the control agent's); in fast time from one,
 * and the lock is never contended. The Beaconing task needs no lock: it reads the motion and
 * the status as published values and publishes its prediction the same way.
 */
public final class UavNode {

    private final long id;
    private final MbcapParams params;
    private final Copter copter;
    private final MotionTracker tracker = new MotionTracker();
    private final BeaconTable beacons;
    private final Beaconing beaconing;
    private final Listener listener;
    private final CollisionDetector detector;
    /** The fresh beacons of the cycle under way; reused, read by the step only. */
    private final List<HeardBeacon> fresh = new ArrayList<>();
    private volatile Optional<MotionState> motion = Optional.empty();

    /**
     * Wires UAV {@code id}, flying {@code plan} at {@code plannedSpeed} [m/s] by the rules of
     * paper Fig. 2, and subscribes it to the copter's telemetry.
     */
    public UavNode(long id, MbcapParams params, Copter copter, Radio radio, FlightPlan plan,
            double plannedSpeed, ProtocolListener events) {
        this(id, params, copter, radio, plan, plannedSpeed, events, BeaconSecurity.NONE);
    }

    /** As above, signing and checking beacons as {@code security} says (issue 7). */
    public UavNode(long id, MbcapParams params, Copter copter, Radio radio, FlightPlan plan,
            double plannedSpeed, ProtocolListener events, BeaconSecurity security) {
        this(id, params, copter, radio, plan, plannedSpeed, events, security,
                new Figure2(id, params, plan));
    }

    /** As above, deciding by {@code rules} instead of Fig. 2's. */
    public UavNode(long id, MbcapParams params, Copter copter, Radio radio, FlightPlan plan,
            double plannedSpeed, ProtocolListener events, BeaconSecurity security,
            CollisionRules rules) {
        this.id = id;
        this.params = params;
        this.copter = copter;
        this.beacons = new BeaconTable(id, MbcapParams.nanos(params.beaconExpiry()));
        BeaconCodec codec = new BeaconCodec(params.pointEncoding());
        this.listener = new Listener(codec, beacons, security.verifier(codec).orElse(null));
        this.detector = new CollisionDetector(id, rules, copter, events);
        this.beaconing = new Beaconing(id, params, plan, plannedSpeed, this::motion,
                detector::status, radio, security);
        copter.addTelemetryListener(this::onTelemetry);
    }

    /** Takes one telemetry sample: the own motion, then the detector's pending commands. */
    public synchronized void onTelemetry(Telemetry t) {
        tracker.update(t);
        Optional<MotionState> m = tracker.current();
        motion = m;
        detector.onTelemetry(t.timeNanos(), m.orElseThrow());
    }

    /** Takes one datagram received at {@code now} (the Listener task, reference §2.3). */
    public synchronized void onDatagram(byte[] data, int offset, int length, long now) {
        listener.onDatagram(data, offset, length, now);
    }

    /**
     * Hands the Listener what arrived since the last call ({@code arrivals} feeds it, in
     * arrival order): the fast-time engine's deliveries, kept until the detector reads.
     */
    public synchronized void receive(Consumer<Listener> arrivals) {
        arrivals.accept(listener);
    }

    /** Runs one detector cycle at {@code now} (reference §3.4) over the beacons fresh then. */
    public synchronized void stepDetector(long now) {
        beacons.collectFresh(now, fresh);
        try {
            detector.step(new DetectorInput.Tick(now, motion, beaconing.ownPrediction(),
                    copter.linkUp(), fresh));
        } finally {
            fresh.clear();
        }
    }

    /** Sends one beacon (reference §2.2). */
    public void stepBeaconing(long now) {
        beaconing.step(now);
    }

    /** The companion's hold, land, RTL or recover ({@link CollisionDetector#override}). */
    public synchronized boolean override(long now, ProtocolActivity next, String name,
            BooleanSupplier command) {
        return detector.override(now, next, name, command);
    }

    /** The companion's resume ({@link CollisionDetector#resumeFromHold}). */
    public synchronized boolean resumeFromHold(long now) {
        return detector.resumeFromHold(now);
    }

    /** Returns how many other UAVs' beacons are fresh at {@code now}. */
    public synchronized int peersHeard(long now) {
        return beacons.fresh(now).size();
    }

    /** Returns the newest beacon heard from UAV {@code senderId}, whatever its age. */
    public synchronized Optional<HeardBeacon> heardFrom(long senderId) {
        return beacons.latest(senderId);
    }

    /** Returns the UAV id (higher has priority). */
    public long id() {
        return id;
    }

    /** Returns the parameters. */
    public MbcapParams params() {
        return params;
    }

    /** Returns the copter. */
    public Copter copter() {
        return copter;
    }

    /** Returns the Beaconing task, for its counters and prediction. */
    public Beaconing beaconing() {
        return beaconing;
    }

    /** Returns the Listener task, for its counters. */
    public Listener listener() {
        return listener;
    }

    /** Returns the CollisionDetector task, for its state and counters. */
    public CollisionDetector detector() {
        return detector;
    }

    /** Returns the own motion as the tasks see it, empty before the first sample. */
    public Optional<MotionState> motion() {
        return motion;
    }
}
