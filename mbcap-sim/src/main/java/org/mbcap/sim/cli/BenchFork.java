package org.mbcap.sim.cli;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.lang.management.GarbageCollectorMXBean;
import java.lang.management.ManagementFactory;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;
import java.util.regex.Pattern;

/**
 * Runs one size of {@code mbcap-sim bench} in a fresh JVM, as JMH forks its benchmarks: the
 * size's JIT profile and heap figures are its own, not left over from the sizes before it, and
 * the child runs on the throughput collector (Parallel GC) unless this JVM was told which
 * collector to use. A fast-time run is a batch job on one thread: G1's write barriers and its
 * concurrent refinement threads, which on two cores compete with that thread, slow it down.
 * Where the kernel offers transparent huge pages the child's heap uses them: a run walks a
 * thousand UAVs' objects spread over hundreds of megabytes, and 2 MB pages spare it most TLB
 * misses. docs/performance.md ("One fresh JVM per size") has the measured figures.
 */
final class BenchFork {

    /** The collector a child runs on when this JVM's arguments name none. */
    static final String THROUGHPUT_COLLECTOR = "-XX:+UseParallelGC";

    /** Huge pages for the heap, where the kernel lets a process ask for them. */
    static final String HUGE_PAGES = "-XX:+UseTransparentHugePages";

    private static final Pattern CHOOSES_COLLECTOR = Pattern.compile("-XX:\\+Use\\w+GC");
    private static final Pattern CHOOSES_PAGES =
            Pattern.compile("-XX:[+-]Use\\w*(Huge|Large)Pages\\w*");
    private static final Path THP_MODE = Path.of("/sys/kernel/mm/transparent_hugepage/enabled");
    /** A debugger agent would fight the parent for its port. */
    private static final Pattern DEBUG_AGENT = Pattern.compile("-agentlib:jdwp.*|-Xrunjdwp.*");

    private final List<String> jvmArguments;

    private BenchFork(List<String> jvmArguments) {
        this.jvmArguments = List.copyOf(jvmArguments);
    }

    /**
     * Children of this JVM: its own arguments, plus the throughput collector and huge pages
     * where they name none and the kernel offers them.
     */
    static BenchFork ofThisJvm() {
        return of(ManagementFactory.getRuntimeMXBean().getInputArguments(), hugePagesOffered());
    }

    /**
     * Children started with {@code parentArguments}, as {@link #ofThisJvm} treats them, on a
     * kernel that offers transparent huge pages or not.
     */
    static BenchFork of(List<String> parentArguments, boolean hugePages) {
        List<String> args = new ArrayList<>();
        boolean collector = false;
        boolean pages = false;
        for (String a : parentArguments) {
            if (DEBUG_AGENT.matcher(a).matches()) {
                continue;
            }
            collector |= CHOOSES_COLLECTOR.matcher(a).matches();
            pages |= CHOOSES_PAGES.matcher(a).matches();
            args.add(a);
        }
        if (!collector) {
            args.add(THROUGHPUT_COLLECTOR);
        }
        if (!pages && hugePages) {
            args.add(HUGE_PAGES);
        }
        return new BenchFork(args);
    }

    /** Tells whether the kernel lets a process ask for huge pages (mode always or madvise). */
    static boolean hugePagesOffered() {
        try {
            String mode = Files.readString(THP_MODE);
            return mode.contains("[always]") || mode.contains("[madvise]");
        } catch (IOException | SecurityException e) {
            return false;  // not Linux, or not readable: the JVM would only warn
        }
    }

    /** Returns the JVM arguments each child gets. */
    List<String> jvmArguments() {
        return jvmArguments;
    }

    /** Returns the full command line of a child running {@code benchArguments}. */
    List<String> command(List<String> benchArguments) {
        List<String> cmd = new ArrayList<>();
        cmd.add(Path.of(System.getProperty("java.home"), "bin", "java").toString());
        cmd.addAll(jvmArguments);
        cmd.add("-cp");
        cmd.add(System.getProperty("java.class.path"));
        cmd.add(Main.class.getName());
        cmd.add("bench");
        cmd.addAll(benchArguments);
        return cmd;
    }

    /**
     * Runs a child with {@code benchArguments}, handing each line it prints to {@code lines}
     * (its errors go to this JVM's); returns its exit code. A child still running when this
     * JVM shuts down (Ctrl-C) is stopped with it.
     */
    int run(List<String> benchArguments, Consumer<String> lines)
            throws IOException, InterruptedException {
        Process child = new ProcessBuilder(command(benchArguments))
                .redirectError(ProcessBuilder.Redirect.INHERIT)
                .redirectInput(ProcessBuilder.Redirect.INHERIT)
                .start();
        Thread stop = new Thread(child::destroy, "bench-fork-stop");
        Runtime.getRuntime().addShutdownHook(stop);
        try (BufferedReader out = new BufferedReader(new InputStreamReader(
                child.getInputStream(), StandardCharsets.UTF_8))) {
            for (String line = out.readLine(); line != null; line = out.readLine()) {
                lines.accept(line);
            }
            return child.waitFor();
        } finally {
            child.destroy();
            try {
                Runtime.getRuntime().removeShutdownHook(stop);
            } catch (IllegalStateException shuttingDown) {
                // The hook runs anyway.
            }
        }
    }

    /** Returns the young collector of this JVM by its family: Parallel, G1, Serial, ZGC... */
    static String collector() {
        for (GarbageCollectorMXBean gc : ManagementFactory.getGarbageCollectorMXBeans()) {
            String name = gc.getName();
            if (name.startsWith("PS ")) {
                return "Parallel";
            }
            if (name.startsWith("G1 ")) {
                return "G1";
            }
            if (name.equals("Copy")) {
                return "Serial";
            }
            if (name.startsWith("ZGC")) {
                return "ZGC";
            }
            if (name.startsWith("Shenandoah")) {
                return "Shenandoah";
            }
        }
        return "other";
    }
}
