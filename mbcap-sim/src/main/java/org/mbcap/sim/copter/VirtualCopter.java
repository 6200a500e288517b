package org.mbcap.sim.copter;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.OptionalDouble;
import java.util.function.Consumer;
import java.util.function.IntConsumer;
import java.util.random.RandomGenerator;
import org.mbcap.copter.Copter;
import org.mbcap.copter.FlightMode;
import org.mbcap.copter.Telemetry;
import org.mbcap.geo.UtmPoint;
import org.mbcap.geo.PlanarGeometry;

/**
 * An ArduCopter-like multicopter for the fast-time simulator: the protocol drives it through
 * {@link Copter}, the engine moves it with {@link #advance} and reads it with {@link #sample}.
 *
 * <p>It starts on the ground at home, disarmed, in STABILIZE. {@link #arm()} then {@link
 * #startMission()} take it off in AUTO and fly the mission; BRAKE, LOITER, GUIDED, LAND and RTL
 * behave as in mavlink-notes §2.4-2.6. A command takes effect {@link
 * CopterConfig#commandLatency()} after the call, measured from the last time the engine gave
 * ({@link #advance} or {@link #sample}); it returns false, and does nothing, when the copter
 * cannot do it (for example {@code goTo} while disarmed). Telemetry reports the state {@link
 * CopterConfig#telemetryLatency()} old, with the GPS error added to the position only.
 *
 * <p>Single-threaded and deterministic: the same seed, config and calls give the same
 * telemetry to the bit. {@link #advance} allocates nothing in steady state.
 */
public final class VirtualCopter implements Copter {

    /** Wind parameters SITL takes (reference §7.2: ArduSim sets both at start-up). */
    private static final String SIM_WIND_SPD = "SIM_WIND_SPD";
    private static final String SIM_WIND_DIR = "SIM_WIND_DIR";
    private static final double HEADING_MIN_SPEED = 0.5;

    private enum Command {
        ARM, DISARM, START, RESUME, BRAKE, LOITER, GOTO, LAND, RTL, SPEED, TAKEOFF
    }

    private record Pending(Command command, long due, double x, double y, double z) {
    }

    private final long id;
    private final VehicleProfile profile;
    private CopterMission mission;
    private final Autopilot autopilot;
    private final GpsErrorProcess gps;
    private final TelemetryDelayLine delayLine;
    private final ArrayDeque<Pending> pending = new ArrayDeque<>();
    private final List<Consumer<Telemetry>> telemetryListeners = new ArrayList<>();
    private final List<IntConsumer> reachedListeners = new ArrayList<>();
    private final List<Integer> reached = new ArrayList<>();
    private final double[] delayed = new double[TelemetryDelayLine.WIDTH];
    private CopterConfig config;
    private Wind wind;
    private long now;
    private double heading;
    private Telemetry last;

    /**
     * Creates a copter standing disarmed at the mission's home, flying like {@code profile}.
     *
     * @param id the UAV's id (for logs and the SITL layer)
     * @param profile which ArduCopter it flies like
     * @param config its parameters (usually the profile's defaults, maybe changed)
     * @param mission the mission it will fly
     * @param wind the run's wind
     * @param gpsError the error of its position estimate, which it flies and reports
     * @param rng its own random stream (style.md §6.6), used for the GPS error only
     * @param startNanos the engine's time at creation [ns]
     */
    public VirtualCopter(long id, VehicleProfile profile, CopterConfig config,
            CopterMission mission, Wind wind, GpsErrorModel gpsError, RandomGenerator rng,
            long startNanos) {
        if (profile == null || config == null || mission == null || wind == null
                || gpsError == null || rng == null) {
            throw new IllegalArgumentException("profile, config, mission, wind, GPS error and "
                    + "rng are required");
        }
        this.id = id;
        this.profile = profile;
        this.config = config;
        this.mission = mission;
        this.wind = wind;
        this.now = startNanos;
        this.autopilot = new Autopilot(profile, config, mission, wind, this::onReached);
        this.gps = new GpsErrorProcess(gpsError, rng);
        autopilot.setNavigationError(gps.biasX(), gps.biasY());
        // Room for the telemetry latency at steps down to 5 ms.
        this.delayLine = new TelemetryDelayLine(16 + (int) Math.ceil(config.telemetryLatency()
                / 0.005));
        recordState();
    }

