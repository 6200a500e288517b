package org.mbcap.sim.sitl;

import io.dronefleet.mavlink.common.MavParamType;
import io.dronefleet.mavlink.common.MavResult;
import io.dronefleet.mavlink.common.MavSeverity;
import io.dronefleet.mavlink.common.MissionItemReached;
import io.dronefleet.mavlink.common.ParamValue;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.SplittableRandom;
import java.util.concurrent.CopyOnWriteArrayList;
import org.mbcap.copter.FlightMode;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmPoint;
import org.mbcap.sim.copter.CopterConfig;
import org.mbcap.sim.copter.CopterMission;
import org.mbcap.sim.copter.GpsErrorModel;
import org.mbcap.sim.copter.VirtualCopter;
import org.mbcap.sim.copter.Wind;

/**
 * One virtual copter as ArduCopter presents it over MAVLink: the simulator's {@link
 * VirtualCopter} plus what the flight controller adds around it, the mode and arming rules
 * ({@link ModeRules}), home (set at arming), the parameters, the mission storage and its
 * protocol, and what it tells every link on its own (STATUSTEXT "Reached command #N",
 * MISSION_ITEM_REACHED, MISSION_CURRENT on change).
 *
 * <p>Thread-safe: the scheduler thread advances it and the sessions' reader threads command
 * it; every method takes its lock, and messages go out through {@link Link#send}, which never
 * blocks.
 *
 * <p>Its firmware ({@link FirmwareProfile}) decides what differs between ArduCopter versions:
 * the start-up counted from the first connection ({@link BootSequence}: silence, fix, home,
 * EKF, arming refused with PreArm texts until armable), and the speed rules.
 *
 * <p>Differs from ArduCopter: no RC, so AUTO entered on the ground waits for a throttle that
 * never comes (as SITL with the throttle low) unless MISSION_START or AUTO_OPTIONS bit 1 start
 * it; DO_* mission items are stored and downloaded but not executed; STABILIZE, CIRCLE and
 * SMART_RTL cannot be entered in flight; a forced disarm in flight is refused; velocity and
 * acceleration targets make the copter hold.
 */
public final class SitlCopter {

    /** Physics step of the model [s], the real-time simulator's. */
    static final double PHYSICS_STEP = 0.02;
    private static final long PHYSICS_STEP_NANOS = Math.round(PHYSICS_STEP * 1e9);
    /** Heading follows the course above this ground speed [m/s]. */
    private static final double HEADING_MIN_SPEED = 0.5;
    /** Time constant of the attitude estimate's smoothing [s]. */
    private static final double ATTITUDE_TAU = 0.2;
    private static final int HOVER_THROTTLE = 36;

    private final int systemId;
    private final FirmwareProfile firmware;
    private final BootSequence startup;
    private final GeoFrame geo;
    private final LocalFrame ekf;
    private final long bootNanos;
    private final long bootUnixMicros;
    private final ParameterTable params;
    private final MissionStore store;
    private final MissionProtocol protocol;
    private final List<Link> links = new CopyOnWriteArrayList<>();
    private final List<Integer> reachedNow = new ArrayList<>();

    private VirtualCopter model;
    private HomeLocation home;
    private UtmPoint homePlane;
    private long now;
    private double heading;
    private double roll;
    private double pitch;
    private double vx;
    private double vy;
    private double vz;
    private FlightMode holdAs;
    private boolean missionStarted;
    private int idleCurrent;
    private int lastCurrent = -1;
    private UtmPoint guidedTarget;
    private boolean warnedTargets;
    private FlightMode announcedMode;
    /** The id of the last chunked STATUSTEXT (1-65535, then round again). */
    private int textId;
    private final SitlBattery battery = new SitlBattery();

