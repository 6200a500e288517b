package org.mbcap.sim.sitl;

import java.net.InetAddress;
import java.util.List;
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
 */
public record SitlOptions(int count, List<HomeLocation> homes, double spacing, double speedup,
        InetAddress bind, int basePort, Consumer<String> log) {

    /** SITL's first MAVLink port (SERIAL0, {@code tcp:0}). */
    public static final int SITL_BASE_PORT = 5760;
    /** The most copters: sysids 1..254. */
    public static final int MAX_COUNT = 254;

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
        if (bind == null || log == null) {
            throw new IllegalArgumentException("bind address and log are required");
        }
    }

    /** Returns the port copter {@code i} asks for (0 for any free one). */
    public int portOf(int i) {
        return basePort == 0 ? 0 : basePort + 10 * i;
    }
}
