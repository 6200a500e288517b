package org.mbcap.sim.scenario;

import org.mbcap.sim.paper.PaperCatalogue;

/** A deliberate violation for {@code SimLayersTest}: the scenario reaching up into paper. */
public final class UpwardFixture {

    /** Names a study. */
    public String name(PaperCatalogue study) {
        return study.toString();
    }
}
