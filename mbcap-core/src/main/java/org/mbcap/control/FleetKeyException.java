package org.mbcap.control;

/** A fleet key file that is missing, unreadable or not a key; the message names the file. */
public final class FleetKeyException extends Exception {

    /** Creates the exception with a one-line message. */
    public FleetKeyException(String message) {
        super(message);
    }

    /** Creates the exception with a one-line message and its cause. */
    public FleetKeyException(String message, Throwable cause) {
        super(message, cause);
    }
}
