package org.mbcap.sim.sitl;

import java.util.ArrayList;
import java.util.EnumMap;
import java.util.List;
import java.util.Map;

/**
 * When each telemetry message is due on one link. ArduCopter sends nothing but HEARTBEAT until
 * asked (its SRn_* rates default to 0; mavlink-notes §2.3), then each message at the rate
 * asked last: REQUEST_DATA_STREAM sets a whole group ({@code start_stop} 0 stops it; at most
 * 50 Hz, the SRn_* limit), SET_MESSAGE_INTERVAL one message (interval -1 stops it, 0 restores
 * the group's rate). Times are the vehicle's [ns]; messages keep their cadence (the next one
 * is due a period after the last was due, not after it was sent). When the scheduler thread
 * was held up (a busy machine at a high {@code --speedup}), what fell due in the last {@link
 * #CATCH_UP_NANOS} is still sent, so the count per vehicle second stays the rate asked; older
 * sends are skipped. Thread-safe.
 */
public final class StreamScheduler {

    /** Highest REQUEST_DATA_STREAM rate [Hz]. */
    public static final int MAX_STREAM_HZ = 50;
    /** How far back in vehicle time missed sends are caught up [ns]. */
    public static final long CATCH_UP_NANOS = 1_000_000_000L;

    private final Map<StreamedMessage, Long> interval = new EnumMap<>(StreamedMessage.class);
    private final Map<StreamedMessage, Long> groupInterval =
            new EnumMap<>(StreamedMessage.class);
    private final Map<StreamedMessage, Long> next = new EnumMap<>(StreamedMessage.class);

    /** Handles REQUEST_DATA_STREAM at vehicle time {@code now}. */
    public synchronized void requestDataStream(int streamId, int rateHz, boolean start, long now) {
        long period = !start || rateHz <= 0 ? 0
                : Math.round(1e9 / Math.min(rateHz, MAX_STREAM_HZ));
        for (StreamedMessage m : StreamedMessage.values()) {
            if (m.inStream(streamId)) {
                groupInterval.put(m, period);
                apply(m, period, now);
            }
        }
    }

    /**
     * Handles SET_MESSAGE_INTERVAL for {@code m}: {@code intervalMicros} > 0 sets the period,
     * -1 (any negative) stops it, 0 restores the group's rate.
     */
    public synchronized void setInterval(StreamedMessage m, long intervalMicros, long now) {
        long period;
        if (intervalMicros < 0) {
            period = 0;
        } else if (intervalMicros == 0) {
            period = groupInterval.getOrDefault(m, 0L);
        } else {
            period = intervalMicros * 1000;
        }
        apply(m, period, now);
    }

    /**
     * Returns the interval of {@code m} for MESSAGE_INTERVAL [µs]: -1 when it is not sent.
     */
    public synchronized long intervalMicros(StreamedMessage m) {
        long p = interval.getOrDefault(m, 0L);
        return p == 0 ? -1 : p / 1000;
    }

    /**
     * Returns the messages due at {@code now}, each as many times as it fell due within the
     * last {@link #CATCH_UP_NANOS}, and schedules their next sending.
     */
    public synchronized List<StreamedMessage> due(long now) {
        List<StreamedMessage> out = new ArrayList<>();
        for (Map.Entry<StreamedMessage, Long> e : next.entrySet()) {
            long period = interval.get(e.getKey());
            long t = e.getValue();
            long oldest = now - CATCH_UP_NANOS;
            if (t < oldest) {
                t += ((oldest - t) / period + 1) * period;
            }
            while (t <= now) {
                out.add(e.getKey());
                t += period;
            }
            e.setValue(t);
        }
        return out;
    }

    private void apply(StreamedMessage m, long period, long now) {
        if (period <= 0) {
            interval.remove(m);
            next.remove(m);
            return;
        }
        Long old = interval.put(m, period);
        if (old == null || old != period) {
            next.put(m, now);
        }
    }
}
