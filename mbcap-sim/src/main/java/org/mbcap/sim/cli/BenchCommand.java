package org.mbcap.sim.cli;

import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import java.io.IOException;
import java.io.PrintWriter;
import java.lang.management.ManagementFactory;
import java.lang.management.MemoryPoolMXBean;
import java.lang.management.MemoryType;
import java.lang.management.ThreadMXBean;
import java.lang.ref.Reference;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.OptionalDouble;
import java.util.concurrent.Callable;
import org.mbcap.sim.copter.GpsErrorModel;
import org.mbcap.sim.copter.Wind;
import org.mbcap.sim.radio.ChannelConfig;
import org.mbcap.sim.run.RunOptions;
import org.mbcap.sim.run.Simulation;
import org.mbcap.sim.run.SimulationResult;
import org.mbcap.sim.scenario.Protocol;
import org.mbcap.sim.scenario.RandomFleetSpec;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.scenario.ScenarioLoader;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * {@code mbcap-sim bench}: how fast the fast-time engine flies random fleets of the paper's
 * §5.4.1 on a 5 x 5 km area, in simulated seconds per wall second, with peak heap. A benchmark
 * command, not a timed test.
 */
@Command(name = "bench", mixinStandardHelpOptions = true,
        versionProvider = VersionProvider.class,
        header = "Measures simulation speed for random fleets (Algorithms 1-2).",
        description = {"Flies a random fleet of each size for --seconds of simulated time "
                + "(MBCAP-e, 800 m fixed-range channel, no recording) and prints simulated "
                + "seconds per wall second, the peak heap, the heap still live after the "
                + "run (what the fleet needs) and the share of the machine's CPU time the "
                + "hypervisor gave to others meanwhile (steal, Linux). Before each measured "
                + "run, untimed runs of other fleets of that size (other seeds, as long as the "
                + "measured run) for --warmup wall seconds, at least one whole run, let the "
                + "JIT compile the paths that size takes, as the first minutes of a long "
                + "simulation would. Each size runs in a fresh JVM, as JMH forks, with this "
                + "JVM's options plus, unless they name them, the throughput collector "
                + "(-XX:+UseParallelGC) and, where the kernel offers them, transparent huge "
                + "pages (docs/performance.md).", ""})
