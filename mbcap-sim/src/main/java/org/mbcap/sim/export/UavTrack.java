package org.mbcap.sim.export;

import java.util.List;
import java.util.Objects;
import java.util.Optional;
import org.mbcap.geo.UtmPoint;

/**
 * Everything the exports need about one UAV of a finished run.
 *
 * @param id the UAV id (higher id has right of way, paper §4.1)
 * @param label a display name, for example {@code "UAV 3"}
 * @param plannedSpeed the mission's planned ground speed [m/s]
 * @param plannedPath the mission's waypoints in UTM, {@code z} above the reference altitude
 * @param flown the telemetry samples, in time order
 * @param states the protocol states over time, in time order
 */
public record UavTrack(long id, String label, double plannedSpeed, List<UtmPoint> plannedPath,
        List<TrackPoint> flown, List<StateSpan> states) {

    /** Copies the lists and checks that samples and spans are in time order. */
    public UavTrack {
        Objects.requireNonNull(label, "label");
        if (!Double.isFinite(plannedSpeed) || plannedSpeed < 0) {
            throw new IllegalArgumentException("planned speed must be finite and >= 0: "
                    + plannedSpeed);
        }
        plannedPath = List.copyOf(plannedPath);
        flown = List.copyOf(flown);
        states = List.copyOf(states);
        for (int i = 1; i < flown.size(); i++) {
            if (flown.get(i).t() < flown.get(i - 1).t()) {
                throw new IllegalArgumentException("UAV " + id + ": samples out of time order"
                        + " at index " + i);
            }
        }
        for (int i = 1; i < states.size(); i++) {
            if (states.get(i).from() < states.get(i - 1).from()) {
                throw new IllegalArgumentException("UAV " + id + ": state spans out of time"
                        + " order at index " + i);
            }
        }
    }

    /** Returns the time of the last telemetry sample, if there is one. */
    public Optional<Double> lastSampleTime() {
        return flown.isEmpty() ? Optional.empty() : Optional.of(flown.get(flown.size() - 1).t());
    }

    /**
     * Returns the latest sample time over all {@code tracks} [s], the time the reference's
     * mobility files end at (§8, "a final entry at the latest experiment time"); 0 if no track
     * has a sample.
     */
    public static double latestSampleTime(List<UavTrack> tracks) {
        double latest = 0;
        for (UavTrack track : tracks) {
            latest = Math.max(latest, track.lastSampleTime().orElse(0.0));
        }
        return latest;
    }
}