    /**
     * Boots a copter standing at {@code home}.
     *
     * @param systemId its MAVLink sysid
     * @param home where it stands and faces
     * @param geo the server's plane
     * @param bootNanos the vehicle time it boots at [ns]
     * @param bootUnixMicros the UTC time it boots at [µs since 1970]
     * @param firmware how its flight controller behaves
     * @param timeline its start-up (the firmware's, maybe scaled)
     * @param unarmable whether it refuses to arm for ever (a fault to try a run with)
     */
    public SitlCopter(int systemId, HomeLocation home, GeoFrame geo, long bootNanos,
            long bootUnixMicros, FirmwareProfile firmware, BootTimeline timeline,
            boolean unarmable) {
        this.systemId = systemId;
        this.firmware = firmware;
        this.startup = new BootSequence(firmware, timeline, unarmable);
        this.geo = geo;
        this.home = home;
        this.homePlane = geo.toPlane(home.point());
        this.ekf = geo.localFrame(homePlane);
        this.bootNanos = bootNanos;
        this.bootUnixMicros = bootUnixMicros;
        this.now = bootNanos;
        this.heading = Math.toRadians(((home.headingDeg() % 360) + 360) % 360);
        this.params = new ParameterTable(ArduCopterParameters.definitions(systemId),
                this::applyToModel);
        this.store = new MissionStore(homeItem());
        this.protocol = new MissionProtocol(store, this::homeItem, this::currentSeqForDownload,
                this::missionChanged);
        this.model = buildModel(homePlane, FlightMode.STABILIZE);
        params.report("MIS_TOTAL", store.count());
    }

    // ---- links ----------------------------------------------------------------------------

    /** Returns the MAVLink sysid. */
    public int systemId() {
        return systemId;
    }

    /** Returns how its flight controller behaves. */
    public FirmwareProfile firmware() {
        return firmware;
    }

    /**
     * A link connected at vehicle time {@code now}: the first starts the boot, as SITL waits
     * for its TCP client before it starts.
     */
    public synchronized void connected(long now) {
        startup.connected(now);
    }

    /** Tells whether the copter sends nothing now: booting before its first heartbeat, or in
     *  the boot's silence (ArduCopter 3.5.7: 3.2 s, 3.6 s after the connect). */
    public synchronized boolean silent(long now) {
        return startup.silent(now);
    }

    /** Tells whether home is known yet (GET_HOME_POSITION FAILs before). */
    public synchronized boolean homeSet() {
        return startup.home(now);
    }

    /** Tells whether the EKF uses GPS yet. */
    public synchronized boolean usingGps() {
        return startup.usingGps(now);
    }

    /** Adds a link that hears this copter's broadcasts. */
    public void attach(Link link) {
        links.add(link);
    }

    /** Removes a link. */
    public void detach(Link link) {
        links.remove(link);
    }

    private void broadcast(Object payload) {
        for (Link l : links) {
            l.send(payload);
        }
    }

    private void broadcastText(MavSeverity severity, String text) {
        if (!firmware.chunkedStatusText()) {
            // MAVLink1's STATUSTEXT has no id or chunk_seq (MAVLink2 extensions): 3.5.7 cuts
            // a long text to its 50 characters.
            broadcast(StatusText.of(severity, text));
            return;
        }
        if (text.length() > StatusText.MAX_LENGTH) {
            textId = textId % 0xFFFF + 1;
        }
        for (Object chunk : StatusText.chunks(severity, text, Math.max(1, textId))) {
            broadcast(chunk);
        }
    }

    // ---- time -----------------------------------------------------------------------------

    /**
     * Advances the physics to vehicle time {@code t} [ns] in steps of {@link #PHYSICS_STEP},
     * then reports what happened (items reached, the current item) and runs the mission
     * protocol's timers.
     */
    public synchronized void advanceTo(long t) {
        while (now + PHYSICS_STEP_NANOS <= t) {
            UtmPoint before = model.truePosition();
            now += PHYSICS_STEP_NANOS;
            model.advance(now, PHYSICS_STEP);
            UtmPoint after = model.truePosition();
            track(before, after);
            battery.advance(PHYSICS_STEP, model.armed(), !model.landed(), vz,
                    params.value("BATT_CAPACITY"));
        }
        for (int seq : reachedNow) {
            broadcastText(MavSeverity.MAV_SEVERITY_INFO, "Reached command #" + seq);
            broadcast(MissionItemReached.builder().seq(seq).build());
        }
        reachedNow.clear();
        for (String text : startup.dueTexts(now)) {
            broadcastText(MavSeverity.MAV_SEVERITY_INFO, text);
        }
        for (String text : startup.dueDisplay(now)) {
            broadcastText(MavSeverity.MAV_SEVERITY_CRITICAL, text);
        }
        FlightMode shown = reportedMode();
        if (shown != announcedMode) {
            if (announcedMode != null && firmware.heartbeatOnModeChange() && !startup.silent(now)) {
                broadcast(TelemetryMessages.heartbeat(stateLocked()));  // 4.x: at once
            }
            announcedMode = shown;
        }
        int current = currentSeq();
        if (current != lastCurrent) {
            if (missionStarted && current > 0 && model.mode() == FlightMode.AUTO
                    && !model.missionComplete()) {
                store.get(current).ifPresent(i -> broadcastText(MavSeverity.MAV_SEVERITY_INFO,
                        "Mission: " + current + " " + commandName(i.command())));
            }
            lastCurrent = current;
            broadcast(TelemetryMessages.missionCurrent(stateLocked()));
        }
        protocol.tick(now);
    }

