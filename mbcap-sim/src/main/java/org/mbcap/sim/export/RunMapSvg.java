package org.mbcap.sim.export;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmPoint;

/**
 * Draws the map of a run in UTM metres with equal scales on both axes: a light grid labelled in
 * longitude and latitude (where each grid line crosses the middle of the map; the grid is the
 * UTM zone's, whose lines a degree bends from by well under a pixel over a run's few
 * kilometres), or in plane metres for a run that is not on the globe, the missions dotted and
 * the flown paths solid in one colour per UAV, start points, the markers (their tooltips say
 * where), a scale bar and a grid-north arrow. Fits the data with a margin.
 *
 * <p>Made for 1 to 1000 UAVs: strokes and symbols get finer as the fleet grows, each path is
 * simplified to about half a pixel ({@link TrackSimplifier}) within a point budget shared by
 * all UAVs, and at most {@value #MAX_MARKERS} markers are drawn, the most severe first.
 */
final class RunMapSvg {

    /** The most markers drawn; the most severe kinds are kept. */
    static final int MAX_MARKERS = 5000;
    /** The path points shared by all UAVs, flown and planned together. */
    static final int POINT_BUDGET = 400_000;

    private static final double WIDTH = 1000;
    private static final double LEFT = 78;
    private static final double RIGHT = 14;
    private static final double TOP = 12;
    private static final double BOTTOM = 44;
    private static final double MIN_HEIGHT = 300;
    private static final double MAX_HEIGHT = 720;
    private static final double MIN_EXTENT = 40;
    private static final String INK = "#1F2933";
    private static final String MUTED = "#52606D";

    private RunMapSvg() {
    }

    /** Returns the map, in plane metres, as one {@code <svg>} element. */
    static String render(List<UavTrack> tracks, List<Marker> markers) {
        return render(tracks, markers, Optional.empty());
    }

    /** Returns the map as one {@code <svg>} element, in degrees when {@code geo} is given. */
    static String render(List<UavTrack> tracks, List<Marker> markers,
            Optional<GeoReference> geo) {
        Bounds bounds = Bounds.of(tracks, markers);
        double innerWidth = WIDTH - LEFT - RIGHT;
        double innerHeight = Math.max(MIN_HEIGHT, Math.min(MAX_HEIGHT,
                innerWidth * bounds.height() / bounds.width()));
        Projection px = Projection.fit(bounds, innerWidth, innerHeight);
        double height = TOP + innerHeight + BOTTOM;
        Sizes sizes = Sizes.forFleet(tracks.size());

        SvgMarkup svg = new SvgMarkup(64 * 1024);
        svg.openSvg(WIDTH, height, "map", geo.map(g -> "Map of the run on the " + g.projection()
                + " grid").orElse("Map of the run in plane metres")).newline();
        svg.leaf("rect", "class", "frame", "x", SvgMarkup.num(LEFT), "y", SvgMarkup.num(TOP),
                "width", SvgMarkup.num(innerWidth), "height", SvgMarkup.num(innerHeight),
                "fill", "#F8FAFC", "stroke", "#CBD2D9").newline();
        grid(svg, px, innerWidth, innerHeight, geo);
        if (bounds.empty()) {
            svg.text("text", "No positions to draw", "x", SvgMarkup.num(LEFT + innerWidth / 2),
                    "y", SvgMarkup.num(TOP + innerHeight / 2), "text-anchor", "middle",
                    "fill", MUTED, "font-size", "14");
            return svg.close("svg").newline().toString();
        }
        int perPath = Math.max(50, POINT_BUDGET / Math.max(1, 2 * tracks.size()));
        double tolerance = 0.5 / px.scale();
        svg.open("g", "class", "missions", "fill", "none", "stroke-linecap", "round")
                .newline();
        for (int i = 0; i < tracks.size(); i++) {
            mission(svg, tracks.get(i), Palette.uav(i), px, sizes, tolerance, perPath);
        }
        svg.close("g").newline();
        svg.open("g", "class", "paths", "fill", "none", "stroke-linejoin", "round",
                "stroke-linecap", "round").newline();
        for (int i = 0; i < tracks.size(); i++) {
            flown(svg, tracks.get(i), Palette.uav(i), px, sizes, tolerance, perPath);
        }
        svg.close("g").newline();
        markers(svg, markers, px, sizes, geo);
        if (tracks.size() <= Sizes.LABELLED_FLEET) {
            labels(svg, tracks, px);
        }
        scaleBar(svg, px, innerHeight);
        northArrow(svg, innerWidth);
        return svg.close("svg").newline().toString();
    }

