package org.mbcap.protocol;

import java.util.HashMap;
import java.util.Map;
import org.mbcap.geo.UtmPoint;

/**
 * The risk points of one {@link Figure2} step: a {@link DetectorState}'s map, copied on the
 * first change only, since most cycles of most UAVs change nothing.
 */
final class RiskMarks {

    private final Map<Long, UtmPoint> base;
    private Map<Long, UtmPoint> changed;

    RiskMarks(Map<Long, UtmPoint> base) {
        this.base = base;
    }

    UtmPoint get(long uav) {
        return (changed != null ? changed : base).get(uav);
    }

    boolean containsKey(long uav) {
        return (changed != null ? changed : base).containsKey(uav);
    }

    void put(long uav, UtmPoint at) {
        writable().put(uav, at);
    }

    void remove(long uav) {
        if (containsKey(uav)) {
            writable().remove(uav);
        }
    }

    void clear() {
        if (!(changed != null ? changed : base).isEmpty()) {
            writable().clear();
        }
    }

    boolean changed() {
        return changed != null;
    }

    /** Returns the marks as they are now, immutable. */
    Map<Long, UtmPoint> value() {
        return changed != null ? Map.copyOf(changed) : base;
    }

    private Map<Long, UtmPoint> writable() {
        if (changed == null) {
            changed = new HashMap<>(base);
        }
        return changed;
    }
}
