package org.mbcap.sim.export;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.w3c.dom.Document;
import org.w3c.dom.Element;

class SvgPlotTest {

    private static final List<PlotPoint> RISING = List.of(new PlotPoint(0, 0.2),
            new PlotPoint(0.5, 0.9), new PlotPoint(1.0, 1.6), new PlotPoint(1.5, 2.9));
    private static final List<PlotPoint> SCATTER = List.of(new PlotPoint(0.2, 1.1),
            new PlotPoint(0.7, 0.4), new PlotPoint(1.3, 2.2));

    @Test
    void rendersTitleAxesLegendAndOneElementPerSeries() {
        SvgPlot plot = SvgPlot.builder("Prediction error")
                .xAxis("Horizon", "s").yAxis("Error", "m").yFromZero()
                .series("mean", SeriesStyle.LINE, RISING)
                .series("max", SeriesStyle.DASHED_LINE, RISING)
                .series("samples", SeriesStyle.MARKERS, SCATTER)
                .build();

        Document svg = Dom.parse(plot.toSvg());

        Element root = svg.getDocumentElement();
        assertThat(root.getLocalName()).isEqualTo("svg");
        assertThat(root.getAttribute("viewBox")).isEqualTo("0 0 640 400");
        assertThat(root.getTextContent()).contains("Prediction error", "Horizon (s)",
                "Error (m)");
        assertThat(Dom.withClass(svg, Dom.SVG, "g", "legend-item")).hasSize(3);
        List<Element> series = Dom.withClass(svg, Dom.SVG, "g", "series");
        assertThat(series).hasSize(3);
        Element dashed = (Element) series.get(1).getElementsByTagNameNS(Dom.SVG, "path").item(0);
        assertThat(dashed.getAttribute("stroke-dasharray")).isEqualTo("6 4");
        assertThat(Dom.withClass(series.get(2), Dom.SVG, "path", "mark")).hasSize(3);
        List<String> colours = List.of(firstPath(series.get(0)).getAttribute("stroke"),
                firstPath(series.get(1)).getAttribute("stroke"),
                firstPath(series.get(2)).getAttribute("fill"));
        assertThat(colours).doesNotHaveDuplicates().allMatch(c -> c.matches("#[0-9A-F]{6}"));
    }

    @Test
    void ticksAreNiceNumbersCoveringTheData() {
        Document svg = Dom.parse(SvgPlot.builder("t").xAxis("x", "").yAxis("y", "")
                .yFromZero().series("s", SeriesStyle.LINE, RISING).build().toSvg());

        Element ticks = Dom.first(svg, Dom.SVG, "g", "ticks");
        List<String> labels = new ArrayList<>();
        for (int i = 0; i < ticks.getChildNodes().getLength(); i++) {
            labels.add(ticks.getChildNodes().item(i).getTextContent());
        }
        assertThat(labels).containsExactly("0", "1", "2", "3", "0.0", "0.5", "1.0", "1.5");
    }

    @Test
    void escapesTextSoTheSvgStaysWellFormed() {
        String title = "Error < 5 m & \"fast\" 'UAVs'";
        SvgPlot plot = SvgPlot.builder(title).xAxis("t <s>", "").yAxis("d & e", "m")
                .series("a<b", SeriesStyle.LINE_AND_MARKERS, RISING).build();

        Document svg = Dom.parse(plot.toSvg());

        assertThat(svg.getDocumentElement().getAttribute("aria-label")).isEqualTo(title);
        assertThat(svg.getDocumentElement().getTextContent())
                .contains(title, "t <s>", "d & e (m)", "a<b");
    }

    @Test
    void aNonFiniteValueBreaksTheLine() {
        List<PlotPoint> gap = List.of(new PlotPoint(0, 1), new PlotPoint(1, 2),
                new PlotPoint(2, Double.NaN), new PlotPoint(3, 1), new PlotPoint(4, 0));
        Document svg = Dom.parse(SvgPlot.builder("gap")
                .series("s", SeriesStyle.LINE, gap).build().toSvg());

        Element line = (Element) Dom.first(svg, Dom.SVG, "g", "series")
                .getElementsByTagNameNS(Dom.SVG, "path").item(0);
        assertThat(line.getAttribute("d").chars().filter(c -> c == 'M')).hasSize(2);
    }

    @Test
    void anEmptyPlotStillRendersAxes() {
        Document svg = Dom.parse(SvgPlot.builder("nothing").size(480, 300).build().toSvg());

        assertThat(svg.getDocumentElement().getAttribute("viewBox")).isEqualTo("0 0 480 300");
        assertThat(Dom.withClass(svg, Dom.SVG, "path", "axis")).hasSize(1);
        assertThat(Dom.withClass(svg, Dom.SVG, "g", "series")).isEmpty();
    }

    private static Element firstPath(Element parent) {
        return (Element) parent.getElementsByTagNameNS(Dom.SVG, "path").item(0);
    }
}
