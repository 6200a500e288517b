package org.mbcap.companion;

import org.mbcap.control.Action;
import picocli.CommandLine.Command;

/** {@code hold} (docs/protocol.md, "What each command does"): Stops and hovers (BRAKE); the
 * protocol is paused until resume.
 */
@Command(name = "hold", mixinStandardHelpOptions = true,
        versionProvider = VersionProvider.class,
        description = {"Stops and hovers (BRAKE); the protocol is paused until resume.",
            "Repeated until every UAV meant acknowledges or --timeout passes; prints who "
                + "confirmed and who did not."})
final class HoldCommand extends ActionCommand {

    @Override
    Action action() {
        return Action.HOLD;
    }
}