    /** Returns the vehicle time the physics has reached [ns]. */
    public synchronized long now() {
        return now;
    }

    private void track(UtmPoint before, UtmPoint after) {
        double nvx = (after.x() - before.x()) / PHYSICS_STEP;
        double nvy = (after.y() - before.y()) / PHYSICS_STEP;
        double nvz = (after.z() - before.z()) / PHYSICS_STEP;
        LocalFrame.Ned a = ekf.vectorToNed((nvx - vx) / PHYSICS_STEP, (nvy - vy) / PHYSICS_STEP,
                0);
        vx = nvx;
        vy = nvy;
        vz = nvz;
        if (Math.hypot(vx, vy) > HEADING_MIN_SPEED) {
            heading = ekf.heading(vx, vy);
        }
        double fwd = a.north() * Math.cos(heading) + a.east() * Math.sin(heading);
        double right = -a.north() * Math.sin(heading) + a.east() * Math.cos(heading);
        double k = Math.min(1, PHYSICS_STEP / ATTITUDE_TAU);
        boolean air = !model.landed();
        pitch += ((air ? -Math.atan(fwd / CopterConfig.GRAVITY) : 0) - pitch) * k;
        roll += ((air ? Math.atan(right / CopterConfig.GRAVITY) : 0) - roll) * k;
    }

    // ---- state ----------------------------------------------------------------------------

    /** Returns the telemetry snapshot of now. */
    public synchronized VehicleState state() {
        return stateLocked();
    }

    private VehicleState stateLocked() {
        UtmPoint p = model.truePosition();
        GeoPoint g = geo.toGeo(p);
        long boot = now - bootNanos;
        boolean landed = model.landed();
        int throttle = !model.armed() || landed ? 0
                : (int) Math.max(0, Math.min(100, HOVER_THROTTLE + 10 * vz));
        return new VehicleState(boot / 1_000_000, bootUnixMicros + boot / 1000, g,
                p.z() - homePlane.z(), ekf.toNed(p), ekf.vectorToNed(vx, vy, vz), heading, roll,
                pitch, throttle, reportedMode(), model.armed(), landed, currentSeq(),
                store.count() - 1, missionState(), home.point(), ekf.toNed(homePlane),
                startup.fix(now), startup.home(now), startup.ekfFlags(now), startup.armable(now),
                battery.reading(params.value("BATT_CAPACITY")));
    }

    /** Returns the flight mode the copter reports. */
    public synchronized FlightMode mode() {
        return reportedMode();
    }

    private FlightMode reportedMode() {
        FlightMode m = model.mode();
        return holdAs != null && m == FlightMode.LOITER ? holdAs : m;
    }

    private int currentSeq() {
        if (!missionStarted) {
            return idleCurrent;
        }
        return model.currentSeq();
    }

    private int currentSeqForDownload() {
        return missionStarted && !model.missionComplete() ? model.currentSeq() : -1;
    }

    private int missionState() {
        if (store.count() <= 1) {
            return 1;                                   // MISSION_STATE_NO_MISSION
        }
        if (!missionStarted) {
            return 2;                                   // NOT_STARTED
        }
        if (model.missionComplete()) {
            return 5;                                   // COMPLETE
        }
        return model.mode() == FlightMode.AUTO ? 3 : 4; // ACTIVE, PAUSED
    }

    /** Returns the true position in the server's plane (for tests and the via-MAVLink run). */
    public synchronized UtmPoint truePosition() {
        return model.truePosition();
    }

    /**
     * Returns the flight model, the ground truth of a via-MAVLink run (docs/via-mavlink.md);
     * read it while holding this copter's lock.
     */
    public VirtualCopter model() {
        return model;
    }

    /** Returns the home, altitude above mean sea level. */
    public synchronized HomeLocation home() {
        return home;
    }

    /** Returns the plane this copter lives in. */
    public GeoFrame geoFrame() {
        return geo;
    }