    /**
     * Creates a copter flying like ArduCopter 4.x ({@link VehicleProfile#ARDUCOPTER_4}), the
     * generation whose defaults {@link CopterConfig#ARDUCOPTER_DEFAULTS} holds.
     */
    public VirtualCopter(long id, CopterConfig config, CopterMission mission, Wind wind,
            GpsErrorModel gpsError, RandomGenerator rng, long startNanos) {
        this(id, VehicleProfile.ARDUCOPTER_4, config, mission, wind, gpsError, rng, startNanos);
    }

    // ---- engine side ------------------------------------------------------------------

    /**
     * Advances the physics over the step of {@code dt} s that ends at {@code now} [ns],
     * applying each command that falls due inside the step at its due time.
     *
     * @throws IllegalArgumentException if {@code dt} is not in (0, 1] s
     */
    public void advance(long now, double dt) {
        if (!(dt > 0 && dt <= 1)) {
            throw new IllegalArgumentException("dt must be in (0, 1] s: " + dt);
        }
        long t = now - Math.round(dt * 1e9);
        while (!pending.isEmpty() && pending.peekFirst().due() <= now) {
            Pending p = pending.pollFirst();
            if (p.due() > t) {
                autopilot.step((p.due() - t) * 1e-9);
                t = p.due();
            }
            apply(p);
        }
        if (now > t) {
            autopilot.step((now - t) * 1e-9);
        }
        this.now = Math.max(this.now, now);
        if (!Double.isNaN(autoAbove) && autopilot.body().z >= autoAbove) {
            autoAbove = Double.NaN;
            resumeMission();
        }
        recordState();
    }

    /**
     * Flies a mission after a GUIDED take-off, as an operator does for a mission without a
     * take-off item (ArduCopter refuses AUTO on the ground then, "Auto: Missing Takeoff Cmd"):
     * GUIDED, take off to {@code z} in the run's plane, and AUTO once 90 % up, as the deployment
     * jar's FlightSteps.takeOff does; false unless armed and on the ground.
     */
    public boolean takeoffThenMission(double z) {
        if (!setGroundMode(FlightMode.GUIDED) || !takeoff(z)) {
            return false;
        }
        double ground = mission.home().z();
        autoAbove = ground + 0.9 * (z - ground);
        return true;
    }

    /**
     * Builds the telemetry sample of time {@code now}: the state {@link
     * CopterConfig#telemetryLatency()} ago, with the GPS error on the position; hands it to the
     * listeners and returns it.
     */
    public Telemetry sample(long now) {
        this.now = Math.max(this.now, now);
        delayLine.lookup(now - Math.round(config.telemetryLatency() * 1e9), delayed);
        gps.draw(now);
        autopilot.setNavigationError(gps.biasX(), gps.biasY());
        double vx = delayed[3];
        double vy = delayed[4];
        double speed = PlanarGeometry.hypot(vx, vy);
        if (speed > HEADING_MIN_SPEED) {
            double h = Math.atan2(vx, vy);
            heading = h < 0 ? h + 2 * Math.PI : h;
        }
        // The delay line holds the estimate the autopilot flies with (true + bias); the
        // reported position adds the sample's own noise.
        Telemetry t = new Telemetry(now, new UtmPoint(delayed[0] + gps.noiseX(),
                delayed[1] + gps.noiseY(), delayed[2]), speed, delayed[5], heading,
                autopilot.mode(), autopilot.armed(), autopilot.lastReachedSeq(),
                OptionalDouble.empty());
        last = t;
        for (Consumer<Telemetry> l : telemetryListeners) {
            l.accept(t);
        }
        return t;
    }

