package org.mbcap.architecture;

import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.noClasses;
import static com.tngtech.archunit.library.dependencies.SlicesRuleDefinition.slices;

import com.tngtech.archunit.core.importer.ImportOption;
import com.tngtech.archunit.junit.AnalyzeClasses;
import com.tngtech.archunit.junit.ArchTest;
import com.tngtech.archunit.lang.ArchRule;

/**
 * Keeps the protocol pure (ARCHITECTURE.md): no clock reads, no sleeping and no sockets in
 * {@code protocol} and {@code beacon}; no locks, atomics, volatile fields or threads in
 * {@code protocol} (the node serialises a UAV's inputs, the rules are a plain function); the
 * packages form no cycle. That the core knows nothing of the simulator, the deployment jar or
 * the companion Maven already keeps: they are not on its classpath.
 */
@AnalyzeClasses(packages = "org.mbcap", importOptions = ImportOption.DoNotIncludeTests.class)
class ArchitectureTest {

    @ArchTest
    static final ArchRule protocolAndBeaconNeverReadTheClock = noClasses()
            .that().resideInAnyPackage("org.mbcap.protocol..", "org.mbcap.beacon..")
            .should().callMethod(System.class, "nanoTime")
            .orShould().callMethod(System.class, "currentTimeMillis")
            .because("the protocol gets 'now' from its caller, so fast-time runs reproduce");

    @ArchTest
    static final ArchRule protocolAndBeaconNeverSleep = noClasses()
            .that().resideInAnyPackage("org.mbcap.protocol..", "org.mbcap.beacon..")
            .should().callMethod(Thread.class, "sleep", long.class)
            .orShould().callMethod(Thread.class, "sleep", long.class, int.class)
            .orShould().dependOnClassesThat().haveFullyQualifiedName(
                    "java.util.concurrent.TimeUnit")
            .because("protocol steps never block (reference Decision 3)");

    @ArchTest
    static final ArchRule protocolAndBeaconUseNoSockets = noClasses()
            .that().resideInAnyPackage("org.mbcap.protocol..", "org.mbcap.beacon..")
            .should().dependOnClassesThat().resideInAPackage("java.net..")
            .because("the same code runs on the simulated channel and on real UDP");

    @ArchTest
    static final ArchRule pureLogicDoesNotReachIntoRuntimeOrNet = noClasses()
            .that().resideInAnyPackage("org.mbcap.protocol..", "org.mbcap.beacon..",
                    "org.mbcap.geo..", "org.mbcap.mission..", "org.mbcap.copter..")
            .should().dependOnClassesThat().resideInAnyPackage("org.mbcap.runtime..",
                    "org.mbcap.net..");

    @ArchTest
    static final ArchRule protocolUsesNoConcurrency = ProtocolConcurrency.RULE;

    @ArchTest
    static final ArchRule packagesFormNoCycle = slices()
            .matching("org.mbcap.(*)..").should().beFreeOfCycles();
}
