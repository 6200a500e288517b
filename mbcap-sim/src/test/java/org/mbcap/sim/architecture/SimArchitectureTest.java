package org.mbcap.sim.architecture;

import com.tngtech.archunit.core.importer.ImportOption;
import com.tngtech.archunit.junit.AnalyzeClasses;
import com.tngtech.archunit.junit.ArchTest;
import com.tngtech.archunit.lang.ArchRule;

/** The simulator's main classes keep the layering of {@link SimLayers}. */
@AnalyzeClasses(packages = "org.mbcap.sim", importOptions = ImportOption.DoNotIncludeTests.class)
class SimArchitectureTest {

    @ArchTest
    static final ArchRule layersPointDown = SimLayers.LAYERS;

    @ArchTest
    static final ArchRule everyPackageHasALayer = SimLayers.EVERY_PACKAGE_HAS_A_LAYER;
}
