package org.mbcap.sim.copter;

/**
 * The virtual copter's parameters, in SI units: ArduCopter 4.x navigation parameters
 * (mavlink-notes §2.7), the airframe's limits, the calibrated stop, and the latencies of the
 * link. {@link #ARDUCOPTER_DEFAULTS} holds the values used unless a run says otherwise.
 *
 * @param wpSpeed planned horizontal speed, WPNAV_SPEED [m/s], 1..15
 * @param wpAccel horizontal acceleration of the S-curves, WPNAV_ACCEL [m/s²]
 * @param wpJerk horizontal jerk of the S-curves, WPNAV_JERK [m/s³]
 * @param wpRadius waypoint radius, WPNAV_RADIUS [m]
 * @param climbSpeed climb rate, WPNAV_SPEED_UP [m/s]
 * @param descentSpeed descent rate, WPNAV_SPEED_DN (LAND_SPEED_HIGH 0 uses it) [m/s]
 * @param landSpeed final landing speed, LAND_SPEED [m/s]
 * @param landAltLow height above ground below which LAND descends at landSpeed,
 *     LAND_ALT_LOW [m]
 * @param accelZ vertical acceleration, WPNAV_ACCEL_Z [m/s²]
 * @param jerkZ vertical jerk, PSC_JERK_Z [m/s³]
 * @param angleMaxDeg lean limit, ANGLE_MAX [deg]; the horizontal thrust is g·tan of it
 * @param dragCoefficient airframe drag: drag acceleration = k·|va|·va for air velocity va
 *     [1/m]
 * @param rtlAltitude lowest return altitude above home, RTL_ALT [m]
 * @param rtlLoiterSeconds hover above home before the RTL descent, RTL_LOIT_TIME [s]
 * @param brakeTimeConstant time constant τ of the stop law dv/dt = −(v/τ + c·v²) [s]
 * @param brakeQuadratic the c of that law [1/m]
 * @param commandLatency from a command call to its effect [s]
 * @param telemetryLatency age of the reported position when a sample is taken (GPS delay
 *     plus link) [s]
 * @param telemetryRateHz how often the engine should call {@code sample}: GLOBAL_POSITION_INT
 *     at 4 Hz (reference §1.7) [Hz]
 * @param missionEnd what the copter does when its mission ends at a waypoint
 * @param disarmDelay an armed copter left on the ground disarms after this, DISARM_DELAY [s];
 *     0 never does
 * @param landDetectorSeconds after touch-down in a landing, the land detector confirms and
 *     the copter disarms after this (LAND_DETECTOR_TRIGGER_SEC) [s]
 */
