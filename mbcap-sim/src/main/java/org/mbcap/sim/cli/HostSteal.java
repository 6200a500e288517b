package org.mbcap.sim.cli;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Optional;
import java.util.OptionalDouble;

/**
 * How much of the machine's CPU time the hypervisor gave to others over a span: the steal
 * counter of Linux's {@code /proc/stat}. On a shared virtual machine it moves a benchmark's
 * wall-clock figure more than most code changes do (docs/performance.md), so {@code bench}
 * prints it beside each figure.
 */
final class HostSteal {

    private static final Path PROC_STAT = Path.of("/proc/stat");

    private HostSteal() {
    }

    /** Returns the machine's CPU line of /proc/stat now, if there is one (Linux). */
    static Optional<String> sample() {
        try {
            return Files.readAllLines(PROC_STAT).stream().filter(l -> l.startsWith("cpu "))
                    .findFirst();
        } catch (IOException | SecurityException e) {
            return Optional.empty();
        }
    }

    /**
     * Returns the share of CPU time stolen between two CPU lines of /proc/stat ("cpu  user
     * nice system idle iowait irq softirq steal ..."), or empty if either is missing or
     * malformed or no time passed.
     */
    static OptionalDouble share(Optional<String> before, Optional<String> after) {
        if (before.isEmpty() || after.isEmpty()) {
            return OptionalDouble.empty();
        }
        long[] a = counters(before.get());
        long[] b = counters(after.get());
        if (a == null || b == null) {
            return OptionalDouble.empty();
        }
        long total = 0;
        for (int k = 0; k < 8; k++) {
            total += b[k] - a[k];
        }
        return total > 0 ? OptionalDouble.of((double) (b[7] - a[7]) / total)
                : OptionalDouble.empty();
    }

    /** The first eight counters of a CPU line, user to steal; null if it has fewer. */
    private static long[] counters(String line) {
        String[] f = line.trim().split("\\s+");
        if (f.length < 9 || !f[0].equals("cpu")) {
            return null;
        }
        long[] c = new long[8];
        try {
            for (int k = 0; k < 8; k++) {
                c[k] = Long.parseLong(f[k + 1]);
            }
        } catch (NumberFormatException e) {
            return null;
        }
        return c;
    }
}
