package org.mbcap.uav.peer;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.net.DatagramSocket;
import java.net.ServerSocket;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.TimeUnit;
import java.util.function.Predicate;

/**
 * The pymavlink scripted flight controller ({@code src/test/resources/pymavlink/
 * scripted_vehicle.py}) as a child process: a MAVLink implementation nobody here wrote, acting
 * like ArduCopter (MISSION_REQUEST uploads, no telemetry until asked, 1 Hz heartbeat). The
 * pinned pymavlink venv comes from {@code tools/test-env/pymavlink-venv.sh}; if it cannot be
 * made the test fails (never skips). Commands go to its stdin, its {@code EVENT} lines are
 * collected from its stdout, its stderr goes to {@code target/scripted-vehicle-*.log}.
 */
public final class ScriptedVehicle implements AutoCloseable {

    private static Path python;

    private final Process process;
    private final PrintWriter stdin;
    private final List<String> events = new CopyOnWriteArrayList<>();
    private final Path log;

    private ScriptedVehicle(Process process, Path log) {
        this.process = process;
        this.log = log;
        this.stdin = new PrintWriter(process.getOutputStream(), true, StandardCharsets.UTF_8);
        Thread reader = new Thread(this::readEvents, "scripted-vehicle-stdout");
        reader.setDaemon(true);
        reader.start();
    }

    /** Returns the module folder (Maven runs tests there). */
    public static Path moduleDir() {
        Path here = Path.of("").toAbsolutePath();
        return Files.isDirectory(here.resolve("src/test/resources/pymavlink")) ? here
                : here.resolve("mbcap-uav");
    }