    private void recordState() {
        NavState n = autopilot.nav();
        delayLine.record(now, n.x, n.y, n.z, n.vx, n.vy, n.vz);
    }

    // ---- observation --------------------------------------------------------------------

    /** Returns the UAV's id. */
    public long id() {
        return id;
    }

    /** Returns the mission it flies. */
    public CopterMission mission() {
        return mission;
    }

    /** Returns the parameters in force. */
    public CopterConfig config() {
        return config;
    }

    /**
     * Returns the highest air speed the copter can hold at its lean limit (ANGLE_MAX) with its
     * airframe's drag [m/s]: beyond it a headwind pushes it back.
     */
    public double maxAirSpeed() {
        return profile.airframe().maxAirSpeed(autopilot.guidance().maxAccel(config.leanAccel()));
    }

    /** Returns which ArduCopter it flies like. */
    public VehicleProfile profile() {
        return profile;
    }

    /** Returns the position the autopilot believes it is at (true plus GPS bias). */
    public UtmPoint estimatedPosition() {
        NavState n = autopilot.nav();
        return new UtmPoint(n.x, n.y, n.z);
    }

    /** Returns the wind in force. */
    public Wind wind() {
        return wind;
    }

    /** Returns the true position now (no error, no delay). */
    public UtmPoint truePosition() {
        Airframe b = autopilot.body();
        return new UtmPoint(b.x, b.y, b.z);
    }

    /** Returns the true horizontal speed over the ground [m/s]. */
    public double trueGroundSpeed() {
        return autopilot.body().groundSpeed();
    }

    /** Returns the true velocity east over the ground [m/s]. */
    public double trueVelocityEast() {
        return autopilot.body().vx;
    }

    /** Returns the true velocity north over the ground [m/s]. */
    public double trueVelocityNorth() {
        return autopilot.body().vy;
    }

    /** Returns the true climb rate, positive up [m/s]. */
    public double trueVerticalSpeed() {
        return autopilot.body().vz;
    }

    /** Returns the flight mode. */
    public FlightMode mode() {
        return autopilot.mode();
    }

    /** Tells whether the motors are armed. */
    public boolean armed() {
        return autopilot.armed();
    }

    /** Tells whether the copter is on the ground. */
    public boolean landed() {
        return autopilot.landed();
    }

    /** Tells whether it has taken off at least once. */
    public boolean hasFlown() {
        return autopilot.hasFlown();
    }

    /** Tells whether the mission is done and the copter has landed and disarmed. */
    public boolean finished() {
        return autopilot.missionIsComplete() && autopilot.landed() && !autopilot.armed();
    }

    /** Tells whether every mission item has been flown (it may still be holding or landing). */
    public boolean missionComplete() {
        return autopilot.missionIsComplete();
    }

    /** Returns the seq of the last MISSION_ITEM_REACHED, 0 before any. */
    public int lastReachedSeq() {
        return autopilot.lastReachedSeq();
    }

    /** Returns the seq of the item being flown, as MISSION_CURRENT reports it. */
    public int currentSeq() {
        return autopilot.currentSeq();
    }

    /** Returns every MISSION_ITEM_REACHED seq so far, in order. */
    public List<Integer> reachedSeqs() {
        return List.copyOf(reached);
    }

    /**
     * Registers {@code listener} to receive the seq of each MISSION_ITEM_REACHED when it
     * happens (inside {@link #advance}); the SITL layer turns it into the message and the
     * STATUSTEXT "Reached command #N".
     */
    public void addMissionItemReachedListener(IntConsumer listener) {
        reachedListeners.add(listener);
    }

    /** Returns the true horizontal distance flown [m]. */
    public double pathLength() {
        return autopilot.pathLength();
    }

    private void onReached(int seq) {
        reached.add(seq);
        for (IntConsumer l : reachedListeners) {
            l.accept(seq);
        }
    }

