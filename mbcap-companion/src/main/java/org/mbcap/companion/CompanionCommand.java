package org.mbcap.companion;

import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Spec;

/**
 * The top command: discover, watch and command a fleet of MBCAP UAVs over the control
 * protocol (docs/protocol.md). Replaces the reference's PC Companion GUI (reference §10) with a
 * CLI whose commands only the holder of the fleet key can send.
 */
@Command(name = "mbcap-companion", mixinStandardHelpOptions = true,
        versionProvider = VersionProvider.class,
        description = {"The MBCAP fleet controller: see every UAV, start the experiment, and "
                + "take control back at once.", "",
            "Every UAV and the companion share a fleet key (keygen); commands and status are "
                + "signed with it (docs/protocol.md)."},
        subcommands = {KeygenCommand.class, DiscoverCommand.class, StatusCommand.class,
            SetupCommand.class, StartCommand.class, HoldCommand.class, ResumeCommand.class,
            LandCommand.class, RtlCommand.class, RecoverCommand.class, BeaconsCommand.class})
public final class CompanionCommand implements Runnable {

    @Spec
    private CommandSpec spec;

    @Override
    public void run() {
        spec.commandLine().usage(spec.commandLine().getErr());
        throw new picocli.CommandLine.ParameterException(spec.commandLine(),
                "name a command (discover, status, start, land, recover, ...)");
    }
}
