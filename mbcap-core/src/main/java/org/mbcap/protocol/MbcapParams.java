package org.mbcap.protocol;

import com.fasterxml.jackson.annotation.JsonIgnore;
import org.mbcap.beacon.Beacon;
import org.mbcap.beacon.PointEncoding;

/**
 * Every parameter of one MBCAP variant, in SI units (seconds, metres, m/s), with the two
 * presets the paper compares: {@link #MBCAP_E} (Sensors 2019) and {@link #MBCAP_I} (the 2017
 * original). Values and names follow reference §1.1-1.2; load and save them with {@link
 * MbcapParamsJson}.
 *
 * @param name preset name, e.g. {@code "MBCAP-e"}
 * @param beaconPeriod time between two beacons [s] (200 ms)
 * @param beaconsPerPrediction beacons sent per prediction before it is rebuilt (5)
 * @param hopTime time between two predicted points [s] (0.5)
 * @param minSpeed below this ground speed only the current position is sent [m/s] (1)
 * @param beaconExpiry a beacon is forgotten this long after its data was captured [s] (10)
 * @param riskDistance horizontal distance below which two points clash [m] (20, strict)
 * @param riskAltitudeDifference vertical distance below which two points clash [m] (50)
 * @param riskTimeWindow two predicted points clash in time if |Δt| is below this [s] (0.5)
 * @param riskCheckPeriod CollisionDetector period, also dreact's time [s] (1)
 * @param packetLossThreshold beacons that may be lost in a row; dcomm's time is this times
 *     the beacon period (10, so 2 s)
 * @param gpsError expected GPS error, dGPS of Eq. 2 and GPSerror of Eq. 5 [m] (2.5)
 * @param curveError Eq. 5's curve error margin [m] (1.5)
 * @param positionError Eq. 5's margin for drift while hovering [m] (1)
 * @param safetyDistanceOverride if above 0, the move-aside distance ds instead of Eq. 5 [m]
 * @param brakingThreshold below this filtered acceleration only the current position is sent
 *     [m/s²] (-0.6)
 * @param standStillTimeout SStimeout of Fig. 2 [s] (5)
 * @param passingTimeout Ptimeout of Fig. 2: least time overtaking [s] (5)
 * @param overtakenDistance the overtaking ends once the other UAV is farther than this from
 *     the own position [m] (20, strict; reference §3.4 step 3.3 (iii))
 * @param resumeTimeout the "risk check timeout" of §4.4: after a state change, wait this long
 *     before adopting a UAV that says it avoids us [s] (4)
 * @param recheckTimeout after a conflict with a UAV is solved, ignore it this long [s] (5)
 * @param globalTimeout Gtimeout of Fig. 2: longest stay in any state but Normal [s] (120)
 * @param maxWaypointDistance waypoints sent in Stand still lie within this distance [m] (400)
 * @param missionEndDistance this close to the last waypoint only the position is sent [m] (2)
 * @param safeSpotTolerance the safe spot counts as reached within this distance [m] (1)
 * @param stabilizationSpeed a UAV counts as stopped at or below this speed [m/s] (0.6)
 * @param stopTimeout longest wait for a stop after braking; also the least time between two
 *     asks for a resume or an emergency landing the copter has not taken [s] (5)
 * @param stabilizationTimeout longest wait for a stop at the safe spot [s] (10)
 * @param lookAhead how many points are predicted (Eq. 2 or fixed)
 * @param brakeModel dbrake of Eq. 2
 * @param pointEncoding float64 (MBCAP-e) or float32 (MBCAP-i) points on the wire
 * @param plus the rules MBCAP-e+ adds, {@link PlusRules#PAPER} (all off) for the paper's two
 */
