package org.mbcap.uav.mavlink;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

class LinkSpecParserTest {

    @ParameterizedTest
    @CsvSource(delimiter = '|', value = {
        "serial:/dev/ttyAMA0:921600 | serial:/dev/ttyAMA0:921600",
        "SERIAL:/tmp/ttyV0:57600    | serial:/tmp/ttyV0:57600",
        "tcp:127.0.0.1:5760         | tcp:127.0.0.1:5760",
        "tcp:localhost:5770         | tcp:localhost:5770",
        "udp:192.168.1.10:14550     | udp:192.168.1.10:14550",
        "udpin:14550                | udpin:14550",
        "udpin:0.0.0.0:14550        | udpin:14550",
        "udpin:127.0.0.1:0          | udpin:127.0.0.1:0",
        "udpin:14550@10.0.0.5       | udpin:14550@10.0.0.5",
        "udpin:0.0.0.0:14550@h:9    | udpin:14550@h:9",
    })
    void readsEveryForm(String text, String normalised) {
        assertThat(LinkSpecParser.parse(text).text()).isEqualTo(normalised);
    }

    @ParameterizedTest
    @CsvSource(delimiter = '|', value = {
        "garbage                   | unknown link type 'garbage'",
        "serial:/dev/ttyAMA0       | needs a device and a baud rate",
        "serial:/dev/ttyAMA0:fast  | baud rate 'fast' is not a number",
        "serial:/dev/ttyAMA0:0     | baud rate must be > 0",
        "tcp:5760                  | needs HOST:PORT",
        "tcp:host:99999            | port must be 0..65535: 99999",
        "tcp:host:0                | port must be 1..65535: 0",
        "udp:host:x                | port 'x' is not a number",
        "udpin:                    | port '' is not a number",
        "udpin:14550@              | the peer after @ needs a host",
    })
    void rejectsWithOneLineNamingTheProblem(String text, String reason) {
        assertThatThrownBy(() -> LinkSpecParser.parse(text))
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining(reason)
                .hasMessageContaining("'" + text + "'")
                .hasMessageContaining("expected serial:DEVICE:BAUD")
                .hasMessageNotContaining("\n");
    }

    @ParameterizedTest
    @CsvSource({"tcp:h:1, true", "udp:h:1, false", "udpin:1, false", "serial:/d:1, false"})
    void onlyTcpIsReopenedWhenSilent(String text, boolean reopen) {
        assertThat(LinkSpecParser.parse(text).reopenWhenSilent()).isEqualTo(reopen);
    }
}
