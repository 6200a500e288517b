package org.mbcap.sim.export;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Optional;
import org.mbcap.beacon.ProtocolState;

/**
 * Draws the protocol states of the UAVs over time (paper Fig. 2): one row per UAV, horizontal
 * bars coloured by state, the markers that involve the UAV on its row, a state legend and a
 * time axis in seconds.
 */
final class StateTimeline {

    /** The most rows drawn; for bigger fleets the UAVs that left Normal first are shown. */
    static final int MAX_ROWS = 50;
    /** The most markers drawn on one row. */
    static final int MAX_MARKERS_PER_ROW = 200;

    private static final double WIDTH = 1000;
    private static final double LEFT = 100;
    private static final double RIGHT = 18;
    private static final double TOP = 40;
    private static final double ROW = 20;
    private static final double BAR = 13;
    private static final double BOTTOM = 46;
    private static final String INK = "#1F2933";
    private static final String MUTED = "#52606D";

    private StateTimeline() {
    }

    /**
     * Returns the UAVs to draw, at most {@code maxRows}: first those that ever left Normal, in
     * the order they first did, then the others by id.
     */
    static List<UavTrack> rows(List<UavTrack> tracks, int maxRows) {
        List<UavTrack> sorted = new ArrayList<>(tracks);
        sorted.sort(Comparator.comparingDouble(
                (UavTrack t) -> firstDeparture(t).orElse(Double.POSITIVE_INFINITY))
                .thenComparingLong(UavTrack::id));
        return List.copyOf(sorted.subList(0, Math.min(maxRows, sorted.size())));
    }

    /** Returns when {@code track} first entered a state other than Normal, if it ever did. */
    static Optional<Double> firstDeparture(UavTrack track) {
        for (StateSpan s : track.states()) {
            if (s.state() != ProtocolState.NORMAL) {
                return Optional.of(s.from());
            }
        }
        return Optional.empty();
    }

    /** Returns the time the axis must reach: the last sample or state change [s]. */
    static double endTime(List<UavTrack> tracks) {
        double end = UavTrack.latestSampleTime(tracks);
        for (UavTrack t : tracks) {
            for (StateSpan s : t.states()) {
                end = Math.max(end, s.to());
            }
        }
        return end;
    }

    /** Returns the timeline of {@code rows} up to {@code endTime} as one {@code <svg>}. */
    static String render(List<UavTrack> rows, List<Marker> markers, double endTime) {
        double height = TOP + Math.max(1, rows.size()) * ROW + BOTTOM;
        double end = Math.max(endTime, 1e-3);
        NiceScale time = new NiceScale(0, end, NiceScale.niceStep(end, 11));
        double plotWidth = WIDTH - LEFT - RIGHT;
        double scale = plotWidth / end;
        double bottom = TOP + Math.max(1, rows.size()) * ROW;

        SvgMarkup svg = new SvgMarkup(32 * 1024);
        svg.openSvg(WIDTH, height, "timeline", "Protocol states over time").newline();
        legend(svg);
        svg.open("g", "class", "stripes", "fill", "#F5F7FA");
        for (int i = 1; i < rows.size(); i += 2) {
            svg.leaf("rect", "x", "0", "y", SvgMarkup.num(TOP + i * ROW),
                    "width", SvgMarkup.num(WIDTH), "height", SvgMarkup.num(ROW));
        }
        svg.close("g").newline();
        svg.open("g", "class", "grid", "stroke", "#E4E7EB", "shape-rendering", "crispEdges");
        for (double t : time.ticks()) {
            String x = SvgMarkup.num(LEFT + t * scale);
            svg.leaf("line", "x1", x, "x2", x, "y1", SvgMarkup.num(TOP - 4),
                    "y2", SvgMarkup.num(bottom));
        }
        svg.close("g").newline();
        for (int i = 0; i < rows.size(); i++) {
            row(svg, rows.get(i), markers, TOP + i * ROW, scale);
        }
        if (rows.isEmpty()) {
            svg.text("text", "No UAVs", "x", SvgMarkup.num(LEFT + plotWidth / 2),
                    "y", SvgMarkup.num(TOP + ROW / 2), "dy", "0.35em", "text-anchor", "middle",
                    "fill", MUTED, "font-size", "12");
        }
        axis(svg, time, scale, bottom);
        return svg.close("svg").newline().toString();
    }

