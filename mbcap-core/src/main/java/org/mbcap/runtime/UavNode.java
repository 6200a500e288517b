package org.mbcap.runtime;

import org.mbcap.beacon.BeaconCodec;
import org.mbcap.beacon.BeaconSecurity;
import org.mbcap.beacon.BeaconTable;
import org.mbcap.copter.Copter;
import org.mbcap.mission.FlightPlan;
import org.mbcap.net.Radio;
import org.mbcap.protocol.CollisionDetector;
import org.mbcap.protocol.MbcapParams;
import org.mbcap.protocol.MotionTracker;
import org.mbcap.protocol.ProtocolListener;

/**
 * One UAV's MBCAP, wired: its copter, its radio, the three tasks of paper §4.1 and what they
 * share (the beacon table, the own motion, the own prediction and the protocol status). The
 * same node runs under the fast-time engine and under {@link ThreadedRunner}.
 */
public final class UavNode {

    private final long id;
    private final MbcapParams params;
    private final Copter copter;
    private final MotionTracker motion = new MotionTracker();
    private final BeaconTable beacons;
    private final Beaconing beaconing;
    private final Listener listener;
    private final CollisionDetector detector;

    /**
     * Wires UAV {@code id}, flying {@code plan} at {@code plannedSpeed} [m/s], and subscribes
     * it to the copter's telemetry.
     */
    public UavNode(long id, MbcapParams params, Copter copter, Radio radio, FlightPlan plan,
            double plannedSpeed, ProtocolListener events) {
        this(id, params, copter, radio, plan, plannedSpeed, events, BeaconSecurity.NONE);
    }

    /** As above, signing and checking beacons as {@code security} says (issue 7). */
    public UavNode(long id, MbcapParams params, Copter copter, Radio radio, FlightPlan plan,
            double plannedSpeed, ProtocolListener events, BeaconSecurity security) {
        this.id = id;
        this.params = params;
        this.copter = copter;
        this.beacons = new BeaconTable(id, MbcapParams.nanos(params.beaconExpiry()));
        BeaconCodec codec = new BeaconCodec(params.pointEncoding());
        this.listener = new Listener(codec, beacons, security.verifier(codec).orElse(null));
        // The detector reads the own prediction through a lambda: Beaconing is created after it.
        Beaconing[] beaconingRef = new Beaconing[1];
        this.detector = new CollisionDetector(id, params, copter, beacons, motion,
                () -> beaconingRef[0].ownPrediction(), plan, events);
        this.beaconing = new Beaconing(id, params, plan, plannedSpeed, motion, detector::status,
                radio, security);
        beaconingRef[0] = beaconing;
        copter.addTelemetryListener(t -> {
            motion.update(t);
            detector.onTelemetry(t.timeNanos());
        });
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

    /** Returns the Beaconing task. */
    public Beaconing beaconing() {
        return beaconing;
    }

    /** Returns the Listener task. */
    public Listener listener() {
        return listener;
    }

    /** Returns the CollisionDetector task. */
    public CollisionDetector detector() {
        return detector;
    }

    /** Returns the beacons heard from the others. */
    public BeaconTable beacons() {
        return beacons;
    }

    /** Returns the own motion as the tasks see it. */
    public MotionTracker motion() {
        return motion;
    }
}
