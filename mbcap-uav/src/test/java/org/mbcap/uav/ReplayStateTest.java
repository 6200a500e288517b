package org.mbcap.uav;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CopyOnWriteArrayList;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mbcap.beacon.BeaconTrailer;

/**
 * What a UAV remembers between starts (issue 23, attacks 4-6): the beacon epoch always rises,
 * whatever the clock says, and what its receivers accepted comes back after a restart; a
 * corrupt file is moved aside with a warning, never a crash. Real files.
 */
class ReplayStateTest {

    private static final long NOW = 1_760_000_000L;  // wall clock [s since 1970]

    @TempDir
    Path dir;

    private final List<String> reports = new CopyOnWriteArrayList<>();
    private final LogHealth health = new LogHealth(reports::add);

    @Test
    void theEpochRisesFromStartToStartEvenWithTheClockAnHourBehind() {
        List<Integer> epochs = new java.util.ArrayList<>();
        long[] clock = {NOW, NOW + 5, NOW - 3600, NOW - 3590};  // a battery swap in between
        for (long wall : clock) {
            try (ReplayKeeper k = ReplayKeeper.start(dir, 9, wall, health, reports::add)) {
                epochs.add(k.epoch());
            }
        }
        assertThat(epochs).containsExactly((int) NOW, (int) NOW + 5, (int) NOW + 6,
                (int) NOW + 7);
        assertThat(reports).isEmpty();
    }

    @Test
    void whatTheReceiversAcceptedComesBackAfterARestart() throws Exception {
        ReplayState s = new ReplayState(NOW, Map.of(3L, BeaconTrailer.sequence((int) NOW, 73),
                -5L, BeaconTrailer.sequence(-1, -1)), Map.of(4242L, 1_760_000_000_123_456L));
        s.save(ReplayState.file(dir, 9), 9);
        ReplayState.Loaded back = ReplayState.load(ReplayState.file(dir, 9));
        assertThat(back.warning()).isEmpty();
        assertThat(back.state()).isEqualTo(s);
        assertThat(Files.list(dir).map(p -> p.getFileName().toString()).toList())
                .containsExactly("uav-9.state.json");  // no temporary file left
    }

    @Test
    void aCorruptFileIsMovedAsideWithAWarningAndTheUavStartsAfresh() throws Exception {
        Path f = ReplayState.file(dir, 9);
        Files.writeString(f, "{\"format\": \"mbcap-uav replay state 1\", \"beacons\": "
                + "{\"3\": {\"epoch\": -4}}}");
        try (ReplayKeeper k = ReplayKeeper.start(dir, 9, NOW, health, reports::add)) {
            assertThat(k.epoch()).isEqualTo((int) NOW);
            assertThat(k.state().beacons()).isEmpty();
        }
        assertThat(reports).hasSize(1);
        assertThat(reports.get(0)).startsWith("warning: cannot read the replay state " + f)
                .contains("moved aside to " + f + ".corrupt");
        assertThat(Files.exists(f.resolveSibling("uav-9.state.json.corrupt"))).isTrue();
        assertThat(ReplayState.load(f).state().beaconEpoch()).isEqualTo(NOW);
    }

    @Test
    void aStateThatCannotBeSavedIsReportedOnceAndTheFlightGoesOn() throws Exception {
        Path notADir = Files.writeString(dir.resolve("file"), "x");
        try (ReplayKeeper k = ReplayKeeper.start(notADir, 9, NOW, health, reports::add)) {
            assertThat(k.epoch()).isEqualTo((int) NOW);
            assertThat(health.failing()).isTrue();
        }
        assertThat(reports).hasSize(1);
        assertThat(reports.get(0)).startsWith("warning: cannot write the replay state");
    }
}
