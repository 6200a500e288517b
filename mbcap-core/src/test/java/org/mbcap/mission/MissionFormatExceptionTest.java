package org.mbcap.mission;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;

class MissionFormatExceptionTest {

    @Test
    void messageReadsLikeACompilerError() {
        MissionFormatException e = new MissionFormatException(Path.of("quad.waypoints"), 5,
                "command 177 is not supported");
        assertThat(e.getMessage()).isEqualTo("quad.waypoints:5: command 177 is not supported");
        assertThat(e.file()).isEqualTo(Path.of("quad.waypoints"));
        assertThat(e.line()).isEqualTo(5);
        assertThat(e.reason()).isEqualTo("command 177 is not supported");
    }

    @Test
    void unreadableFileHasLineZeroAndTheIoReason() {
        Path file = Path.of("missing.plan");
        MissionFormatException e = MissionFormatException.cannotRead(file,
                new NoSuchFileException(file.toString()));
        assertThat(e.getMessage()).isEqualTo("missing.plan:0: cannot read file: no such file");
    }

    @Test
    void ioReasonWithoutMessageNamesTheExceptionClass() {
        MissionFormatException e = MissionFormatException.cannotRead(Path.of("a.kml"),
                new IOException());
        assertThat(e.reason()).isEqualTo("cannot read file: IOException");
    }

    @Test
    void longQuotedTextIsShortened() {
        assertThat(MissionFormatException.quote("x".repeat(100)))
                .isEqualTo("'" + "x".repeat(40) + "...'");
        assertThat(MissionFormatException.quote("16")).isEqualTo("'16'");
    }
}
