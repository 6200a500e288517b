package org.mbcap.sim.export;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.w3c.dom.Document;
import org.w3c.dom.Element;

class ReportWriterTest {

    /** Reports a person can open; the build leaves them here for a look. */
    private static final Path SAMPLES = Path.of("target", "export-samples");

    @TempDir
    Path dir;

    @Test
    void twoUavEncounterHasOnePathPerUavTheLegendAndTwoTimelineRows() throws IOException {
        SyntheticRuns.Run run = SyntheticRuns.faceToFace();
        RunReport report = new RunReport("Scenario 1: face to face", summary(2),
                run.tracks(), run.markers(), List.of(metrics()), List.of());
        Path file = writeSample(report, "two-uav-report.html");

        String html = Files.readString(file, StandardCharsets.UTF_8);
        Document doc = Dom.parse(html);
        assertThat(Dom.withClass(doc, Dom.SVG, "path", "flown")).hasSize(2);
        assertThat(Dom.withClass(doc, Dom.SVG, "path", "planned")).hasSize(2);
        assertThat(Dom.withClass(doc, Dom.SVG, "circle", "start")).hasSize(2);
        Element legend = Dom.first(doc, Dom.XHTML, "ul", "uav-legend");
        assertThat(legend.getElementsByTagNameNS(Dom.XHTML, "li").getLength()).isEqualTo(2);
        assertThat(legend.getTextContent()).contains("UAV 1", "UAV 2");
        assertThat(Dom.withClass(doc, Dom.SVG, "g", "row")).hasSize(2);
        Element map = Dom.first(doc, Dom.SVG, "svg", "map");
        assertThat(Dom.withClass(map, Dom.SVG, "g", "marker-risk")).hasSize(2);
        assertThat(Dom.withClass(map, Dom.SVG, "g", "marker-stop")).hasSize(2);
        Element timeline = Dom.first(doc, Dom.SVG, "svg", "timeline");
        assertThat(Dom.withClass(timeline, Dom.SVG, "g", "marker-risk")).hasSize(2 * 2);
        assertThat(map.getAttribute("viewBox")).startsWith("0 0 1000 ");
        assertThat(Dom.withClass(doc, Dom.SVG, "rect", "span")).extracting(
                e -> e.getAttribute("fill")).contains(Palette.state(
                        org.mbcap.beacon.ProtocolState.MOVING_ASIDE));
        assertThat(html).doesNotContain("<script", "src=", "href=", "url(", "@import");
    }

    /** A person reads the map in latitude and longitude; UTM is named with its zone. */
    @Test
    void theMapOfARunOnTheGlobeReadsInLatitudeAndLongitude() throws IOException {
        SyntheticRuns.Run run = SyntheticRuns.faceToFace();
        RunReport report = new RunReport("Scenario 1: face to face", summary(2),
                run.tracks(), run.markers(), List.of(metrics()), List.of(),
                java.util.Optional.of(SyntheticRuns.GEO));
        String html = Files.readString(writeSample(report, "two-uav-report-geo.html"),
                StandardCharsets.UTF_8);
        Element map = Dom.first(Dom.parse(html), Dom.SVG, "svg", "map");
        String text = map.getTextContent();
        assertThat(text).contains("Longitude (°), UTM zone 30N grid", "Latitude (°)")
                .doesNotContain("easting", "northing");
        org.mbcap.geo.GeoPoint origin = SyntheticRuns.GEO.toGeo(SyntheticRuns.ORIGIN);
        // Tick labels are degrees near the run's origin (Valencia), not metres.
        List<String> ticks = new java.util.ArrayList<>();
        var labels = Dom.withClass(map, Dom.SVG, "g", "grid-labels").get(0)
                .getElementsByTagNameNS(Dom.SVG, "text");
        for (int i = 0; i < labels.getLength(); i++) {
            ticks.add(labels.item(i).getTextContent());
        }
        assertThat(ticks).isNotEmpty().allSatisfy(t -> assertThat(Math.min(
                Math.abs(Double.parseDouble(t) - origin.latitudeDeg()),
                Math.abs(Double.parseDouble(t) - origin.longitudeDeg()))).isLessThan(0.05));
        // A marker's tooltip says where it was.
        Element risk = Dom.withClass(map, Dom.SVG, "g", "marker-risk").get(0);
        assertThat(risk.getTextContent()).matches("(?s).* at 39\\.4\\d+, -0\\.3\\d+.*");
        assertThat(html).contains("Latitude and longitude on the UTM zone 30N grid");
    }

    @Test
    void fleetOfHundredCapsTheTimelineAtFiftyRowsThoseThatLeftNormalFirst()
            throws IOException {
        SyntheticRuns.Run run = SyntheticRuns.fleet(100, 7);
        RunReport report = new RunReport("Fleet of 100", summary(100), run.tracks(),
                run.markers(), List.of(metrics()), List.of(errorPlot()));
        Path file = writeSample(report, "fleet-100-report.html");

        Document doc = Dom.parse(Files.readString(file, StandardCharsets.UTF_8));
        assertThat(Dom.withClass(doc, Dom.SVG, "path", "flown")).hasSize(100);
        List<Element> rows = Dom.withClass(doc, Dom.SVG, "g", "row");
        assertThat(rows).hasSize(StateTimeline.MAX_ROWS);
        long leftNormal = run.tracks().stream()
                .filter(t -> StateTimeline.firstDeparture(t).isPresent()).count();
        assertThat(leftNormal).isBetween(30L, 40L);
        List<Long> shownFirst = rows.stream().limit(leftNormal)
                .map(e -> Long.parseLong(e.getAttribute("data-uav"))).toList();
        assertThat(shownFirst).allMatch(id -> (id - 1) % 3 == 0);
        assertThat(Dom.first(doc, Dom.XHTML, "section", "card").getOwnerDocument()
                .getDocumentElement().getTextContent())
                .contains("Showing 50 of 100 UAVs", "and 60 more");
        assertThat(Dom.first(doc, Dom.XHTML, "ul", "uav-legend")
                .getElementsByTagNameNS(Dom.XHTML, "li").getLength())
                .isEqualTo(ReportWriter.MAX_LEGEND_UAVS);
        assertThat(Dom.withClass(doc, Dom.SVG, "svg", "plot")).hasSize(1);
    }

