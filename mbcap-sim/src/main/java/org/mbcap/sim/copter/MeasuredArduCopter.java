package org.mbcap.sim.copter;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.util.Optional;

/**
 * The figures measured on real ArduCopter SITLs (3.5.7, 4.7, and 4.7 with ANGLE_MAX 45 deg),
 * as shipped in the jar: {@code arducopter-measured.json}, reduced from the measurement's own
 * file by tools/copter-data/reduce.py (docs/copter-test/README.md says how they were flown).
 */
public final class MeasuredArduCopter {

    private static final String RESOURCE = "arducopter-measured.json";
    private static final MeasuredArduCopter INSTANCE = load();

    private final JsonNode versions;

    /**
     * One measured quantity over the runs that had it.
     *
     * @param mean the mean
     * @param sd the standard deviation
     * @param min the smallest run
     * @param max the largest run
     * @param n how many runs
     * @param unit its unit
     */
    public record Figure(double mean, double sd, double min, double max, int n, String unit) {
    }

    private MeasuredArduCopter(JsonNode versions) {
        this.versions = versions;
    }

    /** Returns the shipped measurements. */
    public static MeasuredArduCopter get() {
        return INSTANCE;
    }

    private static MeasuredArduCopter load() {
        try (InputStream in = MeasuredArduCopter.class.getResourceAsStream(RESOURCE)) {
            if (in == null) {
                throw new IllegalStateException(RESOURCE + " is missing from the jar");
            }
            return new MeasuredArduCopter(new ObjectMapper().readTree(in).path("versions"));
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /**
     * Returns the figure at {@code path} below data set {@code set} (e.g. "3.5.7", "stop",
     * "BRAKE", "10", "d_stop_m"), empty when the data has none (no run reached it).
     */
    public Optional<Figure> figure(String set, String... path) {
        JsonNode n = versions.path(set);
        for (String p : path) {
            n = n.path(p);
        }
        if (!n.has("mean") || n.path("n").asInt() == 0) {
            return Optional.empty();
        }
        return Optional.of(new Figure(n.path("mean").asDouble(), n.path("sd").asDouble(),
                n.path("min").asDouble(), n.path("max").asDouble(), n.path("n").asInt(),
                n.path("unit").asText()));
    }

    /** Returns a parameter the data set read back from the vehicle, in ArduPilot's unit. */
    public Optional<Double> parameter(String set, String name) {
        JsonNode n = versions.path(set).path("params_read_back").path(name);
        return n.isNumber() ? Optional.of(n.asDouble()) : Optional.empty();
    }
}
