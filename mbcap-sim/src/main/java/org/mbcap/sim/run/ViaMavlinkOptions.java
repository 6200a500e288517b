package org.mbcap.sim.run;

import java.nio.file.Path;
import java.util.Objects;
import java.util.Optional;
import java.util.function.Consumer;

/**
 * How a {@link ViaMavlinkSimulation} reaches its copters (docs/via-mavlink.md).
 *
 * @param speedup how many times faster than the wall the copters, the MAVLink drivers and the
 *     protocol run, in (0, 100]; 1 is real time
 * @param basePort copter i of the in-process SITL listens on basePort + 10·i (5760, SITL's
 *     layout); 0 takes free ports (tests); with {@code sitlBinary}, 5760 + 10·k starts
 *     the instances at k
 * @param sitlBinary an {@code arducopter} executable to start per UAV instead of the
 *     in-process copters; empty for the in-process ones
 * @param sitlDefaults the parameter file handed to {@code arducopter --defaults}, if any
 * @param workDir where each SITL process runs (its {@code eeprom.bin} and log)
 * @param log where one-line reports go (ports, links, each UAV's flight steps)
 */
public record ViaMavlinkOptions(double speedup, int basePort, Optional<Path> sitlBinary,
        Optional<Path> sitlDefaults, Path workDir, Consumer<String> log) {

    /** Checks the values. */
    public ViaMavlinkOptions {
        if (!(speedup > 0 && speedup <= 100)) {
            throw new IllegalArgumentException("--speedup must be in (0, 100]: " + speedup);
        }
        Objects.requireNonNull(sitlBinary, "sitlBinary");
        Objects.requireNonNull(sitlDefaults, "sitlDefaults");
        Objects.requireNonNull(workDir, "workDir");
        Objects.requireNonNull(log, "log");
    }
}
