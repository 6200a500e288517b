package org.mbcap.mission;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.StreamReadFeature;
import java.io.CharConversionException;
import java.io.IOException;
import java.io.InputStream;
import java.io.Reader;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.regex.Pattern;

/**
 * Reads QGroundControl {@code .plan} files (JSON, {@code "fileType": "Plan"}, mission version 2):
 * the planned home, the multicopter speed (hoverSpeed) and the items of the mission. Geofence
 * and rally points are skipped.
 *
 * <p>The items must follow the same rules as QGC WPL text (reference §9.1). Survey and corridor
 * scans ({@code ComplexItem}) become the items QGroundControl generated for them and saved in
 * the file, which are what it uploads to the copter.
 */
public final class QgcPlanReader {

    // Strict duplicate detection: with two "params" in an item, which one QGC flies is a guess.
    private static final JsonFactory JSON = JsonFactory.builder()
            .enable(StreamReadFeature.STRICT_DUPLICATE_DETECTION)
            .disable(StreamReadFeature.AUTO_CLOSE_SOURCE)
            .build();

    private static final Pattern START_MARKER = Pattern.compile(" ?\\(start marker at .*?\\]\\)");
    private static final Pattern ENABLE_HINT = Pattern.compile("[:;] ?(?:enable|use) `.*");

    private QgcPlanReader() {
    }

    /** Reads the plan in {@code file}; it must start with a take-off. */
    public static Mission read(Path file) throws MissionFormatException {
        return read(file, false);
    }

    /**
     * Reads the plan in {@code file}; with {@code guidedTakeoff} it may lack a take-off item
     * (the copter is flown up in GUIDED first).
     */
    public static Mission read(Path file, boolean guidedTakeoff) throws MissionFormatException {
        try (InputStream in = Files.newInputStream(file)) {
            return read(file, in, guidedTakeoff);
        } catch (IOException e) {
            throw MissionFormatException.cannotRead(file, e);
        }
    }

    /**
     * Reads a plan from {@code in} (UTF-8, or UTF-16/32 as JSON allows), naming it {@code name}
     * in errors. Does not close {@code in}.
     */
    public static Mission read(String name, InputStream in) throws MissionFormatException {
        return read(Path.of(name), in, false);
    }

    /** Reads a plan from {@code in}, naming it {@code name} in errors. Does not close it. */
    public static Mission read(String name, Reader in) throws MissionFormatException {
        Path file = Path.of(name);
        try (JsonParser json = JSON.createParser(in)) {
            return parse(file, json, false);
        } catch (IOException e) {
            throw MissionFormatException.cannotRead(file, e);
        }
    }

    private static Mission read(Path file, InputStream in, boolean guidedTakeoff)
            throws MissionFormatException {
        try (JsonParser json = JSON.createParser(in)) {
            return parse(file, json, guidedTakeoff);
        } catch (CharConversionException e) {
            // Thrown while detecting the encoding, before there is a parser to ask for a line.
            throw new MissionFormatException(file, 1, "not JSON text: " + e.getMessage(), e);
        } catch (IOException e) {
            throw MissionFormatException.cannotRead(file, e);
        }
    }

    /**
     * Drops what Jackson adds for programmers (the start marker's source, the feature that would
     * allow the input), which means nothing to whoever edits the plan.
     */
    private static String plain(String jacksonMessage) {
        String message = jacksonMessage == null ? "syntax error" : jacksonMessage;
        return START_MARKER.matcher(ENABLE_HINT.matcher(message).replaceAll("")).replaceAll("")
                .lines().findFirst().orElse("syntax error");
    }

    private static Mission parse(Path file, JsonParser json, boolean guidedTakeoff)
            throws IOException, MissionFormatException {
        try {
            return new QgcPlanParser(file, json, guidedTakeoff).plan();
        } catch (JsonProcessingException e) {
            JsonLocation where = e.getLocation() != null ? e.getLocation() : json.currentLocation();
            throw new MissionFormatException(file, where.getLineNr(),
                    "not valid JSON: " + plain(e.getOriginalMessage()), e);
        } catch (CharConversionException e) {
            throw new MissionFormatException(file, json.currentLocation().getLineNr(),
                    "not valid text: " + e.getMessage(), e);
        }
    }
}
