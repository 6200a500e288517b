package org.mbcap.sim.sitl;

import io.dronefleet.mavlink.common.MavSeverity;
import io.dronefleet.mavlink.common.Statustext;
import java.util.ArrayList;
import java.util.List;

/** Builds STATUSTEXT messages, ArduPilot's one-line reports to the ground station. */
public final class StatusText {

    /** STATUSTEXT.text holds 50 characters. */
    public static final int MAX_LENGTH = 50;

    private StatusText() {
    }

    /** Returns a STATUSTEXT of {@code text}, cut to 50 characters (fixed texts that fit). */
    public static Statustext of(MavSeverity severity, String text) {
        String t = text.length() > MAX_LENGTH ? text.substring(0, MAX_LENGTH) : text;
        return Statustext.builder().severity(severity).text(t).build();
    }

    /**
     * Returns {@code text} as MAVLink2 sends a long one: a text that fits is one STATUSTEXT
     * with id 0 ("the only chunk"); a longer one is cut into 50-character chunks that share
     * {@code id} (1-65535) and count chunk_seq from 0. A receiver knows the last chunk by a
     * NUL in its text, so a text of an exact multiple of 50 characters ends with an empty
     * chunk.
     */
    public static List<Statustext> chunks(MavSeverity severity, String text, int id) {
        if (text.length() <= MAX_LENGTH) {
            return List.of(of(severity, text));
        }
        if (id < 1 || id > 0xFFFF) {
            throw new IllegalArgumentException("a chunked STATUSTEXT's id is 1-65535: " + id);
        }
        List<Statustext> out = new ArrayList<>();
        int seq = 0;
        for (int from = 0; from <= text.length(); from += MAX_LENGTH) {
            if (from == text.length() && text.length() % MAX_LENGTH != 0) {
                break;
            }
            String part = text.substring(from, Math.min(text.length(), from + MAX_LENGTH));
            out.add(Statustext.builder().severity(severity).text(part).id(id).chunkSeq(seq++)
                    .build());
        }
        return out;
    }
}
