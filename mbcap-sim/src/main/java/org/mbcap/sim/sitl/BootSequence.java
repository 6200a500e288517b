package org.mbcap.sim.sitl;

import java.util.ArrayList;
import java.util.List;

/**
 * Where one virtual copter is in its start-up ({@link BootTimeline}), counted from its first
 * TCP connection, as real SITL waits for its client before it starts. Until the connection
 * nothing has started. Not thread-safe: its {@link SitlCopter} calls it under its lock.
 */
final class BootSequence {

    /** EKF_STATUS_REPORT: attitude, vertical velocity and position, constant-position mode. */
    static final int EKF_WAITING_FOR_GPS = 1 | 4 | 32 | 128;
    /** EKF_STATUS_REPORT when it navigates: the above with horizontal velocity and position
     *  (relative, absolute, predicted), without constant-position mode. */
    static final int EKF_NAVIGATING = 1 | 2 | 4 | 8 | 16 | 32 | 256 | 512;

    private final FirmwareProfile profile;
    private final BootTimeline timeline;
    private final boolean unarmable;
    private long start = Long.MIN_VALUE;
    private boolean originAnnounced;
    private boolean gpsAnnounced;
    private double nextDisplay;

    /**
     * Prepares the start-up.
     *
     * @param profile the firmware, for its texts
     * @param timeline the times, maybe scaled
     * @param unarmable whether arming is refused for ever ({@link
     *     FirmwareProfile#UNARMABLE_TEXT}), once the boot's own refusals are over
     */
    BootSequence(FirmwareProfile profile, BootTimeline timeline, boolean unarmable) {
        this.profile = profile;
        this.timeline = timeline;
        this.unarmable = unarmable;
        this.nextDisplay = timeline.displayFirst();
    }

    /** Starts the clock of the start-up at vehicle time {@code now}, unless started. */
    void connected(long now) {
        if (start == Long.MIN_VALUE) {
            start = now;
        }
    }

    private double since(long now) {
        return start == Long.MIN_VALUE ? -1 : (now - start) / 1e9;
    }

    /** Tells whether the copter sends nothing now: before its first heartbeat, or in the gap. */
    boolean silent(long now) {
        double t = since(now);
        return t < timeline.firstHeartbeat()
                || (t >= timeline.gapStart() && t < timeline.gapStart() + timeline.gapLength());
    }

    /** Tells whether it has a 3-D fix. */
    boolean fix(long now) {
        return since(now) >= timeline.fix();
    }

    /** Tells whether home is set. */
    boolean home(long now) {
        return since(now) >= timeline.home();
    }

    /** Returns the EKF_STATUS_REPORT flags. */
    int ekfFlags(long now) {
        double t = since(now);
        if (t < timeline.attitude() || t < 0) {
            return 0;
        }
        return t >= timeline.positionAbsolute() ? EKF_NAVIGATING : EKF_WAITING_FOR_GPS;
    }

    /** Tells whether an arm would be accepted. */
    boolean armable(long now) {
        return !unarmable && since(now) >= timeline.armable();
    }

    /** Tells whether the EKF uses GPS (the "EKF... is using GPS" texts were due). */
    boolean usingGps(long now) {
        return since(now) >= timeline.usingGps();
    }

    /** Returns the STATUSTEXTs of an arm refused now (empty if it is accepted). */
    List<String> refusal(long now) {
        double t = since(now);
        List<String> texts = timeline.refusalAt(Math.max(0, t));
        if (texts.isEmpty() && unarmable) {
            return List.of(FirmwareProfile.UNARMABLE_TEXT);
        }
        return texts;
    }

    /**
     * Returns the pre-arm failures the autopilot says unasked now, if it is time (every 30 s
     * from 15 s, as ArduCopter's 1 Hz pre-arm check does), empty otherwise or once armable.
     */
    List<String> dueDisplay(long now) {
        double t = since(now);
        if (t < nextDisplay || silent(now) || !(timeline.displayPeriod() > 0)) {
            return List.of();
        }
        while (nextDisplay <= t) {
            nextDisplay += timeline.displayPeriod();
        }
        return armable(now) ? List.of() : refusal(now);
    }

    /** Returns the one-off texts that fall due by {@code now} (origin set, using GPS). */
    List<String> dueTexts(long now) {
        List<String> out = new ArrayList<>();
        if (silent(now)) {
            return out;
        }
        if (!originAnnounced && home(now)) {
            originAnnounced = true;
            out.add(profile.originText(0));
        }
        if (!gpsAnnounced && since(now) >= timeline.usingGps()) {
            gpsAnnounced = true;
            out.add(profile.usingGpsText(0));
            out.add(profile.usingGpsText(1));
        }
        return out;
    }
}
