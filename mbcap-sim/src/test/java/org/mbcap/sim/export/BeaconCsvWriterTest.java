package org.mbcap.sim.export;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.io.StringWriter;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.mbcap.geo.UtmPoint;

class BeaconCsvWriterTest {

    @Test
    void writesTheCorrectHeaderAndPadsShortBeacons() throws IOException {
        List<BuiltBeacon> beacons = List.of(
                new BuiltBeacon(3, 1.25, List.of(new UtmPoint(1, 2, 0), new UtmPoint(3, 4, 0),
                        new UtmPoint(5.0006, 6, 0))),
                new BuiltBeacon(3, 2.5, List.of(new UtmPoint(7, 8, 0))));
        StringWriter out = new StringWriter();

        BeaconCsvWriter.write(beacons, out);

        assertThat(out.toString().lines().toList()).containsExactly(
                "time(s),x1,y1,x2,y2,x3,y3",
                "1.250000000,1.000,2.000,3.000,4.000,5.001,6.000",
                "2.500000000,7.000,8.000,,,,");
    }

    @Test
    void refusesBeaconsOfTwoUavsInOneFile() {
        List<BuiltBeacon> beacons = List.of(new BuiltBeacon(1, 0, List.of()),
                new BuiltBeacon(2, 1, List.of()));

        assertThatThrownBy(() -> BeaconCsvWriter.write(beacons, new StringWriter()))
                .isInstanceOf(IllegalArgumentException.class);
    }
}