    /** Draws the mission, dotted; all missions go under all flown paths. */
    private static void mission(SvgMarkup svg, UavTrack track, String colour, Projection px,
            Sizes sizes, double tolerance, int perPath) {
        List<UtmPoint> planned = TrackSimplifier.simplify(track.plannedPath(), tolerance,
                perPath);
        if (planned.size() >= 2) {
            svg.open("path", "class", "planned", "data-uav", Long.toString(track.id()),
                    "d", px.path(planned), "stroke", colour,
                    "stroke-width", SvgMarkup.num(sizes.planned()),
                    "stroke-dasharray", SvgMarkup.num(sizes.planned() * 0.1) + " "
                            + SvgMarkup.num(sizes.planned() * 2.6),
                    "opacity", "0.9");
            svg.title(track.label() + ", mission").close("path").newline();
        }
    }

    /** Draws the flown path, its start and, for small fleets, an arrowhead at its end. */
    private static void flown(SvgMarkup svg, UavTrack track, String colour, Projection px,
            Sizes sizes, double tolerance, int perPath) {
        svg.open("g", "class", "uav", "data-uav", Long.toString(track.id()), "stroke", colour);
        svg.title(track.label());
        List<UtmPoint> flownPoints = new ArrayList<>(track.flown().size());
        for (TrackPoint p : track.flown()) {
            flownPoints.add(p.position());
        }
        List<UtmPoint> flown = TrackSimplifier.simplify(flownPoints, tolerance, perPath);
        if (flown.size() >= 2) {
            svg.leaf("path", "class", "flown", "d", px.path(flown),
                    "stroke-width", SvgMarkup.num(sizes.flown()),
                    "opacity", SvgMarkup.num(sizes.opacity()));
            if (sizes.arrows()) {
                arrowHead(svg, flown, colour, px, sizes);
            }
        }
        if (!flown.isEmpty()) {
            UtmPoint start = flown.get(0);
            svg.leaf("circle", "class", "start", "cx", px.x(start), "cy", px.y(start),
                    "r", SvgMarkup.num(sizes.start()), "fill", colour, "stroke", "#FFFFFF",
                    "stroke-width", SvgMarkup.num(Math.max(0.6, sizes.start() / 3)));
        }
        svg.close("g").newline();
    }

    /** Draws an arrowhead at the end of the path, along its last non-zero step. */
    private static void arrowHead(SvgMarkup svg, List<UtmPoint> path, String colour,
            Projection px, Sizes sizes) {
        UtmPoint end = path.get(path.size() - 1);
        for (int i = path.size() - 2; i >= 0; i--) {
            UtmPoint before = path.get(i);
            double dx = (end.x() - before.x()) * px.scale();
            double dy = -(end.y() - before.y()) * px.scale();
            double length = Math.hypot(dx, dy);
            if (length >= 0.5) {
                double ux = dx / length;
                double uy = dy / length;
                double size = 3.2 * sizes.flown() + 3;
                double tipX = px.xValue(end);
                double tipY = px.yValue(end);
                double baseX = tipX - ux * size;
                double baseY = tipY - uy * size;
                double half = size * 0.5;
                String d = "M" + SvgMarkup.num(tipX) + " " + SvgMarkup.num(tipY) + "L"
                        + SvgMarkup.num(baseX - uy * half) + " " + SvgMarkup.num(baseY + ux * half)
                        + "L" + SvgMarkup.num(baseX + uy * half) + " "
                        + SvgMarkup.num(baseY - ux * half) + "Z";
                svg.leaf("path", "class", "end", "d", d, "fill", colour, "stroke", "none");
                return;
            }
        }
    }

    private static void markers(SvgMarkup svg, List<Marker> markers, Projection px,
            Sizes sizes, Optional<GeoReference> geo) {
        List<Marker> drawn = new ArrayList<>(markers);
        drawn.sort(Comparator.comparing(Marker::kind).reversed());
        if (drawn.size() > MAX_MARKERS) {
            drawn = new ArrayList<>(drawn.subList(0, MAX_MARKERS));
        }
        drawn.sort(Comparator.comparing(Marker::kind));
        svg.open("g", "class", "markers").newline();
        for (Marker m : drawn) {
            svg.open("g", "class", "marker " + cssName(m.kind()));
            svg.title(m.describe() + geo.map(g -> {
                GeoPoint at = g.toGeo(m.position());
                return String.format(Locale.ROOT, " at %.6f, %.6f", at.latitudeDeg(),
                        at.longitudeDeg());
            }).orElse(""));
            symbol(svg, m.kind(), px.xValue(m.position()), px.yValue(m.position()),
                    sizes.marker());
            svg.close("g").newline();
        }
        svg.close("g").newline();
    }

