package org.mbcap.uav.architecture;

import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.classes;
import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.noClasses;

import com.tngtech.archunit.lang.ArchRule;

/**
 * The deployment jar's two layers: {@code org.mbcap.uav} (the node's wiring, settings, flight
 * recorder and command line) above {@code org.mbcap.uav.mavlink} (the flight controller's link
 * behind the core's {@code Copter}). Only the lower one speaks MAVLink or opens a serial port.
 */
final class UavLayers {

    static final ArchRule MAVLINK_KNOWS_NO_DEPLOYMENT = noClasses()
            .that().resideInAPackage("org.mbcap.uav.mavlink..")
            .should().dependOnClassesThat().resideInAPackage("org.mbcap.uav")
            .because("the MAVLink link is a Copter to whoever wires it (issue 19)");

    static final ArchRule ONLY_MAVLINK_SPEAKS_MAVLINK = noClasses()
            .that().resideInAPackage("org.mbcap.uav")
            .should().dependOnClassesThat().resideInAnyPackage("io.dronefleet..",
                    "com.fazecast..")
            .because("the deployment sees the flight controller only as a Copter");

    static final ArchRule EVERY_PACKAGE_HAS_A_LAYER = classes()
            .that().resideInAPackage("org.mbcap.uav..")
            .should().resideInAnyPackage("org.mbcap.uav", "org.mbcap.uav.mavlink..")
            .because("the layering above names every package of the deployment jar");

    private UavLayers() {
    }
}
