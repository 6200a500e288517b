package org.mbcap.sim.export;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.algorithm.Distance;
import org.locationtech.jts.geom.Coordinate;
import org.mbcap.geo.UtmPoint;

class TrackSimplifierTest {

    @Test
    void aStraightLineBecomesItsEnds() {
        List<UtmPoint> line = new ArrayList<>();
        for (int i = 0; i <= 1000; i++) {
            line.add(new UtmPoint(i * 0.5, i * 0.25, 30));
        }

        List<UtmPoint> simplified = TrackSimplifier.simplify(line, 0.1, 100);

        assertThat(simplified).containsExactly(line.get(0), line.get(1000));
    }

    @Test
    void everyPointStaysWithinTwiceTheToleranceAndTheEndsAreKept() {
        List<UtmPoint> walk = randomWalk(5000, 3);
        double tolerance = 1.0;

        List<UtmPoint> simplified = TrackSimplifier.simplify(walk, tolerance, 5000);

        assertThat(simplified.size()).isLessThan(walk.size() / 2);
        assertThat(simplified.get(0)).isEqualTo(walk.get(0));
        assertThat(simplified.get(simplified.size() - 1)).isEqualTo(walk.get(walk.size() - 1));
        for (UtmPoint p : walk) {
            assertThat(distanceToPolyline(p, simplified)).isLessThanOrEqualTo(2 * tolerance);
        }
    }

    @Test
    void stopsAtThePointBudget() {
        List<UtmPoint> walk = randomWalk(20_000, 5);

        List<UtmPoint> simplified = TrackSimplifier.simplify(walk, 0.01, 300);

        assertThat(simplified.size()).isBetween(2, 300);
    }

    @Test
    void aHoverCollapsesToOnePointAndAnEmptyPathStaysEmpty() {
        UtmPoint p = new UtmPoint(1, 2, 3);

        assertThat(TrackSimplifier.simplify(List.of(p, p, p, p), 0.5, 10)).containsExactly(p);
        assertThat(TrackSimplifier.simplify(List.of(), 0.5, 10)).isEmpty();
    }

    private static List<UtmPoint> randomWalk(int n, long seed) {
        SplittableRandom random = new SplittableRandom(seed);
        List<UtmPoint> walk = new ArrayList<>(n);
        double x = 0;
        double y = 0;
        double heading = 0;
        for (int i = 0; i < n; i++) {
            heading += random.nextDouble(-0.3, 0.3);
            x += 2 * Math.sin(heading);
            y += 2 * Math.cos(heading);
            walk.add(new UtmPoint(x, y, 0));
        }
        return walk;
    }

    private static double distanceToPolyline(UtmPoint p, List<UtmPoint> line) {
        double best = Double.POSITIVE_INFINITY;
        Coordinate c = new Coordinate(p.x(), p.y());
        for (int i = 1; i < line.size(); i++) {
            best = Math.min(best, Distance.pointToSegment(c,
                    new Coordinate(line.get(i - 1).x(), line.get(i - 1).y()),
                    new Coordinate(line.get(i).x(), line.get(i).y())));
        }
        return best;
    }
}
