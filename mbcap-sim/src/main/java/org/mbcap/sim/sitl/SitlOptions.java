package org.mbcap.sim.sitl;

import java.net.InetAddress;
import java.nio.file.Path;
import java.util.List;
import java.util.Set;
import java.util.function.Consumer;

/**
 * How to run a {@link SitlServer}.
 *
 * @param count how many copters, 1..254 (sysid i + 1; 255 is the ground station's)
 * @param homes one home for every copter, or a single one that the others are placed east of
 * @param spacing the distance between consecutive copters placed from a single home [m]; 0
 *     stacks them, as SITL does with one {@code --home}
 * @param speedup how many times faster than the wall clock the vehicles run
 * @param bind the address to listen on
 * @param basePort copter i listens on basePort + 10·i (SITL's layout from 5760); 0 gives each
 *     copter a free port, for tests
 * @param log where one-line reports go (connections, bad input, errors)
 * @param firmware how the copters' flight controllers behave ({@code --vehicle}; ArduCopter
 *     3.5.7's start-up and MAVLink by default)
 * @param bootScale every start-up time times this, in [0, 1] ({@code --boot-scale}): 1 as
 *     measured (armable after about 41 s), 0.1 ten times quicker, 0 ready at once
 * @param unarmable the copters (from 0) that refuse to arm for ever ({@code --unarmable})
 * @param tlogDir where each copter writes its telemetry log, {@code copter-SYSID.tlog}; null
 *     for none
 */
public record SitlOptions(int count, List<HomeLocation> homes, double spacing, double speedup,
        InetAddress bind, int basePort, Consumer<String> log, FirmwareProfile firmware,
        double bootScale, Set<Integer> unarmable, Path tlogDir) {

    /** The options without telemetry logs. */
    public SitlOptions(int count, List<HomeLocation> homes, double spacing, double speedup,
            InetAddress bind, int basePort, Consumer<String> log, FirmwareProfile firmware,
            double bootScale, Set<Integer> unarmable) {
        this(count, homes, spacing, speedup, bind, basePort, log, firmware, bootScale,
                unarmable, null);
    }

    /** SITL's first MAVLink port (SERIAL0, {@code tcp:0}). */
    public static final int SITL_BASE_PORT = 5760;
    /** The most copters: sysids 1..254. */
    public static final int MAX_COUNT = 254;

    /** Options with the default firmware (ArduCopter 3.5.7) and its measured start-up. */
    public SitlOptions(int count, List<HomeLocation> homes, double spacing, double speedup,
            InetAddress bind, int basePort, Consumer<String> log) {
        this(count, homes, spacing, speedup, bind, basePort, log, FirmwareProfile.defaults(), 1,
                Set.of());
    }

    /** Checks the numbers, each error naming the option. */
    public SitlOptions {
        if (count < 1 || count > MAX_COUNT) {
            throw new IllegalArgumentException("--count must be 1.." + MAX_COUNT + ": " + count);
        }
        if (homes == null || homes.isEmpty() || (homes.size() != 1 && homes.size() != count)) {
            throw new IllegalArgumentException("give one --home, or one per copter (" + count
                    + "): " + (homes == null ? 0 : homes.size()));
        }
        homes = List.copyOf(homes);
        if (!(spacing >= 0 && spacing <= 10_000)) {
            throw new IllegalArgumentException("--spacing must be 0..10000 m: " + spacing);
        }
        if (!(speedup > 0 && speedup <= 100)) {
            throw new IllegalArgumentException("--speedup must be in (0, 100]: " + speedup);
        }
        if (basePort != 0 && (basePort < 1 || basePort + 10L * (count - 1) > 65_535)) {
            throw new IllegalArgumentException("--base-port " + basePort + " leaves no room for "
                    + count + " copters 10 ports apart (the last must be <= 65535)");
        }
        if (bind == null || log == null || firmware == null) {
            throw new IllegalArgumentException("bind address, log and firmware are required");
        }
        if (!(bootScale >= 0 && bootScale <= 1)) {
            throw new IllegalArgumentException("--boot-scale must be in [0, 1]: " + bootScale);
        }
        unarmable = Set.copyOf(unarmable);
        for (int i : unarmable) {
            if (i < 0 || i >= count) {
                throw new IllegalArgumentException("--unarmable " + (i + 1) + ": there are "
                        + count + " copters");
            }
        }
    }

    /** Returns these options with {@code newFirmware}, its start-up times {@code scale}. */
    public SitlOptions withFirmware(FirmwareProfile newFirmware, double scale) {
        return new SitlOptions(count, homes, spacing, speedup, bind, basePort, log,
                newFirmware, scale, unarmable, tlogDir);
    }

    /** Returns these options with copters {@code indices} (from 0) unable to arm. */
    public SitlOptions withUnarmable(Set<Integer> indices) {
        return new SitlOptions(count, homes, spacing, speedup, bind, basePort, log, firmware,
                bootScale, indices, tlogDir);
    }

    /** Returns these options with each copter's telemetry log in {@code dir} (null: none). */
    public SitlOptions withTlog(Path dir) {
        return new SitlOptions(count, homes, spacing, speedup, bind, basePort, log, firmware,
                bootScale, unarmable, dir);
    }

    /** Returns the start-up every copter goes through: the firmware's, scaled. */
    public BootTimeline bootTimeline() {
        return firmware.boot().scaled(bootScale);
    }

    /** Returns the port copter {@code i} asks for (0 for any free one). */
    public int portOf(int i) {
        return basePort == 0 ? 0 : basePort + 10 * i;
    }
}
