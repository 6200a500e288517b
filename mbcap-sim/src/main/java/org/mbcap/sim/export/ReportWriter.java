package org.mbcap.sim.export;

import java.io.IOException;
import java.nio.file.Path;
import java.util.EnumMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.regex.Pattern;
import org.mbcap.log.AtomicFiles;

/**
 * Writes {@code report.html}: one self-contained file (inline CSS and SVG, no scripts, no
 * external resources) with the run's summary, a map ({@link RunMapSvg}), the protocol-state
 * timeline ({@link StateTimeline}), the metrics tables and any extra figures.
 *
 * <p>The file is well-formed XML as well as HTML5 (XHTML syntax), so tools can parse it with
 * any XML parser. Hovering a path, bar or marker shows what it is.
 */
public final class ReportWriter {

    /** The most UAVs named in the map legend; colours repeat beyond {@link Palette#UAVS}. */
    static final int MAX_LEGEND_UAVS = 40;

    private static final Pattern NUMBER =
            Pattern.compile("[-+\u2212]?(\\d+([.,]\\d+)?|[.,]\\d+)( ?%)?");

    /**
     * The style sheet. HTML reads {@code <style>} as raw text, XML parses it, so it must hold
     * nothing either would read differently: no {@code & < "}.
     */
    private static final String CSS = """
            :root { --ink: #1f2933; --muted: #616e7c; --line: #e4e7eb; --bg: #f3f5f8; }
            * { box-sizing: border-box; }
            body { margin: 0; background: var(--bg); color: var(--ink);
              font: 14px/1.45 system-ui, -apple-system, Segoe UI, Roboto,
                Helvetica Neue, Arial, sans-serif; }
            .wrap { max-width: 1200px; margin: 0 auto; padding-left: 28px;
              padding-right: 28px; }
            header.top { background: #102a43; color: #f0f4f8; padding: 26px 0 22px; }
            header .eyebrow { margin: 0; font-size: 11px; letter-spacing: .12em;
              text-transform: uppercase; color: #9fb3c8; }
            header h1 { margin: 4px 0 6px; font-size: 24px; font-weight: 650; }
            header .facts { margin: 0; color: #bcccdc; font-size: 13.5px; }
            main { padding-top: 22px; padding-bottom: 12px; }
            .card { background: #fff; border: 1px solid var(--line); border-radius: 8px;
              padding: 18px 22px 20px; margin-bottom: 20px;
              box-shadow: 0 1px 2px rgba(16, 42, 67, .05); }
            h2 { font-size: 16px; margin: 0 0 2px; font-weight: 650; }
            h3 { font-size: 12.5px; margin: 0 0 8px; font-weight: 650; color: var(--muted); }
            p.note { color: var(--muted); margin: 0 0 14px; font-size: 13px; }
            dl.summary { display: flex; flex-wrap: wrap; gap: 1px; margin: 10px 0 0;
              background: var(--line); border: 1px solid var(--line); border-radius: 6px;
              overflow: hidden; }
            dl.summary div { flex: 1 1 180px; background: #fff; padding: 9px 14px; }
            dl.summary dt { font-size: 11px; letter-spacing: .05em; text-transform: uppercase;
              color: var(--muted); }
            dl.summary dd { margin: 2px 0 0; font-size: 15px; font-weight: 600;
              font-variant-numeric: tabular-nums; overflow-wrap: anywhere; }
            svg.map, svg.timeline, svg.plot { display: block; width: 100%; height: auto; }
            .legend { display: flex; flex-wrap: wrap; gap: 18px 40px; margin-top: 14px;
              padding-top: 14px; border-top: 1px solid var(--line); }
            .legend ul { list-style: none; margin: 0; padding: 0; display: flex;
              flex-wrap: wrap; gap: 6px 18px; }
            .legend li { display: flex; align-items: center; gap: 7px; font-size: 12.5px; }
            .legend li svg { flex: none; }
            .legend .uavs { flex: 1 1 520px; }
            .legend .symbols { flex: 1 1 380px; }
            .legend p.note { margin: 8px 0 0; }
            .tables { display: grid; gap: 22px; }
            table { border-collapse: collapse; width: 100%; font-variant-numeric: tabular-nums; }
            caption { text-align: left; font-weight: 650; padding: 0 0 8px; }
            th, td { padding: 6px 12px; border-bottom: 1px solid var(--line); text-align: left; }
            th { font-size: 12px; color: var(--muted); font-weight: 600; background: #f8fafc;
              border-top: 1px solid var(--line); }
            th.num, td.num { text-align: right; }
            tbody tr:hover { background: #f8fafc; }
            .figures { display: grid; grid-template-columns: repeat(auto-fill,
              minmax(460px, 1fr)); gap: 20px; }
            figure { margin: 0; }
            footer { color: var(--muted); font-size: 12px; padding-bottom: 28px; }
            """;

    private ReportWriter() {
    }

