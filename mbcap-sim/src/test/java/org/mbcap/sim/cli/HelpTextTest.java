package org.mbcap.sim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import picocli.CommandLine;

/**
 * Every command's {@code --help} renders cleanly: picocli formats descriptions as format
 * strings, so a bare {@code %} (robustness said "0-50 %, bursty") printed a picocli warning
 * above the help and left {@code %n} unexpanded.
 */
class HelpTextTest {

    @Test
    void everyCommandsHelpRendersWithoutAFormatWarning() {
        List<CommandLine> all = new ArrayList<>();
        collect(Main.commandLine(), all);
        assertThat(all).hasSizeGreaterThan(5);
        PrintStream err = System.err;
        ByteArrayOutputStream warnings = new ByteArrayOutputStream();
        try {
            System.setErr(new PrintStream(warnings, true, StandardCharsets.UTF_8));
            for (CommandLine c : all) {
                String usage = c.getUsageMessage(CommandLine.Help.Ansi.OFF);
                assertThat(usage).as(c.getCommandName()).doesNotContain("%n")
                        .contains("Usage:");
            }
        } finally {
            System.setErr(err);
        }
        assertThat(warnings.toString(StandardCharsets.UTF_8)).doesNotContain("picocli WARN");
    }

    /** One table: every command's help lists its codes with the table's words. */
    @Test
    void everyCommandsExitCodesComeFromTheOneTable() {
        CommandLine root = Main.commandLine();
        ExitCodes.COMMANDS.forEach((name, codes) -> {
            CommandLine c = name.isEmpty() ? root : root.getSubcommands().get(name);
            assertThat(c).as(name).isNotNull();
            String help = c.getUsageMessage(CommandLine.Help.Ansi.OFF);
            assertThat(help).as(name).contains("Exit codes:");
            for (int code : codes) {
                String meaning = ExitCodes.TABLE.get(code);
                assertThat(help.replaceAll("\\s+", " ")).as(name + " " + code)
                        .contains(code + " " + meaning.substring(0, Math.min(30,
                                meaning.length())));
            }
        });
        // A failed robustness check is 5, as everywhere, not 3 (a bad input file).
        assertThat(root.getSubcommands().get("robustness").getUsageMessage(
                CommandLine.Help.Ansi.OFF).replaceAll("\\s+", " ")).contains("5 a check failed")
                .doesNotContain("3 a check");
        assertThat(root.getSubcommands().get("bench").getUsageMessage(
                CommandLine.Help.Ansi.OFF).replaceAll("\\s+", " ")).contains("Exit codes:")
                .contains("2 bad command line");
        // The codes of issues 17 and 21 are in the one table, listed where they are returned.
        assertThat(root.getSubcommands().get("run").getUsageMessage(
                CommandLine.Help.Ansi.OFF).replaceAll("\\s+", " "))
                .contains("6 over MAVLink, some UAV could not fly");
        for (String study : List.of("paper", "robustness", "safety", "sweep", "merge",
                "status")) {
            assertThat(root.getSubcommands().get(study).getUsageMessage(
                    CommandLine.Help.Ansi.OFF).replaceAll("\\s+", " ")).as(study)
                    .contains("7 a study's records are incomplete");
        }
    }

    private static void collect(CommandLine c, List<CommandLine> into) {
        into.add(c);
        c.getSubcommands().values().stream().distinct().forEach(s -> collect(s, into));
    }
}
