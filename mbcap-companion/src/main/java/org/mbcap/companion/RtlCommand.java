package org.mbcap.companion;

import org.mbcap.control.Action;
import picocli.CommandLine.Command;

/** {@code rtl} (docs/protocol.md, "What each command does"): Returns to launch and lands; the
 * protocol stops.
 */
@Command(name = "rtl", mixinStandardHelpOptions = true,
        versionProvider = VersionProvider.class,
        description = {"Returns to launch and lands; the protocol stops.",
            "Repeated until every UAV meant acknowledges or --timeout passes; prints who "
                + "confirmed and who did not."},
        exitCodeListHeading = "%nExit codes:%n", exitCodeList = {
            "0:every UAV meant confirmed", "1:internal error", "2:bad command line",
            "3:bad fleet key file", "4:the control port cannot be opened",
            "5:some UAV did not answer, or none was heard", "6:some UAV refused"})
final class RtlCommand extends ActionCommand {

    @Override
    Action action() {
        return Action.RTL;
    }
}
