package org.mbcap.uav;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.OptionalDouble;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mbcap.copter.FlightMode;
import org.mbcap.copter.Telemetry;
import org.mbcap.geo.UtmPoint;

/**
 * The flight's logs never blind the flight (issue 23, attacks 3 and 9): a file that cannot be
 * written (a full device, a vanished folder) is reported once, its lines are counted lost, the
 * caller never sees an exception, and the file comes back at the next retry; a writer
 * interrupted mid-line does not close the file for the others. Real files; {@code /dev/full}
 * stands for a full disk. Issue 17 §7: closing twice, or writing after the close, is harmless.
 */
class FlightRecorderTest {

    private static final long RETRY = 200_000_000L;  // 0.2 s instead of 5

    @TempDir
    Path dir;

    private final List<String> reports = new CopyOnWriteArrayList<>();
    private final LogHealth health = new LogHealth(reports::add);

    private static Telemetry sample(long t) {
        return new Telemetry(t, new UtmPoint(725_000, 4_372_000, 20), 5, 0, 0,
                FlightMode.AUTO, true, 1, OptionalDouble.empty());
    }

    @Test
    void aFullDiskIsReportedOnceNeverThrownAndTheFileComesBackWhenThereIsRoom()
            throws Exception {
        Path logs = Files.createDirectories(dir.resolve("logs"));
        Path path = logs.resolve("path.csv");
        Files.createSymbolicLink(path, Path.of("/dev/full"));  // every write: ENOSPC
        FlightRecorder r = FlightRecorder.open(logs, 7, 0, health, RETRY);
        for (int i = 0; i < 100; i++) {
            r.onTelemetry(sample(i * 250_000_000L));  // would have thrown to the copter
        }
        r.record(0, "still", "n", 1);
        assertThat(health.failing()).isTrue();
        assertThat(reports).hasSize(1);
        assertThat(reports.get(0)).startsWith("warning: cannot write " + path)
                .contains("the protocol goes on");
        assertThat(r.lostLines()).isGreaterThanOrEqualTo(100);

        Files.delete(path);  // room again
        Thread.sleep(2 * RETRY / 1_000_000);
        r.onTelemetry(sample(30_000_000_000L));
        r.close();
        assertThat(health.failing()).isFalse();
        assertThat(reports).hasSize(2);
        assertThat(reports.get(1)).startsWith(path + " is written again; ").contains("lost");
        List<String> lines = Files.readAllLines(path);
        assertThat(lines).hasSize(2);
        assertThat(lines.get(0)).isEqualTo(FlightRecorder.PATH_HEADER);
        assertThat(lines.get(1)).startsWith("30.000,");
        // The event log was never touched by the other file's failure.
        assertThat(Files.readString(logs.resolve("events.jsonl"))).contains("\"still\"");
    }

    @Test
    void aVanishedFolderIsNoticedAndMadeAgain() throws Exception {
        Path logs = dir.resolve("flight");
        FlightRecorder r = FlightRecorder.open(logs, 7, 0, health, RETRY);
        r.record(0, "before");
        for (Path f : List.of(logs.resolve("events.jsonl"), logs.resolve("path.csv"))) {
            Files.delete(f);
        }
        Files.delete(logs);
        r.sync();
        assertThat(health.failing()).isTrue();
        assertThat(reports.get(0)).contains("vanished");
        r.record(1_000_000_000L, "lost while it was gone");
        Thread.sleep(2 * RETRY / 1_000_000);
        r.record(2_000_000_000L, "after");
        r.close();
        assertThat(health.failing()).isFalse();
        List<String> events = Files.readAllLines(logs.resolve("events.jsonl"));
        assertThat(events).hasSize(1);
        assertThat(events.get(0)).contains("\"after\"");
        assertThat(Files.readAllLines(logs.resolve("path.csv")))
                .containsExactly(FlightRecorder.PATH_HEADER);
    }

    @Test
    void aWriterInterruptedMidLineLeavesTheLogOpenForEveryoneElse() throws Exception {
        Path logs = dir.resolve("flight");
        FlightRecorder r = FlightRecorder.open(logs, 7, 0, health, RETRY);
        Thread interrupted = new Thread(() -> {
            Thread.currentThread().interrupt();  // as a close() interrupts a reader thread
            for (int i = 0; i < 50; i++) {
                r.record(i, "from the interrupted thread", "i", i);
                r.onTelemetry(sample(i));
            }
        });
        interrupted.start();
        interrupted.join();
        r.record(99, "from another thread afterwards");
        r.close();
        assertThat(reports).isEmpty();
        List<String> events = Files.readAllLines(logs.resolve("events.jsonl"),
                StandardCharsets.UTF_8);
        assertThat(events).hasSize(51);
        ObjectMapper json = new ObjectMapper();
        for (String line : events) {
            json.readTree(line);  // every line whole
        }
        assertThat(events.get(50)).contains("from another thread afterwards");
        assertThat(Files.readAllLines(logs.resolve("path.csv"))).hasSize(51);
    }

    @Test
    void closingTwiceAndWritingAfterTheCloseAreHarmless() throws Exception {
        Path logs = dir.resolve("flight");
        FlightRecorder r = FlightRecorder.open(logs, 42, 0, health, RETRY);
        r.onTelemetry(sample(1_000_000_000L));
        r.close();
        r.onTelemetry(sample(2_000_000_000L));
        r.record(2_000_000_000L, "late");
        r.close();
        assertThat(Files.readAllLines(logs.resolve("path.csv"))).hasSize(2);
        assertThat(Files.readString(logs.resolve("events.jsonl"))).doesNotContain("late");
        assertThat(reports).isEmpty();
    }
}
