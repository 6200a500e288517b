package org.mbcap.sim.export;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.mbcap.geo.UtmPoint;

class DashesTest {

    @Test
    void cutsAStraightLineIntoEqualDashes() {
        List<UtmPoint> line = List.of(new UtmPoint(0, 0, 0), new UtmPoint(100, 0, 0));

        List<List<UtmPoint>> dashes = Dashes.of(line, 10, 10);

        assertThat(dashes).hasSize(5);
        for (int i = 0; i < dashes.size(); i++) {
            List<UtmPoint> dash = dashes.get(i);
            assertThat(dash.get(0).x()).isCloseTo(20 * i, within(1e-9));
            assertThat(length(dash)).isCloseTo(10, within(1e-9));
        }
    }

    @Test
    void aDashFollowsTheLineRoundACorner() {
        List<UtmPoint> corner = List.of(new UtmPoint(0, 0, 0), new UtmPoint(6, 0, 0),
                new UtmPoint(6, 30, 0));

        List<List<UtmPoint>> dashes = Dashes.of(corner, 10, 5);

        assertThat(dashes.get(0)).containsExactly(new UtmPoint(0, 0, 0), new UtmPoint(6, 0, 0),
                new UtmPoint(6, 4, 0));
        assertThat(dashes).allSatisfy(d -> assertThat(length(d)).isLessThanOrEqualTo(10 + 1e-9));
        assertThat(dashes.stream().mapToDouble(DashesTest::length).sum())
                .isCloseTo(10 + 10 + 6, within(1e-9));
    }

    private static double length(List<UtmPoint> path) {
        double sum = 0;
        for (int i = 1; i < path.size(); i++) {
            sum += path.get(i - 1).distance2d(path.get(i));
        }
        return sum;
    }
}
