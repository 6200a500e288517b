package org.mbcap.sim.radio;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.json.JsonMapper;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

class ChannelConfigTest {

    private static final ObjectMapper JSON = JsonMapper.builder()
            .enable(DeserializationFeature.FAIL_ON_UNKNOWN_PROPERTIES)
            .build();

    @Test
    void defaultsAreTheReferences() {
        ChannelConfig c = ChannelConfig.defaults();
        assertThat(c.rangeModel()).isEqualTo(RangeModel.FIXED_RANGE);
        assertThat(c.fixedRange()).isEqualTo(800);
        assertThat(c.carrierSense()).isTrue();
        assertThat(c.collisionDetection()).isTrue();
        assertThat(c.perPairPerSecond()).isFalse();
        assertThat(c.receiveBufferBytes()).isEqualTo(163_840);
        assertThat(c.difsNanos()).isEqualTo(34_000);
        assertThat(c.slotNanos()).isEqualTo(9_000);
        assertThat(c.contentionWindow()).isEqualTo(15);
        assertThat(c.audibleRange()).isEqualTo(800);
    }

    @ParameterizedTest
    @ValueSource(doubles = {0, -1, 1500, 2000, Double.NaN})
    void fixedRangesOutsideTheReferencesLimitsAreRejected(double range) {
        assertThatThrownBy(() -> ChannelConfig.defaults().withFixedRange(range))
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("fixedRange");
    }

    @Test
    void impossibleTimingsAndBuffersAreRejected() {
        ChannelConfig d = ChannelConfig.defaults();
        assertThatThrownBy(() -> d.withReceiveBufferBytes(0))
                .hasMessageContaining("receiveBufferBytes");
        assertThatThrownBy(() -> d.withPositionRefreshNanos(0))
                .hasMessageContaining("positionRefreshNanos");
        assertThatThrownBy(() -> new ChannelConfig(RangeModel.FIXED_RANGE, 800, false, true,
                true, 1000, 34_000, 0, 15, 1)).hasMessageContaining("slotNanos");
        assertThatThrownBy(() -> new ChannelConfig(null, 800, false, true, true, 1000, 34_000,
                9_000, 15, 1)).isInstanceOf(NullPointerException.class);
    }

    @Test
    void withersChangeOneSettingOnly() {
        ChannelConfig d = ChannelConfig.defaults();
        ChannelConfig wifi = d.withRangeModel(RangeModel.WIFI_5GHZ).withCarrierSense(false);
        assertThat(wifi).isEqualTo(new ChannelConfig(RangeModel.WIFI_5GHZ, 800, false, false,
                true, 163_840, 34_000, 9_000, 15, 100_000_000));
        assertThat(wifi.audibleRange()).isEqualTo(Wifi5GhzFit.RANGE);
    }

    @Test
    void configRoundTripsThroughJsonAsPlainFields() throws Exception {
        ChannelConfig c = ChannelConfig.defaults().withRangeModel(RangeModel.WIFI_5GHZ)
                .withPerPairPerSecond(true).withCollisionDetection(false);
        String json = JSON.writeValueAsString(c);
        assertThat(json).contains("\"rangeModel\":\"WIFI_5GHZ\"", "\"fixedRange\":800.0",
                "\"perPairPerSecond\":true").doesNotContain("audibleRange");
        assertThat(JSON.readValue(json, ChannelConfig.class)).isEqualTo(c);
    }
}
