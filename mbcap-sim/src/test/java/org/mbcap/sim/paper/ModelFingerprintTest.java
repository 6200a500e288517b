package org.mbcap.sim.paper;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Paper results record what flew them (issue 18): the check fails when the protocol, copter
 * or channel sources changed since the results were generated, and not for other sources; the
 * committed docs/paper/results must pass it.
 */
class ModelFingerprintTest {

    private static final Path ROOT = ModelFingerprint.findRoot(Path.of("")).orElseThrow();
    private static final String RESULTS = "docs/paper/results";

    /**
     * docs/paper/results was flown with the protocol, copter and channel sources of this
     * checkout: fails once one of them changes until `paper all` regenerates the results.
     */
    @Test
    void theCommittedResultsWereFlownWithTheseModelSources() throws IOException {
        assertThat(ModelFingerprint.check(ROOT.resolve(RESULTS), ROOT)).isEmpty();
    }

    @Test
    void aChangedProtocolCopterOrChannelSourceFailsTheCheck(@TempDir Path tmp)
            throws IOException {
        for (String dir : ModelFingerprint.MODEL_SOURCES) {
            copyTree(ROOT.resolve(dir), tmp.resolve(dir));
        }
        Path results = tmp.resolve(RESULTS);
        ModelFingerprint.write(results, tmp, "test");
        assertThat(Files.readString(results.resolve(ModelFingerprint.FILE)))
                .contains("commit=test", "fingerprint=" + ModelFingerprint.of(ROOT));
        assertThat(ModelFingerprint.check(results, tmp)).as("an exact copy").isEmpty();

        Path copter = tmp.resolve("mbcap-sim/src/main/java/org/mbcap/sim/copter/"
                + "Guidance35.java");
        Path protocol = firstJava(tmp.resolve("mbcap-core/src/main/java"));
        Path channel = firstJava(tmp.resolve("mbcap-sim/src/main/java/org/mbcap/sim/radio"));
        for (Path changed : new Path[] {copter, protocol, channel}) {
            byte[] before = Files.readAllBytes(changed);
            Files.writeString(changed, "\n// one changed line\n", StandardOpenOption.APPEND);
            assertThat(ModelFingerprint.check(results, tmp)).as("after changing %s", changed)
                    .hasValueSatisfying(m -> assertThat(m).contains("changed since"));
            Files.write(changed, before);
            assertThat(ModelFingerprint.check(results, tmp)).as("restored %s", changed)
                    .isEmpty();
        }
        Path added = tmp.resolve("mbcap-sim/src/main/java/org/mbcap/sim/radio/Extra.java");
        Files.writeString(added, "class Extra {}\n");
        assertThat(ModelFingerprint.check(results, tmp)).as("a file added").isPresent();
        Files.delete(added);

        // Outside the model (a report's wording) the results still describe the code.
        Path report = tmp.resolve("mbcap-sim/src/main/java/org/mbcap/sim/paper/Verdicts.java");
        Files.createDirectories(report.getParent());
        Files.writeString(report, "class Verdicts {}\n");
        assertThat(ModelFingerprint.check(results, tmp)).isEmpty();

        Files.delete(results.resolve(ModelFingerprint.FILE));
        assertThat(ModelFingerprint.check(results, tmp)).hasValueSatisfying(
                m -> assertThat(m).contains("missing"));
    }

    private static Path firstJava(Path dir) throws IOException {
        try (Stream<Path> s = Files.walk(dir)) {
            return s.filter(p -> p.toString().endsWith(".java")).sorted().findFirst()
                    .orElseThrow();
        }
    }

    private static void copyTree(Path from, Path to) throws IOException {
        try (Stream<Path> s = Files.walk(from)) {
            for (Path p : (Iterable<Path>) s::iterator) {
                Path t = to.resolve(from.relativize(p).toString());
                if (Files.isDirectory(p)) {
                    Files.createDirectories(t);
                } else {
                    Files.copy(p, t);
                }
            }
        }
    }
}
