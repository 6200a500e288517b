package org.mbcap.sim.copter;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;

/**
 * Flies every manoeuvre the real ArduCopter SITLs were measured with on the virtual copter of a
 * {@link VehicleProfile} and puts each of our figures beside the measured one
 * (docs/copter-test/README.md): stop distance and time in BRAKE and LOITER per speed, time and
 * distance to 90 % of WPNAV_SPEED, corner closest approach, turn start and slowest speed per
 * angle and speed, the take-off, the landing and the GUIDED 20 m move.
 *
 * <p>{@code arducopter-3.5} is compared with ArduCopter 3.5.7; {@code arducopter-4} with 4.7 at
 * its defaults and, with ANGLE_MAX set to 45 deg, with the 4.7-angle45 set (12 and 15 m/s).
 */
public final class CopterTest {

    /** The largest relative difference a row may have [fraction]. */
    public static final double TOLERANCE = 0.15;

    private static final double[] SPEEDS = {2, 4, 5, 6, 8, 10, 12, 15};
    private static final double[] ANGLE45_SPEEDS = {12, 15};
    private static final double[] CORNER_SPEEDS = {5, 10, 15};
    private static final int[] TURNS = {45, 90, 135};

    /** How a row compares. */
    public enum Verdict {
        /** Within {@link #TOLERANCE} of the measured mean (or of its floor, see the row). */
        WITHIN,
        /**
         * Further off than that, where the measured runs themselves spread by more than the
         * tolerance (a mean of two behaviours), but within the tolerance of their range.
         */
        WITHIN_RUNS,
        /** Outside both. */
        OFF,
        /** The data file has no figure for it (no real run reached it). */
        NO_FIGURE
    }

    /**
     * One comparison.
     *
     * @param dataSet the measured data set ("3.5.7", "4.7", "4.7-angle45")
     * @param manoeuvre what was flown, e.g. "BRAKE from 10 m/s"
     * @param quantity what was measured, e.g. "stop distance"
     * @param unit its unit
     * @param ours our figure (NaN if our copter never got there)
     * @param measured the measured figure, if the data has one
     * @param floor the absolute difference that always counts as close: the measurement's own
     *     resolution for figures near zero [unit]
     * @param verdict how it compares
     */
    public record Row(String dataSet, String manoeuvre, String quantity, String unit,
            double ours, Optional<MeasuredArduCopter.Figure> measured, double floor,
            Verdict verdict) {

        /** Returns (ours − measured) / measured, NaN without a figure. */
        public double relativeError() {
            return measured.map(m -> (ours - m.mean()) / m.mean()).orElse(Double.NaN);
        }

        /** Tells whether the row passes: within the tolerance or the runs, or no figure. */
        public boolean passes() {
            return verdict != Verdict.OFF;
        }
    }

    private CopterTest() {
    }

    /** Flies every manoeuvre for {@code profile} at physics step {@code dt} s. */
    public static List<Row> run(VehicleProfile profile, double dt) {
        List<Row> rows = new ArrayList<>();
        CopterConfig base = profile.defaults();
        switch (profile.generation()) {
            case ARDUCOPTER_3_5 -> rows.addAll(set(profile, base, "3.5.7", SPEEDS, true, dt));
            case ARDUCOPTER_4 -> {
                rows.addAll(set(profile, base, "4.7", SPEEDS, true, dt));
                CopterConfig steep = base.toBuilder().angleMaxDeg(45).build();
                rows.addAll(set(profile, steep, "4.7-angle45", ANGLE45_SPEEDS, false, dt));
            }
            default -> throw new IllegalStateException("unknown generation");
        }
        return List.copyOf(rows);
    }

