package org.mbcap.mission;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.StringReader;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.util.List;
import java.util.concurrent.Callable;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;

/**
 * Feeds arbitrary and damaged input to every reader: each must return missions or throw a
 * {@link MissionFormatException} with a line inside the input, never anything else.
 */
class MissionReaderFuzzProperties {

    private static final String WPL = sample("quad.waypoints");
    private static final String PLAN = sample("survey-area.plan");
    private static final String KML = sample("mbcap.kml");

    /** Characters that matter to one of the formats, so edits reach deep into the parsers. */
    private static final String SYNTAX = "0123456789.-+eE,;: \t\n\r{}[]\"'<>/=&!?#x"
            + "nulltrueNaN\uFEFF\u00e9";

    @Property(tries = 300)
    void arbitraryTextGivesAMissionOrAFormatException(@ForAll String text) throws Exception {
        checkAllReaders(text);
    }

    @Property(tries = 300)
    void arbitraryBytesGiveAMissionOrAFormatException(@ForAll byte[] bytes) throws Exception {
        // Every line but the first takes at least one byte, in any encoding.
        int lines = bytes.length + 1;
        check(lines, () -> QgcWplReader.read("fuzz.waypoints", new ByteArrayInputStream(bytes)));
        check(lines, () -> QgcPlanReader.read("fuzz.plan", new ByteArrayInputStream(bytes)));
        check(lines, () -> new KmlMissionReader().read("fuzz.kml",
                new ByteArrayInputStream(bytes)));
    }

    @Property(tries = 400)
    void damagedWplGivesAMissionOrAFormatException(@ForAll("damagedWpl") String text)
            throws Exception {
        checkAllReaders(text);
    }

    @Property(tries = 400)
    void damagedPlanGivesAMissionOrAFormatException(@ForAll("damagedPlan") String text)
            throws Exception {
        checkAllReaders(text);
        byte[] utf8 = text.getBytes(StandardCharsets.UTF_8);
        check(lineCount(text), () -> QgcPlanReader.read("fuzz.plan",
                new ByteArrayInputStream(utf8)));
    }

    @Property(tries = 400)
    void damagedKmlGivesAMissionOrAFormatException(@ForAll("damagedKml") String text)
            throws Exception {
        checkAllReaders(text);
        byte[] utf8 = text.getBytes(StandardCharsets.UTF_8);
        check(lineCount(text), () -> new KmlMissionReader().read("fuzz.kml",
                new ByteArrayInputStream(utf8)));
    }

    @Provide
    Arbitrary<String> damagedWpl() {
        return damaged(WPL);
    }

    @Provide
    Arbitrary<String> damagedPlan() {
        return damaged(PLAN);
    }

    @Provide
    Arbitrary<String> damagedKml() {
        return damaged(KML);
    }

    private static void checkAllReaders(String text) throws Exception {
        int lines = lineCount(text);
        check(lines, () -> QgcWplReader.read("fuzz.waypoints", new StringReader(text)));
        check(lines, () -> QgcPlanReader.read("fuzz.plan", new StringReader(text)));
        check(lines, () -> new KmlMissionReader().read("fuzz.kml", new StringReader(text)));
        check(lines, () -> new KmlMissionReader().readSingle("fuzz.kml",
                new StringReader(text)));
    }

    /**
     * Runs {@code read}; a {@link MissionFormatException} must name a line of the input (or 0),
     * and any other exception fails the property.
     */
    private static void check(int maxLine, Callable<?> read) throws Exception {
        try {
            assertThat(read.call()).isNotNull();
        } catch (MissionFormatException e) {
            assertThat(e.line()).as(e.getMessage()).isBetween(0, maxLine);
            assertThat(e.reason()).isNotBlank();
        }
    }

    /** Counts lines as the readers do: a line ends at LF, CR or CR LF. */
    private static int lineCount(String text) {
        return text.split("\r\n|\r|\n", -1).length;
    }

    /** Applies 1..4 random edits (delete, insert or replace a few characters) to the sample. */
    private static Arbitrary<String> damaged(String sample) {
        Arbitrary<String> inserted = Arbitraries.oneOf(
                Arbitraries.strings().withChars(SYNTAX).ofMinLength(1).ofMaxLength(6),
                Arbitraries.strings().ofMinLength(1).ofMaxLength(3));
        Arbitrary<Edit> edit = Combinators.combine(
                Arbitraries.doubles().between(0, 1), Arbitraries.integers().between(0, 8),
                inserted).as(Edit::new);
        return edit.list().ofMinSize(1).ofMaxSize(4).map(edits -> apply(sample, edits));
    }

    /** Replaces {@code deleted} characters at {@code where} (a fraction) with {@code text}. */
    private record Edit(double where, int deleted, String text) {
    }

    private static String apply(String sample, List<Edit> edits) {
        StringBuilder text = new StringBuilder(sample);
        for (Edit edit : edits) {
            int start = (int) (edit.where() * text.length());
            int end = Math.min(text.length(), start + edit.deleted());
            text.replace(start, end, edit.text());
        }
        return text.toString();
    }

    private static String sample(String name) {
        try (InputStream in = MissionReaderFuzzProperties.class
                .getResourceAsStream("/missions/" + name)) {
            return new String(in.readAllBytes(), StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
