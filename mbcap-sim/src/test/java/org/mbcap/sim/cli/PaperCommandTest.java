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
 * The reduced paper reproduction (--quick --reps 1): the CSVs have the headers, the
 * two-UAV scenarios 1-5 fly without collision, and fleets without protocol do collide.
 */
class PaperCommandTest {

    private static int run(StringWriter out, String... args) {
        CommandLine cmd = Main.commandLine();
        cmd.setOut(new PrintWriter(out));
        cmd.setErr(new PrintWriter(new StringWriter()));
        return cmd.execute(args);
    }

    @Test
    void quickTablesHaveTheirHeadersAndTheExpectedOutcome(@TempDir Path dir) throws Exception {
        StringWriter out = new StringWriter();
        int code = run(out, "paper", "table1", "table4", "table5", "--quick", "--reps", "1",
                "--out", dir.toString());
        assertThat(code).isZero();
        assertThat(out.toString()).contains("real time");

        List<String> t1 = Files.readAllLines(dir.resolve("table1.csv"));
        assertThat(t1.get(0)).isEqualTo("scenario,uav,protocol,on_s,off_s,delta_s");
        assertThat(t1).hasSize(1 + 6 * 2 * 2);
        for (String row : t1.subList(1, t1.size())) {
            String[] f = row.split(",");
            if (Integer.parseInt(f[0]) <= 5) {
                // Every UAV finished, a bit later with the protocol than without.
                assertThat(Double.parseDouble(f[5])).as(row).isBetween(0.0, 120.0);
            }
        }
        String md = Files.readString(dir.resolve("paper.md"));
        assertThat(md).contains("Collisions (soft or hard, without landing UAVs: the paper's way)"
                + " in all runs with a protocol: 0");

        List<String> t4 = Files.readAllLines(dir.resolve("table4.csv"));
        assertThat(t4.get(0)).isEqualTo("protocol,uavs,collisions_expected,risks_detected,"
                + "soft_collisions,hard_collisions,deadlocks_avoided,deadlock_failures");
        assertThat(t4).hasSize(1 + 2 * 4);
        double expectedAt100 = Double.parseDouble(t4.stream().filter(r -> r.startsWith(
                "mbcap-e,100,")).findFirst().orElseThrow().split(",")[2]);
        assertThat(expectedAt100).as("collisions without protocol, 100 UAVs").isPositive();

        assertThat(Files.readAllLines(dir.resolve("table5.csv")).get(0)).isEqualTo("protocol,"
                + "flight_time_min_s,flight_time_mean_s,flight_time_max_s,"
                + "flight_time_max_overhead_s,flight_length_min_m,flight_length_mean_m,"
                + "flight_length_max_m,flight_length_max_overhead_m,mean_speed_ms");
        assertThat(Files.readString(dir.resolve("index.html"))).contains("<table>")
                .contains("Table 4.");
    }

    @Test
    void quickFiguresWriteTheirSvgAndKeepEarlierSections(@TempDir Path dir) throws Exception {
        assertThat(run(new StringWriter(), "paper", "fig4", "--quick", "--out", dir.toString()))
                .isZero();
        assertThat(run(new StringWriter(), "paper", "fig5", "fig7", "--quick", "--out",
                dir.toString())).isZero();
        for (String f : new String[] {"fig4.svg", "fig5a.svg", "fig5b.svg", "fig7a.svg",
            "fig7b.svg"}) {
            assertThat(Files.readString(dir.resolve(f))).as(f).contains("<svg");
        }
        assertThat(Files.readAllLines(dir.resolve("fig5a.csv")).get(0))
                .isEqualTo("protocol,speed_ms,stop_distance_m");
        String md = Files.readString(dir.resolve("paper.md"));
        assertThat(md).contains("## Figure 4.").contains("## Figure 5a.").contains(
                "## Figure 7.");
        assertThat(Files.readString(dir.resolve("index.html"))).contains("<svg");
    }

    @Test
    void anUnknownTableIsAUsageError(@TempDir Path dir) {
        assertThat(run(new StringWriter(), "paper", "table3", "--out", dir.toString()))
                .isEqualTo(ExitCodes.USAGE);
    }
}
