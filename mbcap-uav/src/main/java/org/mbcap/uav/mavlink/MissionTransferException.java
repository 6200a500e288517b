package org.mbcap.uav.mavlink;

/** A mission upload or download that failed; the message says why, in one line. */
public final class MissionTransferException extends Exception {

    private static final long serialVersionUID = 1L;

    /** Creates the exception with {@code reason}. */
    public MissionTransferException(String reason) {
        super(reason);
    }
}