    // ---- modes and commands -----------------------------------------------------------------

    /**
     * Changes the flight mode to ArduCopter mode number {@code customMode} (SET_MODE,
     * DO_SET_MODE): ACCEPTED, or FAILED with a STATUSTEXT saying why.
     */
    public synchronized MavResult setMode(long customMode) {
        if (!ModeRules.exists(customMode)) {
            broadcastText(MavSeverity.MAV_SEVERITY_WARNING, "No such mode " + customMode);
            return MavResult.MAV_RESULT_FAILED;
        }
        Optional<FlightMode> target = ModeRules.mode(customMode);
        if (target.isPresent() && target.get() == reportedMode()) {
            return MavResult.MAV_RESULT_ACCEPTED;
        }
        String name = ModeRules.name(customMode);
        if (target.isEmpty()) {
            return modeFailed(name, "not modelled by the virtual copter");
        }
        FlightMode m = target.get();
        if (m == FlightMode.AUTO) {
            return enterAuto(false);
        }
        if (!model.willFly()) {
            if (!ModeRules.selectableOnGround(m)) {
                return modeFailed(name, "not modelled by the virtual copter");
            }
            holdAs = null;
            model.setGroundMode(m);
            return MavResult.MAV_RESULT_ACCEPTED;
        }
        if (!ModeRules.flyableInAir(m)) {
            return modeFailed(name, "not modelled in flight");
        }
        holdAs = null;
        boolean ok = switch (m) {
            case GUIDED -> model.goTo(stoppingPoint());
            case LOITER -> model.loiter();
            case BRAKE -> model.brake();
            case LAND -> model.land();
            case RTL -> model.returnToLaunch();
            case ALT_HOLD, POSHOLD -> {
                holdAs = m;
                yield model.loiter() || model.mode() == FlightMode.LOITER;
            }
            default -> false;
        };
        if (m == FlightMode.GUIDED) {
            guidedTarget = stoppingPoint();
        }
        return ok ? MavResult.MAV_RESULT_ACCEPTED : modeFailed(name, "init failed");
    }

    private MavResult modeFailed(String name, String why) {
        broadcastText(MavSeverity.MAV_SEVERITY_WARNING, "Mode change to " + name + " failed: "
                + why);
        return MavResult.MAV_RESULT_FAILED;
    }

    /**
     * Enters AUTO ({@code ModeAuto::init}): refused without a mission, or landed and armed
     * with a first item that is not a take-off. With {@code autoArmed} (MISSION_START) or
     * AUTO_OPTIONS bit 1, a landed armed copter takes off at once; otherwise it waits for the
     * throttle.
     */
    private MavResult enterAuto(boolean autoArmed) {
        if (store.count() <= 1) {
            return modeFailed("AUTO", "init failed");
        }
        holdAs = null;
        if (model.willFly()) {
            if (!firmware.speedInAnyMode() && reportedMode() != FlightMode.AUTO) {
                resetSpeed();  // 4.x ModeAuto::init: AUTO starts at WPNAV_SPEED
            }
            if (!model.resumeMission()) {
                return modeFailed("AUTO", "init failed");
            }
            missionStarted = true;
            return MavResult.MAV_RESULT_ACCEPTED;
        }
        if (!firmware.speedInAnyMode() && reportedMode() != FlightMode.AUTO) {
            resetSpeed();  // 4.x ModeAuto::init: AUTO starts at WPNAV_SPEED
        }
        boolean armed = model.willBeArmed();
        if (armed && !model.mission().startsWithTakeoff()) {
            broadcastText(MavSeverity.MAV_SEVERITY_CRITICAL, "Auto: Missing Takeoff Cmd");
            return MavResult.MAV_RESULT_FAILED;
        }
        model.setGroundMode(FlightMode.AUTO);
        boolean go = autoArmed || ((int) params.value("AUTO_OPTIONS")
                & ModeRules.AUTO_TAKEOFF_WITHOUT_THROTTLE) != 0;
        if (armed && go && model.startMission()) {
            missionStarted = true;
        }
        return MavResult.MAV_RESULT_ACCEPTED;
    }

    private void resetSpeed() {
        model.setSpeed(Math.max(1, Math.min(15, params.value("WPNAV_SPEED") / 100.0)));
    }

