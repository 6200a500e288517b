package org.mbcap.sim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/**
 * The reduced robustness matrix (--quick --reps 1) in process: the CSV has issue 7's header,
 * what must hold holds, the faults bite where they must (a UAV without the protocol is hit),
 * each fault has its figure, and the same seed gives the same table.
 */
class RobustnessCommandTest {

    private static int run(StringWriter out, String... args) {
        CommandLine cmd = Main.commandLine();
        cmd.setOut(new PrintWriter(out));
        cmd.setErr(new PrintWriter(new StringWriter()));
        return cmd.execute(args);
    }

    @Test
    void quickMatrixHoldsAndIsReproducible(@TempDir Path dir) throws Exception {
        StringWriter out = new StringWriter();
        assertThat(run(out, "robustness", "--quick", "--reps", "1", "--out",
                dir.resolve("a").toString())).as(out.toString()).isZero();
        assertThat(out.toString()).contains("Every check holds");
        List<String> csv = Files.readAllLines(dir.resolve("a/robustness.csv"));
        assertThat(csv.get(0)).isEqualTo("fault,level,scenario,reps,collisions_soft,"
                + "collisions_hard,min_separation_m,mean_overhead_s,deadlock_failures");
        assertThat(csv).hasSize(1 + 9 * 2);
        for (String row : csv.subList(1, csv.size())) {
            String[] f = row.split(",", -1);
            switch (f[0]) {
                case "loss" -> assertThat(f[5]).as(row).isEqualTo("0");
                case "radio-death" -> {
                    assertThat(f[5]).as(row).isEqualTo("0");
                    // The survivor waited out Fig. 2's 120 s global timeout.
                    assertThat(Double.parseDouble(f[7])).as(row).isGreaterThan(100);
                }
                case "non-cooperative" -> assertThat(Integer.parseInt(f[5])).as(row)
                        .isPositive();
                default -> assertThat(f[6]).as(row).isNotEmpty();
            }
        }
        for (String fault : List.of("loss", "burst", "latency", "gps", "radio-death",
                "link-drop", "clock-jump", "non-cooperative")) {
            assertThat(Files.readString(dir.resolve("a/robustness-" + fault + ".svg")))
                    .startsWith("<svg").contains("scenario 3");
        }
        String md = Files.readString(dir.resolve("a/robustness.md"));
        assertThat(md.split("\\*\\*holds\\*\\*", -1)).hasSize(4);
        assertThat(md).contains("global timeout, other UAV silent");

        assertThat(run(new StringWriter(), "robustness", "--quick", "--reps", "1", "--out",
                dir.resolve("b").toString())).isZero();
        assertThat(Files.readAllLines(dir.resolve("b/robustness.csv"))).isEqualTo(csv);
    }

    @Test
    void badRepsIsAUsageError(@TempDir Path dir) {
        assertThat(run(new StringWriter(), "robustness", "--reps", "0", "--out",
                dir.toString())).isEqualTo(ExitCodes.USAGE);
    }
}
