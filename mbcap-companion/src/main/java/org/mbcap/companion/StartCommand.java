package org.mbcap.companion;

import org.mbcap.control.Action;
import picocli.CommandLine.Command;

/** {@code start} (docs/protocol.md, "What each command does"): Starts the experiment: ready to
 * flying; each UAV takes off and flies its mission under MBCAP.
 */
@Command(name = "start", mixinStandardHelpOptions = true,
        versionProvider = VersionProvider.class,
        description = {"Starts the experiment: ready to flying; each UAV takes off and flies "
                + "its mission under MBCAP.",
            "Repeated until every UAV meant acknowledges or --timeout passes; prints who "
                + "confirmed and who did not."})
final class StartCommand extends ActionCommand {

    @Override
    Action action() {
        return Action.START;
    }
}
