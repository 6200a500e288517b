package org.mbcap.protocol;

/**
 * The rules MBCAP-e+ adds to MBCAP-e (issue 20, docs/mbcap-e-plus.md), each switched on on its
 * own. {@link #PAPER} has every rule off: MBCAP-e and MBCAP-i run the paper's Fig. 2 exactly.
 *
 * @param watchAll an overtaking UAV keeps checking every UAV but its partner, stopped ones
 *     included, and stops for the first it would meet (the paper checks none while overtaking)
 * @param stoppedIsObstacle a UAV that publishes Normal but deals with another (it is braking
 *     for it) is checked without the time window: where it predicted itself to be is where it
 *     may stand, not where it will have gone
 * @param signalForMe a UAV in Go on please resumes only when its partner's event went up from
 *     overtaking it, or when its partner is back in Normal, dealing with no one, moving away
 *     and farther than the overtaken distance (not when it finished with a third UAV)
 * @param avoidLanding a landing UAV's current position is a risk while it is within the
 *     landing clearance below the own points, and a UAV stopped for it waits instead of
 *     resuming (the paper disables risk detection against landing UAVs)
 * @param reacquire a partner whose beacons expired is followed again as soon as it is heard
 *     (the paper forgets it for good)
 * @param landingClearance how far below (or above) a landing UAV must be to no longer count
 *     [m]; used by {@code avoidLanding}
 * @param beaconJitter each beacon goes out up to this much before or after its period [s],
 *     uniformly (0: strictly periodic, as the paper's), so two UAVs whose frames collide at
 *     a hidden receiver do not collide again at every period
 */
public record PlusRules(boolean watchAll, boolean stoppedIsObstacle, boolean signalForMe,
        boolean avoidLanding, boolean reacquire, double landingClearance,
        double beaconJitter) {

    /** Every rule off: the paper's protocol. */
    public static final PlusRules PAPER = new PlusRules(false, false, false, false, false,
            15.0, 0.0);

    /** Every rule on: MBCAP-e+. */
    public static final PlusRules ALL = new PlusRules(true, true, true, true, true, 15.0,
            0.02);

    /** Checks the clearance and the jitter. */
    public PlusRules {
        if (!(Double.isFinite(landingClearance) && landingClearance > 0)) {
            throw new IllegalArgumentException("plus.landingClearance must be > 0, was "
                    + landingClearance);
        }
        if (!(Double.isFinite(beaconJitter) && beaconJitter >= 0)) {
            throw new IllegalArgumentException("plus.beaconJitter must be >= 0, was "
                    + beaconJitter);
        }
    }

    /** Tells whether any rule is on. */
    public boolean any() {
        return watchAll || stoppedIsObstacle || signalForMe || avoidLanding || reacquire
                || beaconJitter > 0;
    }
}
