package org.mbcap.sim.sitl;

import java.io.IOException;
import java.net.InetSocketAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.concurrent.TimeUnit;

/**
 * Real ArduPilot SITL processes, one {@code arducopter} per UAV, started the way ArduSim
 * starts them: instance i runs in its own folder (SITL keeps its parameters in {@code
 * eeprom.bin} there) as {@code arducopter -S -I<i> --model + --speedup S [--defaults
 * copter.parm] --home lat,lon,alt,heading} and serves MAVLink on TCP 5760 + 10·i (SERIAL0).
 * Each process's output goes to {@code arducopter.log} in its folder. The instances may start
 * at k instead of 0 (ports from 5760 + 10·k), to run next to another SITL. {@link #close()} kills
 * them all (also from a JVM shutdown hook, so a Ctrl-C leaves none behind).
 */
public final class SitlProcesses implements AutoCloseable {

    private static final long PORT_WAIT_NANOS = 60_000_000_000L;

    private final List<Process> processes = new ArrayList<>();
    private final List<Integer> ports = new ArrayList<>();
    private final List<List<String>> commands = new ArrayList<>();
    private final Thread reaper = new Thread(this::kill, "sitl-processes-reaper");
    private boolean closed;

    private SitlProcesses() {
    }

    /**
     * Checks {@code binary} before anything starts: it must exist, be a file and executable.
     *
     * @throws IllegalArgumentException with a one-line reason
     */
    public static void check(Path binary) {
        if (!Files.exists(binary)) {
            throw new IllegalArgumentException("--sitl-binary " + binary + ": no such file");
        }
        if (!Files.isRegularFile(binary)) {
            throw new IllegalArgumentException("--sitl-binary " + binary + ": not a file");
        }
        if (!Files.isExecutable(binary)) {
            throw new IllegalArgumentException("--sitl-binary " + binary + ": not executable "
                    + "(chmod +x it)");
        }
    }

    /** Returns the command line of instance {@code i}, as ArduSim builds it. */
    public static List<String> commandLine(Path binary, int i, double speedup,
            Optional<Path> defaults, HomeLocation home) {
        List<String> c = new ArrayList<>(List.of(binary.toAbsolutePath().toString(), "-S",
                "-I" + i, "--model", "+", "--speedup", number(speedup)));
        defaults.ifPresent(d -> {
            c.add("--defaults");
            c.add(d.toAbsolutePath().toString());
        });
        c.add("--home");
        c.add(String.format(Locale.ROOT, "%.7f,%.7f,%.2f,%.0f", home.latitudeDeg(),
                home.longitudeDeg(), home.altitude(), home.headingDeg()));
        return c;
    }

    /** Returns the TCP port of instance {@code i}: SITL's SERIAL0, 5760 + 10·i. */
    public static int portOf(int i) {
        return SitlOptions.SITL_BASE_PORT + 10 * i;
    }

    /**
     * Returns the first instance whose port is {@code basePort}: (basePort - 5760) / 10.
     *
     * @throws IllegalArgumentException unless basePort is 5760 + 10·k, k >= 0
     */
    public static int firstInstance(int basePort) {
        int k = (basePort - SitlOptions.SITL_BASE_PORT) / 10;
        if (basePort < SitlOptions.SITL_BASE_PORT || portOf(k) != basePort) {
            throw new IllegalArgumentException("--base-port " + basePort + ": arducopter "
                    + "instance k listens on 5760 + 10*k (-I<k>), so give 5760, 5770, ...");
        }
        return k;
    }

