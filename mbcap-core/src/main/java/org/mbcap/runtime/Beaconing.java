package org.mbcap.runtime;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.atomic.AtomicLongArray;
import java.util.function.Supplier;
import org.mbcap.beacon.Beacon;
import org.mbcap.beacon.BeaconCodec;
import org.mbcap.beacon.BeaconSecurity;
import org.mbcap.beacon.BeaconSigner;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.copter.FlightMode;
import org.mbcap.copter.Telemetry;
import org.mbcap.geo.UtmPoint;
import org.mbcap.mission.FlightPlan;
import org.mbcap.net.Radio;
import org.mbcap.protocol.MbcapParams;
import org.mbcap.protocol.MotionState;
import org.mbcap.protocol.OwnPrediction;
import org.mbcap.protocol.PathPredictor;
import org.mbcap.protocol.ProtocolStatus;

/**
 * The Beaconing task (paper §4.1; reference §2.2): every beacon period it broadcasts the own
 * beacon. It rebuilds the prediction on every {@code beaconsPerPrediction}-th send, and at
 * once when the protocol state has changed; the sends in between resend the same bytes with
 * state, landing flag, avoided id and age patched in place. A UAV without a position, or whose
 * mission target cannot be located, sends nothing.
 *
 * <p>One thread calls {@link #step}; {@link #ownPrediction()} may be read from any.
 */
public final class Beaconing {

    /** Counters of what was sent. */
    public record Stats(long sent, long rebuilt, long sendErrors, int minBytes, int maxBytes,
            long bytesSent) {
    }

    /** Indices into {@link #counts}. */
    private static final int SENT = 0;
    private static final int REBUILT = 1;
    private static final int SEND_ERRORS = 2;
    private static final int BYTES_SENT = 3;
    private static final int MIN_BYTES = 4;
    private static final int MAX_BYTES = 5;

    private final long id;
    private final MbcapParams params;
    private final FlightPlan plan;
    private final Supplier<Optional<MotionState>> motion;
    private final Supplier<ProtocolStatus> status;
    private final Radio radio;
    private final float plannedSpeed;
    private final BeaconCodec codec;
    private final PathPredictor predictor;
    private final BeaconSigner signer;

    private final byte[] buffer = new byte[BeaconCodec.MAX_DATAGRAM_BYTES];
    private int length;
    private long captureNanos;
    private ProtocolState builtIn;
    private int sendsSinceBuild;
    private volatile Optional<OwnPrediction> ownPrediction = Optional.empty();

    /** Sent, rebuilt, send errors, bytes sent, and the smallest and largest datagram. */
    private final AtomicLongArray counts = new AtomicLongArray(MAX_BYTES + 1);

    /**
     * Creates the task of UAV {@code id}, flying {@code plan} at {@code plannedSpeed} [m/s],
     * advertising the state {@code status} supplies.
     */
    public Beaconing(long id, MbcapParams params, FlightPlan plan, double plannedSpeed,
            Supplier<Optional<MotionState>> motion, Supplier<ProtocolStatus> status,
            Radio radio) {
        this(id, params, plan, plannedSpeed, motion, status, radio, BeaconSecurity.NONE);
    }

    /** As above, signing every beacon sent when {@code security} holds a key (issue 7). */
    public Beaconing(long id, MbcapParams params, FlightPlan plan, double plannedSpeed,
            Supplier<Optional<MotionState>> motion, Supplier<ProtocolStatus> status,
            Radio radio, BeaconSecurity security) {
        this.id = id;
        this.params = params;
        this.plan = plan;
        this.plannedSpeed = (float) plannedSpeed;
        this.motion = motion;
        this.status = status;
        this.radio = radio;
        this.codec = new BeaconCodec(params.pointEncoding());
        this.predictor = new PathPredictor(params, plan, plannedSpeed);
        this.signer = security.signer(codec).orElse(null);
        counts.set(MIN_BYTES, Long.MAX_VALUE);
    }

    /** Returns the prediction of the last beacon built, or empty if none could be built. */
    public Optional<OwnPrediction> ownPrediction() {
        return ownPrediction;
    }

    /** Sends one beacon, rebuilding it first when due (reference §2.2). */
    public void step(long now) {
        Optional<MotionState> m = motion.get();
        if (m.isEmpty()) {
            return;
        }
        ProtocolStatus s = status.get();
        boolean landing = isLanding(m.get().telemetry());
        boolean due = length == 0 || s.state() != builtIn
                || sendsSinceBuild >= params.beaconsPerPrediction();
        if (due) {
            rebuild(m.get(), s, landing, now);
        } else {
            BeaconCodec.patch(buffer, s.event(), s.state(), landing, s.idAvoiding(),
                    Math.max(0, now - captureNanos));
        }
        if (length == 0) {
            return;
        }
        sendsSinceBuild++;
        // Each send is signed afresh: the patched fields and the counter change every time.
        int datagram = signer == null ? length : signer.sign(buffer);
        try {
            radio.broadcast(buffer, 0, datagram);
            counts.incrementAndGet(SENT);
            counts.addAndGet(BYTES_SENT, datagram);
            if (datagram < counts.get(MIN_BYTES)) {
                counts.set(MIN_BYTES, datagram);
            }
            if (datagram > counts.get(MAX_BYTES)) {
                counts.set(MAX_BYTES, datagram);
            }
        } catch (IOException | UncheckedIOException e) {
            counts.incrementAndGet(SEND_ERRORS);  // the next period tries again
        }
    }

    private void rebuild(MotionState m, ProtocolStatus s, boolean landing, long now) {
        List<UtmPoint> points = predictor.predict(m, s);
        builtIn = s.state();
        sendsSinceBuild = 0;
        captureNanos = m.timeNanos();
        counts.incrementAndGet(REBUILT);
        if (points.isEmpty()) {
            length = 0;
            ownPrediction = Optional.empty();
            return;
        }
        Beacon beacon = new Beacon(id, s.event(), s.state(), landing, s.idAvoiding(),
                plannedSpeed, (float) m.speed(), Math.max(0, now - captureNanos), points);
        length = codec.encode(beacon, buffer);
        ownPrediction = Optional.of(new OwnPrediction(captureNanos, s.state(), m.speed(),
                points));
    }

    /**
     * Tells whether the UAV counts as landing for the others (reference §2.1): not armed, in
     * LAND, or past its last waypoint.
     */
    boolean isLanding(Telemetry t) {
        return !t.armed() || t.mode() == FlightMode.LAND || plan.isFinished(t.lastReachedSeq());
    }

    /** Returns the counters. */
    public Stats stats() {
        long min = counts.get(MIN_BYTES);
        return new Stats(counts.get(SENT), counts.get(REBUILT), counts.get(SEND_ERRORS),
                min == Long.MAX_VALUE ? 0 : (int) min, (int) counts.get(MAX_BYTES),
                counts.get(BYTES_SENT));
    }
}
