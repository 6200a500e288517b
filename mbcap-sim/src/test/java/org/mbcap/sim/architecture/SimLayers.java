package org.mbcap.sim.architecture;

import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.classes;
import static com.tngtech.archunit.library.Architectures.layeredArchitecture;

import com.tngtech.archunit.lang.ArchRule;

/**
 * The simulator's layers, top to bottom: {@code cli} (the commands) uses {@code paper} (the
 * paper's experiments), which uses {@code run} (the three engines), which uses {@code fleet}
 * and {@code faults} (building and breaking a fleet), which use {@code scenario} (what a run
 * flies), which uses the parts: {@code copter}, {@code radio}, {@code world}, {@code export},
 * {@code engine} and {@code sitl}. A layer may use any layer below it, none above.
 */
final class SimLayers {

    private static final String[] PARTS = {"org.mbcap.sim.copter..", "org.mbcap.sim.radio..",
        "org.mbcap.sim.world..", "org.mbcap.sim.export..", "org.mbcap.sim.engine..",
        "org.mbcap.sim.sitl.."};

    static final ArchRule LAYERS = layeredArchitecture().consideringOnlyDependenciesInLayers()
            .withOptionalLayers(true)
            .layer("cli").definedBy("org.mbcap.sim.cli..")
            .layer("paper").definedBy("org.mbcap.sim.paper..")
            .layer("run").definedBy("org.mbcap.sim.run..")
            .layer("fleet").definedBy("org.mbcap.sim.fleet..", "org.mbcap.sim.faults..")
            .layer("scenario").definedBy("org.mbcap.sim.scenario..")
            .layer("parts").definedBy(PARTS)
            .whereLayer("cli").mayNotBeAccessedByAnyLayer()
            .whereLayer("paper").mayOnlyBeAccessedByLayers("cli")
            .whereLayer("run").mayOnlyBeAccessedByLayers("cli", "paper")
            .whereLayer("fleet").mayOnlyBeAccessedByLayers("cli", "paper", "run")
            .whereLayer("scenario").mayOnlyBeAccessedByLayers("cli", "paper", "run", "fleet")
            .whereLayer("parts").mayOnlyBeAccessedByLayers("cli", "paper", "run", "fleet",
                    "scenario")
            .because("nothing in the simulator reaches upward (issue 19)");

    /** A new package has to be given a layer before it can hold code. */
    static final ArchRule EVERY_PACKAGE_HAS_A_LAYER = classes()
            .that().resideInAPackage("org.mbcap.sim..")
            .should().resideInAnyPackage(concat("org.mbcap.sim.cli..", "org.mbcap.sim.paper..",
                    "org.mbcap.sim.run..", "org.mbcap.sim.fleet..", "org.mbcap.sim.faults..",
                    "org.mbcap.sim.scenario.."))
            .because("the layering above names every package of the simulator");

    private SimLayers() {
    }

    private static String[] concat(String... upper) {
        String[] all = new String[upper.length + PARTS.length];
        System.arraycopy(upper, 0, all, 0, upper.length);
        System.arraycopy(PARTS, 0, all, upper.length, PARTS.length);
        return all;
    }
}
