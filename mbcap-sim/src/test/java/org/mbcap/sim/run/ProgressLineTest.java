package org.mbcap.sim.run;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.util.concurrent.atomic.AtomicLong;
import org.junit.jupiter.api.Test;

/** Progress reads well on a terminal (one live line) and in a file (a few plain lines). */
class ProgressLineTest {

    private static final long SECOND = 1_000_000_000L;

    @Test
    void onATerminalTheLineIsRewrittenInPlaceAndEndedOnce() {
        StringWriter text = new StringWriter();
        ProgressLine p = new ProgressLine(new PrintWriter(text), true, () -> 0);
        p.show("  run 1 of 3");
        p.show("  run 2 of 3");
        p.end();
        p.end();
        assertThat(text.toString()).isEqualTo("\r  run 1 of 3   \r  run 2 of 3   \n");
    }

    @Test
    void inAFileAPlainLineEveryFifteenSecondsAndTheLastOneAtTheEnd() {
        StringWriter text = new StringWriter();
        AtomicLong now = new AtomicLong();
        ProgressLine p = new ProgressLine(new PrintWriter(text), false, now::get);
        // 420 updates over 60 s, as robustness makes: five lines, not 420 glued together.
        for (int i = 1; i <= 420; i++) {
            now.set(i * 60 * SECOND / 420);
            p.show("  robustness run " + i + " of 420");
        }
        p.end();
        String[] lines = text.toString().split("\n");
        assertThat(text.toString()).doesNotContain("\r");
        assertThat(lines).hasSize(5).startsWith("robustness run 1 of 420")
                .endsWith("robustness run 420 of 420");
    }
}
