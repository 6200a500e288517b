package org.mbcap.sim.run;

import java.nio.file.Path;
import java.util.Objects;
import java.util.Optional;
import java.util.Set;
import java.util.function.Consumer;
import org.mbcap.sim.sitl.FirmwareProfile;
import org.mbcap.uav.FlightSteps;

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
 * @param firmware how the in-process copters' flight controllers behave ({@code --vehicle},
 *     default arducopter-3.5: ArduCopter 3.5.7's start-up and MAVLink)
 * @param bootScale the in-process copters' start-up times times this, in [0, 1] ({@code
 *     --boot-scale}; 1 as measured, 0 ready at once)
 * @param startupTimeout how long each UAV waits for its autopilot to be ready, and again to
 *     arm and take off [s of vehicle time], 0 for ever ({@code --startup-timeout}, 120)
 * @param unarmable the UAVs (by id) whose in-process autopilot refuses to arm for ever
 *     ({@code --unarmable}, to try what a run does then)
 */
public record ViaMavlinkOptions(double speedup, int basePort, Optional<Path> sitlBinary,
        Optional<Path> sitlDefaults, Path workDir, Consumer<String> log,
        FirmwareProfile firmware, double bootScale, double startupTimeout,
        Set<Long> unarmable) {

    /**
     * Options with the default firmware (arducopter-3.5), its measured start-up, the 120 s
     * start-up timeout and every autopilot able to arm.
     */
    public ViaMavlinkOptions(double speedup, int basePort, Optional<Path> sitlBinary,
            Optional<Path> sitlDefaults, Path workDir, Consumer<String> log) {
        this(speedup, basePort, sitlBinary, sitlDefaults, workDir, log,
                FirmwareProfile.defaults(), 1, FlightSteps.STARTUP_TIMEOUT, Set.of());
    }

    /** Checks the values. */
    public ViaMavlinkOptions {
        if (!(speedup > 0 && speedup <= 100)) {
            throw new IllegalArgumentException("--speedup must be in (0, 100]: " + speedup);
        }
        Objects.requireNonNull(sitlBinary, "sitlBinary");
        Objects.requireNonNull(sitlDefaults, "sitlDefaults");
        Objects.requireNonNull(workDir, "workDir");
        Objects.requireNonNull(log, "log");
        Objects.requireNonNull(firmware, "firmware");
        if (!(bootScale >= 0 && bootScale <= 1)) {
            throw new IllegalArgumentException("--boot-scale must be in [0, 1]: " + bootScale);
        }
        if (!(startupTimeout >= 0) || Double.isInfinite(startupTimeout)) {
            throw new IllegalArgumentException("--startup-timeout must be >= 0 s (0 for "
                    + "ever): " + startupTimeout);
        }
        unarmable = Set.copyOf(unarmable);
    }

    /** Returns these options with the in-process copters' firmware and start-up scale. */
    public ViaMavlinkOptions withFirmware(FirmwareProfile newFirmware, double scale) {
        return new ViaMavlinkOptions(speedup, basePort, sitlBinary, sitlDefaults, workDir, log,
                newFirmware, scale, startupTimeout, unarmable);
    }

    /** Returns these options with {@code seconds} as the start-up timeout. */
    public ViaMavlinkOptions withStartupTimeout(double seconds) {
        return new ViaMavlinkOptions(speedup, basePort, sitlBinary, sitlDefaults, workDir, log,
                firmware, bootScale, seconds, unarmable);
    }

    /** Returns these options with the autopilots of UAVs {@code ids} unable to arm. */
    public ViaMavlinkOptions withUnarmable(Set<Long> ids) {
        return new ViaMavlinkOptions(speedup, basePort, sitlBinary, sitlDefaults, workDir, log,
                firmware, bootScale, startupTimeout, ids);
    }
}