    /** Writes the report to {@code file}, UTF-8, replacing it. */
    public static void write(RunReport report, Path file) throws IOException {
        AtomicFiles.writeText(file, out -> {
            out.write(render(report));
        });
    }

    /** Returns the whole report document. */
    public static String render(RunReport report) {
        SvgMarkup html = new SvgMarkup(256 * 1024);
        html.raw("<!DOCTYPE html>\n");
        html.open("html", "xmlns", "http://www.w3.org/1999/xhtml", "lang", "en").newline();
        html.open("head").leaf("meta", "charset", "utf-8")
                .leaf("meta", "name", "viewport", "content", "width=device-width, initial-scale=1")
                .leaf("meta", "name", "generator", "content", "mbcap")
                .text("title", report.title()).newline()
                .open("style").raw(CSS).close("style").close("head").newline();
        html.open("body").newline();
        header(html, report);
        html.open("main", "class", "wrap").newline();
        if (!report.summary().isEmpty()) {
            summary(html, report.summary());
        }
        map(html, report);
        timeline(html, report);
        if (!report.tables().isEmpty()) {
            tables(html, report.tables());
        }
        if (!report.figures().isEmpty()) {
            figures(html, report.figures());
        }
        html.close("main").newline();
        html.open("footer", "class", "wrap")
                .text("p", "Generated by mbcap. One self-contained file: no scripts, no"
                        + " external resources; hover a path, bar or symbol for details.")
                .close("footer").newline();
        return html.close("body").newline().close("html").newline().toString();
    }

    private static void header(SvgMarkup html, RunReport report) {
        double end = StateTimeline.endTime(report.uavs());
        StringBuilder facts = new StringBuilder();
        facts.append(count(report.uavs().size(), "UAV", "UAVs")).append(" \u00b7 ")
                .append(Decimals.fixed(end, 1)).append(" s simulated");
        Map<MarkerKind, Integer> counts = markerCounts(report.markers());
        for (MarkerKind kind : MarkerKind.values()) {
            int n = counts.getOrDefault(kind, 0);
            if (n > 0) {
                facts.append(" \u00b7 ").append(n).append(' ')
                        .append(kind.label().toLowerCase(Locale.ROOT))
                        .append(n == 1 ? "" : "s");
            }
        }
        html.open("header", "class", "top").open("div", "class", "wrap")
                .text("p", "mbcap simulation report", "class", "eyebrow")
                .text("h1", report.title())
                .text("p", facts.toString(), "class", "facts")
                .close("div").close("header").newline();
    }

    private static void summary(SvgMarkup html, Map<String, String> summary) {
        html.open("section", "class", "card", "id", "summary").text("h2", "Run");
        html.open("dl", "class", "summary");
        summary.forEach((k, v) -> html.open("div").text("dt", k).text("dd", v).close("div"));
        html.close("dl").close("section").newline();
    }

    private static void map(SvgMarkup html, RunReport report) {
        html.open("section", "class", "card", "id", "map").text("h2", "Map").newline();
        html.text("p", report.geo().map(g -> "Latitude and longitude on the " + g.projection()
                + " grid, the same scale on both axes.").orElse("Plane metres, the same scale"
                + " on both axes.") + " Missions dotted, flown paths solid; a dot marks where"
                + " each UAV started and an arrowhead where it ended.", "class", "note");
        html.raw(RunMapSvg.render(report.uavs(), report.markers(), report.geo()));
        html.open("div", "class", "legend");
        html.open("div", "class", "uavs").text("h3", "UAVs").open("ul", "class", "uav-legend");
        int shown = Math.min(MAX_LEGEND_UAVS, report.uavs().size());
        for (int i = 0; i < shown; i++) {
            html.open("li");
            swatch(html, "line", Palette.uav(i));
            html.raw(XmlText.escape(report.uavs().get(i).label())).close("li");
        }
        html.close("ul");
        if (shown < report.uavs().size()) {
            html.text("p", "and " + (report.uavs().size() - shown) + " more; colours repeat"
                    + " every " + Palette.UAVS.size() + " UAVs.", "class", "note");
        }
        html.close("div");
        html.open("div", "class", "symbols").text("h3", "Symbols")
                .open("ul", "class", "symbol-legend");
        legendItem(html, "planned", "Mission (planned path)");
        legendItem(html, "flown", "Flown path");
        legendItem(html, "start", "Start");
        Map<MarkerKind, Integer> counts = markerCounts(report.markers());
        for (MarkerKind kind : MarkerKind.values()) {
            html.open("li");
            html.open("svg", "xmlns", SvgMarkup.SVG_NAMESPACE, "width", "18", "height", "18",
                    "viewBox", "0 0 18 18", "aria-hidden", "true");
            RunMapSvg.symbol(html, kind, 9, 9, 5);
            html.close("svg");
            html.raw(XmlText.escape(kind.label() + " (" + counts.getOrDefault(kind, 0) + ")"))
                    .close("li");
        }
        html.close("ul");
        if (report.markers().size() > RunMapSvg.MAX_MARKERS) {
            html.text("p", "The map shows the " + RunMapSvg.MAX_MARKERS + " most severe of "
                    + report.markers().size() + " markers.", "class", "note");
        }
        html.close("div").close("div").close("section").newline();
    }

