package org.mbcap.sim.export;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import net.jqwik.api.constraints.Size;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mbcap.geo.UtmPoint;

class PathCsvWriterTest {

    @TempDir
    Path dir;

    @Test
    void writesOnlyMovesWithStepsAndCumulativeDistanceAsTheReference() throws IOException {
        UavTrack track = track(
                sample(0.5, 100, 200, 30, 1.0),
                sample(0.75, 100, 200, 30, 2.0),
                sample(1.0, 103, 204, 30, 3.0),
                sample(1.25, 103, 204, 31, 3.0),
                sample(1.5, 103, 204, 31, 3.0),
                sample(1.75, 109, 212, 31, 1.0));

        List<String> lines = csv(track, 20.0).lines().toList();

        assertThat(lines).containsExactly(PathCsvWriter.HEADER,
                "100.000,200.000,50.000,30.000,0.5,0.000000000,1.000,0.000,0.000,0.000",
                "100.000,200.000,50.000,30.000,0.5,0.500000000,1.000,0.000,0.000,0.000",
                "103.000,204.000,50.000,30.000,0.5,1.000000000,3.000,4.000,5.000,5.000",
                "103.000,204.000,51.000,31.000,0.5,1.250000000,3.000,0.000,0.0,5.000",
                "109.000,212.000,51.000,31.000,0.5,1.750000000,1.000,-8.000,10.000,15.000");
    }

    @Test
    void aFirstSampleAtTimeZeroIsWrittenOnce() throws IOException {
        UavTrack track = track(sample(0, 1, 2, 3, 0), sample(0.25, 1, 3, 3, 4));

        List<String> lines = csv(track, 0).lines().toList();

        assertThat(lines).hasSize(3);
        assertThat(lines.get(1)).startsWith("1.000,2.000,3.000,3.000,0.5,0.000000000,");
        assertThat(lines.get(2)).endsWith(",0.250000000,4.000,16.000,1.000,1.000");
    }

    @Test
    void numbersUseADotWhateverTheDefaultLocale() throws IOException {
        Locale saved = Locale.getDefault();
        Locale.setDefault(Locale.GERMANY);
        try {
            Path file = dir.resolve("1_path_test.csv");
            PathCsvWriter.write(track(sample(0, 1.5, 2.25, 3, 0.5)), 0, file);
            String text = Files.readString(file, StandardCharsets.UTF_8);
            assertThat(text).startsWith("x(m),y(m),z(m),zRelative(m),heading(rad),t(s),s(m/s),"
                    + "a(m/s²),Δd(m),d(m)\n").contains("1.500,2.250,3.000,3.000,");
        } finally {
            Locale.setDefault(saved);
        }
    }

    @Test
    void anEmptyTrackGivesTheHeaderOnly() throws IOException {
        assertThat(csv(track(), 0)).isEqualTo(PathCsvWriter.HEADER + "\n");
    }

    @Property(tries = 200)
    void theLastDistanceIsTheSumOfTheSteps(
            @ForAll @Size(min = 1, max = 60) List<@DoubleRange(min = -20, max = 20) Double> dx)
            throws IOException {
        List<TrackPoint> samples = new ArrayList<>();
        double x = 0;
        double flown = 0;
        for (int i = 0; i < dx.size(); i++) {
            double step = i % 3 == 0 ? 0 : dx.get(i);
            x += step;
            flown += Math.abs(step);
            samples.add(sample(i * 0.25, x, 0, 10, 1));
        }
        List<String> rows = csv(track(samples.toArray(new TrackPoint[0])), 0).lines()
                .skip(1).toList();

        double sum = 0;
        for (String row : rows) {
            sum += Double.parseDouble(row.split(",")[8]);
        }
        double last = Double.parseDouble(rows.get(rows.size() - 1).split(",")[9]);
        assertThat(last).isCloseTo(flown, org.assertj.core.data.Offset.offset(0.0011));
        assertThat(sum).isCloseTo(flown, org.assertj.core.data.Offset.offset(
                0.0006 * rows.size()));
    }

    private static String csv(UavTrack track, double referenceAltitude) throws IOException {
        StringWriter out = new StringWriter();
        PathCsvWriter.write(track, referenceAltitude, out);
        return out.toString();
    }

    static TrackPoint sample(double t, double x, double y, double z, double speed) {
        return new TrackPoint(t, new UtmPoint(x, y, z), 0.5, speed, 0);
    }

    static UavTrack track(TrackPoint... samples) {
        return new UavTrack(1, "UAV 1", 10, List.of(), List.of(samples), List.of());
    }
}
