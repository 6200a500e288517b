package org.mbcap.companion;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Runs the README's fleet-companion walkthrough as it is written there, line for line with
 * bash, against the built jars: the three simulated UAVs take off on {@code start}, and every
 * command the README shows does what the README says. If the README changes, this runs the new
 * lines; if they stop working, this fails.
 */
class ReadmeWalkthroughIT {

    private static final Path REPO = Path.of("..").toAbsolutePath().normalize();

    @TempDir
    Path dir;

    @Test
    void theReadmesCompanionLinesRunAsWritten() throws Exception {
        List<String> block = walkthrough();
        assertThat(block).anyMatch(l -> l.startsWith("$C discover"))
                .anyMatch(l -> l.startsWith("$C land --all"));
        // A scratch folder that looks like the repository's root, so the README's relative
        // paths work and fleet.key lands here, not in the working tree.
        for (String module : List.of("mbcap-companion", "mbcap-sim")) {
            Files.createSymbolicLink(dir.resolve(module), REPO.resolve(module));
        }
        Path script = dir.resolve("walkthrough.sh");
        Files.writeString(script, "set -e\n" + String.join("\n", block) + "\n");
        Path log = dir.resolve("out.txt");
        Process bash = new ProcessBuilder("bash", script.toString()).directory(dir.toFile())
                .redirectErrorStream(true).redirectOutput(log.toFile()).start();
        boolean ended = bash.waitFor(240, TimeUnit.SECONDS);
        if (!ended) {
            bash.descendants().forEach(ProcessHandle::destroyForcibly);
            bash.destroyForcibly();
        }
        String out = Files.readString(log, StandardCharsets.UTF_8);
        assertThat(ended).as("the walkthrough ended within 240 s:%n%s", out).isTrue();
        assertThat(bash.exitValue()).as(out).isZero();
        assertThat(out).as(out)
                .contains("3 UAV(s) heard.")
                .contains("  beacons: real UDP broadcast to 127.255.255.255:14650")
                .containsPattern("ID +STATE +PROTOCOL +MODE +LAT +LON")
                .containsPattern("\\n1 +flying ")
                .containsPattern("UAV [123] (Normal|Stand still|Moving aside|Go on, please|"
                        + "Overtaking) ")
                .containsPattern("at 39\\.4\\d+,-0\\.3\\d+ ")
                .contains("All UAVs on the ground")
                // Before start the progress says the UAVs wait, not "3 UAVs flying"; in a
                // file it is plain lines, not carriage returns.
                .contains("waiting for the companion's start")
                .doesNotContain("\r");
        assertThat(Files.exists(dir.resolve("fleet.key"))).isTrue();
    }

    /** Returns the lines of the bash block under "## The fleet companion", continuations kept. */
    static List<String> walkthrough() throws IOException {
        String readme = Files.readString(REPO.resolve("README.md"), StandardCharsets.UTF_8);
        String section = readme.substring(readme.indexOf("## The fleet companion"));
        int start = section.indexOf("```bash\n") + "```bash\n".length();
        return section.substring(start, section.indexOf("```", start)).lines().toList();
    }
}
