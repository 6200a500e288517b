package org.mbcap.sim.sitl;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import org.mbcap.beacon.ProtocolState;

/**
 * What src/test/resources/sitl/gcs_listen.py heard as a ground station (issue 22), and the
 * figures the live-view tests read from it.
 */
final class GroundStationLog {

    /** One line, split: kind, wall time of arrival, sender, and the rest of the fields. */
    record Line(String kind, double t, int sysid, int compid, String[] rest) {
        static Line parse(String s) {
            String[] f = s.split(" ", 5);
            String rest = f.length > 4 ? f[4] : "";
            return new Line(f[0], Double.parseDouble(f[1]), Integer.parseInt(f[2]),
                    Integer.parseInt(f[3]), f[0].equals("TEXT") ? rest.split(" ", 2)
                            : rest.split(" "));
        }

        double d(int i) {
            return Double.parseDouble(rest[i]);
        }
    }

    /** How far the ADSB_VEHICLE reports were from where their UAVs were. */
    record Errors(int reports, double median, double p95, double max, int[][] pairs) {
        @Override
        public String toString() {
            return String.format(Locale.ROOT, "%d reports of moving UAVs, 3-D error median %.2f"
                    + " m, p95 %.2f m, max %.2f m", reports, median, p95, max);
        }
    }

    final List<Line> lines;

    GroundStationLog(String output) {
        lines = output.lines().filter(l -> l.matches("^(HB|POS|ADSB|TEXT|PARAM) .*"))
                .map(Line::parse).toList();
    }

    /** Returns MBCAP's texts (component 191) of system {@code sysid}, in order. */
    List<String> mbcapTexts(int sysid) {
        return lines.stream().filter(l -> l.kind.equals("TEXT") && l.sysid == sysid
                && l.compid == 191).map(l -> l.rest[1]).toList();
    }

    /**
     * Compares every ADSB_VEHICLE of a moving UAV (hor_velocity over 1 m/s) with that UAV's own
     * GLOBAL_POSITION_INT, interpolated, at the moment nearest to it within {@code lagSeconds}
     * of wall time before the report arrived (a beacon tells where its sender was when it was
     * built: a 4 Hz position sample, a beacon period and a poll before the ground station
     * hears of it).
     */
    Errors adsbErrors(double lagSeconds) {
        Map<Integer, List<Line>> tracks = new TreeMap<>();
        for (Line l : lines) {
            if (l.kind.equals("POS")) {
                tracks.computeIfAbsent(l.sysid, k -> new ArrayList<>()).add(l);
            }
        }
        List<Double> errors = new ArrayList<>();
        int[][] pairs = new int[256][256];
        for (Line l : lines) {
            if (!l.kind.equals("ADSB")) {
                continue;
            }
            int other = (int) l.d(0);
            pairs[l.sysid][other & 0xFF]++;
            List<Line> track = tracks.getOrDefault(other, List.of());
            double best = Double.MAX_VALUE;
            for (double lag = 0; lag <= lagSeconds; lag += 0.002) {
                double[] p = at(track, l.t - lag);
                if (p != null) {
                    best = Math.min(best, Math.hypot(metres(p[0], p[1], l.d(1), l.d(2)),
                            p[2] - l.d(3)));
                }
            }
            if (best < Double.MAX_VALUE && l.d(5) > 100) {
                errors.add(best);
            }
        }
        Collections.sort(errors);
        if (errors.isEmpty()) {
            return new Errors(0, Double.NaN, Double.NaN, Double.NaN, pairs);
        }
        return new Errors(errors.size(), errors.get(errors.size() / 2),
                errors.get((int) (errors.size() * 0.95)), errors.get(errors.size() - 1), pairs);
    }

    /** The text a state change to {@code s} starts with. */
    static String prefix(ProtocolState s) {
        return switch (s) {
            case NORMAL -> "MBCAP: normal";
            case STAND_STILL -> "MBCAP: stand still";
            case MOVING_ASIDE -> "MBCAP: moving aside";
            case GO_ON_PLEASE -> "MBCAP: go on, please";
            case OVERTAKING -> "MBCAP: overtaking";
            case EMERGENCY_LAND -> "MBCAP: emergency land";
        };
    }

    /** The track's lat, lon, alt at wall time {@code t}, linearly between samples. */
    private static double[] at(List<Line> track, double t) {
        for (int i = 1; i < track.size(); i++) {
            Line a = track.get(i - 1);
            Line b = track.get(i);
            if (a.t <= t && t <= b.t) {
                double f = b.t == a.t ? 0 : (t - a.t) / (b.t - a.t);
                return new double[] {a.d(0) + f * (b.d(0) - a.d(0)),
                    a.d(1) + f * (b.d(1) - a.d(1)), a.d(2) + f * (b.d(2) - a.d(2))};
            }
        }
        return null;
    }

    private static double metres(double lat1, double lon1, double lat2, double lon2) {
        double dn = Math.toRadians(lat2 - lat1) * 6_371_000;
        double de = Math.toRadians(lon2 - lon1) * 6_371_000
                * Math.cos(Math.toRadians((lat1 + lat2) / 2));
        return Math.hypot(dn, de);
    }
}
