package org.mbcap.companion;

import org.mbcap.control.Action;
import picocli.CommandLine.Command;

/** {@code setup} (docs/protocol.md, "What each command does"): Prepares the experiment:
 * configuring to ready.
 */
@Command(name = "setup", mixinStandardHelpOptions = true,
        versionProvider = VersionProvider.class,
        description = {"Prepares the experiment: configuring to ready.",
            "Repeated until every UAV meant acknowledges or --timeout passes; prints who "
                + "confirmed and who did not."})
final class SetupCommand extends ActionCommand {

    @Override
    Action action() {
        return Action.SETUP;
    }
}
