package org.mbcap.geo;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

class UtmProjectionTest {

    @ParameterizedTest(name = "lon {1} -> zone {2}")
    @CsvSource({
        "39.4699, -0.3763, 30",   // Valencia, where MBCAP was flown
        "0.0, 3.0, 31",
        "-33.86, 151.21, 56",     // Sydney
        "60.0, -179.9, 1",
        "10.0, 179.9, 60",
    })
    void zoneComesFromTheHomeLongitude(double lat, double lon, int zone) {
        assertThat(UtmProjection.forHome(new GeoPoint(lat, lon, 0)).zone()).isEqualTo(zone);
    }

    @Test
    void centralMeridianAtTheEquatorIsTheFalseEasting() {
        UtmPoint p = UtmProjection.of(31, true).toUtm(new GeoPoint(0.0, 3.0, 12.5));
        assertThat(p.x()).isCloseTo(500_000.0, within(1e-6));
        assertThat(p.y()).isCloseTo(0.0, within(1e-6));
        assertThat(p.z()).isEqualTo(12.5);
    }

    @Test
    void northingOnTheCentralMeridianIsTheScaledMeridianArc() {
        // WGS-84 meridian arc from the equator to 45 deg N is 4 984 944.378 m; k0 = 0.9996.
        UtmPoint p = UtmProjection.of(31, true).toUtm(new GeoPoint(45.0, 3.0, 0));
        assertThat(p.y()).isCloseTo(0.9996 * 4_984_944.378, within(0.01));
        assertThat(p.x()).isCloseTo(500_000.0, within(1e-6));
    }

    @Test
    void southernHemisphereUsesTheFalseNorthing() {
        UtmPoint p = UtmProjection.of(56, false).toUtm(new GeoPoint(-0.000001, 153.0, 0));
        assertThat(p.y()).isCloseTo(10_000_000.0, within(0.5));
    }

    @Test
    void aFixedZoneKeepsNeighboursAcrossTheZoneEdgeInOnePlane() {
        // Two points 100 m apart either side of the 30/31 edge at 0 deg longitude.
        UtmProjection zone30 = UtmProjection.forHome(new GeoPoint(40.0, -0.0006, 0));
        UtmPoint west = zone30.toUtm(new GeoPoint(40.0, -0.000585, 0));
        UtmPoint east = zone30.toUtm(new GeoPoint(40.0, 0.000585, 0));
        assertThat(zone30.zone()).isEqualTo(30);
        assertThat(west.distance2d(east)).isCloseTo(100.0, within(0.2));
    }

    @Test
    void rejectsAnImpossibleZone() {
        assertThatThrownBy(() -> UtmProjection.of(61, true))
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("1..60");
    }

    @Property(tries = 300)
    void roundTripsWithinAMillimetre(
            @ForAll @DoubleRange(min = -79.9, max = 83.9) double lat,
            @ForAll @DoubleRange(min = -2.9, max = 2.9) double dLon,
            @ForAll @DoubleRange(min = -100, max = 3000) double alt) {
        UtmProjection proj = UtmProjection.of(30, lat >= 0);
        GeoPoint start = new GeoPoint(lat, -3.0 + dLon, alt);
        GeoPoint back = proj.toGeo(proj.toUtm(start));
        // 1e-8 deg is about 1 mm.
        assertThat(back.latitudeDeg()).isCloseTo(lat, within(1e-8));
        assertThat(back.longitudeDeg()).isCloseTo(start.longitudeDeg(), within(1e-8));
        assertThat(back.altitude()).isEqualTo(alt);
    }
}
