package org.mbcap.sim.copter;

/**
 * The virtual copter's autopilot parameters, in SI units: ArduCopter's navigation and LOITER
 * parameters (mavlink-notes §2.7; the values each version's SITL read back, kept in
 * docs/copter-test/data), the mission end, and the latencies of the link. Each {@link
 * VehicleProfile} has its defaults: {@link #ARDUCOPTER_3_5_DEFAULTS} and {@link
 * #ARDUCOPTER_4_DEFAULTS}. A parameter one generation does not have keeps a value the other
 * generation's laws never read.
 *
 * @param wpSpeed planned horizontal speed, WPNAV_SPEED [m/s], 1..15
 * @param wpAccel horizontal acceleration of waypoint navigation, WPNAV_ACCEL [m/s²]
 * @param wpJerk S-curve jerk, WPNAV_JERK (4.x) [m/s³]
 * @param wpRadius waypoint radius, WPNAV_RADIUS [m]
 * @param cornerAccel corner acceleration, WPNAV_ACCEL_C (4.x; 0 means 2·WPNAV_ACCEL) [m/s²]
 * @param climbSpeed climb rate, WPNAV_SPEED_UP [m/s]
 * @param descentSpeed descent rate, WPNAV_SPEED_DN (LAND above landAltLow uses it) [m/s]
 * @param landSpeed final landing speed, LAND_SPEED [m/s]
 * @param landAltLow height above ground below which LAND descends at landSpeed, LAND_ALT_LOW (3.5:
 *     fixed 10 m) [m]
 * @param accelZ vertical acceleration, WPNAV_ACCEL_Z [m/s²]
 * @param jerkZ vertical jerk of the position controller's shaping, PSC_JERK_Z (4.x) [m/s³]
 * @param jerkXY horizontal jerk of the position controller: PSC_JERK_XY in 4.x, the fixed 17 m/s³
 *     of 3.5's waypoint controller [m/s³]
 * @param angleMaxDeg lean limit, ANGLE_MAX [deg]; the horizontal thrust is g·tan of it
 * @param loiterSpeed LOITER's speed limit, WPNAV_LOIT_SPEED (3.5) or LOIT_SPEED (4.x) [m/s]
 * @param loiterAccel LOITER's acceleration, WPNAV_LOIT_MAXA (3.5) or LOIT_ACC_MAX (4.x) [m/s²]
 * @param loiterMinAccel LOITER's smallest stop deceleration, WPNAV_LOIT_MINA (3.5) [m/s²]
 * @param loiterJerk LOITER's jerk: WPNAV_LOIT_JERK (3.5) or LOIT_BRK_JERK (4.x) [m/s³]
 * @param loiterBrakeAccel LOITER's braking deceleration once the sticks are centred,
 *     LOIT_BRK_ACCEL (4.x) [m/s²]
 * @param loiterBrakeDelay delay of that braking after the sticks are centred, LOIT_BRK_DELAY (4.x)
 *     [s]
 * @param rtlAltitude lowest return altitude above home, RTL_ALT [m]
 * @param rtlLoiterSeconds hover above home before the RTL descent, RTL_LOIT_TIME [s]
 * @param commandLatency from a command call to its effect (the autopilot's COMMAND_ACK latency) [s]
 * @param telemetryLatency age of the reported position when a sample is taken (GPS delay plus
 *     link) [s]
 * @param telemetryRateHz how often the engine should call {@code sample}: GLOBAL_POSITION_INT at 4
 *     Hz (reference §1.7) [Hz]
 * @param missionEnd what the copter does when its mission ends at a waypoint
 * @param disarmDelay an armed copter left on the ground disarms after this, DISARM_DELAY [s]; 0
 *     never does
 * @param landDetectorSeconds after touch-down in a landing, the land detector confirms and the
 *     copter disarms after this (LAND_DETECTOR_TRIGGER_SEC) [s]
 */
