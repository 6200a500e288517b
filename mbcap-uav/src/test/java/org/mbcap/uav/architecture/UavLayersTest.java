package org.mbcap.uav.architecture;

import static org.assertj.core.api.Assertions.assertThatCode;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import com.tngtech.archunit.core.domain.JavaClasses;
import com.tngtech.archunit.core.importer.ClassFileImporter;
import org.junit.jupiter.api.Test;
import org.mbcap.uav.Deployment;
import org.mbcap.uav.WireFixture;
import org.mbcap.uav.mavlink.MavlinkCopter;
import org.mbcap.uav.mavlink.UpwardFixture;

/** The deployment jar's layer rules can fail: on test-only classes that break them. */
class UavLayersTest {

    @Test
    void theLinkReachingUpFails() {
        JavaClasses c = new ClassFileImporter().importClasses(UpwardFixture.class);
        assertThatThrownBy(() -> UavLayers.MAVLINK_KNOWS_NO_DEPLOYMENT.check(c))
                .isInstanceOf(AssertionError.class)
                .hasMessageContaining("org.mbcap.uav.UavIds");
    }

    @Test
    void theWiringSpeakingMavlinkFails() {
        JavaClasses c = new ClassFileImporter().importClasses(WireFixture.class);
        assertThatThrownBy(() -> UavLayers.ONLY_MAVLINK_SPEAKS_MAVLINK.check(c))
                .isInstanceOf(AssertionError.class)
                .hasMessageContaining("io.dronefleet.mavlink.common.MavMissionType");
    }

    @Test
    void theRealClassesPass() {
        JavaClasses c = new ClassFileImporter().importClasses(Deployment.class,
                MavlinkCopter.class);
        assertThatCode(() -> {
            UavLayers.MAVLINK_KNOWS_NO_DEPLOYMENT.check(c);
            UavLayers.ONLY_MAVLINK_SPEAKS_MAVLINK.check(c);
            UavLayers.EVERY_PACKAGE_HAS_A_LAYER.check(c);
        }).doesNotThrowAnyException();
    }
}
