package org.mbcap.sim.export;

import static org.assertj.core.api.Assertions.assertThat;
import static org.mbcap.sim.export.PathCsvWriterTest.sample;

import java.io.IOException;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class MobilityWritersTest {

    /** Starts late, hovers, climbs without moving, then moves once more. */
    private static final UavTrack LATE_STARTER = new UavTrack(7, "UAV 7", 5, List.of(),
            List.of(sample(0.5, 100, 200, 30, 0), sample(0.75, 100, 200, 30, 0),
                    sample(1.0, 101.5, 200, 30, 6), sample(1.25, 101.5, 200, 31, 0),
                    sample(1.5, 101.5, 202.256, 31, 9)),
            List.of());

    /** Starts at time 0 and ends at the latest time of the run. */
    private static final UavTrack ON_TIME = new UavTrack(8, "UAV 8", 5, List.of(),
            List.of(sample(0, 0, 0, 10, 0), sample(2.0, 4, 3, 10, 0)), List.of());

    @TempDir
    Path dir;

    @Test
    void ns2TwoDimensionalListsHorizontalMovesThenTheEndTime() throws IOException {
        StringWriter out = new StringWriter();

        Ns2MobilityWriter.write2d(LATE_STARTER, 2.0, out);

        assertThat(out.toString().lines().toList()).containsExactly(
                "$node_(0) set X_ 100.00",
                "$node_(0) set Y_ 200.00",
                "$ns_ at 0.5 $node_(0) set X_ 100.00",
                "$ns_ at 0.5 $node_(0) set Y_ 200.00",
                "$ns_ at 1 $node_(0) set X_ 101.50",
                "$ns_ at 1 $node_(0) set Y_ 200.00",
                "$ns_ at 1.5 $node_(0) set X_ 101.50",
                "$ns_ at 1.5 $node_(0) set Y_ 202.26",
                "$ns_ at 2 $node_(0) set X_ 101.50",
                "$ns_ at 2 $node_(0) set Y_ 202.26");
    }

    @Test
    void ns2ThreeDimensionalAddsAbsoluteAltitudeAndVerticalMoves() throws IOException {
        Path file = dir.resolve("7_mobility_NS2_3D.txt");

        Ns2MobilityWriter.write3d(LATE_STARTER, 2.0, 20.0, file);

        List<String> lines = Files.readAllLines(file, StandardCharsets.UTF_8);
        assertThat(lines).hasSize(3 * 6);
        assertThat(lines.subList(0, 3)).containsExactly("$node_(0) set X_ 100.00",
                "$node_(0) set Y_ 200.00", "$node_(0) set Z_ 50.00");
        assertThat(lines.subList(9, 12)).containsExactly(
                "$ns_ at 1.25 $node_(0) set X_ 101.50",
                "$ns_ at 1.25 $node_(0) set Y_ 200.00",
                "$ns_ at 1.25 $node_(0) set Z_ 51.00");
    }

    @Test
    void ns2AddsNoFinalEntryWhenTheUavEndsTheRun() throws IOException {
        StringWriter out = new StringWriter();

        Ns2MobilityWriter.write2d(ON_TIME, 2.0, out);

        assertThat(out.toString().lines().toList()).containsExactly(
                "$node_(0) set X_ 0.00", "$node_(0) set Y_ 0.00",
                "$ns_ at 2 $node_(0) set X_ 4.00", "$ns_ at 2 $node_(0) set Y_ 3.00");
    }

    @Test
    void bonnMotionWritesOneLinePerUavOfTimedWaypoints() throws IOException {
        StringWriter out = new StringWriter();

        BonnMotionWriter.write2d(List.of(LATE_STARTER, ON_TIME), out);

        assertThat(out.toString()).isEqualTo(
                "0 100.00 200.00 0.5 100.00 200.00 1 101.50 200.00 1.5 101.50 202.26"
                        + " 2 101.50 202.26\n"
                        + "0 0.00 0.00 2 4.00 3.00\n");
    }

    @Test
    void bonnMotionThreeDimensionalWritesQuadruplesWithVerticalMoves() throws IOException {
        Path file = dir.resolve("mobility_OMNeT-INET-BoonMotionModel_3D.txt");

        BonnMotionWriter.write3d(List.of(LATE_STARTER, ON_TIME), 20.0, file);

        List<String> lines = Files.readAllLines(file, StandardCharsets.UTF_8);
        assertThat(lines).hasSize(2);
        assertThat(lines.get(0).split(" ")).hasSize(4 * 6);
        assertThat(lines.get(0)).contains(" 1.25 101.50 200.00 51.00 ");
        assertThat(lines.get(1)).isEqualTo("0 0.00 0.00 30.00 2 4.00 3.00 30.00");
    }
}
