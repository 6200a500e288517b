package org.mbcap.sim.export;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;

/**
 * What the HTML report shows about one run.
 *
 * @param title the heading, for example the scenario name
 * @param summary key facts in display order (seed, protocol, wall time, ...)
 * @param uavs the UAVs, in legend and colour order
 * @param markers the point events
 * @param tables the metrics tables
 * @param figures extra charts, shown after the tables
 * @param geo where the run's UTM plane lies on the globe, so the map reads in latitude and
 *     longitude; empty for a plane of its own
 */
public record RunReport(String title, Map<String, String> summary, List<UavTrack> uavs,
        List<Marker> markers, List<Table> tables, List<SvgPlot> figures,
        Optional<GeoReference> geo) {

    /** Copies everything, keeping the summary's iteration order. */
    public RunReport {
        Objects.requireNonNull(title, "title");
        Map<String, String> ordered = new LinkedHashMap<>();
        summary.forEach((k, v) -> ordered.put(Objects.requireNonNull(k, "summary key"),
                Objects.requireNonNull(v, "summary value")));
        summary = Collections.unmodifiableMap(ordered);
        uavs = List.copyOf(uavs);
        markers = List.copyOf(markers);
        tables = List.copyOf(tables);
        figures = List.copyOf(figures);
        Objects.requireNonNull(geo, "geo");
    }

    /** A report whose map is in plane metres. */
    public RunReport(String title, Map<String, String> summary, List<UavTrack> uavs,
            List<Marker> markers, List<Table> tables, List<SvgPlot> figures) {
        this(title, summary, uavs, markers, tables, figures, Optional.empty());
    }
}
