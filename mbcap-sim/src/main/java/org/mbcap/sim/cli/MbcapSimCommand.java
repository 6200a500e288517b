package org.mbcap.sim.cli;

import java.util.concurrent.Callable;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Spec;

/** The root command; without a subcommand it flies the built-in demo scenario. */
@Command(name = "mbcap-sim", mixinStandardHelpOptions = true,
        versionProvider = VersionProvider.class,
        header = "Simulates fleets of multicopters flying missions under MBCAP.",
        description = {"Without a command, flies the built-in demo: two UAVs face to face "
                + "under MBCAP-e, in fast time, and writes its outputs to mbcap-out/demo.", ""},
        subcommands = {RunCommand.class, PaperCommand.class, BrakeTestCommand.class,
            CopterTestCommand.class,
            BenchCommand.class, RobustnessCommand.class, SafetyCommand.class,
            SweepCommand.class,
            MergeCommand.class, StatusCommand.class, SitlCommand.class,
            CommandLine.HelpCommand.class})
public final class MbcapSimCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Override
    public Integer call() {
        return spec.commandLine().getSubcommands().get("run").execute("--demo");
    }
}
