package org.mbcap.protocol;

import org.mbcap.geo.UtmPoint;

/**
 * A command the state machine of Fig. 2 gives the copter: the actions on its arrows (paper
 * §4.2: stop, move aside, resume the mission, land). The node that steps the machine hands it
 * to its {@link org.mbcap.copter.Copter}; each is handed over without waiting for its effect,
 * which later telemetry shows (reference Decision 3).
 */
public sealed interface CopterCommand {

    /** Stop as fast as possible and hold (Fig. 2 "Stop"; mode BRAKE). */
    CopterCommand BRAKE = new Brake();
    /** Fly the mission on from where the UAV is (Fig. 2 "Resume"; mode AUTO). */
    CopterCommand RESUME = new Resume();
    /** Land where the UAV is (Fig. 2 "Land"; mode LAND). */
    CopterCommand LAND = new Land();

    /** Stop as fast as possible and hold. */
    record Brake() implements CopterCommand {
    }

    /** Fly the mission on. */
    record Resume() implements CopterCommand {
    }

    /** Land where the UAV is. */
    record Land() implements CopterCommand {
    }

    /** Fly to the safe spot and hold there (Fig. 2 "Move aside"; GUIDED, §4.5). */
    record GoTo(UtmPoint spot) implements CopterCommand {
    }
}
