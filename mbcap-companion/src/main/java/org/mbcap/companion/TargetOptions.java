package org.mbcap.companion;

import org.mbcap.control.Target;
import picocli.CommandLine.Option;

/** Whom a command is for: {@code --id N} or {@code --all} (exactly one). */
final class TargetOptions {

    @Option(names = "--id", paramLabel = "N", required = true, description = "Only UAV N.")
    Long id;

    @Option(names = "--all", required = true, description = "Every UAV that hears it.")
    boolean all;

    /** Returns the protocol's target. */
    Target target() {
        return all ? Target.everyUav() : Target.uav(id);
    }
}