    /**
     * Starts one process per home and waits until every one listens on its port.
     *
     * @param binary the {@code arducopter} executable
     * @param homes where each copter boots
     * @param speedup SITL's {@code --speedup}
     * @param defaults the parameter file for {@code --defaults}, if any
     * @param workDir the folder under which instance k runs, in {@code sitl-<k>}
     * @param first the first instance: UAV i's copter is instance first + i
     * @throws IOException if a port is taken, a process cannot start, dies or never listens;
     *     every process started so far is killed
     */
    public static SitlProcesses start(Path binary, List<HomeLocation> homes, double speedup,
            Optional<Path> defaults, Path workDir, int first) throws IOException {
        check(binary);
        SitlProcesses s = new SitlProcesses();
        Runtime.getRuntime().addShutdownHook(s.reaper);
        try {
            for (int i = first; i < first + homes.size(); i++) {
                ensureFree(portOf(i), i);
            }
            for (int i = first; i < first + homes.size(); i++) {
                Path dir = workDir.resolve("sitl-" + i);
                Files.createDirectories(dir);
                List<String> command = commandLine(binary, i, speedup, defaults,
                        homes.get(i - first));
                ProcessBuilder pb = new ProcessBuilder(command).directory(dir.toFile())
                        .redirectErrorStream(true)
                        .redirectOutput(dir.resolve("arducopter.log").toFile());
                s.commands.add(command);
                s.processes.add(pb.start());
                s.ports.add(portOf(i));
            }
            for (int i = 0; i < homes.size(); i++) {
                s.awaitPort(i, first + i, workDir.resolve("sitl-" + (first + i))
                        .resolve("arducopter.log"));
            }
            return s;
        } catch (IOException | RuntimeException e) {
            s.close();
            throw e;
        }
    }

    private static void ensureFree(int port, int i) throws IOException {
        try (ServerSocket probe = new ServerSocket()) {
            probe.bind(new InetSocketAddress("127.0.0.1", port));
        } catch (IOException e) {
            throw new IOException("TCP port " + port + " for SITL instance " + i
                    + " is taken (is another SITL running?)", e);
        }
    }

    private void awaitPort(int i, int instance, Path log) throws IOException {
        long deadline = System.nanoTime() + PORT_WAIT_NANOS;
        Process p = processes.get(i);
        while (System.nanoTime() < deadline) {
            if (!p.isAlive()) {
                throw new IOException("SITL instance " + instance + " exited with code "
                        + p.exitValue()
                        + " before listening on " + ports.get(i) + ": " + lastLine(log)
                        + " (log " + log + ")");
            }
            try (Socket probe = new Socket()) {
                probe.connect(new InetSocketAddress("127.0.0.1", ports.get(i)), 500);
                return;
            } catch (IOException notYet) {
                sleep(200);
            }
        }
        throw new IOException("SITL instance " + instance + " did not listen on "
                + ports.get(i)
                + " within " + PORT_WAIT_NANOS / 1_000_000_000L + " s (log " + log + ")");
    }

    private static String lastLine(Path log) {
        try {
            List<String> lines = Files.readAllLines(log, StandardCharsets.UTF_8);
            return lines.isEmpty() ? "no output" : lines.get(lines.size() - 1).strip();
        } catch (IOException e) {
            return "no log";
        }
    }

    /** Returns the TCP port of UAV {@code i}'s instance. */
    public int port(int i) {
        return ports.get(i);
    }

    /** Returns the command line UAV {@code i}'s instance was started with. */
    public List<String> command(int i) {
        return commands.get(i);
    }

    /** Returns the processes' ids, in instance order. */
    public List<Long> pids() {
        return processes.stream().map(Process::pid).toList();
    }

    /** Kills every process and waits for it (5 s each at most). */
    @Override
    public synchronized void close() {
        if (closed) {
            return;
        }
        closed = true;
        kill();
        try {
            Runtime.getRuntime().removeShutdownHook(reaper);
        } catch (IllegalStateException shuttingDown) {
            // the hook runs or has run
        }
    }

    private void kill() {
        for (Process p : processes) {
            p.descendants().forEach(ProcessHandle::destroy);
            p.destroy();
        }
        for (Process p : processes) {
            try {
                if (!p.waitFor(5, TimeUnit.SECONDS)) {
                    p.descendants().forEach(ProcessHandle::destroyForcibly);
                    p.destroyForcibly().waitFor(5, TimeUnit.SECONDS);
                }
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                return;
            }
        }
    }

    private static String number(double v) {
        return v == Math.rint(v) ? Long.toString((long) v) : Double.toString(v);
    }

    private static void sleep(long millis) {
        try {
            Thread.sleep(millis);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
