package org.mbcap.uav;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import picocli.CommandLine;

/** The jar's help lists every code of its one table. */
class ExitCodesTest {

    @Test
    void theHelpListsTheTable() {
        String help = UavMain.commandLine().getUsageMessage(CommandLine.Help.Ansi.OFF)
                .replaceAll("\\s+", " ");
        ExitCodes.TABLE.forEach((code, meaning) -> assertThat(help).contains(code + " "
                + meaning));
        // Issue 17's and 23's codes are rows of the table, hence of the help.
        assertThat(help).contains("5 pre-flight check refused").contains("6 the flight did not"
                + " end as planned").contains("10 out of memory");
    }
}
