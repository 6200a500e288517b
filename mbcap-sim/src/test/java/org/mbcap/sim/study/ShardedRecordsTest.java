package org.mbcap.sim.study;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Set;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The records of a study's shards: N shards merge to the unsharded bytes, numbers survive the
 * JSON to the bit, a rerun flies only what has no complete record, failed runs are recorded
 * and retried, and a merge refuses missing, failed or other builds' records.
 */
class ShardedRecordsTest {

    private static final PrintWriter QUIET = new PrintWriter(new StringWriter());

    private static ShardRunner.Outcome fly(Study s, Shard shard, Path dir) throws IOException {
        return ShardRunner.fly(s, s.runs(), shard, new RecordFolder(dir), 2, QUIET);
    }

    private static String merge(Study s, Path... dirs) throws Exception {
        List<RecordFolder> folders = Stream.of(dirs).map(RecordFolder::new).toList();
        Path out = dirs[0].resolve("out");
        return Files.readString(RecordMerge.merge(s, s.runs(), folders, out).report());
    }

    @Test
    void shardsFlownOneByOneMergeToTheUnshardedBytes(@TempDir Path dir) throws Exception {
        TableStudy whole = new TableStudy(10, Set.of());
        assertThat(fly(whole, Shard.ALL, dir.resolve("all")).flown()).isEqualTo(10);
        String expected = merge(whole, dir.resolve("all"));
        for (int k = 0; k < 3; k++) {
            ShardRunner.Outcome o = fly(new TableStudy(10, Set.of()), new Shard(k, 3),
                    dir.resolve("shards"));
            assertThat(o.owned()).isEqualTo(k == 0 ? 4 : 3);
        }
        assertThat(merge(whole, dir.resolve("shards"))).isEqualTo(expected);
        // NaN, the infinities, -0.0 and the doubles of k / 3 came back bit for bit.
        assertThat(expected).contains("3 3ff0000000000000 7ff8000000000000 7ff0000000000000 "
                + "fff0000000000000 8000000000000000 3fd3333333333334 1\n")
                .contains("1 3fd5555555555555 ").contains("simulated 4.5\n");
    }

    @Test
    void aRerunFliesOnlyTheRunsWithoutACompleteRecord(@TempDir Path dir) throws Exception {
        fly(new TableStudy(6, Set.of()), Shard.ALL, dir);
        RecordFolder folder = new RecordFolder(dir);
        // A record cut short (a crash mid-write on a file system without rename) and a
        // missing one: both count as not recorded.
        Path cut = folder.file("table-test", "row.2");
        Files.writeString(cut, Files.readString(cut).substring(0, 40));
        Files.delete(folder.file("table-test", "row.4"));
        TableStudy again = new TableStudy(6, Set.of());
        ShardRunner.Outcome o = fly(again, Shard.ALL, dir);
        assertThat(again.flown()).containsExactlyInAnyOrder(2, 4);
        assertThat(o.recorded()).isEqualTo(4);
        assertThat(o.flown()).isEqualTo(2);
        try (Stream<Path> files = Files.walk(dir)) {
            assertThat(files.map(Path::toString)).noneMatch(f -> f.endsWith(".tmp"));
        }
    }

    @Test
    void aFailedRunIsRecordedAsSuchAndFlownAgainNextTime(@TempDir Path dir) throws Exception {
        ShardRunner.Outcome o = fly(new TableStudy(5, Set.of(3)), Shard.ALL, dir);
        assertThat(o.failed()).singleElement().asString().startsWith("row.3: ")
                .contains("row 3 fails on purpose").doesNotContain("\n");
        TableStudy s = new TableStudy(5, Set.of());
        Manifest m = Manifest.of(s, 5);
        StudyStatus status = StudyStatus.of(m, s.runs(), List.of(new RecordFolder(dir)));
        assertThat(status.done()).containsExactly("row.0", "row.1", "row.2", "row.4");
        assertThat(status.failed()).singleElement().asString().startsWith("row.3: ");
        assertThat(status.complete()).isFalse();
        assertThatThrownBy(() -> merge(s, dir)).isInstanceOf(StudyException.class)
                .hasMessageContaining("1 failed (row.3 (java.lang.IllegalStateException");
        fly(s, Shard.ALL, dir);
        assertThat(s.flown()).containsExactly(3);
        assertThat(merge(s, dir)).startsWith("0 0 ");
    }

    @Test
    void aMergeRefusesMissingRecordsAndOtherBuilds(@TempDir Path dir) throws Exception {
        TableStudy s = new TableStudy(4, Set.of());
        fly(s, new Shard(0, 2), dir);
        assertThatThrownBy(() -> merge(s, dir)).isInstanceOf(StudyException.class)
                .hasMessageContaining("2 have no record (row.1, ...)");
        fly(s, new Shard(1, 2), dir.resolve("other"));
        // Two folders together hold every run.
        assertThat(merge(s, dir, dir.resolve("other"))).startsWith("0 0 ");

        RecordFolder folder = new RecordFolder(dir);
        rebuild(folder, "row.0", "0.0.9/00000000deadbeef");
        assertThatThrownBy(() -> merge(s, dir, dir.resolve("other")))
                .isInstanceOf(StudyException.class).hasMessageContaining("records of "
                        + "different builds: " + BuildId.current() + " (3 runs, this build), "
                        + "0.0.9/00000000deadbeef (1 runs)");
        rebuild(folder, "row.2", "0.0.9/00000000deadbeef");
        // Alone, the first folder holds two runs of another build and misses two.
        assertThatThrownBy(() -> merge(s, dir)).isInstanceOf(StudyException.class)
                .hasMessage("the records were flown by build 0.0.9/00000000deadbeef (2 runs); "
                        + "this is build " + BuildId.current() + ": merge them with the jar "
                        + "that flew them; and of the 4 runs of `table-test 4`, 2 have no "
                        + "record (row.1, ...)");
    }

    /** Makes the record of run {@code id} say that build {@code build} flew it. */
    private static void rebuild(RecordFolder folder, String id, String build) throws IOException {
        RunRecord r = folder.read("table-test", id).orElseThrow();
        folder.write(new RunRecord(r.scope(), r.run(), r.study(), build, r.status(), r.error(),
                r.simulatedSeconds(), r.wallSeconds(), r.result()));
    }

    @Test
    void theManifestReadsBackAsTheSameStudyAndBuild(@TempDir Path dir) throws Exception {
        RecordFolder folder = new RecordFolder(dir);
        assertThat(folder.manifest()).isEmpty();
        Manifest m = Manifest.of(new TableStudy(3, Set.of()), 3);
        folder.writeManifest(m);
        Manifest back = folder.manifest().orElseThrow();
        assertThat(back.sameAs(m)).isTrue();
        assertThat(back.sameAs(Manifest.of(new TableStudy(4, Set.of()), 4))).isFalse();
        assertThat(back.build()).isEqualTo(BuildId.current()).matches(".+/[0-9a-f]{16}");
        Files.writeString(dir.resolve("study.json"), "{\"kind\": 3}");
        assertThatThrownBy(folder::manifest).isInstanceOf(StudyException.class)
                .hasMessageEndingWith("study.json: not a study manifest");
    }
}
