package org.mbcap.uav;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.OptionalDouble;
import java.util.concurrent.atomic.AtomicReference;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mbcap.copter.FlightMode;
import org.mbcap.copter.Telemetry;
import org.mbcap.geo.UtmPoint;

/**
 * Issue 17 §7: the MAVLink reader thread that writes {@code path.csv} is interrupted when the
 * link closes at the end of a flight. The log must survive that: no "ClosedByInterruptException
 * ... cannot write path.csv", no "cannot close the logs: null", and every sample in the file.
 */
class FlightRecorderTest {

    private static Telemetry sample(long nanos, double z) {
        return new Telemetry(nanos, new UtmPoint(1, 2, z), 0, 0, 0, FlightMode.LAND, false, 7,
                OptionalDouble.empty());
    }

    @Test
    void anInterruptedWriterThreadStillWritesAndTheLogsCloseCleanly(@TempDir Path dir)
            throws Exception {
        FlightRecorder recorder = FlightRecorder.open(dir, 42, 0);
        AtomicReference<Throwable> thrown = new AtomicReference<>();
        Thread reader = new Thread(() -> {
            try {
                recorder.onTelemetry(sample(1_000_000_000L, 3));
                // MavlinkLink.close() interrupts the reader while it handles a message.
                Thread.currentThread().interrupt();
                recorder.onTelemetry(sample(2_000_000_000L, 0.5));
                recorder.record(2_000_000_000L, "statustext", "text", "Disarming motors");
                recorder.onTelemetry(sample(3_000_000_000L, 0));
            } catch (Throwable t) {
                thrown.set(t);
            }
        }, "mavlink-reader");
        reader.start();
        reader.join(5000);
        recorder.close();

        assertThat(thrown.get()).isNull();
        List<String> path = Files.readAllLines(dir.resolve("path.csv"));
        assertThat(path).containsExactly(FlightRecorder.PATH_HEADER,
                "1.000,1.000,2.000,3.000,0.000,0.000,0.0,LAND,false,7",
                "2.000,1.000,2.000,0.500,0.000,0.000,0.0,LAND,false,7",
                "3.000,1.000,2.000,0.000,0.000,0.000,0.0,LAND,false,7");
        assertThat(Files.readString(dir.resolve("events.jsonl")))
                .contains("\"event\":\"statustext\",\"text\":\"Disarming motors\"");
    }

    @Test
    void closingTwiceAndWritingAfterTheCloseAreHarmless(@TempDir Path dir) throws Exception {
        FlightRecorder recorder = FlightRecorder.open(dir, 42, 0);
        recorder.onTelemetry(sample(1_000_000_000L, 1));
        recorder.close();
        recorder.onTelemetry(sample(2_000_000_000L, 1));
        recorder.record(2_000_000_000L, "late");
        recorder.close();
        assertThat(Files.readAllLines(dir.resolve("path.csv"))).hasSize(2);
        assertThat(Files.readString(dir.resolve("events.jsonl"))).doesNotContain("late");
    }
}
