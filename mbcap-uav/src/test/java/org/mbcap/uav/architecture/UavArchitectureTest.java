package org.mbcap.uav.architecture;

import com.tngtech.archunit.core.importer.ImportOption;
import com.tngtech.archunit.junit.AnalyzeClasses;
import com.tngtech.archunit.junit.ArchTest;
import com.tngtech.archunit.lang.ArchRule;

/** The deployment jar's main classes keep the layering of {@link UavLayers}. */
@AnalyzeClasses(packages = "org.mbcap.uav", importOptions = ImportOption.DoNotIncludeTests.class)
class UavArchitectureTest {

    @ArchTest
    static final ArchRule mavlinkKnowsNoDeployment = UavLayers.MAVLINK_KNOWS_NO_DEPLOYMENT;

    @ArchTest
    static final ArchRule onlyMavlinkSpeaksMavlink = UavLayers.ONLY_MAVLINK_SPEAKS_MAVLINK;

    @ArchTest
    static final ArchRule everyPackageHasALayer = UavLayers.EVERY_PACKAGE_HAS_A_LAYER;
}
