package org.mbcap.companion;

import org.mbcap.control.Action;
import picocli.CommandLine.Command;

/** {@code land} (docs/protocol.md, "What each command does"): Lands where it is; the protocol
 * stops.
 */
@Command(name = "land", mixinStandardHelpOptions = true,
        versionProvider = VersionProvider.class,
        description = {"Lands where it is; the protocol stops.",
            "Repeated until every UAV meant acknowledges or --timeout passes; prints who "
                + "confirmed and who did not."})
final class LandCommand extends ActionCommand {

    @Override
    Action action() {
        return Action.LAND;
    }
}