    private static void legendItem(SvgMarkup html, String kind, String label) {
        html.open("li");
        swatch(html, kind, "#52606D");
        html.raw(XmlText.escape(label)).close("li");
    }

    /** Draws a small key: a solid or dotted line, or a start dot. */
    private static void swatch(SvgMarkup html, String kind, String colour) {
        html.open("svg", "xmlns", SvgMarkup.SVG_NAMESPACE, "width", "28", "height", "12",
                "viewBox", "0 0 28 12", "aria-hidden", "true");
        switch (kind) {
            case "planned" -> html.leaf("line", "x1", "2", "y1", "6", "x2", "26", "y2", "6",
                    "stroke", colour, "stroke-width", "2", "stroke-dasharray", "0.2 4.5",
                    "stroke-linecap", "round");
            case "start" -> html.leaf("circle", "cx", "14", "cy", "6", "r", "4.5",
                    "fill", colour, "stroke", "#FFFFFF", "stroke-width", "1.5");
            default -> html.leaf("line", "x1", "1", "y1", "6", "x2", "27", "y2", "6",
                    "stroke", colour, "stroke-width", "3", "stroke-linecap", "round");
        }
        html.close("svg");
    }

    private static void timeline(SvgMarkup html, RunReport report) {
        List<UavTrack> rows = StateTimeline.rows(report.uavs(), StateTimeline.MAX_ROWS);
        int left = 0;
        for (UavTrack t : report.uavs()) {
            if (StateTimeline.firstDeparture(t).isPresent()) {
                left++;
            }
        }
        String note;
        if (rows.size() < report.uavs().size()) {
            note = "Showing " + rows.size() + " of " + report.uavs().size() + " UAVs: the "
                    + Math.min(left, rows.size()) + " that left Normal first, in the order they"
                    + " did" + (left < rows.size() ? ", then the others by id." : ".")
                    + " " + count(left, "UAV", "UAVs") + " left Normal in all.";
        } else {
            note = count(left, "UAV", "UAVs") + " of " + report.uavs().size()
                    + " left Normal; those come first, in the order they did.";
        }
        html.open("section", "class", "card", "id", "states").text("h2", "Protocol states")
                .text("p", note, "class", "note").newline();
        html.raw(StateTimeline.render(rows, report.markers(),
                StateTimeline.endTime(report.uavs())));
        html.close("section").newline();
    }

    private static void tables(SvgMarkup html, List<Table> tables) {
        html.open("section", "class", "card", "id", "metrics").text("h2", "Metrics")
                .open("div", "class", "tables").newline();
        for (Table table : tables) {
            boolean[] numeric = numericColumns(table);
            html.open("table").text("caption", table.title()).open("thead").open("tr");
            for (int c = 0; c < table.header().size(); c++) {
                html.text("th", table.header().get(c), numericClass(numeric[c]));
            }
            html.close("tr").close("thead").open("tbody");
            for (List<String> row : table.rows()) {
                html.open("tr");
                for (int c = 0; c < row.size(); c++) {
                    html.text("td", row.get(c), numericClass(numeric[c]));
                }
                html.close("tr");
            }
            html.close("tbody").close("table").newline();
        }
        html.close("div").close("section").newline();
    }

    private static String[] numericClass(boolean numeric) {
        return numeric ? new String[] {"class", "num"} : new String[0];
    }

    /** Tells per column whether every non-empty cell is a number, to right-align it. */
    private static boolean[] numericColumns(Table table) {
        boolean[] numeric = new boolean[table.header().size()];
        for (int c = 0; c < numeric.length; c++) {
            boolean any = false;
            boolean all = true;
            for (List<String> row : table.rows()) {
                String cell = row.get(c).strip();
                if (!cell.isEmpty()) {
                    any = true;
                    all &= NUMBER.matcher(cell).matches();
                }
            }
            numeric[c] = any && all;
        }
        return numeric;
    }

    private static void figures(SvgMarkup html, List<SvgPlot> figures) {
        html.open("section", "class", "card", "id", "figures").text("h2", "Figures")
                .open("div", "class", "figures").newline();
        for (SvgPlot plot : figures) {
            html.open("figure").raw(plot.toSvg()).close("figure").newline();
        }
        html.close("div").close("section").newline();
    }

    private static Map<MarkerKind, Integer> markerCounts(List<Marker> markers) {
        Map<MarkerKind, Integer> counts = new EnumMap<>(MarkerKind.class);
        for (Marker m : markers) {
            counts.merge(m.kind(), 1, Integer::sum);
        }
        return counts;
    }

    private static String count(int n, String one, String many) {
        return n + " " + (n == 1 ? one : many);
    }
}