    /**
     * MAV_CMD_MISSION_START: params 1 and 2 (first and last item) must be 0, else DENIED; then
     * AUTO with auto_armed, so a landed armed copter with a take-off first takes off.
     */
    public synchronized MavResult missionStart(float first, float last) {
        if (first != 0 || last != 0) {
            return MavResult.MAV_RESULT_DENIED;
        }
        if (reportedMode() == FlightMode.AUTO && !model.willFly() && model.willBeArmed()) {
            if (!model.mission().startsWithTakeoff()) {
                broadcastText(MavSeverity.MAV_SEVERITY_CRITICAL, "Auto: Missing Takeoff Cmd");
                return MavResult.MAV_RESULT_FAILED;
            }
            if (model.startMission()) {
                missionStarted = true;
            }
            return MavResult.MAV_RESULT_ACCEPTED;
        }
        return enterAuto(true);
    }

    /**
     * MAV_CMD_COMPONENT_ARM_DISARM with param1 1: refused (FAILED, "Arm: Mode not armable")
     * in a mode that does not allow arming, even when forced; arming sets home to where the
     * copter stands, as ArduPilot does.
     */
    public synchronized MavResult arm() {
        if (model.willBeArmed()) {
            return MavResult.MAV_RESULT_ACCEPTED;
        }
        if (!startup.armable(now)) {
            // The pre-arm checks of a starting autopilot (arducopter-measured.md §7).
            for (String text : startup.refusal(now)) {
                broadcastText(MavSeverity.MAV_SEVERITY_CRITICAL, text);
            }
            return MavResult.MAV_RESULT_FAILED;
        }
        FlightMode m = reportedMode();
        int autoOptions = (int) params.value("AUTO_OPTIONS");
        if (!ModeRules.allowsArming(m, autoOptions)) {
            broadcastText(MavSeverity.MAV_SEVERITY_CRITICAL, "Arm: Mode not armable");
            return MavResult.MAV_RESULT_FAILED;
        }
        if (model.hasFlown()) {
            rehome();
        }
        if (!model.arm()) {
            return MavResult.MAV_RESULT_FAILED;
        }
        if (m == FlightMode.AUTO && (autoOptions & ModeRules.AUTO_TAKEOFF_WITHOUT_THROTTLE) != 0
                && model.mission().startsWithTakeoff() && model.startMission()) {
            missionStarted = true;
        }
        return MavResult.MAV_RESULT_ACCEPTED;
    }

    /**
     * MAV_CMD_COMPONENT_ARM_DISARM with param1 0: on the ground ACCEPTED; in flight FAILED, and
     * also when forced (21196), since the model cannot fall.
     */
    public synchronized MavResult disarm(boolean forced) {
        if (!model.willBeArmed()) {
            return MavResult.MAV_RESULT_ACCEPTED;
        }
        if (model.willFly()) {
            if (forced) {
                broadcastText(MavSeverity.MAV_SEVERITY_WARNING,
                        "SITL: a forced disarm in flight is not modelled");
            }
            return MavResult.MAV_RESULT_FAILED;
        }
        return model.disarm() ? MavResult.MAV_RESULT_ACCEPTED : MavResult.MAV_RESULT_FAILED;
    }

    /**
     * MAV_CMD_NAV_TAKEOFF to {@code altitude} m above home ({@code Mode::do_user_takeoff}):
     * FAILED unless armed, landed, in a mode with a user take-off (GUIDED, LOITER, ALT_HOLD,
     * POSHOLD) and the altitude above the current one.
     */
    public synchronized MavResult takeoff(float altitude) {
        UtmPoint p = model.truePosition();
        if (!model.willBeArmed() || model.willFly() || !ModeRules.hasUserTakeoff(reportedMode())
                || !(altitude > p.z() - homePlane.z())) {
            return MavResult.MAV_RESULT_FAILED;
        }
        if (!model.takeoff(homePlane.z() + altitude)) {
            return MavResult.MAV_RESULT_FAILED;
        }
        if (reportedMode() == FlightMode.GUIDED) {
            guidedTarget = p.withZ(homePlane.z() + altitude);
        }
        return MavResult.MAV_RESULT_ACCEPTED;
    }

