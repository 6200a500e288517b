package org.mbcap.companion;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import picocli.CommandLine;

/** One table: every command's help lists the codes it can return, in the table's words. */
class ExitCodesTest {

    @Test
    void everyCommandsHelpIsGeneratedFromTheTable() {
        CommandLine root = Main.commandLine();
        assertThat(ExitCodes.COMMANDS.keySet()).containsExactlyInAnyOrderElementsOf(
                root.getSubcommands().keySet().stream().filter(n -> !n.equals("help"))
                        .toList());
        ExitCodes.COMMANDS.forEach((name, kind) -> {
            String help = root.getSubcommands().get(name).getUsageMessage(
                    CommandLine.Help.Ansi.OFF).replaceAll("\\s+", " ");
            ExitCodes.rows(kind).forEach((code, meaning) -> assertThat(help).as(name)
                    .contains(code + " " + meaning));
        });
        String status = root.getSubcommands().get("status").getUsageMessage(
                CommandLine.Help.Ansi.OFF).replaceAll("\\s+", " ");
        assertThat(status).contains("5 no UAV heard", "130 interrupted by Ctrl-C")
                .doesNotContain("6 ");
        String land = root.getSubcommands().get("land").getUsageMessage(
                CommandLine.Help.Ansi.OFF).replaceAll("\\s+", " ");
        assertThat(land).contains("0 every UAV meant confirmed", "6 some UAV refused");
        String keygen = root.getSubcommands().get("keygen").getUsageMessage(
                CommandLine.Help.Ansi.OFF).replaceAll("\\s+", " ");
        assertThat(keygen).contains("3 the file exists").doesNotContain("130 ");
    }
}
