package org.mbcap.control;

/**
 * What came of one command on a UAV, for its ack.
 *
 * @param done whether it was done (or already so)
 * @param detail what happened, or why not, in a few words for the pilot
 */
public record ActionResult(boolean done, String detail) {

    /** Checks the detail is present. */
    public ActionResult {
        if (detail == null) {
            throw new IllegalArgumentException("detail is required");
        }
    }

    /** Returns a done result. */
    public static ActionResult done(String detail) {
        return new ActionResult(true, detail);
    }

    /** Returns a refused result. */
    public static ActionResult refused(String detail) {
        return new ActionResult(false, detail);
    }

    /** Returns the ack outcome. */
    public Outcome outcome() {
        return done ? Outcome.DONE : Outcome.REFUSED;
    }
}