    /**
     * MAV_CMD_DO_CHANGE_SPEED: speed type 0 or 1 (ground) sets the planned horizontal speed
     * (clamped to the model's 1-15 m/s), 2 and 3 the climb and descent speeds. ArduCopter 4.x
     * takes it in AUTO, GUIDED and RTL only, DENIES a speed not above 0, and starts AUTO at
     * WPNAV_SPEED again; 3.5.7 takes it in any mode and keeps it, and FAILs a speed not
     * above 0. The WPNAV_SPEED parameter itself is unchanged.
     */
    public synchronized MavResult changeSpeed(float type, float speed) {
        if (!(speed > 0)) {
            return firmware.speedInAnyMode() ? MavResult.MAV_RESULT_FAILED
                    : MavResult.MAV_RESULT_DENIED;
        }
        FlightMode m = reportedMode();
        boolean navigates = m == FlightMode.AUTO || m == FlightMode.GUIDED || m == FlightMode.RTL;
        if (!navigates && !firmware.speedInAnyMode()) {
            return MavResult.MAV_RESULT_FAILED;  // 4.x: Mode::set_speed_xy_cms is false
        }
        int t = (int) type;
        boolean ok;
        if (t == 0 || t == 1) {
            ok = model.setSpeed(Math.max(1, Math.min(15, speed)));
        } else if (t == 2) {
            ok = model.setParam("WPNAV_SPEED_UP", speed * 100.0);
        } else if (t == 3) {
            ok = model.setParam("WPNAV_SPEED_DN", speed * 100.0);
        } else {
            ok = false;
        }
        return ok ? MavResult.MAV_RESULT_ACCEPTED : MavResult.MAV_RESULT_FAILED;
    }

    /**
     * MISSION_SET_CURRENT and MAV_CMD_DO_SET_MISSION_CURRENT: makes {@code seq} the current
     * item; flying in AUTO the copter goes there at once. Returns false for a seq past the end.
     */
    public synchronized boolean setCurrent(int seq) {
        if (seq < 0 || seq >= store.count()) {
            return false;
        }
        int from = Math.max(1, seq);
        if (missionStarted && model.willFly() && model.mode() == FlightMode.AUTO) {
            model.replaceMission(buildMission(from));
        } else {
            missionStarted = false;
            idleCurrent = seq;
            model.replaceMission(buildMission(from));
        }
        lastCurrent = -1;
        return true;
    }

    /**
     * MAV_CMD_CONDITION_YAW: faces {@code angleDeg} (0-360; relative to the heading when
     * {@code relative}, turning the way {@code direction} says), FAILED outside 0-360. The
     * model turns at once and, once moving faster than 0.5 m/s, faces its course again.
     */
    public synchronized MavResult yaw(float angleDeg, float direction, boolean relative) {
        if (!(angleDeg >= 0 && angleDeg <= 360)) {
            return MavResult.MAV_RESULT_FAILED;
        }
        double a = Math.toRadians(angleDeg);
        double h = relative ? heading + (direction < 0 ? -a : a) : a;
        heading = ((h % (2 * Math.PI)) + 2 * Math.PI) % (2 * Math.PI);
        return MavResult.MAV_RESULT_ACCEPTED;
    }

    /** Sends MISSION_CURRENT to {@code link} (the answer to MISSION_SET_CURRENT). */
    public synchronized void sendMissionCurrent(Link link) {
        link.send(TelemetryMessages.missionCurrent(stateLocked()));
    }

    // ---- guided -----------------------------------------------------------------------------

    /**
     * A GUIDED position target ({@code set_destination}): ignored, without any answer, unless
     * the mode is GUIDED; flown at WPNAV speed and acceleration.
     */
    public synchronized void guidedPosition(UtmPoint target) {
        if (reportedMode() != FlightMode.GUIDED) {
            return;
        }
        guidedTarget = target;
        model.goTo(target);
    }

    /**
     * A GUIDED target the model cannot fly (velocity, acceleration, or an invalid one): the
     * copter stops and holds, as ArduCopter does for a target it refuses.
     */
    public synchronized void guidedHold(String why) {
        if (reportedMode() != FlightMode.GUIDED) {
            return;
        }
        if (!warnedTargets) {
            warnedTargets = true;
            broadcastText(MavSeverity.MAV_SEVERITY_WARNING, "SITL: " + why + "; holding");
        }
        guidedTarget = stoppingPoint();
        model.goTo(guidedTarget);
    }

