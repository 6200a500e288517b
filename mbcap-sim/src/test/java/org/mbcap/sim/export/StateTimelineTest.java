package org.mbcap.sim.export;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.mbcap.beacon.ProtocolState;
import org.w3c.dom.Document;

class StateTimelineTest {

    @Test
    void rowsPutTheUavsThatLeftNormalFirstInTheOrderTheyDidThenTheRestById() {
        List<UavTrack> tracks = List.of(
                uav(5, span(0, 100, ProtocolState.NORMAL)),
                uav(2, span(0, 40, ProtocolState.NORMAL), span(40, 45, ProtocolState.STAND_STILL)),
                uav(9, span(0, 12, ProtocolState.NORMAL), span(12, 20, ProtocolState.OVERTAKING)),
                uav(1, span(0, 100, ProtocolState.NORMAL)));

        assertThat(StateTimeline.rows(tracks, 10)).extracting(UavTrack::id)
                .containsExactly(9L, 2L, 1L, 5L);
        assertThat(StateTimeline.rows(tracks, 3)).extracting(UavTrack::id)
                .containsExactly(9L, 2L, 1L);
    }

    @Test
    void touchingSpansOfOneStateBecomeOneBar() {
        List<StateSpan> spans = List.of(span(0, 10, ProtocolState.NORMAL),
                span(10, 15, ProtocolState.NORMAL), span(15, 18, ProtocolState.STAND_STILL),
                span(18, 30, ProtocolState.NORMAL));

        assertThat(StateTimeline.merged(spans)).containsExactly(
                span(0, 15, ProtocolState.NORMAL), span(15, 18, ProtocolState.STAND_STILL),
                span(18, 30, ProtocolState.NORMAL));
    }

    @Test
    void drawsOneRowPerUavWithABarPerSpanAndTheStateLegend() {
        List<UavTrack> rows = new ArrayList<>();
        for (int i = 1; i <= 3; i++) {
            rows.add(uav(i, span(0, 10 * i, ProtocolState.NORMAL),
                    span(10 * i, 10 * i + 4, ProtocolState.GO_ON_PLEASE)));
        }

        Document svg = Dom.parse(StateTimeline.render(rows, List.of(), 40));

        assertThat(Dom.withClass(svg, Dom.SVG, "g", "row")).hasSize(3);
        assertThat(Dom.withClass(svg, Dom.SVG, "rect", "span")).hasSize(6);
        assertThat(Dom.withClass(svg, Dom.SVG, "g", "legend-item"))
                .hasSize(ProtocolState.values().length);
        assertThat(Dom.first(svg, Dom.SVG, "g", "legend").getTextContent())
                .contains("Normal", "Go on, please", "Emergency land");
    }

    private static StateSpan span(double from, double to, ProtocolState state) {
        return new StateSpan(from, to, state);
    }

    private static UavTrack uav(long id, StateSpan... spans) {
        return new UavTrack(id, "UAV " + id, 10, List.of(), List.of(), List.of(spans));
    }
}
