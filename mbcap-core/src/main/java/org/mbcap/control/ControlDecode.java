package org.mbcap.control;

/** The outcome of decoding one datagram: a message, or why it was dropped. */
public sealed interface ControlDecode {

    /**
     * A well-formed message; {@code authenticated} when its signature was checked against the
     * fleet key (always so with a key; never in insecure mode, which checks nothing).
     */
    record Decoded(Envelope envelope, boolean authenticated) implements ControlDecode {
    }

    /** A dropped datagram, with a typed reason and a one-line detail. */
    record Rejected(DropReason reason, String detail) implements ControlDecode {
    }
}
