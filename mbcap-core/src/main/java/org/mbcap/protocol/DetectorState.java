package org.mbcap.protocol;

import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.OptionalInt;
import java.util.OptionalLong;
import org.mbcap.beacon.Beacon;
import org.mbcap.geo.UtmPoint;

/**
 * Everything one UAV's collision detector remembers from one step of its rules to the next
 * (paper Fig. 2 and the reference's bookkeeping, §3.4-3.6): the {@link Stage}, and what
 * outlives a stage. Immutable: a step returns the next one ({@link CollisionRules}).
 *
 * @param stage where the UAV is in Fig. 2, with what that state keeps
 * @param event the event counter of reference §3.6: situations finished, emergency landings
 * @param ignored the UAV whose situation ended last, ignored for {@code recheckTimeout}
 *     (the reference's {@code prevRiskId} and {@code prevSolvedTime})
 * @param risks where a risk with each UAV was found, by UAV id (the reference's marks)
 * @param pathHiddenAt while the prediction must not be projected onto the mission: the last
 *     waypoint reached when the UAV stopped at its safe spot, until a later one is reached
 *     (reference §3.4 step 3.4, {@code projectPath = 0})
 * @param resumeAskedAt when the last resume was handed over, while no cycle has seen the
 *     copter take it or someone else fly it
 * @param activity whether the machine drives the copter, is on hold or is stopped
 * @param counts what paper Table 4 counts
 */
public record DetectorState(Stage stage, int event, Optional<Ignored> ignored,
        Map<Long, UtmPoint> risks, OptionalInt pathHiddenAt, OptionalLong resumeAskedAt,
        ProtocolActivity activity, Counts counts) {

    /** A UAV that has not flown yet. */
    public static final DetectorState INITIAL = new DetectorState(new Stage.Idle(), 0,
            Optional.empty(), Map.of(), OptionalInt.empty(), OptionalLong.empty(),
            ProtocolActivity.ACTIVE, new Counts(0, 0, 0));

    /** The UAV whose situation ended at {@code since}, not dealt with again for a while. */
    public record Ignored(long uav, long since) {
    }

    /**
     * Risks that stopped the UAV; global timeouts that resumed the mission ("deadlocks
     * avoided", Fig. 2 f, i, j, k) and those that ended in a landing ("deadlock failures").
     * The reference also counts a release by a landing partner as solved; Table 4 does not.
     */
    public record Counts(int risksDetected, int deadlocksSolved, int deadlocksFailed) {
    }

    /** Checks the parts are present and copies the risks. */
    public DetectorState {
        Objects.requireNonNull(stage, "stage");
        Objects.requireNonNull(ignored, "ignored");
        risks = Map.copyOf(risks);
        Objects.requireNonNull(pathHiddenAt, "pathHiddenAt");
        Objects.requireNonNull(resumeAskedAt, "resumeAskedAt");
        Objects.requireNonNull(activity, "activity");
        Objects.requireNonNull(counts, "counts");
    }

    /** Returns this state in {@code next}, the rest unchanged. */
    public DetectorState withStage(Stage next) {
        return new DetectorState(next, event, ignored, risks, pathHiddenAt, resumeAskedAt,
                activity, counts);
    }

    /**
     * Returns what the beacon says and the prediction needs (paper §4.3): the state, the
     * event counter modulo 2^16, the partner, the risk point with it, the safe spot while
     * moving aside, and whether the path may be projected onto the mission.
     */
    public ProtocolStatus status() {
        long partner = stage.partnerId();
        Optional<UtmPoint> risk = partner == Beacon.NO_UAV ? Optional.empty()
                : Optional.ofNullable(risks.get(partner));
        Optional<UtmPoint> spot = stage instanceof Stage.MovingAside m ? Optional.of(m.spot())
                : Optional.empty();
        return new ProtocolStatus(stage.published(), event & 0xFFFF, partner, risk, spot,
                pathHiddenAt.isEmpty());
    }
}
