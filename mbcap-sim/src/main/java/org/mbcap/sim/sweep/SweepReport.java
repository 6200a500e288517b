package org.mbcap.sim.sweep;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.mbcap.sim.export.PlotPoint;
import org.mbcap.sim.export.SeriesStyle;
import org.mbcap.sim.export.SvgPlot;
import org.mbcap.sim.paper.Csv;
import org.mbcap.sim.paper.Markdown;
import org.mbcap.sim.study.StudyResults;

/**
 * Writes a sweep's outputs from its runs' results: {@code sweep.csv} (one row a run: the grid
 * point, the seed and the fleet's numbers), {@code sweep.md} (a row a grid point, over its
 * seeds) and {@code sweep.svg} (the smallest separation along the first numeric axis, a line
 * for each combination of the other axes).
 */
final class SweepReport {

    private static final String COLUMNS = "seed,uavs,finished,collisions_soft,"
            + "collisions_hard,min_separation_m,risks_detected,deadlocks_solved,"
            + "deadlocks_failed,emergency_landings,mean_flight_time_s,mean_path_length_m,"
            + "simulated_s";

    private SweepReport() {
    }

    /** Writes the files into {@code out}; returns sweep.md. */
    static Path write(Sweep sweep, StudyResults results, Path out) throws IOException {
        Files.createDirectories(out);
        StringBuilder header = new StringBuilder("run");
        sweep.axes().forEach(a -> header.append(',').append(a.field()));
        Csv csv = new Csv(header + "," + COLUMNS);
        List<List<String>> rows = new ArrayList<>();
        Map<String, List<PlotPoint>> lines = new LinkedHashMap<>();
        int numeric = numericAxis(sweep);
        for (int p = 0; p < sweep.points().size(); p++) {
            Sweep.Point point = sweep.points().get(p);
            long soft = 0;
            long hard = 0;
            double min = Double.POSITIVE_INFINITY;
            double risks = 0;
            long failures = 0;
            double flight = 0;
            int flights = 0;
            for (long seed : sweep.seeds()) {
                String id = SweepStudy.id(point, seed);
                JsonNode r = results.result(id);
                JsonNode f = r.get("fleet");
                List<Object> cells = new ArrayList<>();
                cells.add(id.contains(",") ? quote(id) : id);
                point.values().forEach(v -> cells.add(csvValue(v)));
                cells.add(seed);
                cells.add(f.get("uavs").asLong());
                cells.add(f.get("finished").asLong());
                cells.add(f.get("softCollisions").asLong());
                cells.add(f.get("hardCollisions").asLong());
                cells.add(number(f.get("minSeparation")));
                cells.add(f.get("risksDetected").asLong());
                cells.add(f.get("deadlocksSolved").asLong());
                cells.add(f.get("deadlocksFailed").asLong());
                cells.add(f.get("emergencyLandings").asLong());
                cells.add(number(r.get("meanFlightTime")));
                cells.add(number(r.get("meanPathLength")));
                cells.add(number(f.get("simulatedSeconds")));
                csv.row(cells.toArray());
                soft += f.get("softCollisions").asLong();
                hard += f.get("hardCollisions").asLong();
                if (f.get("minSeparation").isNumber()) {
                    min = Math.min(min, f.get("minSeparation").asDouble());
                }
                risks += f.get("risksDetected").asDouble() / sweep.seeds().size();
                failures += f.get("deadlocksFailed").asLong();
                if (r.get("meanFlightTime").isNumber()) {
                    flight += r.get("meanFlightTime").asDouble();
                    flights++;
                }
            }
            List<String> row = new ArrayList<>();
            point.values().forEach(v -> row.add(mdValue(v)));
            row.add(Integer.toString(sweep.seeds().size()));
            row.add(soft + " / " + hard);
            row.add(Double.isFinite(min) ? Markdown.num(min, 1) : "-");
            row.add(Markdown.num(risks, 1));
            row.add(Long.toString(failures));
            row.add(flights == 0 ? "-" : Markdown.num(flight / flights, 1));
            rows.add(row);
            if (Double.isFinite(min)) {
                double x = numeric < 0 ? p + 1 : point.values().get(numeric).asDouble();
                lines.computeIfAbsent(lineName(sweep, point, numeric), k -> new ArrayList<>())
                        .add(new PlotPoint(x, min));
            }
        }
        Files.writeString(out.resolve("sweep.csv"), csv.toString(), StandardCharsets.UTF_8);
        Files.writeString(out.resolve("sweep.svg"), plot(sweep, numeric, lines),
                StandardCharsets.UTF_8);
        Path md = out.resolve("sweep.md");
        Files.writeString(md, markdown(sweep, results, rows), StandardCharsets.UTF_8);
        return md;
    }

