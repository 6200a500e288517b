package org.mbcap.sim.sitl;

import java.util.List;

/**
 * When a booting ArduCopter can do what, in seconds after the first TCP connection (SITL waits
 * for its client before it starts): first heartbeat, the heartbeat gap, 3-D fix, home, the EKF
 * using GPS, an absolute position in EKF_STATUS_REPORT, the first accepted arm, and the PreArm
 * texts each refused arm gets before that. The figures are measured on real SITLs
 * (arducopter-measured.md §7 and data/arducopter-measured.json {@code timings}: times from
 * spawning the process, less the 1.0 s to the TCP connect).
 *
 * @param firstHeartbeat the first HEARTBEAT [s]
 * @param gapStart when the boot's silence starts (nothing sent at all) [s]
 * @param gapLength how long it lasts [s]; 0 for none
 * @param attitude when the EKF has an attitude (EKF_STATUS_REPORT flags other than 0) [s]
 * @param fix a 3-D fix: GPS_RAW_INT fix_type 3 and GLOBAL_POSITION_INT not 0,0 [s]
 * @param home HOME_POSITION is known (and GET_HOME_POSITION no longer FAILED) [s]
 * @param usingGps the "EKF... is using GPS" STATUSTEXTs [s]
 * @param positionAbsolute EKF_STATUS_REPORT has EKF_POS_HORIZ_ABS, out of CONST_POS_MODE [s]
 * @param armable the first arm accepted [s]
 * @param refusals what a refused arm says, each from its start, in order of time
 * @param displayFirst when the autopilot first says, unasked, why it cannot arm [s]:
 *     ArduCopter's 1 Hz pre-arm check shows its failures every 30 s, the first time half-way
 *     ({@code PREARM_DISPLAY_PERIOD/2}, AP_Arming_Copter::update)
 * @param displayPeriod how often it says it again [s]
 */
public record BootTimeline(double firstHeartbeat, double gapStart, double gapLength,
        double attitude, double fix, double home, double usingGps, double positionAbsolute,
        double armable, List<Refusal> refusals, double displayFirst, double displayPeriod) {

    /** ArduCopter's PREARM_DISPLAY_PERIOD [s]. */
    public static final double DISPLAY_PERIOD = 30;

    /** A start-up whose pre-arm failures show at 15 s and every 30 s, as ArduCopter's do. */
    public BootTimeline(double firstHeartbeat, double gapStart, double gapLength,
            double attitude, double fix, double home, double usingGps, double positionAbsolute,
            double armable, List<Refusal> refusals) {
        this(firstHeartbeat, gapStart, gapLength, attitude, fix, home, usingGps,
                positionAbsolute, armable, refusals, DISPLAY_PERIOD / 2, DISPLAY_PERIOD);
    }

    /**
     * The STATUSTEXTs of an arm refused from {@code from} [s] on (until the next refusal's).
     *
     * @param from when these texts start [s]
     * @param texts what each refused arm sends, as ArduCopter's arming checks word it
     */
    public record Refusal(double from, List<String> texts) {
        /** Copies the texts. */
        public Refusal {
            texts = List.copyOf(texts);
        }
    }

    /** Checks the order and copies the refusals. */
    public BootTimeline {
        refusals = List.copyOf(refusals);
        double[] ordered = {0, firstHeartbeat, fix, home, usingGps, armable};
        for (int i = 1; i < ordered.length; i++) {
            if (!(ordered[i] >= ordered[i - 1])) {
                throw new IllegalArgumentException("boot times out of order: " + this);
            }
        }
        if (!(gapLength >= 0) || !(positionAbsolute <= armable) || !(attitude >= 0)) {
            throw new IllegalArgumentException("bad boot gap or EKF times: " + this);
        }
    }

    /**
     * Returns this start-up with every time times {@code factor} (0 to 1): 0.1 is ten times
     * quicker, 0 is ready at once (no gap, no refusal).
     */
    public BootTimeline scaled(double factor) {
        if (!(factor >= 0 && factor <= 1)) {
            throw new IllegalArgumentException("--boot-scale must be in [0, 1]: " + factor);
        }
        List<Refusal> r = refusals.stream().map(x -> new Refusal(x.from() * factor, x.texts()))
                .toList();
        return new BootTimeline(firstHeartbeat * factor, gapStart * factor, gapLength * factor,
                attitude * factor, fix * factor, home * factor, usingGps * factor,
                positionAbsolute * factor, armable * factor, r, displayFirst * factor,
                displayPeriod * factor);
    }

    /** Returns the texts of an arm refused at {@code t} [s], empty once it is armable. */
    public List<String> refusalAt(double t) {
        List<String> out = List.of();
        if (t >= armable) {
            return out;
        }
        for (Refusal r : refusals) {
            if (t >= r.from()) {
                out = r.texts();
            }
        }
        return out;
    }
}
