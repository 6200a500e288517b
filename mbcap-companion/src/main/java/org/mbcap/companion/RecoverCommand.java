package org.mbcap.companion;

import org.mbcap.control.Action;
import picocli.CommandLine.Command;

/** {@code recover} (docs/protocol.md, "What each command does"): Hands control back to the
 * pilot: releases the RC overrides, LOITER, the protocol stops.
 */
@Command(name = "recover", mixinStandardHelpOptions = true,
        versionProvider = VersionProvider.class,
        description = {"Hands control back to the pilot: releases the RC overrides, LOITER, "
                + "the protocol stops.",
            "Repeated until every UAV meant acknowledges or --timeout passes; prints who "
                + "confirmed and who did not."})
final class RecoverCommand extends ActionCommand {

    @Override
    Action action() {
        return Action.RECOVER;
    }
}
