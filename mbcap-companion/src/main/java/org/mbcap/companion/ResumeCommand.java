package org.mbcap.companion;

import org.mbcap.control.Action;
import picocli.CommandLine.Command;

/** {@code resume} (docs/protocol.md, "What each command does"): Ends a hold: the protocol and
 * the mission go on where they were.
 */
@Command(name = "resume", mixinStandardHelpOptions = true,
        versionProvider = VersionProvider.class,
        description = {"Ends a hold: the protocol and the mission go on where they were.",
            "Repeated until every UAV meant acknowledges or --timeout passes; prints who "
                + "confirmed and who did not."})
final class ResumeCommand extends ActionCommand {

    @Override
    Action action() {
        return Action.RESUME;
    }
}
