package org.mbcap.sim.export;

import java.util.ArrayList;
import java.util.List;
import org.mbcap.geo.UtmPoint;

/**
 * Computes how wrong a UAV's predicted paths were, as the reference does (§8).
 *
 * <p>The real path is the UAV's flown samples with consecutive repeated positions dropped.
 * Predicted point k of a beacon captured at t is dated t + k * hop; the real position at that
 * time is interpolated linearly between the two real samples around it, and the error is the
 * horizontal (2-D) distance between the two. Points dated outside the real path's time span
 * are ignored. Note that dropping repeats makes a hover look like a slow drift towards the next
 * distinct sample, so errors during a hover are slightly off, by at most one sample step, as
 * in the reference.
 */
public final class PredictionError {

    private PredictionError() {
    }

    /**
     * Computes the errors of the beacons of {@code track}'s UAV; beacons from other UAVs in
     * {@code beacons} are skipped.
     *
     * @param hop the time between predicted points [s], > 0 (0.5 s in MBCAP-e, paper §4.3)
     */
    public static PredictionErrors compute(UavTrack track, List<BuiltBeacon> beacons,
            double hop) {
        if (!(hop > 0) || Double.isInfinite(hop)) {
            throw new IllegalArgumentException("hop must be finite and > 0: " + hop);
        }
        RealPath real = RealPath.of(track.flown());
        List<PredictionErrors.PerBeacon> perBeacon = new ArrayList<>();
        List<double[]> horizon = new ArrayList<>();
        for (BuiltBeacon beacon : beacons) {
            if (beacon.uavId() != track.id() || real.isEmpty()) {
                continue;
            }
            double max = 0;
            double sum = 0;
            int samples = 0;
            for (int k = 0; k < beacon.points().size(); k++) {
                double t = beacon.t() + k * hop;
                if (!real.covers(t)) {
                    continue;
                }
                double error = real.at(t).distance2d(beacon.points().get(k));
                max = Math.max(max, error);
                sum += error;
                samples++;
                while (horizon.size() <= k) {
                    horizon.add(new double[3]);
                }
                double[] h = horizon.get(k);
                h[0] = Math.max(h[0], error);
                h[1] += error;
                h[2]++;
            }
            if (samples > 0) {
                perBeacon.add(new PredictionErrors.PerBeacon(beacon.t(), max, sum / samples,
                        samples));
            }
        }
        List<PredictionErrors.PerHorizon> perHorizon = new ArrayList<>();
        for (int k = 0; k < horizon.size(); k++) {
            double[] h = horizon.get(k);
            if (h[2] > 0) {
                perHorizon.add(new PredictionErrors.PerHorizon(k, k * hop, h[0], h[1] / h[2],
                        (int) h[2]));
            }
        }
        return new PredictionErrors(track.id(), hop, perBeacon, perHorizon);
    }

    /** The flown positions without repeats, searchable by time. */
    private static final class RealPath {
        private final double[] times;
        private final UtmPoint[] positions;

        private RealPath(double[] times, UtmPoint[] positions) {
            this.times = times;
            this.positions = positions;
        }

        static RealPath of(List<TrackPoint> flown) {
            List<TrackPoint> kept = new ArrayList<>(flown.size());
            for (TrackPoint p : flown) {
                if (kept.isEmpty() || !kept.get(kept.size() - 1).position().equals(p.position())) {
                    kept.add(p);
                }
            }
            double[] times = new double[kept.size()];
            UtmPoint[] positions = new UtmPoint[kept.size()];
            for (int i = 0; i < kept.size(); i++) {
                times[i] = kept.get(i).t();
                positions[i] = kept.get(i).position();
            }
            return new RealPath(times, positions);
        }

        boolean isEmpty() {
            return times.length == 0;
        }

        boolean covers(double t) {
            return times.length > 0 && t >= times[0] && t <= times[times.length - 1];
        }

        /** Returns the position at {@code t}, which {@link #covers} must accept. */
        UtmPoint at(double t) {
            int lo = 0;
            int hi = times.length - 1;
            while (hi - lo > 1) {
                int mid = (lo + hi) >>> 1;
                if (times[mid] <= t) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            double span = times[hi] - times[lo];
            if (!(span > 0)) {
                return t >= times[hi] ? positions[hi] : positions[lo];
            }
            double f = Math.min(1, Math.max(0, (t - times[lo]) / span));
            return positions[lo].interpolate(positions[hi], f);
        }
    }
}