public record CopterConfig(double wpSpeed, double wpAccel, double wpJerk, double wpRadius,
        double cornerAccel, double climbSpeed, double descentSpeed, double landSpeed,
        double landAltLow, double accelZ, double jerkZ, double jerkXY, double angleMaxDeg,
        double loiterSpeed, double loiterAccel, double loiterMinAccel, double loiterJerk,
        double loiterBrakeAccel, double loiterBrakeDelay, double rtlAltitude,
        double rtlLoiterSeconds, double commandLatency, double telemetryLatency,
        double telemetryRateHz, MissionEnd missionEnd, double disarmDelay,
        double landDetectorSeconds) {

    /** Standard gravity [m/s²]. */
    public static final double GRAVITY = 9.80665;

    /**
     * ArduCopter 3.5.7's defaults (docs/copter-test/data/arducopter-measured.json, params read
     * back).
     */
    public static final CopterConfig ARDUCOPTER_3_5_DEFAULTS = new CopterConfig(
            5.0, 1.0, 1.0, 2.0, 0, 2.5, 1.5, 0.5, 10.0, 1.0, 5.0, 17.0, 45.0, 5.0, 2.5, 0.25,
            10.0, 0, 0, 15.0, 5.0, 0.02, 0.1, 4.0, MissionEnd.HOLD, 10.0, 1.0);

    /**
     * ArduCopter 4.7's defaults (docs/copter-test/data/arducopter-measured.json, params read back).
     */
    public static final CopterConfig ARDUCOPTER_4_DEFAULTS = new CopterConfig(
            10.0, 2.5, 1.0, 2.0, 0, 2.5, 1.5, 0.5, 10.0, 1.0, 5.0, 5.0, 30.0, 12.5, 5.0, 0.25,
            5.0, 2.5, 1.0, 15.0, 5.0, 0.005, 0.1, 4.0, MissionEnd.HOLD, 10.0, 1.0);

    /**
     * ArduCopter 4.x's defaults, the ones the SITL-style MAVLink copter answers with (sim/sitl).
     */
    public static final CopterConfig ARDUCOPTER_DEFAULTS = ARDUCOPTER_4_DEFAULTS;

    /** Checks every parameter is in the range the model supports. */
    public CopterConfig {
        check("wpSpeed", wpSpeed, 1, 15);
        check("wpAccel", wpAccel, 0.05, 10);
        check("wpJerk", wpJerk, 0.05, 20);
        check("wpRadius", wpRadius, 0.05, 10);
        check("cornerAccel", cornerAccel, 0, 20);
        check("climbSpeed", climbSpeed, 0.1, 10);
        check("descentSpeed", descentSpeed, 0.1, 10);
        check("landSpeed", landSpeed, 0.05, 5);
        check("landAltLow", landAltLow, 0, 100);
        check("accelZ", accelZ, 0.1, 10);
        check("jerkZ", jerkZ, 0.1, 50);
        check("jerkXY", jerkXY, 0.1, 50);
        check("angleMaxDeg", angleMaxDeg, 10, 80);
        check("loiterSpeed", loiterSpeed, 0.2, 30);
        check("loiterAccel", loiterAccel, 0.1, 10);
        check("loiterMinAccel", loiterMinAccel, 0, 10);
        check("loiterJerk", loiterJerk, 0.1, 50);
        check("loiterBrakeAccel", loiterBrakeAccel, 0, 10);
        check("loiterBrakeDelay", loiterBrakeDelay, 0, 10);
        check("rtlAltitude", rtlAltitude, 0, 1000);
        check("rtlLoiterSeconds", rtlLoiterSeconds, 0, 600);
        check("commandLatency", commandLatency, 0, 5);
        check("telemetryLatency", telemetryLatency, 0, 2);
        check("telemetryRateHz", telemetryRateHz, 0.1, 100);
        check("disarmDelay", disarmDelay, 0, 600);
        check("landDetectorSeconds", landDetectorSeconds, 0, 60);
        if (missionEnd == null) {
            throw new IllegalArgumentException("missionEnd is required");
        }
    }

    private static void check(String name, double value, double min, double max) {
        if (!(value >= min && value <= max)) {
            throw new IllegalArgumentException(name + " must be in [" + min + ", " + max
                    + "]: " + value);
        }
    }

    /** Returns the horizontal acceleration the lean limit allows, g·tan(ANGLE_MAX) [m/s²]. */
    public double leanAccel() {
        return GRAVITY * Math.tan(Math.toRadians(angleMaxDeg));
    }

    /** Returns WPNAV_ACCEL_C as flown: 2·WPNAV_ACCEL when it is 0 [m/s²]. */
    public double cornerAccelInUse() {
        return cornerAccel > 0 ? cornerAccel : 2 * wpAccel;
    }

    /** Returns the time between two telemetry samples [ns]. */
    public long telemetryPeriodNanos() {
        return Math.round(1e9 / telemetryRateHz);
    }

    /** Returns the command latency [ns]. */
    public long commandLatencyNanos() {
        return Math.round(commandLatency * 1e9);
    }

    /** Returns a copy with planned speed {@code speed} [m/s]. */
    public CopterConfig withWpSpeed(double speed) {
        return toBuilder().wpSpeed(speed).build();
    }

    /** Returns a copy with end-of-mission behaviour {@code end}. */
    public CopterConfig withMissionEnd(MissionEnd end) {
        return toBuilder().missionEnd(end).build();
    }

    /** Returns a builder preset with these values. */
    public Builder toBuilder() {
        return new Builder(this);
    }

    /** Changes a few parameters of a config and builds the (validated) result. */
    public static final class Builder {
        private double wpSpeed;
        private double wpAccel;
        private double wpJerk;
        private double wpRadius;
        private double cornerAccel;
        private double climbSpeed;
        private double descentSpeed;
        private double landSpeed;
        private double landAltLow;
        private double accelZ;
        private double jerkZ;
        private double jerkXY;
        private double angleMaxDeg;
        private double loiterSpeed;
        private double loiterAccel;
        private double loiterMinAccel;
        private double loiterJerk;
        private double loiterBrakeAccel;
        private double loiterBrakeDelay;
        private double rtlAltitude;
        private double rtlLoiterSeconds;
        private double commandLatency;
        private double telemetryLatency;
        private double telemetryRateHz;
        private MissionEnd missionEnd;
        private double disarmDelay;
        private double landDetectorSeconds;

        private Builder(CopterConfig c) {
            wpSpeed = c.wpSpeed;
            wpAccel = c.wpAccel;
            wpJerk = c.wpJerk;
            wpRadius = c.wpRadius;
            cornerAccel = c.cornerAccel;
            climbSpeed = c.climbSpeed;
            descentSpeed = c.descentSpeed;
            landSpeed = c.landSpeed;
            landAltLow = c.landAltLow;
            accelZ = c.accelZ;
            jerkZ = c.jerkZ;
            jerkXY = c.jerkXY;
            angleMaxDeg = c.angleMaxDeg;
            loiterSpeed = c.loiterSpeed;
            loiterAccel = c.loiterAccel;
            loiterMinAccel = c.loiterMinAccel;
            loiterJerk = c.loiterJerk;
            loiterBrakeAccel = c.loiterBrakeAccel;
            loiterBrakeDelay = c.loiterBrakeDelay;
            rtlAltitude = c.rtlAltitude;
            rtlLoiterSeconds = c.rtlLoiterSeconds;
            commandLatency = c.commandLatency;
            telemetryLatency = c.telemetryLatency;
            telemetryRateHz = c.telemetryRateHz;
            missionEnd = c.missionEnd;
            disarmDelay = c.disarmDelay;
            landDetectorSeconds = c.landDetectorSeconds;
        }

        /** Sets wpSpeed: planned horizontal speed, WPNAV_SPEED. */
        public Builder wpSpeed(double v) {
            wpSpeed = v;
            return this;
        }

        /** Sets wpAccel: horizontal acceleration of waypoint navigation, WPNAV_ACCEL. */
        public Builder wpAccel(double v) {
            wpAccel = v;
            return this;
        }

        /** Sets wpJerk: S-curve jerk, WPNAV_JERK (4.x). */
        public Builder wpJerk(double v) {
            wpJerk = v;
            return this;
        }

        /** Sets wpRadius: waypoint radius, WPNAV_RADIUS. */
        public Builder wpRadius(double v) {
            wpRadius = v;
            return this;
        }

        /** Sets cornerAccel: corner acceleration, WPNAV_ACCEL_C (4.x; 0 means 2·WPNAV_ACCEL). */
        public Builder cornerAccel(double v) {
            cornerAccel = v;
            return this;
        }

        /** Sets climbSpeed: climb rate, WPNAV_SPEED_UP. */
        public Builder climbSpeed(double v) {
            climbSpeed = v;
            return this;
        }

        /** Sets descentSpeed: descent rate, WPNAV_SPEED_DN (LAND above landAltLow uses it). */
        public Builder descentSpeed(double v) {
            descentSpeed = v;
            return this;
        }

        /** Sets landSpeed: final landing speed, LAND_SPEED. */
        public Builder landSpeed(double v) {
            landSpeed = v;
            return this;
        }

        /**
         * Sets landAltLow: height above ground below which LAND descends at landSpeed, LAND_ALT_LOW
         * (3.5: fixed 10 m).
         */
        public Builder landAltLow(double v) {
            landAltLow = v;
            return this;
        }

        /** Sets accelZ: vertical acceleration, WPNAV_ACCEL_Z. */
        public Builder accelZ(double v) {
            accelZ = v;
            return this;
        }

        /** Sets jerkZ: vertical jerk of the position controller's shaping, PSC_JERK_Z (4.x). */
        public Builder jerkZ(double v) {
            jerkZ = v;
            return this;
        }

        /**
         * Sets jerkXY: horizontal jerk of the position controller: PSC_JERK_XY in 4.x, the fixed 17
         * m/s³ of 3.5's waypoint controller.
         */
        public Builder jerkXY(double v) {
            jerkXY = v;
            return this;
        }

        /** Sets angleMaxDeg: lean limit, ANGLE_MAX. */
        public Builder angleMaxDeg(double v) {
            angleMaxDeg = v;
            return this;
        }

        /** Sets loiterSpeed: LOITER's speed limit, WPNAV_LOIT_SPEED (3.5) or LOIT_SPEED (4.x). */
        public Builder loiterSpeed(double v) {
            loiterSpeed = v;
            return this;
        }

        /** Sets loiterAccel: LOITER's acceleration, WPNAV_LOIT_MAXA (3.5) or LOIT_ACC_MAX (4.x). */
        public Builder loiterAccel(double v) {
            loiterAccel = v;
            return this;
        }

        /** Sets loiterMinAccel: LOITER's smallest stop deceleration, WPNAV_LOIT_MINA (3.5). */
        public Builder loiterMinAccel(double v) {
            loiterMinAccel = v;
            return this;
        }

        /** Sets loiterJerk: LOITER's jerk: WPNAV_LOIT_JERK (3.5) or LOIT_BRK_JERK (4.x). */
        public Builder loiterJerk(double v) {
            loiterJerk = v;
            return this;
        }

        /**
         * Sets loiterBrakeAccel: LOITER's braking deceleration once the sticks are centred,
         * LOIT_BRK_ACCEL (4.x).
         */
        public Builder loiterBrakeAccel(double v) {
            loiterBrakeAccel = v;
            return this;
        }

        /**
         * Sets loiterBrakeDelay: delay of that braking after the sticks are centred, LOIT_BRK_DELAY
         * (4.x).
         */
        public Builder loiterBrakeDelay(double v) {
            loiterBrakeDelay = v;
            return this;
        }

        /** Sets rtlAltitude: lowest return altitude above home, RTL_ALT. */
        public Builder rtlAltitude(double v) {
            rtlAltitude = v;
            return this;
        }

        /** Sets rtlLoiterSeconds: hover above home before the RTL descent, RTL_LOIT_TIME. */
        public Builder rtlLoiterSeconds(double v) {
            rtlLoiterSeconds = v;
            return this;
        }

        /**
         * Sets commandLatency: from a command call to its effect (the autopilot's COMMAND_ACK
         * latency).
         */
        public Builder commandLatency(double v) {
            commandLatency = v;
            return this;
        }

        /**
         * Sets telemetryLatency: age of the reported position when a sample is taken (GPS delay
         * plus link).
         */
        public Builder telemetryLatency(double v) {
            telemetryLatency = v;
            return this;
        }

        /**
         * Sets telemetryRateHz: how often the engine should call {@code sample}:
         * GLOBAL_POSITION_INT at 4 Hz (reference §1.7).
         */
        public Builder telemetryRateHz(double v) {
            telemetryRateHz = v;
            return this;
        }

        /** Sets missionEnd: what the copter does when its mission ends at a waypoint. */
        public Builder missionEnd(MissionEnd v) {
            missionEnd = v;
            return this;
        }

        /**
         * Sets disarmDelay: an armed copter left on the ground disarms after this, DISARM_DELAY.
         */
        public Builder disarmDelay(double v) {
            disarmDelay = v;
            return this;
        }

        /**
         * Sets landDetectorSeconds: after touch-down in a landing, the land detector confirms and
         * the copter disarms after this (LAND_DETECTOR_TRIGGER_SEC).
         */
        public Builder landDetectorSeconds(double v) {
            landDetectorSeconds = v;
            return this;
        }

        /** Builds and validates the config. */
        public CopterConfig build() {
            return new CopterConfig(wpSpeed, wpAccel, wpJerk, wpRadius, cornerAccel,
                    climbSpeed, descentSpeed, landSpeed, landAltLow, accelZ, jerkZ, jerkXY,
                    angleMaxDeg, loiterSpeed, loiterAccel, loiterMinAccel, loiterJerk,
                    loiterBrakeAccel, loiterBrakeDelay, rtlAltitude, rtlLoiterSeconds,
                    commandLatency, telemetryLatency, telemetryRateHz, missionEnd, disarmDelay,
                    landDetectorSeconds);
        }
    }
}
