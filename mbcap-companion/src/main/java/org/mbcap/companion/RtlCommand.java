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
                + "confirmed and who did not."})
final class RtlCommand extends ActionCommand {

    @Override
    Action action() {
        return Action.RTL;
    }
}
