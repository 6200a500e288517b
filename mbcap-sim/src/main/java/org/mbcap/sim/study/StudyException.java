package org.mbcap.sim.study;

/**
 * Something about a study's records that stops a command, said in one line: a folder holding
 * another study's or another build's records, records missing, failed or mixed.
 */
public final class StudyException extends Exception {

    private static final long serialVersionUID = 1L;

    /** Creates the exception with its one-line message. */
    public StudyException(String message) {
        super(message);
    }
}
