package org.mbcap.sim.engine;

import org.mbcap.sim.run.Simulation;

/** A deliberate violation for {@code SimLayersTest}: a part reaching up into {@code run}. */
public final class UpwardFixture {

    private Simulation run;

    /** Keeps a run. */
    public void keep(Simulation s) {
        run = s;
    }
}