    /** Returns the venv's python, creating the venv once (fails loudly, never skips). */
    public static synchronized Path python() throws IOException, InterruptedException {
        if (python != null) {
            return python;
        }
        Path module = moduleDir();
        Path script = module.resolveSibling("tools/test-env/pymavlink-venv.sh");
        Process p = new ProcessBuilder("bash", script.toString(),
                module.resolve("target/pymavlink-venv").toString())
                .redirectError(ProcessBuilder.Redirect.INHERIT).start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8)
                .trim();
        if (p.waitFor() != 0 || out.isEmpty()) {
            throw new IllegalStateException("cannot make the pymavlink venv with " + script
                    + " (exit " + p.exitValue() + "); the interop tests need it");
        }
        String[] lines = out.split("\n");
        python = Path.of(lines[lines.length - 1].trim());
        return python;
    }

    /**
     * Starts the vehicle on pymavlink connection {@code connect} ({@code tcpin:HOST:PORT},
     * {@code udpin:HOST:PORT}, {@code udpout:HOST:PORT} or a serial device) with its home at
     * {@code home} ("lat,lon,alt"), and waits until it is listening.
     */
    public static ScriptedVehicle start(String connect, String home) throws IOException,
            InterruptedException {
        return start(connect, home, 1.0);
    }

    /**
     * Starts the vehicle as {@link #start(String, String)} does, its clock (time_boot_ms)
     * running {@code clockRate} times the wall, as a SITL sped up that much.
     */
    public static ScriptedVehicle start(String connect, String home, double clockRate)
            throws IOException, InterruptedException {
        Path module = moduleDir();
        Path logDir = Files.createDirectories(module.resolve("target"));
        Path log = Files.createTempFile(logDir, "scripted-vehicle-", ".log");
        ProcessBuilder pb = new ProcessBuilder(python().toString(), "-u",
                module.resolve("src/test/resources/pymavlink/scripted_vehicle.py").toString(),
                "--connect", connect, "--home=" + home, "--clock-rate",
                Double.toString(clockRate))
                .redirectError(log.toFile());
        pb.environment().put("MAVLINK20", "1");
        ScriptedVehicle v = new ScriptedVehicle(pb.start(), log);
        if (v.awaitEvent("ready", 20).isEmpty()) {
            v.close();
            throw new IllegalStateException("the scripted vehicle did not start: "
                    + v.stderr());
        }
        return v;
    }

    /** Returns a free TCP port on loopback (closed again, for the vehicle to bind). */
    public static int freeTcpPort() throws IOException {
        try (ServerSocket s = new ServerSocket(0)) {
            return s.getLocalPort();
        }
    }

    /** Returns a free UDP port (closed again). */
    public static int freeUdpPort() throws IOException {
        try (DatagramSocket s = new DatagramSocket(0)) {
            return s.getLocalPort();
        }
    }

    /**
     * Sends one command line (see the script: silent, reach, garbage, drop, prearm, ekf,
     * refuse-speed, fly, reboot, quit).
     */
    public void send(String line) {
        stdin.println(line);
    }

    /** Returns the events so far, without the "EVENT " prefix. */
    public List<String> events() {
        return List.copyOf(events);
    }

    /** Returns the events starting with {@code prefix}. */
    public List<String> events(String prefix) {
        return events.stream().filter(startsWith(prefix)).toList();
    }

    /** Waits up to {@code seconds} for an event starting with {@code prefix}. */
    public Optional<String> awaitEvent(String prefix, double seconds)
            throws InterruptedException {
        long deadline = System.nanoTime() + (long) (seconds * 1e9);
        do {
            Optional<String> e = events.stream().filter(startsWith(prefix)).findFirst();
            if (e.isPresent()) {
                return e;
            }
            if (!process.isAlive()) {
                break;
            }
            Thread.sleep(20);
        } while (System.nanoTime() < deadline);
        return events.stream().filter(startsWith(prefix)).findFirst();
    }

    /** Returns what the script wrote to stderr (for failure messages). */
    public String stderr() {
        try {
            return Files.readString(log);
        } catch (IOException e) {
            return "(cannot read " + log + ")";
        }
    }

    /** Tells whether the script is still running. */
    public boolean alive() {
        return process.isAlive();
    }

    @Override
    public void close() {
        process.destroy();
        try {
            if (!process.waitFor(3, TimeUnit.SECONDS)) {
                process.destroyForcibly().waitFor(3, TimeUnit.SECONDS);
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    private static Predicate<String> startsWith(String prefix) {
        return e -> e.equals(prefix) || e.startsWith(prefix + " ");
    }

    private void readEvents() {
        try (BufferedReader r = new BufferedReader(new InputStreamReader(
                process.getInputStream(), StandardCharsets.UTF_8))) {
            String line;
            while ((line = r.readLine()) != null) {
                if (line.startsWith("EVENT ")) {
                    events.add(line.substring("EVENT ".length()));
                }
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** A socat pty pair ({@code tools/test-env/need.sh socat} installs socat). */
    public static final class PtyPair implements AutoCloseable {
        private final Process socat;
        private final Path a;
        private final Path b;

        private PtyPair(Process socat, Path a, Path b) {
            this.socat = socat;
            this.a = a;
            this.b = b;
        }

        /** Starts socat with links {@code dir/ttyV0} and {@code dir/ttyV1}. */
        public static PtyPair open(Path dir) throws IOException, InterruptedException {
            Path module = moduleDir();
            Process need = new ProcessBuilder("bash",
                    module.resolveSibling("tools/test-env/need.sh").toString(), "socat")
                    .inheritIO().start();
            if (need.waitFor() != 0) {
                throw new IllegalStateException("socat is missing and could not be installed");
            }
            Path a = dir.resolve("ttyV0");
            Path b = dir.resolve("ttyV1");
            List<String> cmd = new ArrayList<>(List.of("socat", "-d", "-d",
                    "pty,raw,echo=0,link=" + a, "pty,raw,echo=0,link=" + b));
            Process p = new ProcessBuilder(cmd).redirectErrorStream(true)
                    .redirectOutput(dir.resolve("socat.log").toFile()).start();
            long deadline = System.nanoTime() + 10_000_000_000L;
            while (!(Files.exists(a) && Files.exists(b)) && System.nanoTime() < deadline
                    && p.isAlive()) {
                Thread.sleep(20);
            }
            if (!(Files.exists(a) && Files.exists(b))) {
                p.destroyForcibly();
                throw new IllegalStateException("socat made no pty pair: "
                        + Files.readString(dir.resolve("socat.log")));
            }
            return new PtyPair(p, a, b);
        }

        /** Returns the end the Java side opens. */
        public Path javaEnd() {
            return a;
        }

        /** Returns the end the vehicle opens. */
        public Path vehicleEnd() {
            return b;
        }

        @Override
        public void close() {
            socat.destroy();
            try {
                socat.waitFor(3, TimeUnit.SECONDS);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }
    }
}
