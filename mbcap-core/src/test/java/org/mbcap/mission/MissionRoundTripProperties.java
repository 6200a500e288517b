package org.mbcap.mission;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.StringReader;
import java.util.List;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import org.mbcap.mission.MissionArbitraries.KmlCase;

class MissionRoundTripProperties {

    @Property(tries = 500)
    void wplWriteThenReadGivesBackTheMission(@ForAll("wplMissions") Mission mission)
            throws MissionFormatException {
        String text = QgcWplWriter.toText(mission);
        assertThat(QgcWplReader.read("property.waypoints", new StringReader(text)))
                .isEqualTo(mission);
    }

    @Property(tries = 500)
    void kmlWriteThenReadWithTheSameOptionsGivesBackTheMissions(@ForAll("kmlCases") KmlCase kml)
            throws MissionFormatException {
        String text = KmlMissionWriter.toText(kml.missions());
        List<Mission> read = new KmlMissionReader(kml.options())
                .read("property.kml", new StringReader(text));
        assertThat(read).isEqualTo(kml.missions());
    }

    @Provide
    Arbitrary<Mission> wplMissions() {
        return MissionArbitraries.wplMissions();
    }

    @Provide
    Arbitrary<KmlCase> kmlCases() {
        return MissionArbitraries.kmlCases();
    }
}
