package org.mbcap.sim.export;

import java.util.ArrayList;
import java.util.List;
import org.mbcap.geo.UtmPoint;

/**
 * Cuts a polyline into dashes, for formats without a dash style (KML 2.2's {@code LineStyle}
 * has none).
 */
final class Dashes {

    private Dashes() {
    }

    /**
     * Returns the dashes of {@code path}: pieces {@code dash} metres long (horizontally) every
     * {@code dash + gap} metres, starting with a dash; the last one may be shorter.
     */
    static List<List<UtmPoint>> of(List<UtmPoint> path, double dash, double gap) {
        if (!(dash > 0) || !(gap >= 0)) {
            throw new IllegalArgumentException("need dash > 0 and gap >= 0: " + dash + ", "
                    + gap);
        }
        List<List<UtmPoint>> dashes = new ArrayList<>();
        List<UtmPoint> current = new ArrayList<>();
        boolean drawing = true;
        double left = dash;
        if (!path.isEmpty()) {
            current.add(path.get(0));
        }
        for (int i = 1; i < path.size(); i++) {
            UtmPoint from = path.get(i - 1);
            UtmPoint to = path.get(i);
            double length = from.distance2d(to);
            double done = 0;
            while (length - done > left) {
                done += left;
                UtmPoint cut = from.interpolate(to, done / length);
                if (drawing) {
                    current.add(cut);
                    dashes.add(current);
                    current = new ArrayList<>();
                } else {
                    current.add(cut);
                }
                drawing = !drawing;
                left = drawing ? dash : gap;
            }
            left -= length - done;
            if (drawing) {
                current.add(to);
            }
        }
        if (drawing && current.size() > 1) {
            dashes.add(current);
        }
        return dashes;
    }
}
