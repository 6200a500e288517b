package org.mbcap.runtime;

import org.mbcap.beacon.RejectReason;

/**
 * Where a {@link Listener} reports the datagrams it refuses, at a bounded rate: the first of
 * each reason at once, then at most one report per reason every {@link
 * Listener#REJECTION_REPORT_NANOS}, with the count since the last one. The deployment writes
 * them to its event log and console; a flood costs a line every ten seconds per reason.
 */
@FunctionalInterface
public interface RejectionSink {

    /**
     * Reports {@code sinceLast} datagrams refused for {@code reason} since the last report
     * ({@code total} so far), the latest described by {@code detail}, at {@code nowNanos}.
     */
    void rejected(long nowNanos, RejectReason reason, long total, long sinceLast,
            String detail);
}
