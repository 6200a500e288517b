package org.mbcap.protocol;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mbcap.beacon.PointEncoding;

class MbcapParamsJsonTest {

    @Test
    void bothPresetsRoundTripThroughJson() {
        for (MbcapParams p : new MbcapParams[] {MbcapParams.MBCAP_E, MbcapParams.MBCAP_I}) {
            assertThat(MbcapParamsJson.fromJson(MbcapParamsJson.toJson(p))).isEqualTo(p);
        }
    }

    @Test
    void savedFilesLoadBack(@TempDir Path dir) throws Exception {
        Path file = dir.resolve("mbcap-i.json");
        MbcapParamsJson.save(MbcapParams.MBCAP_I, file);
        assertThat(Files.readString(file)).contains("\"pointEncoding\" : \"FLOAT\"");
        assertThat(MbcapParamsJson.load(file)).isEqualTo(MbcapParams.MBCAP_I);
    }

    @Test
    void aPresetWithOverridesChangesOnlyThoseFields() {
        MbcapParams p = MbcapParamsJson.fromJson(
                "{\"preset\": \"mbcap-e\", \"riskDistance\": 25, \"globalTimeout\": 90}");
        assertThat(p.riskDistance()).isEqualTo(25);
        assertThat(p.globalTimeout()).isEqualTo(90);
        assertThat(p.pointEncoding()).isEqualTo(PointEncoding.DOUBLE);
        assertThat(p.standStillTimeout()).isEqualTo(MbcapParams.MBCAP_E.standStillTimeout());
    }

    @Test
    void safetyDistanceIsEquation5UnlessOverridden() {
        assertThat(MbcapParams.MBCAP_E.safetyDistance()).isEqualTo(7.5);
        assertThat(MbcapParams.MBCAP_I.safetyDistance()).isEqualTo(20.0);
        MbcapParams wider = MbcapParamsJson.fromJson("{\"preset\":\"MBCAP-e\",\"gpsError\":4}");
        assertThat(wider.safetyDistance()).isEqualTo(2 * 4 + 1.5 + 1);
    }

    @Test
    void rejectsAnUnknownField() {
        assertThatThrownBy(() -> MbcapParamsJson.fromJson(
                "{\"preset\":\"MBCAP-e\",\"riskDistanse\":25}"))
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("riskDistanse");
    }

    @Test
    void rejectsAnOutOfRangeValueNamingTheField() {
        assertThatThrownBy(() -> MbcapParamsJson.fromJson(
                "{\"preset\":\"MBCAP-e\",\"hopTime\":-1}"))
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("hopTime");
    }

    @Test
    void rejectsACompleteDocumentWithAFieldMissing() {
        String json = MbcapParamsJson.toTree(MbcapParams.MBCAP_E).without("riskDistance")
                .toString();
        assertThatThrownBy(() -> MbcapParamsJson.fromJson(json))
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("riskDistance");
    }

    @Test
    void rejectsAnUnknownPreset() {
        assertThatThrownBy(() -> MbcapParamsJson.fromJson("{\"preset\":\"MBCAP-x\"}"))
                .hasMessageContaining("MBCAP-x");
    }
}
