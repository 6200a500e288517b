package org.mbcap.mission;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.io.Reader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.OptionalDouble;
import java.util.OptionalInt;
import java.util.regex.Pattern;
import org.mbcap.geo.GeoPoint;
import org.mbcap.mission.MissionRules.LocatedItem;

/**
 * Reads QGroundControl {@code QGC WPL 110} text missions ({@code .waypoints}, or {@code .txt}
 * on real UAVs), as ArduSim and Mission Planner write them (reference §9.1).
 *
 * <p>The first line is the header; every further non-blank line holds 12 fields: seq, current,
 * frame, command, param1..param4, latitude, longitude, altitude and autocontinue. Seq 0 is home.
 *
 * <p>Differs from ArduSim: home is kept as {@link Mission#home()} instead of being replaced by
 * a fake item, and the simulation's merge of seq 2 into the take-off is left to the simulator.
 */
public final class QgcWplReader {

    /** The header line the format starts with. */
    static final String HEADER = "QGC WPL 110";
    private static final int FIELD_COUNT = 12;

    // Tabs are the format; QGC-exported files sometimes carry runs of spaces instead.
    private static final Pattern SEPARATOR = Pattern.compile("[\t ]+");
    private static final String[] FIELD_NAMES = {"seq", "current", "frame", "command",
        "param1", "param2", "param3", "param4", "latitude (param5)", "longitude (param6)",
        "altitude (param7)", "autocontinue"};
    private static final char BYTE_ORDER_MARK = '\uFEFF';

    private QgcWplReader() {
    }

    /** Reads the mission in {@code file}, decoded as UTF-8; it must start with a take-off. */
    public static Mission read(Path file) throws MissionFormatException {
        return read(file, false);
    }

    /**
     * Reads the mission in {@code file}, decoded as UTF-8; with {@code guidedTakeoff} it may
     * lack a take-off item (the copter is flown up in GUIDED first).
     */
    public static Mission read(Path file, boolean guidedTakeoff) throws MissionFormatException {
        try (Reader in = new InputStreamReader(Files.newInputStream(file),
                StandardCharsets.UTF_8)) {
            return read(file, in, guidedTakeoff);
        } catch (IOException e) {
            throw MissionFormatException.cannotRead(file, e);
        }
    }

    /**
     * Reads a mission from {@code in}, decoded as UTF-8, naming it {@code name} in errors (for
     * embedded resources). Does not close {@code in}.
     */
    public static Mission read(String name, InputStream in) throws MissionFormatException {
        return read(Path.of(name), new InputStreamReader(in, StandardCharsets.UTF_8), false);
    }

    /**
     * Reads a mission from {@code in}, naming it {@code name} in errors. Does not close
     * {@code in}.
     */
    public static Mission read(String name, Reader in) throws MissionFormatException {
        return read(Path.of(name), in, false);
    }

    private static Mission read(Path file, Reader in, boolean guidedTakeoff)
            throws MissionFormatException {
        BufferedReader lines = new BufferedReader(in);
        try {
            return parse(file, lines, guidedTakeoff);
        } catch (IOException e) {
            throw MissionFormatException.cannotRead(file, e);
        }
    }

    private static Mission parse(Path file, BufferedReader lines, boolean guidedTakeoff)
            throws IOException, MissionFormatException {
        checkHeader(file, lines.readLine());
        int lineNumber = 1;
        int seq = 0;
        GeoPoint home = null;
        List<LocatedItem> items = new ArrayList<>();
        for (String text = lines.readLine(); text != null; text = lines.readLine()) {
            lineNumber++;
            if (text.isBlank()) {
                continue;
            }
            Fields fields = new Fields(file, lineNumber, SEPARATOR.split(text.trim()));
            fields.checkSeq(seq);
            if (seq == 0) {
                // Reference §9.1: only home's position matters, so its command is not checked.
                home = fields.home();
            } else {
                items.add(new LocatedItem(fields.item(), lineNumber));
            }
            seq++;
        }
        if (home == null) {
            throw new MissionFormatException(file, lineNumber,
                    "no home line (seq 0) after the header");
        }
        MissionRules.Checked checked = MissionRules.check(file, items, lineNumber,
                guidedTakeoff);
        return new Mission(Optional.of(home), checked.items(), Optional.empty(),
                checked.warnings());
    }

    private static void checkHeader(Path file, String header) throws MissionFormatException {
        if (header == null) {
            throw new MissionFormatException(file, 1,
                    "file is empty; the first line must be '" + HEADER + "'");
        }
        String trimmed = header.replace(String.valueOf(BYTE_ORDER_MARK), "").trim();
        if (!trimmed.equalsIgnoreCase(HEADER)) {
            throw new MissionFormatException(file, 1, "the first line must be '" + HEADER
                    + "', found " + MissionFormatException.quote(trimmed));
        }
    }

    /** Parses the fields of one data line, rejecting the line with the field's name. */
    private static final class Fields {

        private final Path file;
        private final int line;
        private final String[] fields;

        Fields(Path file, int line, String[] fields) throws MissionFormatException {
            this.file = file;
            this.line = line;
            this.fields = fields;
            if (fields.length != FIELD_COUNT) {
                throw reject("expected " + FIELD_COUNT + " fields (seq, current, frame, command,"
                        + " param1..param7, autocontinue), found " + fields.length);
            }
        }

        void checkSeq(int expected) throws MissionFormatException {
            int seq = integer(0);
            if (seq != expected) {
                throw reject("seq " + seq + " is out of order; expected seq " + expected);
            }
        }

        GeoPoint home() throws MissionFormatException {
            integer(1);
            integer(2);
            integer(3);
            for (int i = 4; i < 8; i++) {
                decimal(i);
            }
            autocontinue();
            return position();
        }

        MissionItem item() throws MissionFormatException {
            integer(1);
            MissionFrame frame = MissionRules.frame(integer(2), file, line);
            MissionCommand command = MissionRules.command(integer(3), file, line);
            return new MissionItem(command, frame, position(), decimal(4), decimal(5),
                    decimal(6), decimal(7), autocontinue());
        }

        private GeoPoint position() throws MissionFormatException {
            return MissionRules.position(decimal(8), decimal(9), decimal(10), file, line);
        }

        private boolean autocontinue() throws MissionFormatException {
            int value = integer(11);
            if (value != 0 && value != 1) {
                throw reject("autocontinue must be 0 or 1, found " + value);
            }
            return value == 1;
        }

        private int integer(int index) throws MissionFormatException {
            OptionalInt value = NumberText.integer(fields[index]);
            if (value.isEmpty()) {
                throw reject(FIELD_NAMES[index] + " must be an integer, found "
                        + MissionFormatException.quote(fields[index]));
            }
            return value.getAsInt();
        }

        private double decimal(int index) throws MissionFormatException {
            OptionalDouble value = NumberText.decimal(fields[index]);
            if (value.isEmpty()) {
                throw reject(FIELD_NAMES[index] + " must be a finite decimal number, found "
                        + MissionFormatException.quote(fields[index]));
            }
            return value.getAsDouble();
        }

        private MissionFormatException reject(String reason) {
            return new MissionFormatException(file, line, reason);
        }
    }
}