    private static List<Row> set(VehicleProfile profile, CopterConfig base, String set,
            double[] speeds, boolean full, double dt) {
        MeasuredArduCopter data = MeasuredArduCopter.get();
        List<Row> rows = new ArrayList<>();
        for (double v : speeds) {
            String s = key(v);
            Manoeuvres.Straight brake = Manoeuvres.straight(profile, base, v, false, dt);
            Manoeuvres.Straight loiter = Manoeuvres.straight(profile, base, v, true, dt);
            rows.add(row(data, set, "AUTO from hover at " + s + " m/s", "time to 90 %", "s",
                    brake.t90(), 0, "accel_from_hover", s, "t90_s"));
            rows.add(row(data, set, "AUTO from hover at " + s + " m/s", "distance to 90 %", "m",
                    brake.d90(), 0, "accel_from_hover", s, "d90_m"));
            rows.add(row(data, set, "BRAKE from " + s + " m/s", "stop distance", "m",
                    brake.stopDistance(), 0, "stop", "BRAKE", s, "d_stop_m"));
            rows.add(row(data, set, "BRAKE from " + s + " m/s", "stop time", "s",
                    brake.stopTime(), 0, "stop", "BRAKE", s, "t_stop_s"));
            rows.add(row(data, set, "LOITER from " + s + " m/s", "stop distance", "m",
                    loiter.stopDistance(), 0, "stop", "LOITER", s, "d_stop_m"));
            rows.add(row(data, set, "LOITER from " + s + " m/s", "stop time", "s",
                    loiter.stopTime(), 0, "stop", "LOITER", s, "t_stop_s"));
        }
        double[] cornerSpeeds = full ? CORNER_SPEEDS : new double[] {15};
        for (double v : cornerSpeeds) {
            String s = key(v);
            List<Manoeuvres.Corner> corners = Manoeuvres.corners(profile, base, v, dt);
            for (int k = 0; k < TURNS.length; k++) {
                Manoeuvres.Corner c = corners.get(k);
                String what = TURNS[k] + " deg corner at " + s + " m/s";
                String turn = TURNS[k] + "deg";
                // Floors: 3.5.7 got its waypoints as float32 (0.4 m steps north); the turn start
                // is defined by a 0.5 m departure from the line.
                rows.add(row(data, set, what, "closest approach", "m", c.closest(), 0.4,
                        "corner", turn, s, "closest_m"));
                rows.add(row(data, set, what, "turn start before the waypoint", "m",
                        c.turnStart(), 0.5, "corner", turn, s, "turn_start_xt05_m"));
                rows.add(row(data, set, what, "slowest speed", "m/s", c.minSpeed(), 0,
                        "corner", turn, s, "v_min_mps"));
            }
        }
        if (full) {
            double delay = data.figure(set, "takeoff_guided_30m", "t_cmd_after_arm_s")
                    .map(MeasuredArduCopter.Figure::mean).orElse(0.5);
            Manoeuvres.Takeoff t = Manoeuvres.takeoff(profile, base, delay, dt);
            rows.add(row(data, set, "GUIDED take-off to 30 m", "arm to 27 m", "s", t.to27m(), 0,
                    "takeoff_guided_30m", "t_90pct_target_s"));
            rows.add(row(data, set, "GUIDED take-off to 30 m", "climb rate 5-25 m", "m/s",
                    t.climbRate(), 0, "takeoff_guided_30m", "climb_rate_5_to_25m_mps"));
            Manoeuvres.Landing l = Manoeuvres.landing(profile, base, dt);
            rows.add(row(data, set, "LAND from 30 m", "descent rate 25-15 m", "m/s",
                    l.rateHigh(), 0, "landing_LAND_mode", "rate_25_to_15m_mps"));
            rows.add(row(data, set, "LAND from 30 m", "descent rate 8-2 m", "m/s", l.rateLow(),
                    0, "landing_LAND_mode", "rate_8_to_2m_mps"));
            rows.add(row(data, set, "LAND from 30 m", "command to 10 m", "s", l.toTenMetres(),
                    0, "landing_LAND_mode", "t_to_10m_s"));
            rows.add(row(data, set, "LAND from 30 m", "command to touch-down", "s",
                    l.touchdown(), 0, "landing_LAND_mode", "t_touchdown_s"));
            Manoeuvres.Sideways g = Manoeuvres.sideways(profile, base, dt);
            rows.add(row(data, set, "GUIDED 20 m sideways", "time to 50 %", "s", g.t50(), 0,
                    "guided_20m", "default", "t50_s"));
            rows.add(row(data, set, "GUIDED 20 m sideways", "time to 90 %", "s", g.t90(), 0,
                    "guided_20m", "default", "t90_s"));
            rows.add(row(data, set, "GUIDED 20 m sideways", "peak speed", "m/s", g.peakSpeed(),
                    0, "guided_20m", "default", "peak_speed_mps"));
        }
        return rows;
    }

    private static Row row(MeasuredArduCopter data, String set, String manoeuvre,
            String quantity, String unit, double ours, double floor, String... path) {
        Optional<MeasuredArduCopter.Figure> m = data.figure(set, path);
        return new Row(set, manoeuvre, quantity, unit, ours, m, floor, verdict(ours, m, floor));
    }

    /** Judges {@code ours} against {@code measured}: see {@link Verdict}. */
    static Verdict verdict(double ours, Optional<MeasuredArduCopter.Figure> measured,
            double floor) {
        if (measured.isEmpty()) {
            return Verdict.NO_FIGURE;
        }
        MeasuredArduCopter.Figure m = measured.get();
        if (!Double.isFinite(ours)) {
            return Verdict.OFF;
        }
        double diff = Math.abs(ours - m.mean());
        if (diff <= Math.max(TOLERANCE * Math.abs(m.mean()), floor)) {
            return Verdict.WITHIN;
        }
        boolean spread = m.n() > 1 && m.min() > 0 && m.max() > (1 + TOLERANCE) * m.min();
        if (spread && ours >= (1 - TOLERANCE) * m.min() && ours <= (1 + TOLERANCE) * m.max()) {
            return Verdict.WITHIN_RUNS;
        }
        return Verdict.OFF;
    }

    private static String key(double v) {
        return v == Math.rint(v) ? String.valueOf((long) v) : String.format(Locale.ROOT, "%s", v);
    }
}
