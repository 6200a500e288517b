package org.mbcap.sim.scenario;

import java.nio.file.Path;

/**
 * A scenario that cannot run, with the file, the field (a JSON path such as {@code
 * uavs[1].speed}) and the reason: {@code scenario.json: uavs[1].speed: must be within 0-15
 * m/s, was 20}.
 */
public final class ScenarioException extends Exception {

    private static final long serialVersionUID = 1L;

    private final transient Path file;
    private final String field;
    private final String reason;

    /** Creates the exception for {@code field} of {@code file}. */
    public ScenarioException(Path file, String field, String reason) {
        super(file + ": " + (field.isEmpty() ? "" : field + ": ") + reason);
        this.file = file;
        this.field = field;
        this.reason = reason;
    }

    /** Returns the scenario file. */
    public Path file() {
        return file;
    }

    /** Returns the JSON path of the offending field, empty for the whole document. */
    public String field() {
        return field;
    }

    /** Returns why the field is refused. */
    public String reason() {
        return reason;
    }
}