    /**
     * A MISSION_ITEM with {@code current} 2 (a guided "go to", ArduSim's MoveTo): true, and
     * flown when airborne, in GUIDED; false (MISSION_ACK ERROR) in any other mode.
     */
    public synchronized boolean guidedRequest(MissionItem item) {
        if (reportedMode() != FlightMode.GUIDED) {
            return false;
        }
        UtmPoint here = model.truePosition();
        UtmPoint xy = item.hasHorizontalPosition() ? planeOf(item) : here;
        double z = item.z() == 0 ? here.z() : altitudeOf(item);
        guidedTarget = new UtmPoint(xy.x(), xy.y(), z);
        model.goTo(guidedTarget);
        return true;
    }

    /** A MISSION_ITEM with {@code current} 3: changes the altitude of the guided target. */
    public synchronized void guidedAltitude(MissionItem item) {
        if (reportedMode() == FlightMode.GUIDED && guidedTarget != null) {
            guidedTarget = guidedTarget.withZ(altitudeOf(item));
            model.goTo(guidedTarget);
        }
    }

    /** Returns the local frame of this copter's EKF origin (its boot home). */
    public LocalFrame localFrame() {
        return ekf;
    }

    /** Returns the plane z of an altitude above home [m]. */
    public synchronized double planeZOfRelative(double relativeAltitude) {
        return homePlane.z() + relativeAltitude;
    }

    /** Returns the plane z of an altitude above mean sea level [m]. */
    public double planeZOfAbsolute(double altitude) {
        return altitude - geo.referenceAltitude();
    }

    private UtmPoint stoppingPoint() {
        UtmPoint p = model.truePosition();
        double v = Math.hypot(vx, vy);
        if (v < 0.1) {
            return p;
        }
        double d = v / (2 * model.config().wpAccel());
        return new UtmPoint(p.x() + vx * d, p.y() + vy * d, p.z());
    }

    // ---- parameters ---------------------------------------------------------------------------

    /** Returns the number of parameters. */
    public synchronized int parameterCount() {
        return params.count();
    }

    /** Returns PARAM_VALUE for index {@code index}, if there is such a parameter. */
    public synchronized Optional<ParamValue> parameter(int index) {
        return params.byIndex(index).map(this::paramValue);
    }

    /** Returns PARAM_VALUE for {@code name}, if there is such a parameter. */
    public synchronized Optional<ParamValue> parameter(String name) {
        return params.byName(name).map(this::paramValue);
    }

    /**
     * Handles PARAM_SET: the new (or, if refused, the old) value goes to every link as
     * PARAM_VALUE, ArduPilot's only confirmation; an unknown name is stored (ParameterTable).
     */
    public synchronized void setParameter(String name, float value) {
        ParameterTable.SetResult r = params.set(name, value);
        r.refusal().ifPresent(why -> broadcastText(MavSeverity.MAV_SEVERITY_WARNING, why));
        r.entry().ifPresent(e -> broadcast(paramValue(e)));
    }

    /**
     * Sets a parameter from a defaults file before any ground station connects, as SITL's
     * {@code --defaults}; returns why the value was refused, if it was.
     */
    public synchronized Optional<String> loadParameter(String name, float value) {
        ParameterTable.SetResult r = params.set(name, value);
        r.entry().ifPresent(e -> broadcast(paramValue(e)));
        return r.refusal();
    }

    /** Returns the value of parameter {@code name} (for tests). */
    public synchronized double parameterValue(String name) {
        return params.value(name);
    }

    private ParamValue paramValue(ParameterTable.Entry e) {
        return ParamValue.builder().paramId(e.name()).paramValue(e.value())
                .paramType(e.type() == null ? MavParamType.MAV_PARAM_TYPE_REAL32 : e.type())
                .paramCount(params.count()).paramIndex(e.index()).build();
    }

    private boolean applyToModel(String name, double value) {
        return model == null || model.setParam(name, value);
    }

    // ---- mission --------------------------------------------------------------------------------

    /** Returns the mission protocol; call it only inside {@link #mission}. */
    private MissionProtocol protocol() {
        return protocol;
    }

    /** Runs {@code action} on the mission protocol under the copter's lock, at vehicle time. */
    public synchronized void mission(MissionAction action) {
        action.run(protocol(), now);
    }

    /** Something done to the mission protocol at vehicle time {@code now}. */
    @FunctionalInterface
    public interface MissionAction {
        /** Does it. */
        void run(MissionProtocol protocol, long now);
    }

    /** Returns the stored mission, home first (for tests). */
    public synchronized List<MissionItem> missionItems() {
        List<MissionItem> all = new ArrayList<>();
        all.add(homeItem());
        all.addAll(store.items());
        return all;
    }

