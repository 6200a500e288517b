package org.mbcap.sim.radio;

/**
 * Answers how long a datagram occupies the air: 802.11a OFDM at 6 Mbit/s, a 20 µs preamble
 * and SIGNAL field, then 4 µs symbols of 3 bytes each over the payload plus 61 bytes of
 * headers (reference §7.4, "Send", step 3: end = start + 20 µs + 4 µs·floor((len + 61)/3)).
 *
 * <p>The 61 bytes are the reference's constant; it reads as MAC, LLC, IP and UDP headers plus
 * the SERVICE and tail bits. The floor (rather than a ceiling) is the reference's, kept so that
 * airtimes match it to the nanosecond.
 */
public final class Airtime {

    /** Preamble and SIGNAL field [ns]. */
    public static final long PREAMBLE_NANOS = 20_000;
    /** One OFDM symbol [ns]. */
    public static final long SYMBOL_NANOS = 4_000;
    /** Bytes one symbol carries at 6 Mbit/s (24 data bits). */
    public static final int BYTES_PER_SYMBOL = 3;
    /** Header bytes the reference adds to the UDP payload. */
    public static final int HEADER_BYTES = 61;
    /** The largest UDP payload of one frame: 1500 − 20 − 8 (reference §2.3). */
    public static final int MAX_PAYLOAD_BYTES = 1472;

    private Airtime() {
    }

    /**
     * Returns the airtime of a frame carrying {@code payloadBytes} of UDP payload [ns].
     *
     * @throws IllegalArgumentException unless 0 ≤ payloadBytes ≤ {@link #MAX_PAYLOAD_BYTES}
     */
    public static long nanos(int payloadBytes) {
        if (payloadBytes < 0 || payloadBytes > MAX_PAYLOAD_BYTES) {
            throw new IllegalArgumentException("payload must be 0.." + MAX_PAYLOAD_BYTES
                    + " bytes: " + payloadBytes);
        }
        return PREAMBLE_NANOS + SYMBOL_NANOS * ((payloadBytes + HEADER_BYTES) / BYTES_PER_SYMBOL);
    }
}
