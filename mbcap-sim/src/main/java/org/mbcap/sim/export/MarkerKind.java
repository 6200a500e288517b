package org.mbcap.sim.export;

import java.util.Locale;

/** The events of a run worth pointing at on a map, most severe last. */
public enum MarkerKind {
    /** A collision risk detected (paper §4.4). */
    RISK("Risk"),
    /** A UAV braking to stand still because of a risk (Fig. 2, transitions a, b). */
    STOP("Stop"),
    /** Two UAVs closer than the soft threshold, 5 m (paper Table 4). */
    SOFT_COLLISION("Soft collision"),
    /** Two UAVs closer than the hard threshold, 4 m (paper Table 4). */
    HARD_COLLISION("Hard collision"),
    /** A UAV landing because the protocol gave up (Fig. 2, EMERGENCY_LAND). */
    EMERGENCY_LAND("Emergency landing");

    private final String label;

    MarkerKind(String label) {
        this.label = label;
    }

    /** Returns the name shown in legends and tooltips. */
    public String label() {
        return label;
    }

    /** Returns the kind as an identifier for styles, for example {@code soft-collision}. */
    String slug() {
        return name().toLowerCase(Locale.ROOT).replace('_', '-');
    }
}