    private void missionChanged(Sender by) {
        params.report("MIS_TOTAL", store.count());
        missionStarted = false;
        idleCurrent = 0;
        lastCurrent = -1;
        model.replaceMission(buildMission(1));
    }

    private MissionItem homeItem() {
        return new MissionItem(16, MissionItem.FRAME_GLOBAL, 0, 0, 0, 0,
                TelemetryMessages.degE7(home.latitudeDeg()),
                TelemetryMessages.degE7(home.longitudeDeg()),
                ((int) ((float) home.altitude() * 100.0f)) * 0.01f, true);
    }

    /**
     * Builds the model's mission from the stored items from {@code fromSeq} on: take-offs,
     * waypoints and loiters (lat/lon 0 or altitude 0 mean "where it is", as ArduCopter reads
     * them), NAV_DELAY, DO_CHANGE_SPEED, LAND, RTL; other items do not move the copter.
     */
    private CopterMission buildMission(int fromSeq) {
        List<CopterMission.Item> items = new ArrayList<>();
        UtmPoint last = homePlane;
        List<MissionItem> stored = store.items();
        for (int i = 0; i < stored.size(); i++) {
            int seq = i + 1;
            MissionItem m = stored.get(i);
            if (seq < fromSeq) {
                continue;
            }
            Optional<UtmPoint> pos = Optional.empty();
            int command = m.command();
            double hold = m.param1();
            switch (command) {
                case 22 -> pos = Optional.of(homePlane.withZ(altitudeOf(m)));
                case 16, 82, 17, 18, 19 -> {
                    UtmPoint xy = m.hasHorizontalPosition() ? planeOf(m) : last;
                    double z = m.z() == 0 ? last.z() : altitudeOf(m);
                    pos = Optional.of(new UtmPoint(xy.x(), xy.y(), z));
                }
                case 21 -> pos = m.hasHorizontalPosition()
                        ? Optional.of(planeOf(m).withZ(homePlane.z())) : Optional.empty();
                case 20, 93, 178 -> pos = Optional.empty();
                default -> {
                    continue;
                }
            }
            if (pos.isPresent()) {
                last = pos.get();
            }
            items.add(new CopterMission.Item(seq, command, hold, m.param2(), m.param3(), pos));
        }
        return CopterMission.fromItems(homePlane, items);
    }

    private UtmPoint planeOf(MissionItem m) {
        return geo.toPlane(new GeoPoint(m.x() * 1e-7, m.y() * 1e-7, 0)).withZ(0);
    }

    private double altitudeOf(MissionItem m) {
        return m.absoluteAltitude() ? planeZOfAbsolute(m.z()) : homePlane.z() + m.z();
    }

    private static String commandName(int command) {
        return switch (command) {
            case 16 -> "WP";
            case 17 -> "LoitUnlim";
            case 19 -> "LoitTime";
            case 20 -> "RTL";
            case 21 -> "Land";
            case 22 -> "Takeoff";
            case 82 -> "SplineWP";
            default -> "Cmd " + command;
        };
    }

    // ---- the model ----------------------------------------------------------------------------

    /** Moves home to where the copter stands (ArduPilot sets home at arming) and rebuilds it. */
    private void rehome() {
        UtmPoint p = model.truePosition();
        homePlane = p;
        home = home.at(geo.toGeo(p));
        FlightMode m = model.mode();
        model = buildModel(p, m);
        missionStarted = false;
        idleCurrent = 0;
        lastCurrent = -1;
        vx = 0;
        vy = 0;
        vz = 0;
    }

    private VirtualCopter buildModel(UtmPoint at, FlightMode mode) {
        CopterConfig config = CopterConfig.ARDUCOPTER_DEFAULTS.toBuilder().commandLatency(0)
                .telemetryLatency(0).build();
        CopterMission mission = new CopterMission(at, List.of());
        VirtualCopter vc = new VirtualCopter(systemId, config, mission, Wind.CALM,
                GpsErrorModel.NONE, new SplittableRandom(systemId), now);
        params.applyAllTo(vc::setParam);
        vc.replaceMission(buildMission(1));
        vc.addMissionItemReachedListener(reachedNow::add);
        if (mode != FlightMode.STABILIZE) {
            vc.setGroundMode(mode);
        }
        return vc;
    }
}
