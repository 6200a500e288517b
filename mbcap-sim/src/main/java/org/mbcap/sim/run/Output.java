package org.mbcap.sim.run;

import java.util.EnumSet;
import java.util.Locale;
import java.util.Optional;
import java.util.Set;

/**
 * The files a run may write besides run.json, metrics.json and events.jsonl, which it always
 * writes: what {@code run --outputs} chooses from.
 */
public enum Output {
    /** report.html: summary, map, timeline and tables, one self-contained page. */
    REPORT("report"),
    /** NAME.kmz: planned and flown paths and events for Google Earth. */
    KMZ("kmz"),
    /** NAME.geojson: the same as GeoJSON (RFC 7946). */
    GEOJSON("geojson"),
    /** paths/ID_path.csv: each UAV's flown path, the reference's columns. */
    PATHS("paths"),
    /** mobility/: NS-2 and OMNeT++ BonnMotion traces for network simulators. */
    MOBILITY("mobility"),
    /** beacons/: each beacon built and its prediction error (small fleets record them). */
    BEACONS("beacons");

    /** From this many UAVs the default leaves out the per-UAV files. */
    public static final int LARGE_FLEET = 50;

    private final String key;

    Output(String key) {
        this.key = key;
    }

    /** Returns the name {@code --outputs} takes. */
    public String key() {
        return key;
    }

    /**
     * Returns what a run of {@code uavs} UAVs writes unless told: the report, the KMZ, the
     * GeoJSON, the paths and the beacons; from {@link #LARGE_FLEET} UAVs the report and the KMZ
     * only. The mobility traces are asked for: they are the largest (70 % of 169 MB at 25
     * UAVs) and only network simulators read them.
     */
    public static Set<Output> defaults(int uavs) {
        return uavs >= LARGE_FLEET ? EnumSet.of(REPORT, KMZ)
                : EnumSet.of(REPORT, KMZ, GEOJSON, PATHS, BEACONS);
    }

    /**
     * Reads {@code --outputs}: a comma-separated list of {@link #key()}s, {@code all} or
     * {@code none}.
     *
     * @throws IllegalArgumentException naming the unknown entry and the known ones
     */
    public static Set<Output> parse(String text) {
        Set<Output> out = EnumSet.noneOf(Output.class);
        for (String part : text.split(",")) {
            String key = part.trim().toLowerCase(Locale.ROOT);
            if (key.equals("all")) {
                out.addAll(EnumSet.allOf(Output.class));
            } else if (!key.equals("none")) {
                out.add(byKey(key).orElseThrow(() -> new IllegalArgumentException(
                        "--outputs: unknown output '" + part.trim() + "'; choose from "
                                + names() + ", all, none")));
            }
        }
        return out;
    }

    /** Returns the keys, comma-separated, in order. */
    public static String names() {
        StringBuilder b = new StringBuilder();
        for (Output o : values()) {
            b.append(b.length() == 0 ? "" : ", ").append(o.key);
        }
        return b.toString();
    }

    private static Optional<Output> byKey(String key) {
        for (Output o : values()) {
            if (o.key.equals(key)) {
                return Optional.of(o);
            }
        }
        return Optional.empty();
    }
}