    // ---- parameters -----------------------------------------------------------------------

    /** Returns the names {@link #param} answers to on some profile. */
    public static List<String> paramNames() {
        List<String> names = new ArrayList<>();
        for (ArduParam p : ArduParam.values()) {
            names.add(p.name());
        }
        names.add(SIM_WIND_DIR);
        names.add(SIM_WIND_SPD);
        return List.copyOf(names);
    }

    /** Returns the names {@link #param} answers to on {@code profile}. */
    public static List<String> paramNames(VehicleProfile profile) {
        List<String> names = new ArrayList<>();
        for (ArduParam p : ArduParam.values()) {
            if (profile.has(p)) {
                names.add(p.name());
            }
        }
        names.add(SIM_WIND_DIR);
        names.add(SIM_WIND_SPD);
        return List.copyOf(names);
    }

    /** Returns the value of ArduPilot parameter {@code name} in its unit, if the model has it. */
    public OptionalDouble param(String name) {
        if (SIM_WIND_SPD.equals(name)) {
            return OptionalDouble.of(wind.speed());
        }
        if (SIM_WIND_DIR.equals(name)) {
            return OptionalDouble.of(wind.fromDeg());
        }
        return ArduParam.byName(name).filter(profile::has)
                .map(p -> OptionalDouble.of(p.read(config))).orElse(OptionalDouble.empty());
    }

    /**
     * Sets ArduPilot parameter {@code name} to {@code value} (its unit) at once, as PARAM_SET
     * does; returns false for an unknown name or a value the model does not support.
     */
    public boolean setParam(String name, double value) {
        if (name == null) {
            return false;
        }
        if (SIM_WIND_SPD.equals(name) || SIM_WIND_DIR.equals(name)) {
            try {
                Wind w = SIM_WIND_SPD.equals(name) ? new Wind(wind.fromDeg(), value)
                        : new Wind(value, wind.speed());
                wind = w;
                autopilot.setWind(w);
                return true;
            } catch (IllegalArgumentException outOfRange) {
                return false;
            }
        }
        Optional<ArduParam> p = ArduParam.byName(name).filter(profile::has);
        if (p.isEmpty()) {
            return false;
        }
        Optional<CopterConfig> next = p.get().write(config, value);
        if (next.isEmpty()) {
            return false;
        }
        boolean speed = next.get().wpSpeed() != config.wpSpeed();
        config = next.get();
        autopilot.setConfig(config);
        if (speed) {
            autopilot.speedChanged();
        }
        return true;
    }

    // ---- Copter -------------------------------------------------------------------------

    @Override
    public Optional<Telemetry> telemetry() {
        return Optional.ofNullable(last);
    }

    @Override
    public void addTelemetryListener(Consumer<Telemetry> listener) {
        telemetryListeners.add(listener);
    }

    @Override
    public boolean arm() {
        if (willBeArmed()) {
            return true;
        }
        return enqueue(Command.ARM);
    }

    /** Disarms on the ground (MAV_CMD_COMPONENT_ARM_DISARM, param1 0); false in flight. */
    public boolean disarm() {
        if (!autopilot.landed() || startPending()) {
            return false;
        }
        return enqueue(Command.DISARM);
    }

    /** The altitude at which a GUIDED take-off switches to AUTO, or NaN. */
    private double autoAbove = Double.NaN;

    @Override
    public boolean startMission() {
        if (willFly()) {
            return resumeMission();
        }
        if (!willBeArmed() || !mission.startsWithTakeoff() || autopilot.hasFlown()) {
            return false;
        }
        return enqueue(Command.START);
    }

    @Override
    public boolean resumeMission() {
        if (!willBeArmed()) {
            return false;
        }
        if (!willFly()) {
            return startMission();
        }
        return enqueue(Command.RESUME);
    }

    @Override
    public boolean brake() {
        return flyingCommand(Command.BRAKE);
    }

