package org.mbcap.sim.sitl;

import io.dronefleet.mavlink.common.MavParamType;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.function.BiPredicate;

/**
 * The parameters a virtual copter answers PARAM_REQUEST_LIST, PARAM_REQUEST_READ and PARAM_SET
 * with, in ArduPilot's names and units (mavlink-notes §2.7). Navigation parameters are bound to
 * the model: setting one changes how the copter flies, and a value the model cannot fly is
 * refused (the PARAM_VALUE echo keeps the old value, ArduPilot's only confirmation, §2.4).
 * The others are stored and echoed, and a few (AUTO_OPTIONS) steer the mode rules. A PARAM_SET
 * of a name the table does not know is taken too, as a stored REAL32 at the end of the list,
 * so that a parameter file written for another vehicle or firmware loads whole.
 *
 * <p>Single-threaded: its owner ({@link SitlCopter}) serialises access.
 */
public final class ParameterTable {

    /**
     * One parameter.
     *
     * @param name ArduPilot's name, at most 16 characters
     * @param value the value in ArduPilot's unit
     * @param type its MAVLink type; integer types hold whole values
     * @param index its place in PARAM_REQUEST_LIST order
     */
    public record Entry(String name, float value, MavParamType type, int index) {
    }

    /**
     * A parameter the table knows.
     *
     * @param name ArduPilot's name
     * @param defaultValue its value at boot
     * @param type its MAVLink type
     * @param bound whether setting it changes the model
     * @param readOnly whether PARAM_SET is ignored (a value the vehicle reports, MIS_TOTAL)
     */
    public record Definition(String name, double defaultValue, MavParamType type, boolean bound,
            boolean readOnly) {

        /** Checks the name fits PARAM_VALUE's 16 characters. */
        public Definition {
            if (name == null || name.isEmpty() || name.length() > 16) {
                throw new IllegalArgumentException("parameter names are 1..16 characters: "
                        + name);
            }
        }
    }

    /**
     * What a PARAM_SET did.
     *
     * @param entry the parameter after the set, to echo
     * @param refusal why the value was not taken, for a STATUSTEXT; empty when it was
     */
    public record SetResult(Optional<Entry> entry, Optional<String> refusal) {
    }

    private final Map<String, Definition> definitions = new LinkedHashMap<>();
    private final Map<String, Float> values = new LinkedHashMap<>();
    private final List<String> order = new ArrayList<>();
    private final Map<String, Integer> index = new LinkedHashMap<>();
    private final BiPredicate<String, Double> model;

    /**
     * Creates the table.
     *
     * @param defs the parameters
     * @param model applies a bound parameter to the model; false if the model cannot fly it
     */
    public ParameterTable(List<Definition> defs, BiPredicate<String, Double> model) {
        this.model = model;
        List<Definition> sorted = new ArrayList<>(defs);
        sorted.sort(Comparator.comparing(Definition::name));
        for (Definition d : sorted) {
            if (definitions.containsKey(d.name())) {
                throw new IllegalArgumentException("parameter twice: " + d.name());
            }
            add(d);
        }
    }

    private void add(Definition d) {
        definitions.put(d.name(), d);
        values.put(d.name(), storable(d.type(), d.defaultValue()));
        index.put(d.name(), order.size());
        order.add(d.name());
    }

    /** Returns how many parameters there are (PARAM_VALUE.param_count). */
    public int count() {
        return order.size();
    }

    /** Returns the parameter at {@code index}, if there is one. */
    public Optional<Entry> byIndex(int index) {
        if (index < 0 || index >= order.size()) {
            return Optional.empty();
        }
        return byName(order.get(index));
    }

    /** Returns the parameter called {@code name}, if there is one. */
    public Optional<Entry> byName(String name) {
        Definition d = definitions.get(name);
        if (d == null) {
            return Optional.empty();
        }
        return Optional.of(new Entry(name, values.get(name), d.type(), index.get(name)));
    }

    /** Returns the value of {@code name}; throws for an unknown one (a programming error). */
    public double value(String name) {
        Float v = values.get(name);
        if (v == null) {
            throw new IllegalArgumentException("no parameter " + name);
        }
        return v;
    }

    /** Sets a read-only parameter from the vehicle's side (MIS_TOTAL). */
    public void report(String name, double value) {
        Definition d = definitions.get(name);
        if (d == null) {
            throw new IllegalArgumentException("no parameter " + name);
        }
        values.put(name, storable(d.type(), value));
    }

    /** Handles PARAM_SET: see {@link SetResult}. */
    public SetResult set(String name, float value) {
        Definition d = definitions.get(name);
        if (d == null) {
            if (name == null || name.isEmpty() || name.length() > 16 || !Float.isFinite(value)) {
                return new SetResult(Optional.empty(), Optional.empty());
            }
            add(new Definition(name, value, MavParamType.MAV_PARAM_TYPE_REAL32, false, false));
            return new SetResult(byName(name), Optional.empty());
        }
        if (d.readOnly()) {
            return new SetResult(byName(name), Optional.of(name + " is read-only"));
        }
        if (!Float.isFinite(value)) {
            return new SetResult(byName(name), Optional.of(name + ": not a number"));
        }
        float v = storable(d.type(), value);
        if (d.bound() && !model.test(name, (double) v)) {
            return new SetResult(byName(name), Optional.of(name + " " + v
                    + " is outside what the virtual copter flies"));
        }
        values.put(name, v);
        return new SetResult(byName(name), Optional.empty());
    }

    /** Applies every bound parameter to a freshly built model. */
    public void applyAllTo(BiPredicate<String, Double> target) {
        for (Definition d : definitions.values()) {
            if (d.bound()) {
                target.test(d.name(), (double) values.get(d.name()));
            }
        }
    }

    private static float storable(MavParamType type, double value) {
        return switch (type) {
            case MAV_PARAM_TYPE_INT8 -> (float) clampRound(value, Byte.MIN_VALUE, Byte.MAX_VALUE);
            case MAV_PARAM_TYPE_INT16 -> (float) clampRound(value, Short.MIN_VALUE,
                    Short.MAX_VALUE);
            case MAV_PARAM_TYPE_INT32 -> (float) clampRound(value, Integer.MIN_VALUE,
                    Integer.MAX_VALUE);
            default -> (float) value;
        };
    }

    private static long clampRound(double v, long min, long max) {
        return Math.max(min, Math.min(max, Math.round(v)));
    }
}