    /** Returns the CSS class of a marker kind, for example {@code marker-soft-collision}. */
    static String cssName(MarkerKind kind) {
        return "marker-" + kind.slug();
    }

    /**
     * Draws the symbol of {@code kind} centred on (x, y), {@code r} its half size: risks as
     * diamonds, stops as squares, collisions as red crosses (hard ones ringed), emergency
     * landings as downward triangles.
     */
    static void symbol(SvgMarkup svg, MarkerKind kind, double x, double y, double r) {
        String colour = Palette.marker(kind);
        String halo = "#FFFFFF";
        switch (kind) {
            case RISK -> svg.leaf("path", "d", SvgPlot.polygon(x, y, r, 4, -90),
                    "fill", colour, "stroke", halo, "stroke-width", "1");
            case STOP -> svg.leaf("rect", "x", SvgMarkup.num(x - r * 0.72),
                    "y", SvgMarkup.num(y - r * 0.72), "width", SvgMarkup.num(r * 1.44),
                    "height", SvgMarkup.num(r * 1.44), "rx", SvgMarkup.num(r * 0.2),
                    "fill", colour, "stroke", halo, "stroke-width", "1");
            case SOFT_COLLISION -> cross(svg, x, y, r * 0.8, colour, 2.2);
            case HARD_COLLISION -> {
                svg.leaf("circle", "cx", SvgMarkup.num(x), "cy", SvgMarkup.num(y),
                        "r", SvgMarkup.num(r * 1.35), "fill", "#FFFFFF", "fill-opacity", "0.7",
                        "stroke", colour, "stroke-width", "1.4");
                cross(svg, x, y, r * 0.8, colour, 2.6);
            }
            case EMERGENCY_LAND -> svg.leaf("path", "d", SvgPlot.polygon(x, y, r * 1.1, 3, 90),
                    "fill", colour, "stroke", halo, "stroke-width", "1");
        }
    }

    private static void cross(SvgMarkup svg, double x, double y, double r, String colour,
            double width) {
        String d = "M" + SvgMarkup.num(x - r) + " " + SvgMarkup.num(y - r) + "L"
                + SvgMarkup.num(x + r) + " " + SvgMarkup.num(y + r) + "M" + SvgMarkup.num(x - r)
                + " " + SvgMarkup.num(y + r) + "L" + SvgMarkup.num(x + r) + " "
                + SvgMarkup.num(y - r);
        svg.leaf("path", "d", d, "fill", "none", "stroke", "#FFFFFF",
                "stroke-width", SvgMarkup.num(width + 2), "stroke-linecap", "round");
        svg.leaf("path", "d", d, "fill", "none", "stroke", colour,
                "stroke-width", SvgMarkup.num(width), "stroke-linecap", "round");
    }

    private static void labels(SvgMarkup svg, List<UavTrack> tracks, Projection px) {
        svg.open("g", "class", "labels", "font-size", "12", "font-weight", "600",
                "stroke", "#FFFFFF", "stroke-width", "3", "paint-order", "stroke",
                "stroke-linejoin", "round");
        for (int i = 0; i < tracks.size(); i++) {
            UavTrack track = tracks.get(i);
            if (track.flown().isEmpty()) {
                continue;
            }
            UtmPoint start = track.flown().get(0).position();
            double x = px.xValue(start);
            boolean nearRight = x > WIDTH - RIGHT - 80;
            svg.text("text", track.label(), "x", SvgMarkup.num(nearRight ? x - 7 : x + 7),
                    "y", SvgMarkup.num(px.yValue(start) - 7), "fill", Palette.uav(i),
                    "text-anchor", nearRight ? "end" : "start");
        }
        svg.close("g").newline();
    }