    private static String markdown(Sweep sweep, StudyResults results, List<List<String>> rows) {
        Markdown md = new Markdown();
        md.paragraph("# Sweep " + sweep.name());
        if (!sweep.description().isEmpty()) {
            md.paragraph(sweep.description());
        }
        List<String> grid = new ArrayList<>();
        for (Sweep.Axis a : sweep.axes()) {
            grid.add("`" + a.field() + "`: " + String.join(", ", a.values().stream()
                    .map(SweepReport::mdValue).toList()));
        }
        md.paragraph(String.format(Locale.ROOT, "`sweep %s` on scenario `%s`: %d grid "
                + "point(s) x %d seed(s) = %d runs, %.0f s of flight simulated.",
                sweep.file().getFileName(), sweep.scenarioFile().getFileName(),
                sweep.points().size(), sweep.seeds().size(), results.runs(),
                results.simulatedSeconds()));
        List<String> bullets = new ArrayList<>(grid);
        bullets.add("seeds: " + String.join(", ", sweep.seeds().stream().map(String::valueOf)
                .toList()));
        md.bullets(bullets);
        List<String> header = new ArrayList<>();
        sweep.axes().forEach(a -> header.add(a.field()));
        header.addAll(List.of("runs", "collisions soft / hard", "min separation (m)",
                "risks detected (mean)", "deadlock failures", "mean flight time (s)"));
        md.table(header, rows);
        md.figure("sweep.svg", "smallest separation");
        md.paragraph("Collisions are summed and the smallest separation is the smallest over "
                + "the seeds of a grid point; every run's numbers are in sweep.csv.");
        return md.toString();
    }

    private static String plot(Sweep sweep, int numeric, Map<String, List<PlotPoint>> lines) {
        String x = numeric < 0 ? "grid point" : sweep.axes().get(numeric).field();
        SvgPlot.Builder plot = SvgPlot.builder("Sweep " + sweep.name() + ": smallest "
                + "separation").xAxis(x, "").yAxis("Minimum separation", "m").yFromZero();
        lines.forEach((name, pts) -> plot.series(name, SeriesStyle.LINE_AND_MARKERS, pts));
        double lo = lines.values().stream().flatMap(List::stream).mapToDouble(PlotPoint::x)
                .min().orElse(0);
        double hi = lines.values().stream().flatMap(List::stream).mapToDouble(PlotPoint::x)
                .max().orElse(1);
        plot.series("hard collision (4 m)", SeriesStyle.DASHED_LINE, List.of(
                new PlotPoint(lo, 4), new PlotPoint(hi == lo ? lo + 1 : hi, 4)));
        return plot.build().toSvg();
    }

    /** Returns the first axis whose values are all numbers, or -1. */
    private static int numericAxis(Sweep sweep) {
        for (int i = 0; i < sweep.axes().size(); i++) {
            if (sweep.axes().get(i).values().stream().allMatch(JsonNode::isNumber)) {
                return i;
            }
        }
        return -1;
    }

    private static String lineName(Sweep sweep, Sweep.Point p, int numeric) {
        List<String> parts = new ArrayList<>();
        for (int i = 0; i < sweep.axes().size(); i++) {
            if (i != numeric) {
                parts.add(sweep.axes().get(i).field() + " " + mdValue(p.values().get(i)));
            }
        }
        return parts.isEmpty() ? "min separation" : String.join(", ", parts);
    }

    private static Object number(JsonNode v) {
        if (v == null || !v.isNumber()) {
            return "";
        }
        return v.isIntegralNumber() ? (Object) v.asLong() : (Object) v.asDouble();
    }

    private static String csvValue(JsonNode v) {
        String text = v.isTextual() ? v.asText() : v.toString();
        return text.contains(",") || text.contains("\"") || text.contains("\n") ? quote(text)
                : text;
    }

    private static String mdValue(JsonNode v) {
        return (v.isTextual() ? v.asText() : v.toString()).replace("|", "\\|");
    }

    private static String quote(String text) {
        return "\"" + text.replace("\"", "\"\"") + "\"";
    }
}
