package org.mbcap.sim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A study's progress as a real user sees it (issue 22, item 6): on a terminal one live line,
 * rewritten in place; in a file no rewrites at all. The terminal is a real pseudo-terminal,
 * util-linux's {@code script}, so the jar decides by itself (System.console()) where it runs.
 */
class TerminalProgressTest {

    private static final Pattern RUN = Pattern.compile("\r {2}run (\\d+) of 60 ");

    @Test
    void onATerminalTheProgressIsOneLiveLineAndInAFileItIsNot(@TempDir Path dir)
            throws Exception {
        Process need = new ProcessBuilder("bash", Path.of("..", "tools", "test-env", "need.sh")
                .toString(), "script").inheritIO().start();
        assertThat(need.waitFor()).as("script there or installed by need.sh").isZero();
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        String sim = java + " -cp '" + System.getProperty("java.class.path") + "' "
                + Main.class.getName() + " robustness --quick --out ";

        Path onTerminal = dir.resolve("terminal.txt");
        Process tty = new ProcessBuilder("script", "-qec", sim + dir.resolve("a"), "/dev/null")
                .redirectErrorStream(true).redirectOutput(onTerminal.toFile()).start();
        assertThat(tty.waitFor(120, TimeUnit.SECONDS)).as("the run on a terminal").isTrue();
        assertThat(tty.exitValue()).isZero();
        String shown = Files.readString(onTerminal, StandardCharsets.UTF_8);
        Matcher m = RUN.matcher(shown);
        int updates = 0;
        int last = 0;
        while (m.find()) {
            updates++;
            last = Integer.parseInt(m.group(1));
        }
        // Each run finished rewrites the one line: carriage returns, no new line between.
        assertThat(updates).as(shown).isGreaterThanOrEqualTo(30);
        assertThat(last).isEqualTo(60);
        String live = shown.substring(shown.indexOf("\r  run 1 of 60"),
                shown.indexOf("run 60 of 60"));
        assertThat(live).doesNotContain("\n");

        Path inFile = dir.resolve("file.txt");
        Process file = new ProcessBuilder(List.of("bash", "-c", sim + dir.resolve("b")))
                .redirectErrorStream(true).redirectOutput(inFile.toFile()).start();
        assertThat(file.waitFor(120, TimeUnit.SECONDS)).as("the run into a file").isTrue();
        assertThat(file.exitValue()).isZero();
        String written = Files.readString(inFile, StandardCharsets.UTF_8);
        assertThat(written).doesNotContain("\r").contains("robustness");
        assertThat(written.lines().filter(l -> l.contains(" of 60")).count())
                .as("plain progress lines in a file of a run of seconds").isLessThanOrEqualTo(2);
    }
}