    private static void grid(SvgMarkup svg, Projection px, double innerWidth,
            double innerHeight, Optional<GeoReference> geo) {
        double step = NiceScale.niceStep(innerWidth / px.scale(), 9);
        NiceScale scale = new NiceScale(0, 0, step);
        double right = LEFT + innerWidth;
        double bottom = TOP + innerHeight;
        svg.open("g", "class", "grid", "stroke", "#E4E7EB", "stroke-width", "1",
                "shape-rendering", "crispEdges");
        List<Double> eastings = scale.ticksWithin(px.x0(), px.x0() + innerWidth / px.scale());
        List<Double> northings = scale.ticksWithin(px.y1() - innerHeight / px.scale(), px.y1());
        for (double e : eastings) {
            String x = SvgMarkup.num(LEFT + (e - px.x0()) * px.scale());
            svg.leaf("line", "x1", x, "x2", x, "y1", SvgMarkup.num(TOP),
                    "y2", SvgMarkup.num(bottom));
        }
        for (double n : northings) {
            String y = SvgMarkup.num(TOP + (px.y1() - n) * px.scale());
            svg.leaf("line", "x1", SvgMarkup.num(LEFT), "x2", SvgMarkup.num(right),
                    "y1", y, "y2", y);
        }
        svg.close("g").newline();
        double midE = px.x0() + innerWidth / px.scale() / 2;
        double midN = px.y1() - innerHeight / px.scale() / 2;
        svg.open("g", "class", "grid-labels", "font-size", "10.5", "fill", MUTED);
        for (double e : eastings) {
            String label = geo.map(g -> degrees(g.toGeo(new UtmPoint(e, midN, 0)).longitudeDeg(),
                    step / metresPerDegreeOfLongitude(g, midE, midN))).orElse(scale.label(e));
            svg.text("text", label, "x", SvgMarkup.num(LEFT + (e - px.x0()) * px.scale()),
                    "y", SvgMarkup.num(bottom + 14), "text-anchor", "middle");
        }
        for (double n : northings) {
            String label = geo.map(g -> degrees(g.toGeo(new UtmPoint(midE, n, 0)).latitudeDeg(),
                    step / METRES_PER_DEGREE_OF_LATITUDE)).orElse(scale.label(n));
            svg.text("text", label, "x", SvgMarkup.num(LEFT - 5),
                    "y", SvgMarkup.num(TOP + (px.y1() - n) * px.scale()), "dy", "0.35em",
                    "text-anchor", "end");
        }
        svg.close("g");
        svg.text("text", geo.map(g -> "Longitude (°), " + g.projection() + " grid")
                .orElse("Easting (m)"), "x", SvgMarkup.num(LEFT + innerWidth / 2),
                "y", SvgMarkup.num(bottom + 34), "text-anchor", "middle", "font-size", "12",
                "fill", INK);
        svg.text("text", geo.isPresent() ? "Latitude (°)" : "Northing (m)", "x", "0", "y", "0",
                "transform", "translate(13 " + SvgMarkup.num(TOP + innerHeight / 2)
                        + ") rotate(-90)", "text-anchor", "middle", "font-size", "12",
                "fill", INK).newline();
    }

    /** A degree of latitude on the ground, near enough for choosing label decimals [m]. */
    private static final double METRES_PER_DEGREE_OF_LATITUDE = 111_320;

    private static double metresPerDegreeOfLongitude(GeoReference g, double e, double n) {
        double lat = g.toGeo(new UtmPoint(e, n, 0)).latitudeDeg();
        return METRES_PER_DEGREE_OF_LATITUDE * Math.max(0.01, Math.cos(Math.toRadians(lat)));
    }

    /** Formats degrees with as many decimals as tell neighbouring lines {@code step}° apart. */
    static String degrees(double value, double step) {
        int decimals = (int) Math.max(0, Math.min(7, Math.ceil(-Math.log10(step))));
        return String.format(Locale.ROOT, "%." + decimals + "f", value);
    }

    private static void scaleBar(SvgMarkup svg, Projection px, double innerHeight) {
        double metres = NiceScale.niceFloor(180 / px.scale());
        double length = metres * px.scale();
        double x = LEFT + 16;
        double y = TOP + innerHeight - 16;
        svg.open("g", "class", "scale-bar", "font-size", "11", "fill", INK);
        svg.leaf("rect", "x", SvgMarkup.num(x - 9), "y", SvgMarkup.num(y - 24),
                "width", SvgMarkup.num(length + 18 + 34), "height", "34", "rx", "4",
                "fill", "#FFFFFF", "fill-opacity", "0.88", "stroke", "#CBD2D9");
        svg.leaf("rect", "x", SvgMarkup.num(x), "y", SvgMarkup.num(y - 4),
                "width", SvgMarkup.num(length / 2), "height", "5", "fill", INK);
        svg.leaf("rect", "x", SvgMarkup.num(x + length / 2), "y", SvgMarkup.num(y - 4),
                "width", SvgMarkup.num(length / 2), "height", "5", "fill", "#FFFFFF",
                "stroke", INK, "stroke-width", "1");
        svg.text("text", "0", "x", SvgMarkup.num(x), "y", SvgMarkup.num(y - 9),
                "text-anchor", "middle");
        svg.text("text", Decimals.trimmed(metres / 2, 3), "x", SvgMarkup.num(x + length / 2),
                "y", SvgMarkup.num(y - 9), "text-anchor", "middle");
        svg.text("text", Decimals.trimmed(metres, 3) + " m", "x", SvgMarkup.num(x + length),
                "y", SvgMarkup.num(y - 9), "text-anchor", "middle");
        svg.close("g").newline();
    }