public record CopterConfig(double wpSpeed, double wpAccel, double wpJerk, double wpRadius,
        double climbSpeed, double descentSpeed, double landSpeed, double landAltLow,
        double accelZ, double jerkZ, double angleMaxDeg, double dragCoefficient,
        double rtlAltitude, double rtlLoiterSeconds, double brakeTimeConstant,
        double brakeQuadratic, double commandLatency, double telemetryLatency,
        double telemetryRateHz, MissionEnd missionEnd, double disarmDelay,
        double landDetectorSeconds) {

    /** Standard gravity [m/s²]. */
    public static final double GRAVITY = 9.80665;

    /**
     * Air speed the default airframe can hold at the default 30° lean [m/s]. Chosen above the
     * "about 18-20 m/s" of a typical quad so that the paper's 20 m/s headwind (Table 2) still
     * leaves about 2 m/s of ground speed; at 3.5.7's 45° lean the same airframe holds 29 m/s,
     * close to what the paper's SITL showed (about 9 of 10 m/s kept against that wind).
     */
    public static final double DEFAULT_MAX_AIR_SPEED = 22.0;

    /**
     * ArduCopter 4.x defaults (mavlink-notes §2.7) with the stop law calibrated against the
     * MBCAP-e preset's LOITER fit (reference §1.3; τ = 3.0 s, c = 0.04 1/m, 0.1 s latency: the
     * stop distance is within 11 % of the fit from 2 to 15 m/s, see {@link BrakeTest}).
     */
    public static final CopterConfig ARDUCOPTER_DEFAULTS = new CopterConfig(
            10.0, 2.5, 1.0, 2.0,
            2.5, 1.5, 0.5, 10.0,
            1.0, 5.0, 30.0,
            GRAVITY * Math.tan(Math.toRadians(30)) / (DEFAULT_MAX_AIR_SPEED
                    * DEFAULT_MAX_AIR_SPEED),
            15.0, 5.0, 3.0,
            0.04, 0.1, 0.1,
            4.0, MissionEnd.HOLD, 10.0,
            1.0);

    /** Checks every parameter is in the range the model supports. */
    public CopterConfig {
        check("wpSpeed", wpSpeed, 1, 15);
        check("wpAccel", wpAccel, 0.05, 10);
        check("wpJerk", wpJerk, 0.05, 20);
        check("wpRadius", wpRadius, 0.05, 10);
        check("climbSpeed", climbSpeed, 0.1, 10);
        check("descentSpeed", descentSpeed, 0.1, 10);
        check("landSpeed", landSpeed, 0.05, 5);
        check("landAltLow", landAltLow, 0, 100);
        check("accelZ", accelZ, 0.1, 10);
        check("jerkZ", jerkZ, 0.1, 50);
        check("angleMaxDeg", angleMaxDeg, 10, 80);
        check("dragCoefficient", dragCoefficient, 1e-5, 1);
        check("rtlAltitude", rtlAltitude, 0, 1000);
        check("rtlLoiterSeconds", rtlLoiterSeconds, 0, 600);
        check("brakeTimeConstant", brakeTimeConstant, 0.1, 30);
        check("brakeQuadratic", brakeQuadratic, 0, 1);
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

    /** Returns the highest air speed the copter can hold at full lean [m/s]. */
    public double maxAirSpeed() {
        return Math.sqrt(leanAccel() / dragCoefficient);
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
        private double climbSpeed;
        private double descentSpeed;
        private double landSpeed;
        private double landAltLow;
        private double accelZ;
        private double jerkZ;
        private double angleMaxDeg;
        private double dragCoefficient;
        private double rtlAltitude;
        private double rtlLoiterSeconds;
        private double brakeTimeConstant;
        private double brakeQuadratic;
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
            climbSpeed = c.climbSpeed;
            descentSpeed = c.descentSpeed;
            landSpeed = c.landSpeed;
            landAltLow = c.landAltLow;
            accelZ = c.accelZ;
            jerkZ = c.jerkZ;
            angleMaxDeg = c.angleMaxDeg;
            dragCoefficient = c.dragCoefficient;
            rtlAltitude = c.rtlAltitude;
            rtlLoiterSeconds = c.rtlLoiterSeconds;
            brakeTimeConstant = c.brakeTimeConstant;
            brakeQuadratic = c.brakeQuadratic;
            commandLatency = c.commandLatency;
            telemetryLatency = c.telemetryLatency;
            telemetryRateHz = c.telemetryRateHz;
            missionEnd = c.missionEnd;
            disarmDelay = c.disarmDelay;
            landDetectorSeconds = c.landDetectorSeconds;
        }

        /** Sets WPNAV_SPEED [m/s]. */
        public Builder wpSpeed(double v) {
            wpSpeed = v;
            return this;
        }

        /** Sets WPNAV_ACCEL [m/s²]. */
        public Builder wpAccel(double v) {
            wpAccel = v;
            return this;
        }

        /** Sets WPNAV_JERK [m/s³]. */
        public Builder wpJerk(double v) {
            wpJerk = v;
            return this;
        }

        /** Sets WPNAV_RADIUS [m]. */
        public Builder wpRadius(double v) {
            wpRadius = v;
            return this;
        }

        /** Sets WPNAV_SPEED_UP [m/s]. */
        public Builder climbSpeed(double v) {
            climbSpeed = v;
            return this;
        }

        /** Sets WPNAV_SPEED_DN [m/s]. */
        public Builder descentSpeed(double v) {
            descentSpeed = v;
            return this;
        }

        /** Sets LAND_SPEED [m/s]. */
        public Builder landSpeed(double v) {
            landSpeed = v;
            return this;
        }

        /** Sets LAND_ALT_LOW [m]. */
        public Builder landAltLow(double v) {
            landAltLow = v;
            return this;
        }

        /** Sets WPNAV_ACCEL_Z [m/s²]. */
        public Builder accelZ(double v) {
            accelZ = v;
            return this;
        }

        /** Sets PSC_JERK_Z [m/s³]. */
        public Builder jerkZ(double v) {
            jerkZ = v;
            return this;
        }

        /** Sets ANGLE_MAX [deg]. */
        public Builder angleMaxDeg(double v) {
            angleMaxDeg = v;
            return this;
        }

        /** Sets the airframe drag coefficient [1/m]. */
        public Builder dragCoefficient(double v) {
            dragCoefficient = v;
            return this;
        }

        /** Sets RTL_ALT [m]. */
        public Builder rtlAltitude(double v) {
            rtlAltitude = v;
            return this;
        }

        /** Sets RTL_LOIT_TIME [s]. */
        public Builder rtlLoiterSeconds(double v) {
            rtlLoiterSeconds = v;
            return this;
        }

        /** Sets the stop law's time constant [s]. */
        public Builder brakeTimeConstant(double v) {
            brakeTimeConstant = v;
            return this;
        }

        /** Sets the stop law's quadratic coefficient [1/m]. */
        public Builder brakeQuadratic(double v) {
            brakeQuadratic = v;
            return this;
        }

        /** Sets the command latency [s]. */
        public Builder commandLatency(double v) {
            commandLatency = v;
            return this;
        }

        /** Sets the telemetry latency [s]. */
        public Builder telemetryLatency(double v) {
            telemetryLatency = v;
            return this;
        }

        /** Sets the telemetry rate [Hz]. */
        public Builder telemetryRateHz(double v) {
            telemetryRateHz = v;
            return this;
        }

        /** Sets the end-of-mission behaviour. */
        public Builder missionEnd(MissionEnd v) {
            missionEnd = v;
            return this;
        }

        /** Sets DISARM_DELAY [s]. */
        public Builder disarmDelay(double v) {
            disarmDelay = v;
            return this;
        }

        /** Sets the land detector's confirmation time [s]. */
        public Builder landDetectorSeconds(double v) {
            landDetectorSeconds = v;
            return this;
        }

        /** Builds and validates the config. */
        public CopterConfig build() {
            return new CopterConfig(wpSpeed, wpAccel, wpJerk, wpRadius, climbSpeed,
                    descentSpeed, landSpeed, landAltLow, accelZ, jerkZ, angleMaxDeg,
                    dragCoefficient, rtlAltitude, rtlLoiterSeconds, brakeTimeConstant,
                    brakeQuadratic, commandLatency, telemetryLatency, telemetryRateHz,
                    missionEnd, disarmDelay, landDetectorSeconds);
        }
    }
}
