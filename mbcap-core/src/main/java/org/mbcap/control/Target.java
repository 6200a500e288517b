package org.mbcap.control;

/**
 * Whom a command is for: one UAV, or every UAV that hears it.
 *
 * @param all whether every UAV is meant
 * @param uavId the UAV meant, when not {@code all} (0 otherwise)
 */
public record Target(boolean all, long uavId) {

    /** Checks that "all" carries no id. */
    public Target {
        if (all && uavId != 0) {
            throw new IllegalArgumentException("a command for all UAVs names no id");
        }
    }

    /** Returns the target "every UAV". */
    public static Target everyUav() {
        return new Target(true, 0);
    }

    /** Returns the target "UAV {@code id} only". */
    public static Target uav(long id) {
        return new Target(false, id);
    }

    /** Tells whether UAV {@code id} is meant. */
    public boolean includes(long id) {
        return all || uavId == id;
    }

    @Override
    public String toString() {
        return all ? "all" : "UAV " + uavId;
    }
}
