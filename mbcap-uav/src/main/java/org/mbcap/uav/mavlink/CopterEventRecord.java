package org.mbcap.uav.mavlink;

/**
 * How a {@link CopterEvent} is written to an event log ({@code events.jsonl}): one record
 * name and its fields, the same for the deployment jar's log and for a simulator run over
 * MAVLink, so every STATUSTEXT and link event of every autopilot reads alike in both.
 */
public final class CopterEventRecord {

    /** Where a record goes: {@code event} at {@code timeNanos} with name, value fields. */
    @FunctionalInterface
    public interface Sink {
        /** Writes one record. */
        void record(long timeNanos, String event, Object... fields);
    }

    private CopterEventRecord() {
    }

    /** Writes {@code e} to {@code sink}. */
    public static void write(CopterEvent e, Sink sink) {
        if (e instanceof CopterEvent.LinkChanged l) {
            sink.record(l.timeNanos(), l.up() ? "link_up" : "link_lost", "reason", l.reason());
        } else if (e instanceof CopterEvent.ModeChanged m) {
            sink.record(m.timeNanos(), "mode", "from", m.from().name(), "to", m.to().name());
        } else if (e instanceof CopterEvent.ModeNotConfirmed m) {
            sink.record(m.timeNanos(), "mode_not_confirmed", "wanted", m.wanted().name(),
                    "reason", m.reason());
        } else if (e instanceof CopterEvent.CommandDone c) {
            sink.record(c.timeNanos(), "command_done", "command", c.command(), "result",
                    c.result().name());
        } else if (e instanceof CopterEvent.ItemReached r) {
            sink.record(r.timeNanos(), "reached", "seq", r.seq());
        } else if (e instanceof CopterEvent.StatusText s) {
            sink.record(s.timeNanos(), "statustext", "severity", s.severity(), "text",
                    s.text());
        } else if (e instanceof CopterEvent.Rebooted r) {
            sink.record(r.timeNanos(), "fc_rebooted", "from_ms", r.fromMillis(), "to_ms",
                    r.toMillis());
        } else if (e instanceof CopterEvent.SpeedNotApplied n) {
            sink.record(n.timeNanos(), "speed_not_applied", "speed", n.speed(), "result",
                    n.result().name());
        }
    }
}