public final class BenchCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Option(names = "--uavs", split = ",", paramLabel = "N[,N...]",
            defaultValue = "25,100,400,1000",
            description = "Fleet sizes (default: ${DEFAULT-VALUE}).")
    private List<Integer> sizes;

    @Option(names = "--seconds", paramLabel = "S", defaultValue = "300",
            description = "Simulated seconds per size (default: ${DEFAULT-VALUE}).")
    private double seconds;

    @Option(names = "--warmup", paramLabel = "S", defaultValue = "10",
            description = "Untimed wall seconds before each size (default: "
                    + "${DEFAULT-VALUE}; 0: none).")
    private double warmup;

    @Option(names = "--protocol", paramLabel = "mbcap-e|mbcap-i|mbcap-e+|none",
            defaultValue = "mbcap-e", description = "Protocol (default: ${DEFAULT-VALUE}).")
    private String protocol;

    @Option(names = "--seed", paramLabel = "N", defaultValue = "1",
            description = "Seed (default: ${DEFAULT-VALUE}).")
    private long seed;

    @Option(names = "--fork", negatable = true, defaultValue = "true", fallbackValue = "true",
            description = "Run each size in a fresh JVM, on the throughput collector and huge "
                    + "pages unless this JVM's options name them (default: true; --no-fork: "
                    + "in this JVM).")
    private boolean fork;

    /** A forked child prints its rows only, for the parent to pass on. */
    @Option(names = "--rows-only", hidden = true)
    private boolean rowsOnly;

    @Override
    public Integer call() {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        Optional<Protocol> p = Protocol.parse(protocol);
        Optional<String> bad = p.isEmpty() ? Optional.of("--protocol must be mbcap-e, mbcap-i"
                + " or none, was " + protocol)
                : !(seconds > 0) ? Optional.of("--seconds must be > 0, was " + seconds)
                : !(warmup >= 0) ? Optional.of("--warmup must be >= 0, was " + warmup)
                : sizes.stream().filter(n -> n < 1).findFirst().map(n -> "--uavs: each fleet"
                        + " size must be >= 1, was " + n);
        if (bad.isPresent()) {
            err.println("mbcap-sim: " + bad.get());
            return ExitCodes.USAGE;
        }
        BenchFork children = fork ? BenchFork.ofThisJvm() : null;
        if (!rowsOnly) {
            out.printf(Locale.ROOT, "mbcap-sim bench: %s, seed %d, %.0f s simulated per size "
                    + "after at least %.0f s (wall) of warm-up on other seeds, %d cores%n",
                    p.get().label(), seed, seconds, warmup,
                    Runtime.getRuntime().availableProcessors());
            out.println(children != null
                    ? "each size in a fresh JVM: " + String.join(" ", children.jvmArguments())
                    : "in this JVM (--no-fork), " + BenchFork.collector() + " collector");
            out.println("  UAVs   sim s/wall s   wall s   sim s/cpu s   events/s"
                    + "   deliveries   peak heap   live heap   GC         steal");
            out.flush();
        }
        for (int n : sizes) {
            int code = children != null ? forked(children, n, out, err) : measure(n, p.get(), out);
            if (code != ExitCodes.OK) {
                return code;
            }
        }
        return ExitCodes.OK;
    }

    private int forked(BenchFork children, int n, PrintWriter out, PrintWriter err) {
        List<String> args = List.of("--uavs", Integer.toString(n), "--seconds",
                Double.toString(seconds), "--warmup", Double.toString(warmup), "--protocol",
                protocol, "--seed", Long.toString(seed), "--no-fork", "--rows-only");
        try {
            int code = children.run(args, line -> {
                out.println(line);
                out.flush();
            });
            if (code != ExitCodes.OK) {
                err.printf(Locale.ROOT, "mbcap-sim: bench of %d UAVs: its JVM exited with %d "
                        + "(its errors are above; --no-fork runs it in this JVM)%n", n, code);
                return ExitCodes.INTERNAL;
            }
            return ExitCodes.OK;
        } catch (IOException e) {
            err.println("mbcap-sim: cannot start a JVM for the bench (" + e.getMessage()
                    + "); --no-fork runs it in this JVM");
            return ExitCodes.UNAVAILABLE;
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return ExitCodes.INTERRUPTED;
        }
    }

    private int measure(int n, Protocol p, PrintWriter out) {
        warmUp(n, p);
        System.gc();
        resetPeaks();
        Simulation sim = simulation(scenario(n, seconds, p, seed));
        // CPU time of the thread that flies the run: on a shared host the wall figure falls
        // with the load of others, this one much less. Both leave out the building of the
        // fleet.
        long cpuStart = CPU.getCurrentThreadCpuTime();
        Optional<String> stealFrom = HostSteal.sample();
        SimulationResult r = sim.run();
        OptionalDouble steal = HostSteal.share(stealFrom, HostSteal.sample());
        double cpu = (CPU.getCurrentThreadCpuTime() - cpuStart) / 1e9;
        long peak = peakHeapBytes();
        // What the fleet needs, as against what the collector let the heap fill to.
        System.gc();
        long live = usedHeapBytes();
        Reference.reachabilityFence(sim);
        out.printf(Locale.ROOT,
                "  %4d   %12.1f   %6.1f   %11.1f   %8.2fM   %10d   %6.0f MB   %6.0f MB   "
                        + "%-8s   %5s%n",
                n, r.realTimeFactor(), r.wallSeconds(), r.simulatedSeconds() / cpu,
                r.schedulerEvents() / r.wallSeconds() / 1e6, r.channel().received(),
                peak / 1e6, live / 1e6, BenchFork.collector(), steal.isPresent()
                        ? String.format(Locale.ROOT, "%.0f%%", 100 * steal.getAsDouble())
                        : "-");
        out.flush();
        return ExitCodes.OK;
    }

    private static final ThreadMXBean CPU = ManagementFactory.getThreadMXBean();

    /**
     * Flies fleets of size {@code n} untimed, each for the measured run's whole length, until
     * {@link #warmup} wall seconds passed (a run under way is finished): a 300 s run of 100
     * UAVs lasts a second or two, most of it before C2 has compiled the paths that fleet takes.
     * Whole runs, because a fleet meets more and longer conflicts as its minutes go by: warmed
     * on its first minute only, the 1000-UAV run still deoptimised and recompiled the
     * detector's step while measured. Each run is another seed's fleet of the same size, so
     * what is measured is a fleet the JIT has not seen, only its kind. docs/performance.md
     * (the bench's warm-up) has the figures.
     */
    private void warmUp(int n, Protocol p) {
        long until = System.nanoTime() + Math.round(warmup * 1e9);
        for (long k = 1; warmup > 0 && System.nanoTime() < until; k++) {
            simulation(scenario(n, seconds, p, seed + k)).run();
        }
    }

    private Scenario scenario(int n, double limit, Protocol p, long fleetSeed) {
        return new Scenario("bench", "bench-" + n, "random fleet of " + n, fleetSeed, p,
                JsonNodeFactory.instance.objectNode(), ScenarioLoader.DEFAULT_ORIGIN, limit, 0.05,
                ChannelConfig.defaults(), Wind.CALM, GpsErrorModel.NONE, Map.of(), List.of(),
                Optional.of(RandomFleetSpec.paper(n)));
    }

    private static Simulation simulation(Scenario s) {
        RunOptions quiet = new RunOptions(0, false, Optional.empty(), Optional.empty(),
                () -> false);
        return new Simulation(s, quiet);
    }

    private static void resetPeaks() {
        for (MemoryPoolMXBean pool : ManagementFactory.getMemoryPoolMXBeans()) {
            if (pool.getType() == MemoryType.HEAP) {
                pool.resetPeakUsage();
            }
        }
    }

    /**
     * Returns the heap in use as the last collection left it: read now, the usage would count
     * the buffers the collector handed to threads since as full.
     */
    private static long usedHeapBytes() {
        long sum = 0;
        for (MemoryPoolMXBean pool : ManagementFactory.getMemoryPoolMXBeans()) {
            if (pool.getType() == MemoryType.HEAP && pool.getCollectionUsage() != null) {
                sum += pool.getCollectionUsage().getUsed();
            }
        }
        return sum;
    }

    private static long peakHeapBytes() {
        long sum = 0;
        for (MemoryPoolMXBean pool : ManagementFactory.getMemoryPoolMXBeans()) {
            if (pool.getType() == MemoryType.HEAP) {
                sum += pool.getPeakUsage().getUsed();
            }
        }
        return sum;
    }
}
