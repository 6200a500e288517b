package org.mbcap.sim.export;

import java.util.List;
import org.mbcap.beacon.ProtocolState;

/**
 * Colours of the figures and the report, as {@code #rrggbb}.
 *
 * <p>Series and UAVs use the colour-blind-safe palette of Okabe and Ito ("Color Universal
 * Design", 2008; also Wong, "Points of view: Color blindness", Nature Methods 8, 2011), extended
 * for UAVs with the darker colours of Paul Tol's "muted" scheme (SRON/EPS/TN/09-002), yellow
 * left out because it is unreadable on white.
 */
final class Palette {

    /** The Okabe-Ito colours, most distinct first; for chart series. */
    static final List<String> SERIES = List.of("#0072B2", "#D55E00", "#009E73", "#CC79A7",
            "#E69F00", "#56B4E9", "#000000", "#F0E442");

    /** The colours UAV paths cycle through on the map. */
    static final List<String> UAVS = List.of("#0072B2", "#E69F00", "#009E73", "#CC79A7",
            "#56B4E9", "#882255", "#117733", "#332288", "#999933", "#AA4499");

    private Palette() {
    }

    /** Returns the colour of the {@code index}-th series, cycling. */
    static String series(int index) {
        return SERIES.get(Math.floorMod(index, SERIES.size()));
    }

    /** Returns the colour of the {@code index}-th UAV on the map, cycling. */
    static String uav(int index) {
        return UAVS.get(Math.floorMod(index, UAVS.size()));
    }

    /**
     * Returns the colour of a protocol state in the timeline: Normal a quiet grey, so that the
     * time spent resolving risks stands out, and Emergency land the only red-orange.
     */
    static String state(ProtocolState state) {
        return switch (state) {
            case NORMAL -> "#D5D9DE";
            case STAND_STILL -> "#E69F00";
            case MOVING_ASIDE -> "#0072B2";
            case GO_ON_PLEASE -> "#56B4E9";
            case OVERTAKING -> "#009E73";
            case EMERGENCY_LAND -> "#D55E00";
        };
    }

    /** Returns the colour of a marker's symbol; collisions in red, as maps mark danger. */
    static String marker(MarkerKind kind) {
        return switch (kind) {
            case RISK -> "#E69F00";
            case STOP -> "#1F2933";
            case SOFT_COLLISION -> "#E8112D";
            case HARD_COLLISION -> "#A50F15";
            case EMERGENCY_LAND -> "#7B2CBF";
        };
    }
}