public record MbcapParams(
        String name,
        double beaconPeriod,
        int beaconsPerPrediction,
        double hopTime,
        double minSpeed,
        double beaconExpiry,
        double riskDistance,
        double riskAltitudeDifference,
        double riskTimeWindow,
        double riskCheckPeriod,
        int packetLossThreshold,
        double gpsError,
        double curveError,
        double positionError,
        double safetyDistanceOverride,
        double brakingThreshold,
        double standStillTimeout,
        double passingTimeout,
        double overtakenDistance,
        double resumeTimeout,
        double recheckTimeout,
        double globalTimeout,
        double maxWaypointDistance,
        double missionEndDistance,
        double safeSpotTolerance,
        double stabilizationSpeed,
        double stopTimeout,
        double stabilizationTimeout,
        LookAhead lookAhead,
        BrakeModel brakeModel,
        PointEncoding pointEncoding,
        PlusRules plus) {

    /** The protocol of the paper (Sensors 2019), with the reference's HEAD constants. */
    public static final MbcapParams MBCAP_E = new MbcapParams("MBCAP-e",
            0.2, 5, 0.5, 1.0, 10.0,
            20.0, 50.0, 0.5, 1.0, 10,
            2.5, 1.5, 1.0, 0.0, -0.6,
            5.0, 5.0, 20.0, 4.0, 5.0, 120.0,
            400.0, 2.0, 1.0, 0.6, 5.0, 10.0,
            LookAhead.EQUATION_2, BrakeModel.LOITER_FIT, PointEncoding.DOUBLE, PlusRules.PAPER);

    /**
     * The original protocol the paper compares against (reference Decision 1): 50 predicted
     * points (25 s) as float32, so 640-byte beacons; a static 90 m reaction distance; a 20 m
     * move-aside distance; the 2017 settings of reference §12: a risk time range of 3 s, a risk
     * check every 2 s, passing 3 s, deadlock 60 s.
     */
    public static final MbcapParams MBCAP_I = new MbcapParams("MBCAP-i",
            0.2, 5, 0.5, 1.0, 10.0,
            20.0, 50.0, 3.0, 2.0, 10,
            2.5, 1.5, 0.1, 20.0, -0.6,
            5.0, 3.0, 20.0, 4.0, 5.0, 60.0,
            400.0, 2.0, 1.0, 0.6, 5.0, 10.0,
            LookAhead.fixed(50, 90.0), BrakeModel.LOITER_FIT, PointEncoding.FLOAT,
            PlusRules.PAPER);

    /**
     * MBCAP-e+ (issue 20, docs/mbcap-e-plus.md): MBCAP-e's beacon, prediction and priority
     * rules and values, extended for conflicts among more than two UAVs: every rule of {@link
     * PlusRules} on.
     */
    public static final MbcapParams MBCAP_E_PLUS = new MbcapParams("MBCAP-e+",
            0.2, 5, 0.5, 1.0, 10.0,
            20.0, 50.0, 0.5, 1.0, 10,
            2.5, 1.5, 1.0, 0.0, -0.6,
            5.0, 5.0, 20.0, 4.0, 5.0, 120.0,
            400.0, 2.0, 1.0, 0.6, 5.0, 10.0,
            LookAhead.EQUATION_2, BrakeModel.LOITER_FIT, PointEncoding.DOUBLE, PlusRules.ALL);

    /** Checks every value is in a range the protocol can work with. */
    public MbcapParams {
        require(name != null && !name.isBlank(), "name", "must not be blank");
        positive(beaconPeriod, "beaconPeriod");
        require(beaconsPerPrediction >= 1, "beaconsPerPrediction", "must be >= 1");
        positive(hopTime, "hopTime");
        nonNegative(minSpeed, "minSpeed");
        positive(beaconExpiry, "beaconExpiry");
        positive(riskDistance, "riskDistance");
        positive(riskAltitudeDifference, "riskAltitudeDifference");
        positive(riskTimeWindow, "riskTimeWindow");
        positive(riskCheckPeriod, "riskCheckPeriod");
        require(packetLossThreshold >= 0, "packetLossThreshold", "must be >= 0");
        nonNegative(gpsError, "gpsError");
        nonNegative(curveError, "curveError");
        nonNegative(positionError, "positionError");
        nonNegative(safetyDistanceOverride, "safetyDistanceOverride");
        require(Double.isFinite(brakingThreshold) && brakingThreshold <= 0, "brakingThreshold",
                "must be <= 0 m/s²");
        nonNegative(standStillTimeout, "standStillTimeout");
        nonNegative(passingTimeout, "passingTimeout");
        positive(overtakenDistance, "overtakenDistance");
        nonNegative(resumeTimeout, "resumeTimeout");
        nonNegative(recheckTimeout, "recheckTimeout");
        positive(globalTimeout, "globalTimeout");
        positive(maxWaypointDistance, "maxWaypointDistance");
        nonNegative(missionEndDistance, "missionEndDistance");
        positive(safeSpotTolerance, "safeSpotTolerance");
        nonNegative(stabilizationSpeed, "stabilizationSpeed");
        nonNegative(stopTimeout, "stopTimeout");
        nonNegative(stabilizationTimeout, "stabilizationTimeout");
        require(lookAhead != null, "lookAhead", "is required");
        require(brakeModel != null, "brakeModel", "is required");
        require(pointEncoding != null, "pointEncoding", "is required");
        require(plus != null, "plus", "is required");
        require(plus.beaconJitter() < beaconPeriod / 2, "plus.beaconJitter",
                "must be below half the beacon period");
    }

    /** Returns the preset called {@code name} ("MBCAP-e", "MBCAP-i" or "MBCAP-e+", any case). */
    public static MbcapParams preset(String name) {
        for (MbcapParams p : new MbcapParams[] {MBCAP_E, MBCAP_I, MBCAP_E_PLUS}) {
            if (p.name.equalsIgnoreCase(name)) {
                return p;
            }
        }
        throw new IllegalArgumentException("unknown preset '" + name
                + "': use MBCAP-e, MBCAP-i or MBCAP-e+");
    }

    /**
     * Returns ds, the distance a low-priority UAV keeps from the other's path: paper Eq. 5,
     * ds = 2 GPSerror + curveerror + positionerror (7.5 m by default), unless overridden.
     */
    @JsonIgnore
    public double safetyDistance() {
        if (safetyDistanceOverride > 0) {
            return safetyDistanceOverride;
        }
        return 2 * gpsError + curveError + positionError;
    }

    /**
     * Returns the look-ahead distance d(v) [m] at ground speed {@code speed} [m/s]: Eq. 2,
     * d = dGPS + dbrake(v) + dreact + dcomm, with dreact = riskCheckPeriod · v and dcomm =
     * packetLossThreshold · beaconPeriod · v, in real seconds (reference Decision 4; the
     * reference truncates dreact's time to whole seconds). 0 below {@link #minSpeed()}.
     */
    public double lookAheadDistance(double speed) {
        if (speed < minSpeed) {
            return 0.0;
        }
        if (lookAhead.mode() == LookAhead.Mode.FIXED) {
            return lookAhead.fixedDistance();
        }
        double reaction = riskCheckPeriod * speed;
        double communication = packetLossThreshold * beaconPeriod * speed;
        return gpsError + brakeModel.stoppingDistance(speed) + reaction + communication;
    }

    /**
     * Returns N, the number of predicted points after the current one at ground speed
     * {@code speed} [m/s]: ceil(d / (v · hop)) for Eq. 2, fixed otherwise; 0 below the minimum
     * speed. A beacon then carries N + 1 points, at most {@link
     * org.mbcap.beacon.Beacon#MAX_POINTS}.
     */
    public int predictedPointsAfterFirst(double speed) {
        if (speed < minSpeed || speed <= 0) {
            return 0;
        }
        int n;
        if (lookAhead.mode() == LookAhead.Mode.FIXED) {
            n = lookAhead.fixedPointsAfterFirst();
        } else {
            n = (int) Math.ceil(lookAheadDistance(speed) / (speed * hopTime) - 1e-9);
        }
        return Math.min(n, Beacon.MAX_POINTS - 1);
    }

    /** Returns the beacon period [ns]. */
    public long beaconPeriodNanos() {
        return nanos(beaconPeriod);
    }

    /** Returns the beacon jitter of {@link PlusRules#beaconJitter} [ns]; 0 for the paper's. */
    public long beaconJitterNanos() {
        return nanos(plus.beaconJitter());
    }

    /** Returns the hop time between predicted points [ns]. */
    public long hopNanos() {
        return nanos(hopTime);
    }

    /** Returns the CollisionDetector period [ns]. */
    public long riskCheckPeriodNanos() {
        return nanos(riskCheckPeriod);
    }

    /** Converts seconds to nanoseconds, rounding to the nearest. */
    public static long nanos(double seconds) {
        return Math.round(seconds * 1e9);
    }

    private static void positive(double v, String field) {
        require(Double.isFinite(v) && v > 0, field, "must be > 0, was " + v);
    }

    private static void nonNegative(double v, String field) {
        require(Double.isFinite(v) && v >= 0, field, "must be >= 0, was " + v);
    }

    private static void require(boolean ok, String field, String reason) {
        if (!ok) {
            throw new IllegalArgumentException(field + " " + reason);
        }
    }
}