    private static void legend(SvgMarkup svg) {
        svg.open("g", "class", "legend", "font-size", "12", "fill", INK);
        double x = LEFT;
        for (ProtocolState state : ProtocolState.values()) {
            svg.open("g", "class", "legend-item");
            svg.leaf("rect", "x", SvgMarkup.num(x), "y", "10", "width", "14", "height", "12",
                    "rx", "2", "fill", Palette.state(state));
            svg.text("text", state.label(), "x", SvgMarkup.num(x + 20), "y", "16",
                    "dy", "0.35em");
            svg.close("g");
            x += 20 + state.label().length() * 6.6 + 22;
        }
        svg.close("g").newline();
    }

    private static void row(SvgMarkup svg, UavTrack track, List<Marker> markers, double y,
            double scale) {
        double barTop = y + (ROW - BAR) / 2;
        svg.open("g", "class", "row", "data-uav", Long.toString(track.id()));
        svg.text("text", track.label(), "x", SvgMarkup.num(LEFT - 10),
                "y", SvgMarkup.num(y + ROW / 2), "dy", "0.35em", "text-anchor", "end",
                "font-size", "11.5", "fill", INK);
        for (StateSpan span : merged(track.states())) {
            double x = LEFT + span.from() * scale;
            double w = span.duration() * scale;
            if (span.state() != ProtocolState.NORMAL) {
                w = Math.max(w, 1.5);
            }
            svg.open("rect", "class", "span", "x", SvgMarkup.num(x), "y", SvgMarkup.num(barTop),
                    "width", SvgMarkup.num(w), "height", SvgMarkup.num(BAR),
                    "fill", Palette.state(span.state()));
            svg.title(track.label() + ": " + span.state().label() + ", "
                    + Decimals.fixed(span.from(), 2) + " s to " + Decimals.fixed(span.to(), 2)
                    + " s (" + Decimals.fixed(span.duration(), 2) + " s)");
            svg.close("rect");
        }
        int drawn = 0;
        for (Marker m : markers) {
            if (drawn < MAX_MARKERS_PER_ROW && m.uavs().contains(track.id())) {
                svg.open("g", "class", "marker " + RunMapSvg.cssName(m.kind()));
                svg.title(m.describe());
                RunMapSvg.symbol(svg, m.kind(), LEFT + m.t() * scale, y + ROW / 2, 4.2);
                svg.close("g");
                drawn++;
            }
        }
        svg.close("g").newline();
    }

    /** Joins consecutive spans of one state that touch, so a bar is one rectangle. */
    static List<StateSpan> merged(List<StateSpan> spans) {
        List<StateSpan> out = new ArrayList<>(spans.size());
        for (StateSpan s : spans) {
            if (!out.isEmpty()) {
                StateSpan last = out.get(out.size() - 1);
                if (last.state() == s.state() && s.from() - last.to() <= 1e-6) {
                    out.set(out.size() - 1, new StateSpan(last.from(),
                            Math.max(last.to(), s.to()), s.state()));
                    continue;
                }
            }
            out.add(s);
        }
        return out;
    }

    private static void axis(SvgMarkup svg, NiceScale time, double scale, double bottom) {
        svg.leaf("line", "class", "axis", "x1", SvgMarkup.num(LEFT),
                "x2", SvgMarkup.num(WIDTH - RIGHT), "y1", SvgMarkup.num(bottom + 0.5),
                "y2", SvgMarkup.num(bottom + 0.5), "stroke", "#9AA5B1");
        svg.open("g", "class", "ticks", "font-size", "11", "fill", MUTED);
        for (double t : time.ticks()) {
            double x = LEFT + t * scale;
            svg.leaf("line", "x1", SvgMarkup.num(x), "x2", SvgMarkup.num(x),
                    "y1", SvgMarkup.num(bottom), "y2", SvgMarkup.num(bottom + 5),
                    "stroke", "#9AA5B1");
            svg.text("text", time.label(t), "x", SvgMarkup.num(x),
                    "y", SvgMarkup.num(bottom + 18), "text-anchor", "middle");
        }
        svg.close("g");
        svg.text("text", "Time since the run start (s)",
                "x", SvgMarkup.num(LEFT + (WIDTH - LEFT - RIGHT) / 2),
                "y", SvgMarkup.num(bottom + 38), "text-anchor", "middle", "font-size", "12",
                "fill", INK).newline();
    }
}