    @Override
    public boolean loiter() {
        return flyingCommand(Command.LOITER);
    }

    @Override
    public boolean land() {
        return flyingCommand(Command.LAND);
    }

    @Override
    public boolean returnToLaunch() {
        return flyingCommand(Command.RTL);
    }

    @Override
    public boolean goTo(UtmPoint target) {
        if (target == null || !willBeArmed() || !willFly()) {
            return false;
        }
        pending.addLast(new Pending(Command.GOTO, due(), target.x(), target.y(), target.z()));
        return true;
    }

    @Override
    public boolean setSpeed(double speed) {
        if (!(speed >= 1 && speed <= 15)) {
            return false;
        }
        pending.addLast(new Pending(Command.SPEED, due(), speed, 0, 0));
        return true;
    }

    /**
     * Takes off where it stands and climbs to {@code z} in the current mode (the user take-off
     * of MAV_CMD_NAV_TAKEOFF); false unless armed and on the ground.
     */
    public boolean takeoff(double z) {
        if (!willBeArmed() || willFly() || !Double.isFinite(z)) {
            return false;
        }
        pending.addLast(new Pending(Command.TAKEOFF, due(), 0, 0, z));
        return true;
    }

    /**
     * Sets the flight mode while on the ground (a mode change before take-off, which moves
     * nothing); false in the air.
     */
    public boolean setGroundMode(FlightMode m) {
        if (m == null || m == FlightMode.UNKNOWN || willFly()) {
            return false;
        }
        autopilot.setGroundMode(m);
        return true;
    }

    /**
     * Replaces the mission by {@code next}, whose home must be this one's; flying in AUTO it
     * flies the new mission from its first item, from where it is.
     *
     * @throws IllegalArgumentException if the home differs
     */
    public void replaceMission(CopterMission next) {
        if (!next.home().equals(mission.home())) {
            throw new IllegalArgumentException("a replacement mission keeps the home: "
                    + mission.home() + " != " + next.home());
        }
        mission = next;
        autopilot.replaceMission(next);
    }

    private boolean flyingCommand(Command c) {
        if (!willBeArmed() || !willFly()) {
            return false;
        }
        return enqueue(c);
    }

    private boolean enqueue(Command c) {
        pending.addLast(new Pending(c, due(), 0, 0, 0));
        return true;
    }

    private long due() {
        return now + config.commandLatencyNanos();
    }

    /** Tells whether the copter is armed once the commands already given take effect. */
    public boolean willBeArmed() {
        boolean armed = autopilot.armed();
        for (Pending p : pending) {
            if (p.command() == Command.ARM) {
                armed = true;
            } else if (p.command() == Command.DISARM) {
                armed = false;
            }
        }
        return armed;
    }

    /** Tells whether the copter is, or is about to be, in the air. */
    public boolean willFly() {
        return autopilot.flying() || startPending();
    }

    private boolean startPending() {
        for (Pending p : pending) {
            if (p.command() == Command.START || p.command() == Command.TAKEOFF) {
                return true;
            }
        }
        return false;
    }

    private void apply(Pending p) {
        switch (p.command()) {
            case ARM -> autopilot.arm();
            case DISARM -> autopilot.disarm();
            case START -> autopilot.startMission();
            case RESUME -> autopilot.resumeMission();
            case BRAKE -> autopilot.brake();
            case LOITER -> autopilot.loiter();
            case GOTO -> autopilot.goTo(p.x(), p.y(), p.z());
            case LAND -> autopilot.land();
            case RTL -> autopilot.returnToLaunch();
            case TAKEOFF -> autopilot.takeoff(p.z());
            case SPEED -> {
                if (p.x() != config.wpSpeed()) {
                    config = config.withWpSpeed(p.x());
                    autopilot.setConfig(config);
                    autopilot.speedChanged();
                }
            }
            default -> throw new IllegalStateException("unknown command " + p.command());
        }
    }
}
