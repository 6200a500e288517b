package org.mbcap.sim.sitl;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * Reads a parameter file as ArduPilot's SITL takes it with {@code --defaults}: ArduPilot and
 * MAVProxy's {@code NAME VALUE}, Mission Planner's {@code NAME,VALUE}, and QGroundControl's
 * {@code SYSID COMPID NAME VALUE TYPE}; {@code #} starts a comment. A later line for the same
 * name wins, as in SITL.
 */
public final class ParameterFile {

    private ParameterFile() {
    }

    /**
     * Returns the file's parameters in order.
     *
     * @throws IllegalArgumentException naming the file and the line that cannot be read
     * @throws IOException if the file cannot be read
     */
    public static Map<String, Float> read(Path file) throws IOException {
        List<String> lines = Files.readAllLines(file, StandardCharsets.UTF_8);
        Map<String, Float> out = new LinkedHashMap<>();
        for (int n = 0; n < lines.size(); n++) {
            String line = lines.get(n);
            int hash = line.indexOf('#');
            String l = (hash >= 0 ? line.substring(0, hash) : line).strip();
            if (l.isEmpty()) {
                continue;
            }
            String[] f = l.split("[\\s,]+");
            String where = file + ":" + (n + 1) + ": ";
            String name;
            String value;
            if (f.length == 2) {
                name = f[0];
                value = f[1];
            } else if (f.length == 5) {               // QGroundControl
                name = f[2];
                value = f[3];
            } else {
                throw new IllegalArgumentException(where + "expected NAME VALUE, NAME,VALUE or "
                        + "QGroundControl's SYSID COMPID NAME VALUE TYPE: '" + l + "'");
            }
            if (name.length() > 16 || !name.matches("[A-Za-z0-9_]+")) {
                throw new IllegalArgumentException(where + "not a parameter name: '" + name
                        + "'");
            }
            try {
                float v = Float.parseFloat(value);
                if (!Float.isFinite(v)) {
                    throw new NumberFormatException();
                }
                out.put(name.toUpperCase(Locale.ROOT), v);
            } catch (NumberFormatException e) {
                throw new IllegalArgumentException(where + name + ": not a number: '" + value
                        + "'");
            }
        }
        return out;
    }
}
