package org.mbcap.sim.scenario;

import java.util.Optional;
import java.util.Set;
import java.util.TreeSet;

/**
 * The faults a scenario injects (issue 7, "Fault injection"): what a real Wi-Fi, a real flight
 * controller and a real fleet do to the protocol. Each is off unless the scenario's
 * {@code "faults"} object asks for it; GPS error is the scenario's {@code gpsError}.
 *
 * @param beaconLoss probability that a frame is lost at a receiver, independently of every
 *     other (0-1), on top of the channel's own losses
 * @param burstLoss bursty loss per sender-receiver pair (Gilbert-Elliott), if any
 * @param latency extra delivery delay with jitter, if any
 * @param radioDeath one UAV whose radio stops for good (no more sending, no more hearing)
 * @param linkDrop one UAV whose flight-controller link is down for a while: telemetry freezes
 *     and commands fail, while the flight controller goes on with what it was doing
 * @param clockJump one UAV whose clock jumps (its protocol sees the jumped time)
 * @param nonCooperative UAVs that fly without the protocol (no beacons, no avoidance)
 * @param spoofer a stranger that forges beacons (docs/security.md), if any
 */
public record FaultSpec(double beaconLoss, Optional<BurstLoss> burstLoss,
        Optional<Latency> latency, Optional<Outage> radioDeath, Optional<Outage> linkDrop,
        Optional<ClockJump> clockJump, Set<Long> nonCooperative, Optional<Spoofer> spoofer) {

    /** No fault at all. */
    public static final FaultSpec NONE = new FaultSpec(0, Optional.empty(), Optional.empty(),
            Optional.empty(), Optional.empty(), Optional.empty(), Set.of(), Optional.empty());

    /** The faults without a spoofer. */
    public FaultSpec(double beaconLoss, Optional<BurstLoss> burstLoss,
            Optional<Latency> latency, Optional<Outage> radioDeath, Optional<Outage> linkDrop,
            Optional<ClockJump> clockJump, Set<Long> nonCooperative) {
        this(beaconLoss, burstLoss, latency, radioDeath, linkDrop, clockJump, nonCooperative,
                Optional.empty());
    }

    /** Checks the ranges and copies the set. */
    public FaultSpec {
        if (!(beaconLoss >= 0 && beaconLoss <= 1)) {
            throw new IllegalArgumentException("beaconLoss must be within 0-1: " + beaconLoss);
        }
        nonCooperative = Set.copyOf(new TreeSet<>(nonCooperative));
    }

    /** Tells whether no fault is injected. */
    public boolean isNone() {
        return beaconLoss == 0 && burstLoss.isEmpty() && latency.isEmpty()
                && radioDeath.isEmpty() && linkDrop.isEmpty() && clockJump.isEmpty()
                && nonCooperative.isEmpty() && spoofer.isEmpty();
    }

    /**
     * When a fault starts: {@code seconds} after the run starts, or after the first moment any
     * UAV leaves NORMAL (mid-encounter).
     */
    public record Trigger(boolean afterFirstRisk, double seconds) {

        /** Checks the delay. */
        public Trigger {
            if (!(seconds >= 0)) {
                throw new IllegalArgumentException("a trigger's seconds must be >= 0: "
                        + seconds);
            }
        }

        @Override
        public String toString() {
            return afterFirstRisk ? seconds + " s after the first risk" : "at " + seconds + " s";
        }
    }

    /**
     * Gilbert-Elliott loss: a pair's link is good (nothing lost) or bad (everything lost), and
     * moves between the two once a frame; {@code meanLoss} is the share of time in bad,
     * {@code meanBurstFrames} how many frames a bad spell lasts on average.
     */
    public record BurstLoss(double meanLoss, double meanBurstFrames) {

        /** Checks the ranges. */
        public BurstLoss {
            if (!(meanLoss >= 0 && meanLoss < 1) || !(meanBurstFrames >= 1)) {
                throw new IllegalArgumentException("burst loss needs meanLoss in [0, 1) and "
                        + "meanBurstFrames >= 1");
            }
        }

        /** Returns the chance, per frame, that a bad spell ends. */
        public double badToGood() {
            return 1 / meanBurstFrames;
        }

        /** Returns the chance, per frame, that a bad spell starts (so the mean loss holds). */
        public double goodToBad() {
            return badToGood() * meanLoss / (1 - meanLoss);
        }
    }

    /** Every delivery waits {@code extra} seconds plus a uniform draw in ±{@code jitter}. */
    public record Latency(double extra, double jitter) {

        /** Checks the ranges. */
        public Latency {
            if (!(extra >= 0) || !(jitter >= 0)) {
                throw new IllegalArgumentException("latency and jitter must be >= 0 s");
            }
        }
    }

    /** UAV {@code uav} loses something from {@code trigger} for {@code duration} seconds. */
    public record Outage(long uav, Trigger trigger, double duration) {

        /** Checks the duration (infinite: for good). */
        public Outage {
            if (!(duration > 0)) {
                throw new IllegalArgumentException("an outage lasts > 0 s: " + duration);
            }
        }
    }

    /**
     * A stranger without the fleet key, flying {@code ahead} metres in front of UAV
     * {@code target}: each beacon of the target it hears it sends straight back, unsigned,
     * claiming to be UAV {@code claimId} (by default the highest id there is), so the target
     * sees a higher-priority UAV on its own predicted path.
     */
    public record Spoofer(long target, long claimId, double ahead) {
    }

    /** UAV {@code uav}'s clock jumps by {@code jump} seconds (either sign) at {@code trigger}. */
    public record ClockJump(long uav, Trigger trigger, double jump) {
    }
}
