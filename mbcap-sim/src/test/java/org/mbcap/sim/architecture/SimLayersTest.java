package org.mbcap.sim.architecture;

import static org.assertj.core.api.Assertions.assertThatCode;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import com.tngtech.archunit.core.domain.JavaClasses;
import com.tngtech.archunit.core.importer.ClassFileImporter;
import org.junit.jupiter.api.Test;
import org.mbcap.sim.cli.RunCommand;
import org.mbcap.sim.engine.EventScheduler;
import org.mbcap.sim.paper.PaperCatalogue;
import org.mbcap.sim.run.Simulation;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.stray.StrayFixture;

/** The simulator's layer rules can fail: on test-only classes that break them. */
class SimLayersTest {

    @Test
    void aPartReachingUpIntoRunFails() {
        JavaClasses c = new ClassFileImporter().importClasses(
                org.mbcap.sim.engine.UpwardFixture.class, Simulation.class);
        assertThatThrownBy(() -> SimLayers.LAYERS.check(c)).isInstanceOf(AssertionError.class)
                .hasMessageContaining("org.mbcap.sim.engine.UpwardFixture")
                .hasMessageContaining("org.mbcap.sim.run.Simulation");
    }

    @Test
    void theScenarioReachingUpIntoPaperFails() {
        JavaClasses c = new ClassFileImporter().importClasses(
                org.mbcap.sim.scenario.UpwardFixture.class, PaperCatalogue.class);
        assertThatThrownBy(() -> SimLayers.LAYERS.check(c)).isInstanceOf(AssertionError.class)
                .hasMessageContaining("org.mbcap.sim.scenario.UpwardFixture")
                .hasMessageContaining("org.mbcap.sim.paper.PaperCatalogue");
    }

    @Test
    void downwardUseIsAllowed() {
        JavaClasses c = new ClassFileImporter().importClasses(RunCommand.class,
                Simulation.class, Scenario.class, EventScheduler.class);
        assertThatCode(() -> SimLayers.LAYERS.check(c)).doesNotThrowAnyException();
    }

    @Test
    void aPackageWithoutALayerFails() {
        JavaClasses c = new ClassFileImporter().importClasses(StrayFixture.class,
                Simulation.class);
        assertThatThrownBy(() -> SimLayers.EVERY_PACKAGE_HAS_A_LAYER.check(c))
                .isInstanceOf(AssertionError.class)
                .hasMessageContaining("org.mbcap.sim.stray.StrayFixture")
                .hasMessageNotContaining("Simulation");
    }
}
