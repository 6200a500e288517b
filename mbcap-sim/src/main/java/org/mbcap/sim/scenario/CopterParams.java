package org.mbcap.sim.scenario;

import java.util.List;
import java.util.Map;
import java.util.SplittableRandom;
import org.mbcap.geo.UtmPoint;
import org.mbcap.sim.copter.CopterConfig;
import org.mbcap.sim.copter.CopterMission;
import org.mbcap.sim.copter.GpsErrorModel;
import org.mbcap.sim.copter.VirtualCopter;
import org.mbcap.sim.copter.Wind;

/** Applies a scenario's ArduPilot parameters to virtual copters. */
public final class CopterParams {

    private CopterParams() {
    }

    /** Sets every parameter of {@code params} on {@code copter}, as a GCS would before flight. */
    public static void apply(Map<String, Double> params, VirtualCopter copter) {
        params.forEach((name, value) -> {
            if (!copter.setParam(name, value)) {
                throw new IllegalArgumentException("copter " + copter.id() + " refuses "
                        + name + " = " + value);
            }
        });
    }

    /** Returns a copter on the ground to try parameters on. */
    static VirtualCopter probe() {
        UtmPoint home = new UtmPoint(500_000, 4_000_000, 0);
        return new VirtualCopter(0, CopterConfig.ARDUCOPTER_DEFAULTS, CopterMission.simple(home,
                10, List.of(new UtmPoint(500_100, 4_000_000, 10)), true), Wind.CALM,
                GpsErrorModel.NONE, new SplittableRandom(0), 0);
    }
}
