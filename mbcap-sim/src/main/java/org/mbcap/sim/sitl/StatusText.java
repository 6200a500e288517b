package org.mbcap.sim.sitl;

import io.dronefleet.mavlink.common.MavSeverity;
import io.dronefleet.mavlink.common.Statustext;

/** Builds STATUSTEXT messages, ArduPilot's one-line reports to the ground station. */
public final class StatusText {

    /** STATUSTEXT.text holds 50 characters. */
    public static final int MAX_LENGTH = 50;

    private StatusText() {
    }

    /** Returns a STATUSTEXT of {@code text}, cut to 50 characters. */
    public static Statustext of(MavSeverity severity, String text) {
        String t = text.length() > MAX_LENGTH ? text.substring(0, MAX_LENGTH) : text;
        return Statustext.builder().severity(severity).text(t).build();
    }
}
