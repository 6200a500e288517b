package org.mbcap.sim.e2e;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * A throw-away IPv4 network of Linux network namespaces, for tests that run real processes as
 * separate hosts: a bridge in the root namespace holding {@code 10.S.0.254/24}, and {@code n}
 * namespaces, each joined to the bridge by a veth pair whose inner end is {@code eth0} with
 * {@code 10.S.0.(i+1)/24} and MAC {@link #mac(int)}, {@code lo} up. Broadcasts to {@code
 * 10.S.0.255} reach every namespace and the root one, and nothing else.
 *
 * <p>Names carry the creating JVM's pid ({@code mbbr<pid>-<k>}, {@code mbns<pid>-<k>-<i>},
 * {@code mbv<pid>-<k>-<i>}): {@link #create} first removes what runs whose JVM is gone left
 * behind (a crash, a kill -9), processes inside included, and never touches a live run's.
 * {@link #close()} kills the processes started through it, then removes the namespaces, the
 * veths and the bridge; a JVM shutdown hook does the same if the JVM ends first. Needs root
 * and iproute2, and fails saying so.
 */
final class TestNetwork implements AutoCloseable {

    private static final Pattern OURS = Pattern.compile("^mb(?:br|ns|v)(\\d+)-\\d+(?:-\\d+)?");
    private static final AtomicInteger RUNS = new AtomicInteger();
    private static final long WAIT_SECONDS = 10;

    private final int subnet;
    private final String bridge;
    private final List<String> namespaces = new ArrayList<>();
    private final List<String> veths = new ArrayList<>();
    private final List<Process> processes = new ArrayList<>();
    private final Thread hook;
    private boolean closed;

    private TestNetwork(int count, int subnet) {
        long pid = ProcessHandle.current().pid();
        int run = RUNS.incrementAndGet();
        this.subnet = subnet;
        this.bridge = "mbbr" + pid + "-" + run;
        for (int i = 0; i < count; i++) {
            namespaces.add("mbns" + pid + "-" + run + "-" + (i + 1));
            veths.add("mbv" + pid + "-" + run + "-" + (i + 1));
        }
        this.hook = new Thread(this::closeQuietly, bridge + "-cleanup");
    }

    /**
     * Creates {@code count} (1..200) namespaces on a new bridge, once leftovers of dead runs are
     * gone.
     *
     * @throws IllegalStateException if this is not root or iproute2 cannot make namespaces,
     *     saying what to do; whatever was made is removed again
     */
    static TestNetwork create(int count) throws IOException, InterruptedException {
        if (count < 1 || count > 200) {
            throw new IllegalArgumentException("1..200 namespaces: " + count);
        }
        requireRootAndIproute2();
        removeLeftovers();
        TestNetwork net = new TestNetwork(count, freeSubnet());
        Runtime.getRuntime().addShutdownHook(net.hook);
        try {
            net.build();
        } catch (IOException | RuntimeException | InterruptedException e) {
            net.close();
            throw e;
        }
        return net;
    }

    private void build() throws IOException, InterruptedException {
        ip("link", "add", bridge, "type", "bridge");
        ip("addr", "add", bridgeAddress() + "/24", "brd", "+", "dev", bridge);
        ip("link", "set", bridge, "up");
        for (int i = 0; i < namespaces.size(); i++) {
            String ns = namespaces.get(i);
            ip("netns", "add", ns);
            ip("link", "add", veths.get(i), "type", "veth", "peer", "name", "eth0", "netns", ns);
            ip("link", "set", veths.get(i), "master", bridge, "up");
            ip("-n", ns, "link", "set", "lo", "up");
            ip("-n", ns, "link", "set", "eth0", "address", mac(i));
            ip("-n", ns, "addr", "add", address(i) + "/24", "brd", "+", "dev", "eth0");
            ip("-n", ns, "link", "set", "eth0", "up");
        }
        for (int i = 0; i < namespaces.size(); i++) {
            awaitUp(namespaces.get(i));
        }
    }

    private static void awaitUp(String ns) throws IOException, InterruptedException {
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(WAIT_SECONDS);
        while (!ip("-n", ns, "-o", "link", "show", "eth0").contains("LOWER_UP")) {
            if (System.nanoTime() > deadline) {
                throw new IllegalStateException("eth0 of " + ns + " got no carrier in "
                        + WAIT_SECONDS + " s");
            }
            Thread.sleep(50);
        }
    }

    /** Returns namespace {@code i} (from 0). */
    String namespace(int i) {
        return namespaces.get(i);
    }

    /** Returns every namespace, in order. */
    List<String> namespaces() {
        return List.copyOf(namespaces);
    }

    /** Returns the host-side veth of namespace {@code i}, on the bridge. */
    String veth(int i) {
        return veths.get(i);
    }

    /** Returns the bridge's name. */
    String bridge() {
        return bridge;
    }

    /** Returns the address of namespace {@code i}'s eth0. */
    String address(int i) {
        return "10." + subnet + ".0." + (i + 1);
    }

    /** Returns the bridge's address: the root namespace on this network. */
    String bridgeAddress() {
        return "10." + subnet + ".0.254";
    }

    /** Returns the network's broadcast address. */
    String broadcastAddress() {
        return "10." + subnet + ".0.255";
    }

    /**
     * Returns the MAC of namespace {@code i}'s eth0, {@code 02:6d:62:00:00:<i+1>} (locally
     * administered), so a process there that takes its id from the MAC gets {@link
     * #macNumber(int)}.
     */
    static String mac(int i) {
        return String.format(Locale.ROOT, "02:6d:62:00:00:%02x", i + 1);
    }

    /** Returns {@link #mac(int)} as an unsigned 48-bit number. */
    static long macNumber(int i) {
        return Long.parseLong(mac(i).replace(":", ""), 16);
    }

    /**
     * Starts {@code command} inside namespace {@code i}, its output and errors into {@code
     * out}; {@link #close()} kills it.
     */
    synchronized Process start(int i, List<String> command, Path out) throws IOException {
        if (closed) {
            throw new IllegalStateException("the network is closed");
        }
        List<String> cmd = new ArrayList<>(List.of("ip", "netns", "exec", namespaces.get(i)));
        cmd.addAll(command);
        Process p = new ProcessBuilder(cmd).redirectErrorStream(true)
                .redirectOutput(out.toFile()).start();
        processes.add(p);
        return p;
    }

    /** Runs {@code command} inside namespace {@code i} and returns its output. */
    String exec(int i, String... command) throws IOException, InterruptedException {
        List<String> cmd = new ArrayList<>(List.of("ip", "netns", "exec", namespaces.get(i)));
        cmd.addAll(List.of(command));
        return run(cmd);
    }

    /**
     * Kills the processes (SIGTERM, then SIGKILL after 5 s), then removes the namespaces (and
     * whatever still runs in them), the veths and the bridge. Idempotent.
     *
     * @throws IllegalStateException naming what could not be removed
     */
    @Override
    public synchronized void close() {
        if (closed) {
            return;
        }
        closed = true;
        if (Thread.currentThread() != hook) {
            try {
                Runtime.getRuntime().removeShutdownHook(hook);
            } catch (IllegalStateException shuttingDown) {
                // The hook runs (or ran) this.
            }
        }
        stop(processes);
        List<String> failures = new ArrayList<>();
        for (String ns : namespaces) {
            removeNamespace(ns, failures);
        }
        Set<String> links = links();
        for (String veth : veths) {
            if (links.contains(veth)) {
                removeLink(veth, failures);
            }
        }
        if (links.contains(bridge)) {
            removeLink(bridge, failures);
        }
        if (!failures.isEmpty()) {
            throw new IllegalStateException("test network clean-up: " + failures);
        }
    }

    private void closeQuietly() {
        try {
            close();
        } catch (RuntimeException e) {
            System.err.println(e.getMessage());
        }
    }

    private static void stop(List<Process> processes) {
        for (Process p : processes) {
            p.destroy();
        }
        for (Process p : processes) {
            try {
                if (!p.waitFor(5, TimeUnit.SECONDS)) {
                    p.destroyForcibly().waitFor(5, TimeUnit.SECONDS);
                }
            } catch (InterruptedException e) {
                p.destroyForcibly();
                Thread.currentThread().interrupt();
            }
        }
    }

    /**
     * Removes the namespaces, veths and bridges of runs whose JVM is gone, killing what still
     * runs in those namespaces first.
     */
    static void removeLeftovers() throws IOException, InterruptedException {
        List<String> failures = new ArrayList<>();
        for (String ns : namespaceList()) {
            if (isLeftover(ns)) {
                removeNamespace(ns, failures);
            }
        }
        for (String link : links()) {
            if (isLeftover(link)) {
                removeLink(link, failures);
            }
        }
        if (!failures.isEmpty()) {
            throw new IllegalStateException("cannot remove the leftovers of earlier runs: "
                    + failures);
        }
    }

    private static boolean isLeftover(String name) {
        Matcher m = OURS.matcher(name);
        return m.find() && ProcessHandle.of(Long.parseLong(m.group(1))).isEmpty();
    }

    private static void removeNamespace(String ns, List<String> failures) {
        try {
            if (!namespaceList().contains(ns)) {
                return;
            }
            String pids = ip("netns", "pids", ns).trim();
            List<ProcessHandle> inside = new ArrayList<>();
            for (String pid : pids.isEmpty() ? new String[0] : pids.split("\\s+")) {
                ProcessHandle.of(Long.parseLong(pid)).ifPresent(inside::add);
            }
            inside.forEach(ProcessHandle::destroyForcibly);
            for (ProcessHandle h : inside) {
                h.onExit().get(5, TimeUnit.SECONDS);
            }
            ip("netns", "del", ns);
        } catch (IOException | RuntimeException | ExecutionException | TimeoutException e) {
            failures.add(ns + ": " + e);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            failures.add(ns + ": interrupted");
        }
    }

    private static void removeLink(String link, List<String> failures) {
        try {
            ip("link", "del", link);
        } catch (IllegalStateException e) {
            // A veth goes by itself once its namespace is gone, which the kernel finishes
            // asynchronously: "Cannot find device" (gone before ip looked it up) or "No such
            // device" (gone between the lookup and the delete) then means done.
            String m = e.getMessage();
            if (!m.contains("Cannot find device") && !m.contains("No such device")) {
                failures.add(link + ": " + e.getMessage());
            }
        } catch (IOException | RuntimeException e) {
            failures.add(link + ": " + e.getMessage());
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            failures.add(link + ": interrupted");
        }
    }

    /** Returns the names of the network namespaces ({@code ip netns list}). */
    static List<String> namespaceList() throws IOException, InterruptedException {
        List<String> out = new ArrayList<>();
        for (String line : ip("netns", "list").split("\n")) {
            if (!line.isBlank()) {
                out.add(line.trim().split("\\s+")[0]);
            }
        }
        return out;
    }

    /** Returns the names of the root namespace's links ({@code ip link}), empty on failure. */
    static Set<String> links() {
        Set<String> out = new HashSet<>();
        try {
            for (String line : ip("-o", "link", "show").split("\n")) {
                String[] f = line.split(":\\s+", 3);
                if (f.length >= 2) {
                    out.add(f[1].split("@")[0].trim());
                }
            }
        } catch (IOException | RuntimeException e) {
            return out;
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        return out;
    }

    /** Picks S so that 10.S.0.0/24 overlaps no address or route of the host. */
    private static int freeSubnet() throws IOException, InterruptedException {
        List<long[]> used = new ArrayList<>();
        String taken = ip("-4", "-o", "addr", "show") + "\n" + ip("-4", "route", "show",
                "table", "all");
        Matcher m = Pattern.compile("(\\d+\\.\\d+\\.\\d+\\.\\d+)(?:/(\\d+))?").matcher(taken);
        while (m.find()) {
            int bits = m.group(2) == null ? 32 : Integer.parseInt(m.group(2));
            long mask = bits == 0 ? 0 : (0xFFFF_FFFFL << (32 - bits)) & 0xFFFF_FFFFL;
            used.add(new long[] {toLong(m.group(1)) & mask, mask});
        }
        int start = (int) (ProcessHandle.current().pid() % 200);
        for (int k = 0; k < 200; k++) {
            int s = 30 + (start + k) % 200;
            long net = toLong("10." + s + ".0.0");
            long mask24 = 0xFFFF_FF00L;
            boolean free = used.stream().noneMatch(u -> (net & u[1]) == u[0]
                    || (u[0] & mask24) == net);
            if (free) {
                return s;
            }
        }
        throw new IllegalStateException("no free 10.S.0.0/24 subnet for a test network");
    }

    private static long toLong(String dotted) {
        long v = 0;
        for (String part : dotted.split("\\.")) {
            v = (v << 8) | Integer.parseInt(part);
        }
        return v;
    }

    private static void requireRootAndIproute2() throws IOException, InterruptedException {
        String how = "; the end-to-end tests make Linux network namespaces (ip netns) and need "
                + "root and iproute2: run them as root (CI does), after tools/test-env/need.sh ip";
        Process need = new ProcessBuilder("bash", Path.of("..", "tools", "test-env", "need.sh")
                .toString(), "ip").redirectErrorStream(true).start();
        String needOut = new String(need.getInputStream().readAllBytes(),
                StandardCharsets.UTF_8).trim();
        if (need.waitFor() != 0) {
            throw new IllegalStateException("iproute2 is missing (" + needOut + ")" + how);
        }
        String uid = run(List.of("id", "-u")).trim();
        if (!uid.equals("0")) {
            throw new IllegalStateException("not root (uid " + uid + ")" + how);
        }
        // Root without CAP_SYS_ADMIN (some containers) cannot make namespaces: try one.
        String probe = "mbns" + ProcessHandle.current().pid() + "-0-0";
        try {
            ip("netns", "add", probe);
            ip("netns", "del", probe);
        } catch (IllegalStateException e) {
            throw new IllegalStateException("ip netns does not work: " + e.getMessage() + how);
        }
    }

    /** Runs {@code ip args} and returns its output. */
    static String ip(String... args) throws IOException, InterruptedException {
        List<String> cmd = new ArrayList<>(List.of("ip"));
        cmd.addAll(List.of(args));
        return run(cmd);
    }

    /**
     * Runs {@code cmd}, returns its standard output.
     *
     * @throws IllegalStateException with the command and its error output when it fails
     */
    static String run(List<String> cmd) throws IOException, InterruptedException {
        Process p = new ProcessBuilder(cmd).redirectError(ProcessBuilder.Redirect.PIPE).start();
        byte[] out = p.getInputStream().readAllBytes();
        byte[] err = p.getErrorStream().readAllBytes();
        if (!p.waitFor(30, TimeUnit.SECONDS)) {
            p.destroyForcibly();
            throw new IllegalStateException(String.join(" ", cmd) + ": no answer in 30 s");
        }
        if (p.exitValue() != 0) {
            throw new IllegalStateException(String.join(" ", cmd) + " failed (exit "
                    + p.exitValue() + "): " + new String(err, StandardCharsets.UTF_8).trim());
        }
        return new String(out, StandardCharsets.UTF_8);
    }
}
