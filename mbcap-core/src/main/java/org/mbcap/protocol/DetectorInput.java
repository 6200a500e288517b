package org.mbcap.protocol;

import java.util.List;
import java.util.Objects;
import java.util.Optional;
import org.mbcap.beacon.HeardBeacon;

/**
 * What a node hands its collision detector's rules at one instant {@code now} (node clock,
 * ns): the periodic cycle, a telemetry sample, or the fleet companion's hold and resume.
 */
public sealed interface DetectorInput {

    /** Returns when the input arrived [ns]. */
    long now();

    /**
     * One cycle, every {@code riskCheckPeriod} (reference §3.4).
     *
     * @param motion the own motion, empty before the first telemetry sample
     * @param own the prediction of the own beacon last built, empty before one was
     * @param linkUp whether commands reach the flight controller now
     * @param heard the others' beacons not yet expired at {@code now}, in any order; read
     *     during the step only
     */
    record Tick(long now, Optional<MotionState> motion, Optional<OwnPrediction> own,
            boolean linkUp, List<HeardBeacon> heard) implements DetectorInput {

        /** Checks the parts are present. */
        public Tick {
            Objects.requireNonNull(motion, "motion");
            Objects.requireNonNull(own, "own");
            Objects.requireNonNull(heard, "heard");
        }
    }

    /** A telemetry sample, as the own motion after it. */
    record Sample(long now, MotionState motion) implements DetectorInput {

        /** Checks the motion is present. */
        public Sample {
            Objects.requireNonNull(motion, "motion");
        }
    }

    /**
     * The companion took the copter ({@code hold}, {@code land}, {@code rtl}, {@code
     * recover}): the node handed its command to the copter, which accepted it, and the
     * machine pauses or stops ({@code next}).
     */
    record Overridden(long now, ProtocolActivity next) implements DetectorInput {

        /** Checks {@code next} pauses or stops. */
        public Overridden {
            if (next == null || next == ProtocolActivity.ACTIVE) {
                throw new IllegalArgumentException("an override pauses or stops: " + next);
            }
        }
    }

    /** The companion ends a hold. */
    record ResumeFromHold(long now) implements DetectorInput {
    }
}