    private static void northArrow(SvgMarkup svg, double innerWidth) {
        double x = LEFT + innerWidth - 22;
        double y = TOP + 14;
        svg.open("g", "class", "north", "fill", INK);
        svg.title("Grid north (UTM)");
        svg.leaf("path", "d", "M" + SvgMarkup.num(x) + " " + SvgMarkup.num(y) + "l7 20l-7 -5"
                + "l-7 5z", "stroke", "#FFFFFF", "stroke-width", "1");
        svg.text("text", "N", "x", SvgMarkup.num(x), "y", SvgMarkup.num(y + 33),
                "text-anchor", "middle", "font-size", "12", "font-weight", "700");
        svg.close("g").newline();
    }

    /** The stroke and symbol sizes for a fleet size. */
    private record Sizes(double flown, double planned, double opacity, double start,
            double marker, boolean arrows) {
        static final int LABELLED_FLEET = 12;

        static Sizes forFleet(int uavs) {
            if (uavs <= 10) {
                return new Sizes(2.4, 1.6, 0.95, 4.5, 6, true);
            }
            if (uavs <= 100) {
                return new Sizes(1.4, 1.1, 0.85, 3, 5, uavs <= 20);
            }
            return new Sizes(0.8, 0.6, 0.6, 1.8, 3, false);
        }
    }

    /** The data's bounding box in UTM metres, padded. */
    private record Bounds(double minX, double minY, double maxX, double maxY, boolean empty) {
        static Bounds of(List<UavTrack> tracks, List<Marker> markers) {
            double[] b = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY,
                Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY};
            for (UavTrack t : tracks) {
                for (TrackPoint p : t.flown()) {
                    include(b, p.position());
                }
                for (UtmPoint p : t.plannedPath()) {
                    include(b, p);
                }
            }
            for (Marker m : markers) {
                include(b, m.position());
            }
            if (b[0] > b[2]) {
                return new Bounds(0, 0, MIN_EXTENT, MIN_EXTENT, true);
            }
            double padX = Math.max((b[2] - b[0]) * 0.05, MIN_EXTENT / 2);
            double padY = Math.max((b[3] - b[1]) * 0.05, MIN_EXTENT / 2);
            return new Bounds(b[0] - padX, b[1] - padY, b[2] + padX, b[3] + padY, false);
        }

        private static void include(double[] b, UtmPoint p) {
            b[0] = Math.min(b[0], p.x());
            b[1] = Math.min(b[1], p.y());
            b[2] = Math.max(b[2], p.x());
            b[3] = Math.max(b[3], p.y());
        }

        double width() {
            return maxX - minX;
        }

        double height() {
            return maxY - minY;
        }
    }

    /**
     * UTM metres to SVG units: one scale for both axes, y flipped, the data centred in the
     * frame.
     *
     * @param x0 the easting at the frame's left edge
     * @param y1 the northing at the frame's top edge
     * @param scale SVG units per metre
     */
    private record Projection(double x0, double y1, double scale) {
        static Projection fit(Bounds b, double innerWidth, double innerHeight) {
            double scale = Math.min(innerWidth / b.width(), innerHeight / b.height());
            double cx = (b.minX() + b.maxX()) / 2;
            double cy = (b.minY() + b.maxY()) / 2;
            return new Projection(cx - innerWidth / scale / 2, cy + innerHeight / scale / 2,
                    scale);
        }

        double xValue(UtmPoint p) {
            return LEFT + (p.x() - x0) * scale;
        }

        double yValue(UtmPoint p) {
            return TOP + (y1 - p.y()) * scale;
        }

        String x(UtmPoint p) {
            return SvgMarkup.num(xValue(p));
        }

        String y(UtmPoint p) {
            return SvgMarkup.num(yValue(p));
        }

        /** Returns SVG path data through {@code points}, with 1 decimal (0.1 SVG unit). */
        String path(List<UtmPoint> points) {
            StringBuilder d = new StringBuilder(points.size() * 12);
            for (int i = 0; i < points.size(); i++) {
                UtmPoint p = points.get(i);
                d.append(i == 0 ? "M" : " ").append(Decimals.trimmed(xValue(p), 1)).append(' ')
                        .append(Decimals.trimmed(yValue(p), 1));
            }
            return d.toString();
        }
    }
}
