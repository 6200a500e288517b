package org.mbcap.protocol;

import java.util.Objects;
import java.util.Optional;
import java.util.OptionalLong;
import org.mbcap.beacon.Beacon;
import org.mbcap.beacon.HeardBeacon;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.geo.UtmPoint;

/**
 * Where one UAV is in the state machine of paper Fig. 2, with what that state keeps: the
 * six states of the figure, plus two the figure leaves implicit, {@link Idle} before the
 * first flying cycle and {@link Braking} between a risk and Stand still (the "Stop" on arrow
 * a, which the beacon shows as Normal). Times are on the node's clock [ns]; {@code since} is
 * when the state began (the reference's {@code stateTime}), which the timeouts count from.
 *
 * <p>A stage with a partner names it twice: {@code partnerId} is the UAV the beacon says it
 * is dealing with ({@code idAvoiding}), {@code partner} that UAV's newest fresh beacon, empty
 * while it is silent (reference §3.4 step 2.2 sets {@code avoidingBeacon} to null then).
 */
public sealed interface Stage {

    /** Returns the state the beacon carries. */
    ProtocolState published();

    /** Returns the UAV being dealt with, or {@link Beacon#NO_UAV}. */
    long partnerId();

    /** Returns the partner's newest fresh beacon, if any. */
    Optional<HeardBeacon> partner();

    /** Not yet flying with the protocol on: no cycle has run. */
    record Idle() implements Stage {

        @Override
        public ProtocolState published() {
            return ProtocolState.NORMAL;
        }

        @Override
        public long partnerId() {
            return Beacon.NO_UAV;
        }

        @Override
        public Optional<HeardBeacon> partner() {
            return Optional.empty();
        }
    }

    /**
     * Flying the mission (Fig. 2 Normal). {@code partner} is the UAV a risk was found with (or
     * that pulled this one into its conflict) while the stop has not been handed over.
     */
    record Normal(long since, Optional<HeardBeacon> partner) implements Stage {

        /** Checks the parts are present. */
        public Normal {
            Objects.requireNonNull(partner, "partner");
        }

        @Override
        public ProtocolState published() {
            return ProtocolState.NORMAL;
        }

        @Override
        public long partnerId() {
            return partner.map(HeardBeacon::senderId).orElse(Beacon.NO_UAV);
        }
    }

    /**
     * Stopping after a risk with {@code risky} (arrow a's "Stop"), the brake handed over at
     * {@code since}: Stand still once the UAV has slowed down. {@code normalSince} is when
     * Normal began, kept for a return to Normal.
     */
    record Braking(long normalSince, HeardBeacon risky, long since) implements Stage {

        /** Checks the parts are present. */
        public Braking {
            Objects.requireNonNull(risky, "risky");
        }

        @Override
        public ProtocolState published() {
            return ProtocolState.NORMAL;
        }

        @Override
        public long partnerId() {
            return risky.senderId();
        }

        @Override
        public Optional<HeardBeacon> partner() {
            return Optional.of(risky);
        }
    }

    /** Stopped, negotiating with the partner (Fig. 2 Stand still). */
    record StandStill(long since, long partnerId, Optional<HeardBeacon> partner)
            implements Stage {

        /** Checks the partner's beacon is the partner's. */
        public StandStill {
            requireSame(partnerId, partner);
        }

        @Override
        public ProtocolState published() {
            return ProtocolState.STAND_STILL;
        }
    }

    /**
     * Flying to {@code spot}, off the partner's path (Fig. 2 Moving aside, §4.5). {@code
     * arrivedAt}: when the UAV first came within tolerance of the spot; {@code goToAskedAt}:
     * when the move was last handed over, while it is watched.
     */
    record MovingAside(long since, long partnerId, Optional<HeardBeacon> partner,
            UtmPoint spot, OptionalLong arrivedAt, OptionalLong goToAskedAt) implements Stage {

        /** Checks the parts are present and the partner's beacon is the partner's. */
        public MovingAside {
            requireSame(partnerId, partner);
            Objects.requireNonNull(spot, "spot");
            Objects.requireNonNull(arrivedAt, "arrivedAt");
            Objects.requireNonNull(goToAskedAt, "goToAskedAt");
        }

        @Override
        public ProtocolState published() {
            return ProtocolState.MOVING_ASIDE;
        }
    }

    /** Holding off the partner's path, letting it pass (Fig. 2 Go on, please). */
    record GoOnPlease(long since, long partnerId, Optional<HeardBeacon> partner)
            implements Stage {

        /** Checks the partner's beacon is the partner's. */
        public GoOnPlease {
            requireSame(partnerId, partner);
        }

        @Override
        public ProtocolState published() {
            return ProtocolState.GO_ON_PLEASE;
        }
    }

    /** Flying the mission past the partner, which granted it (Fig. 2 Overtaking). */
    record Overtaking(long since, long partnerId, Optional<HeardBeacon> partner)
            implements Stage {

        /** Checks the partner's beacon is the partner's. */
        public Overtaking {
            requireSame(partnerId, partner);
        }

        @Override
        public ProtocolState published() {
            return ProtocolState.OVERTAKING;
        }
    }

    /**
     * Landing after a deadlock (Fig. 2 Emergency land), final. {@code landAskedAt}: when the
     * landing was last asked for, while the copter is watched for taking it.
     */
    record EmergencyLand(long since, OptionalLong landAskedAt) implements Stage {

        /** Checks the parts are present. */
        public EmergencyLand {
            Objects.requireNonNull(landAskedAt, "landAskedAt");
        }

        @Override
        public ProtocolState published() {
            return ProtocolState.EMERGENCY_LAND;
        }

        @Override
        public long partnerId() {
            return Beacon.NO_UAV;
        }

        @Override
        public Optional<HeardBeacon> partner() {
            return Optional.empty();
        }
    }

    private static void requireSame(long partnerId, Optional<HeardBeacon> partner) {
        Objects.requireNonNull(partner, "partner");
        if (partnerId == Beacon.NO_UAV) {
            throw new IllegalArgumentException("a partner is required");
        }
        if (partner.isPresent() && partner.get().senderId() != partnerId) {
            throw new IllegalArgumentException("the beacon of UAV " + partner.get().senderId()
                    + " is not partner " + partnerId + "'s");
        }
    }
}