    @Test
    void aThousandUavsFlyingAnHourMakeAReportUnderTwentyMegabytes() throws IOException {
        SyntheticRuns.Run run = SyntheticRuns.wanderingFleet(1000, 3600, 11);
        RunReport report = new RunReport("1000 UAVs, one hour", summary(1000), run.tracks(),
                run.markers(), List.of(), List.of());

        Path file = writeSample(report, "fleet-1000-report.html");

        assertThat(Files.size(file)).isLessThan(20_000_000);
        String html = Files.readString(file, StandardCharsets.UTF_8);
        Document doc = Dom.parse(html);
        assertThat(Dom.withClass(doc, Dom.SVG, "path", "flown")).hasSize(1000);
        assertThat(Dom.withClass(doc, Dom.SVG, "g", "row")).hasSize(StateTimeline.MAX_ROWS);
    }

    @Test
    void tablesRightAlignNumericColumnsAndEscapeMarkup() {
        Table table = new Table("Delivery <per> UAV & run", List.of("UAV", "Beacons", "Share"),
                List.of(List.of("<b>1</b>", "1200", "98.5 %"), List.of("2", "1187", "97.2 %")));
        RunReport report = new RunReport("t", Map.of(), List.of(), List.of(), List.of(table),
                List.of());

        Document doc = Dom.parse(ReportWriter.render(report));

        Element caption = Dom.elements(doc, Dom.XHTML, "caption").get(0);
        assertThat(caption.getTextContent()).isEqualTo("Delivery <per> UAV & run");
        List<Element> cells = Dom.elements(doc, Dom.XHTML, "td");
        assertThat(cells).extracting(Element::getTextContent).startsWith("<b>1</b>");
        assertThat(cells).extracting(e -> e.getAttribute("class"))
                .containsExactly("", "num", "num", "", "num", "num");
    }

    @Test
    void summaryKeepsTheOrderItWasGivenIn() {
        Map<String, String> summary = new LinkedHashMap<>();
        summary.put("Seed", "42");
        summary.put("Protocol", "MBCAP-e");
        summary.put("Collisions", "0");
        RunReport report = new RunReport("t", summary, List.of(), List.of(), List.of(),
                List.of());

        Document doc = Dom.parse(ReportWriter.render(report));

        assertThat(Dom.elements(doc, Dom.XHTML, "dt")).extracting(Element::getTextContent)
                .containsExactly("Seed", "Protocol", "Collisions");
    }

    @Test
    void anEmptyRunStillMakesAWellFormedReport() throws IOException {
        RunReport report = new RunReport("Nothing flew", Map.of(), List.of(), List.of(),
                List.of(), List.of());
        Path file = dir.resolve("report.html");

        ReportWriter.write(report, file);

        Document doc = Dom.parse(Files.readString(file, StandardCharsets.UTF_8));
        assertThat(Dom.withClass(doc, Dom.SVG, "svg", "map")).hasSize(1);
        assertThat(Dom.withClass(doc, Dom.SVG, "path", "flown")).isEmpty();
    }

    private static Path writeSample(RunReport report, String name) throws IOException {
        Files.createDirectories(SAMPLES);
        Path file = SAMPLES.resolve(name);
        ReportWriter.write(report, file);
        return file;
    }

    private static Map<String, String> summary(int uavs) {
        Map<String, String> summary = new LinkedHashMap<>();
        summary.put("Protocol", "MBCAP-e");
        summary.put("Seed", "20190412");
        summary.put("UAVs", Integer.toString(uavs));
        summary.put("Channel", "802.11a 5 GHz, 6 Mbit/s");
        summary.put("Wall time", "3.4 s");
        summary.put("Mode", "fast-time");
        return summary;
    }

    private static Table metrics() {
        return new Table("Risk situations (paper Table 4)",
                List.of("Metric", "MBCAP-e", "MBCAP-i"),
                List.of(List.of("Risks detected", "2", "2"),
                        List.of("Time overhead (s)", "27.4", "41.9"),
                        List.of("Soft collisions (< 5 m)", "0", "0"),
                        List.of("Hard collisions (< 4 m)", "0", "0"),
                        List.of("Beacons delivered", "99.2 %", "98.7 %")));
    }

    private static SvgPlot errorPlot() {
        return SvgPlot.builder("Prediction error by horizon")
                .xAxis("Horizon", "s").yAxis("Error", "m").yFromZero()
                .series("MBCAP-e mean", SeriesStyle.LINE_AND_MARKERS, List.of(
                        new PlotPoint(0, 0.1), new PlotPoint(0.5, 0.4), new PlotPoint(1, 0.9),
                        new PlotPoint(1.5, 1.7), new PlotPoint(2, 2.6)))
                .series("MBCAP-e max", SeriesStyle.DASHED_LINE, List.of(
                        new PlotPoint(0, 0.3), new PlotPoint(0.5, 1.1), new PlotPoint(1, 2.4),
                        new PlotPoint(1.5, 3.9), new PlotPoint(2, 5.6)))
                .build();
    }
}
