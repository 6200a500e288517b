package org.mbcap.sim.architecture;

import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.classes;
import static com.tngtech.archunit.library.Architectures.layeredArchitecture;

import com.tngtech.archunit.lang.ArchRule;

/**
 * The simulator's layers, top to bottom: {@code cli} (the commands) uses {@code sweep} (the
 * parameter sweeps), which uses {@code paper} (the paper's experiments; the sweep writes its
 * tables with the paper's Csv and Markdown), which uses {@code study} (studies as lists of runs:
 * shards, records, merge; it uses no other simulator package) and {@code run} (the three
 * engines), which uses {@code fleet}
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
            .layer("sweep").definedBy("org.mbcap.sim.sweep..")
            .layer("paper").definedBy("org.mbcap.sim.paper..")
            .layer("study").definedBy("org.mbcap.sim.study..")
            .layer("run").definedBy("org.mbcap.sim.run..")
            .layer("fleet").definedBy("org.mbcap.sim.fleet..", "org.mbcap.sim.faults..")
            .layer("scenario").definedBy("org.mbcap.sim.scenario..")
            .layer("parts").definedBy(PARTS)
            .whereLayer("cli").mayNotBeAccessedByAnyLayer()
            .whereLayer("sweep").mayOnlyBeAccessedByLayers("cli")
            .whereLayer("paper").mayOnlyBeAccessedByLayers("cli", "sweep")
            .whereLayer("study").mayOnlyBeAccessedByLayers("cli", "sweep", "paper")
            .whereLayer("run").mayOnlyBeAccessedByLayers("cli", "sweep", "paper")
            .whereLayer("fleet").mayOnlyBeAccessedByLayers("cli", "sweep", "paper", "run")
            .whereLayer("scenario").mayOnlyBeAccessedByLayers("cli", "sweep", "paper", "run",
                    "fleet")
            .whereLayer("parts").mayOnlyBeAccessedByLayers("cli", "sweep", "paper", "run",
                    "fleet", "scenario")
            .because("nothing in the simulator reaches upward (issue 19)");

    /** A new package has to be given a layer before it can hold code. */
    static final ArchRule EVERY_PACKAGE_HAS_A_LAYER = classes()
            .that().resideInAPackage("org.mbcap.sim..")
            .should().resideInAnyPackage(concat("org.mbcap.sim.cli..", "org.mbcap.sim.sweep..",
                    "org.mbcap.sim.paper..", "org.mbcap.sim.study..",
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
