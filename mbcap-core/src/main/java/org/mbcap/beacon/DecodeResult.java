package org.mbcap.beacon;

/** The outcome of decoding one datagram: a beacon, or the reason it was refused. */
public sealed interface DecodeResult {

    /** A well-formed beacon. */
    record Decoded(Beacon beacon) implements DecodeResult {
    }

    /** A refused datagram, with a typed reason and a human-readable detail. */
    record Rejected(RejectReason reason, String detail) implements DecodeResult {
    }
}
