package org.mbcap.sim.e2e;

import java.io.IOException;
import java.net.ServerSocket;
import java.nio.charset.StandardCharsets;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.TimeUnit;
import java.util.function.Predicate;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;

/**
 * A real single-node Slurm cluster on localhost for one test: munged, slurmctld and slurmd
 * (Debian 12's Slurm 22.05), every file of theirs in one temporary folder, on two free ports,
 * so it clashes with no other cluster and no other test. What makes this work on one machine
 * is in docs/cluster.md ("A cluster on one machine, for tests").
 *
 * <p>{@link #close()} cancels every job, waits for an empty queue, shuts the controller down,
 * stops the daemons (SIGTERM, then SIGKILL: a slurmd without a controller ignores SIGTERM for
 * about 30 s) and removes the folder; a JVM shutdown hook does the same if the JVM ends first.
 * {@link #start()} first stops what a dead JVM's cluster left behind. Needs root and the
 * Debian packages (tools/test-env/need.sh installs them as root), and fails saying so.
 */
final class LocalSlurm implements AutoCloseable {

    private static final String PREFIX = "mbcap-slurm-";
    private static final long UP_SECONDS = 30;
    private static final List<String> COMMANDS = List.of("slurmctld", "slurmd", "sbatch",
            "scontrol", "sinfo", "munged", "mungekey", "parallel");

    private final Path dir;
    private final Map<String, String> env;
    private final Thread hook;
    private boolean closed;

    private LocalSlurm(Path dir) {
        this.dir = dir;
        this.env = Map.of("SLURM_CONF", dir.resolve("slurm.conf").toString());
        this.hook = new Thread(this::closeQuietly, "local-slurm-cleanup");
    }

    /**
     * Starts a cluster and waits until its node is idle.
     *
     * @throws IllegalStateException if this is not root, a package is missing, or a daemon
     *     does not come up (with its log)
     */
    static LocalSlurm start() throws IOException, InterruptedException {
        requireRootAndPackages();
        stopLeftovers();
        Path dir = Files.createTempDirectory(PREFIX + ProcessHandle.current().pid() + "-");
        // munged wants execute permission for all on every folder above its socket.
        Files.setPosixFilePermissions(dir, PosixFilePermissions.fromString("rwxr-xr-x"));
        LocalSlurm slurm = new LocalSlurm(dir);
        Runtime.getRuntime().addShutdownHook(slurm.hook);
        try {
            slurm.boot();
        } catch (IOException | RuntimeException | InterruptedException e) {
            slurm.close();
            throw e;
        }
        return slurm;
    }

    private void boot() throws IOException, InterruptedException {
        Path munge = Files.createDirectories(dir.resolve("munge"));
        Files.setPosixFilePermissions(munge, PosixFilePermissions.fromString("rwx------"));
        // munged refuses a socket folder that others cannot enter: a folder of its own, 0755.
        Path socketDir = Files.createDirectories(dir.resolve("munge-socket"));
        Files.setPosixFilePermissions(socketDir, PosixFilePermissions.fromString("rwxr-xr-x"));
        Path socket = socketDir.resolve("munge.socket");
        for (String d : List.of("state", "spool", "log")) {
            Files.createDirectories(dir.resolve(d));
        }
        run(List.of("mungekey", "--create", "--keyfile=" + munge.resolve("munge.key")));
        run(List.of("munged", "--socket=" + socket, "--pid-file=" + munge.resolve("munged.pid"),
                "--log-file=" + dir.resolve("log/munged.log"), "--seed-file="
                        + munge.resolve("munged.seed"), "--key-file="
                        + munge.resolve("munge.key")));
        awaitUp("munged", () -> Files.exists(socket), "log/munged.log");
        Files.writeString(dir.resolve("slurm.conf"), conf(socket, freePort(), freePort()));
        // The daemons exit 0 once detached, even if they die a moment later (a port in use
        // shows only in their log): poll the controller, then the node.
        run(List.of("slurmctld", "-c"));
        awaitUp("slurmctld", () -> tryRun(List.of("scontrol", "ping")).contains("is UP"),
                "log/slurmctld.log");
        run(List.of("slurmd", "-N", "localhost"));
        awaitUp("slurmd", () -> tryRun(List.of("sinfo", "-h", "-o", "%T")).trim()
                .equals("idle"), "log/slurmd.log");
    }

    /** The configuration: one node as {@code slurmd -C} sees this machine, no accounting. */
    private String conf(Path socket, int ctldPort, int slurmdPort)
            throws IOException, InterruptedException {
        String node = run(List.of("slurmd", "-C")).lines().filter(l -> l.startsWith(
                "NodeName=")).findFirst().orElseThrow(() -> new IllegalStateException(
                        "slurmd -C did not describe this machine"));
        Map<String, String> hw = new LinkedHashMap<>();
        for (String f : node.trim().split("\\s+")) {
            String[] kv = f.split("=", 2);
            if (kv.length == 2) {
                hw.put(kv[0], kv[1]);
            }
        }
        StringBuilder c = new StringBuilder();
        line(c, "ClusterName", "mbcaptest");
        // The host's own name need not resolve: localhost everywhere, slurmd -N localhost.
        line(c, "SlurmctldHost", "localhost");
        line(c, "SlurmctldPort", Integer.toString(ctldPort));
        line(c, "SlurmdPort", Integer.toString(slurmdPort));
        line(c, "SlurmUser", "root");
        line(c, "SlurmdUser", "root");
        line(c, "AuthType", "auth/munge");
        line(c, "AuthInfo", "socket=" + socket);
        line(c, "CredType", "cred/munge");
        line(c, "StateSaveLocation", dir.resolve("state").toString());
        line(c, "SlurmdSpoolDir", dir.resolve("spool").toString());
        line(c, "SlurmctldPidFile", dir.resolve("slurmctld.pid").toString());
        line(c, "SlurmdPidFile", dir.resolve("slurmd.pid").toString());
        line(c, "SlurmctldLogFile", dir.resolve("log/slurmctld.log").toString());
        line(c, "SlurmdLogFile", dir.resolve("log/slurmd.log").toString());
        // No cgroups: processes tracked through /proc, tasks not confined.
        line(c, "ProctrackType", "proctrack/linuxproc");
        line(c, "TaskPlugin", "task/none");
        line(c, "SelectType", "select/cons_tres");
        line(c, "SelectTypeParameters", "CR_CPU");
        // Without it, array tasks start in waves every 3 s.
        line(c, "SchedulerParameters", "batch_sched_delay=0");
        line(c, "AccountingStorageType", "accounting_storage/none");
        line(c, "JobAcctGatherType", "jobacct_gather/none");
        line(c, "JobCompType", "jobcomp/none");
        line(c, "MpiDefault", "none");
        line(c, "ReturnToService", "2");
        c.append("NodeName=localhost CPUs=").append(hw.getOrDefault("CPUs", "1"));
        for (String k : List.of("Boards", "SocketsPerBoard", "CoresPerSocket",
                "ThreadsPerCore")) {
            if (hw.containsKey(k)) {
                c.append(' ').append(k).append('=').append(hw.get(k));
            }
        }
        c.append(" RealMemory=1000 State=UNKNOWN\n");
        c.append("PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP\n");
        return c.toString();
    }

    private static void line(StringBuilder c, String key, String value) {
        c.append(key).append('=').append(value).append('\n');
    }

    /** Returns the cluster's folder. */
    Path dir() {
        return dir;
    }

    /** Returns the environment every Slurm command needs: SLURM_CONF. */
    Map<String, String> env() {
        return env;
    }

    /** Returns how many CPUs the node has. */
    int cpus() throws IOException, InterruptedException {
        return Integer.parseInt(run(List.of("sinfo", "-h", "-o", "%c")).trim());
    }

    /**
     * Returns the state of every task of job {@code id} (one entry for a plain job) by task
     * id ("1_3"), from {@code scontrol show job}.
     */
    Map<String, Job> jobs(String id) throws IOException, InterruptedException {
        Map<String, Job> out = new LinkedHashMap<>();
        String text = run(List.of("scontrol", "-o", "show", "job", id));
        Pattern field = Pattern.compile("(\\w+)=(\\S*)");
        for (String line : text.split("\n")) {
            Matcher m = field.matcher(line);
            Map<String, String> f = new HashMap<>();
            while (m.find()) {
                f.putIfAbsent(m.group(1), m.group(2));
            }
            if (f.containsKey("JobId")) {
                String name = f.containsKey("ArrayTaskId") && f.containsKey("ArrayJobId")
                        ? f.get("ArrayJobId") + "_" + f.get("ArrayTaskId") : f.get("JobId");
                out.put(name, new Job(name, f.getOrDefault("JobState", "?"),
                        f.getOrDefault("ExitCode", "?")));
            }
        }
        return out;
    }

    /** One job or array task: its state (PENDING, RUNNING, COMPLETED, FAILED, ...). */
    record Job(String id, String state, String exitCode) {

        /** Tells whether it has ended, one way or another. */
        boolean ended() {
            return !state.equals("PENDING") && !state.equals("RUNNING")
                    && !state.equals("CONFIGURING") && !state.equals("COMPLETING");
        }
    }

    /**
     * Waits until job {@code id} has ended, at most {@code seconds}; returns its tasks.
     *
     * @throws IllegalStateException on time-out, with the queue and the controller's log
     */
    Map<String, Job> await(String id, long seconds) throws IOException, InterruptedException {
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(seconds);
        while (true) {
            Map<String, Job> jobs = jobs(id);
            if (!jobs.isEmpty() && jobs.values().stream().allMatch(Job::ended)) {
                return jobs;
            }
            if (System.nanoTime() > deadline) {
                throw new IllegalStateException("job " + id + " still not done after "
                        + seconds + " s: " + jobs.values() + "\nqueue:\n"
                        + tryRun(List.of("squeue")) + "\nslurmctld log:\n"
                        + tail(dir.resolve("log/slurmctld.log")));
            }
            Thread.sleep(250);
        }
    }

    /**
     * Runs a Slurm (or other) command with this cluster's environment and returns its standard
     * output.
     *
     * @throws IllegalStateException with its error output when it fails
     */
    String run(List<String> cmd) throws IOException, InterruptedException {
        return run(cmd, Map.of());
    }

    /** As {@link #run(List)}, with {@code extra} environment variables. */
    String run(List<String> cmd, Map<String, String> extra)
            throws IOException, InterruptedException {
        Path err = Files.createTempFile(dir, "stderr-", ".txt");
        ProcessBuilder pb = new ProcessBuilder(cmd).redirectError(err.toFile());
        pb.environment().putAll(env);
        pb.environment().putAll(extra);
        Process p = pb.start();
        byte[] out = p.getInputStream().readAllBytes();
        if (!p.waitFor(60, TimeUnit.SECONDS)) {
            p.destroyForcibly();
            throw new IllegalStateException(String.join(" ", cmd) + ": no answer in 60 s");
        }
        String errors = Files.readString(err).trim();
        Files.delete(err);
        if (p.exitValue() != 0) {
            throw new IllegalStateException(String.join(" ", cmd) + " failed (exit "
                    + p.exitValue() + "): " + errors + new String(out, StandardCharsets.UTF_8));
        }
        return new String(out, StandardCharsets.UTF_8);
    }

    private String tryRun(List<String> cmd) {
        try {
            return run(cmd);
        } catch (IOException | IllegalStateException e) {
            return "";
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return "";
        }
    }

    private interface Check {
        boolean ok() throws IOException;
    }

    private void awaitUp(String daemon, Check up, String log)
            throws IOException, InterruptedException {
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(UP_SECONDS);
        while (!up.ok()) {
            if (System.nanoTime() > deadline) {
                throw new IllegalStateException(daemon + " did not come up in " + UP_SECONDS
                        + " s; its log ends:\n" + tail(dir.resolve(log)));
            }
            Thread.sleep(100);
        }
    }

    /**
     * Cancels every job and waits for an empty queue (running jobs survive a controller
     * shutdown), shuts the controller down, stops slurmd, slurmctld and munged (SIGKILL if
     * they linger), and removes the folder. Idempotent.
     *
     * @throws IllegalStateException naming a daemon that would not stop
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
        List<String> alive = new ArrayList<>();
        try {
            // Without a controller (or a slurm.conf) every Slurm command retries for 60 s.
            boolean controller = pid(dir.resolve("slurmctld.pid"), "slurmctld")
                    .filter(LocalSlurm::running).isPresent();
            String queue = controller ? tryRun(List.of("squeue", "-h", "-o", "%i")) : "";
            if (!queue.isBlank()) {
                tryRun(List.of("scancel", "--full", "--user=root"));
                long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(15);
                while (!tryRun(List.of("squeue", "-h", "-o", "%i")).isBlank()
                        && System.nanoTime() < deadline) {
                    Thread.sleep(200);
                }
            }
            if (controller) {
                tryRun(List.of("scontrol", "shutdown"));
            }
            stop(dir, alive);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        deleteTree(dir);
        if (!alive.isEmpty()) {
            throw new IllegalStateException("local Slurm daemons would not stop: " + alive);
        }
    }

    private void closeQuietly() {
        try {
            close();
        } catch (RuntimeException e) {
            System.err.println("local Slurm cleanup: " + e.getMessage());
        }
    }

    /**
     * Stops the daemons whose pid files are in {@code dir}: slurmd and slurmctld first (the
     * controller was asked to shut down), munged last; adds those that survive SIGKILL to
     * {@code alive}.
     */
    private static void stop(Path dir, List<String> alive) throws InterruptedException {
        for (String[] d : List.of(new String[] {"slurmd", "slurmd.pid"},
                new String[] {"slurmctld", "slurmctld.pid"},
                new String[] {"munged", "munge/munged.pid"})) {
            Optional<Long> pid = pid(dir.resolve(d[1]), d[0]);
            if (pid.isEmpty()) {
                continue;
            }
            if (d[0].equals("munged") || !gone(pid.get(), 5)) {
                signal(pid.get(), "TERM");
            }
            if (!gone(pid.get(), 5)) {
                signal(pid.get(), "KILL");
                if (!gone(pid.get(), 5)) {
                    alive.add(d[0] + " (pid " + pid.get() + ")");
                }
            }
        }
    }

    /** Returns the pid in {@code file} if that process runs {@code daemon}. */
    private static Optional<Long> pid(Path file, String daemon) {
        try {
            long pid = Long.parseLong(Files.readString(file).trim());
            String cmdline = Files.readString(Path.of("/proc", Long.toString(pid), "cmdline"))
                    .replace('\0', ' ');
            // A pid file outlives its process; a recycled pid must not be killed.
            return cmdline.contains(daemon) ? Optional.of(pid) : Optional.empty();
        } catch (IOException | NumberFormatException e) {
            return Optional.empty();
        }
    }

    /** Waits up to {@code seconds} for {@code pid} to end; a zombie counts as ended. */
    private static boolean gone(long pid, int seconds) throws InterruptedException {
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(seconds);
        while (System.nanoTime() < deadline) {
            if (!running(pid)) {
                return true;
            }
            Thread.sleep(50);
        }
        return !running(pid);
    }

    /** Tells whether {@code pid} runs: it exists and is no zombie (kill -0 says yes to one). */
    static boolean running(long pid) {
        try {
            String stat = Files.readString(Path.of("/proc", Long.toString(pid), "stat"));
            String state = stat.substring(stat.lastIndexOf(')') + 2).split(" ")[0];
            return !state.equals("Z") && !state.equals("X");
        } catch (IOException e) {
            return false;
        }
    }

    private static void signal(long pid, String signal) {
        try {
            new ProcessBuilder("kill", "-" + signal, Long.toString(pid)).start().waitFor(5,
                    TimeUnit.SECONDS);
        } catch (IOException e) {
            // Already gone: nothing to stop.
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    /** Stops the daemons of clusters whose JVM is gone (a crash, a kill -9) and their folder. */
    private static void stopLeftovers() throws InterruptedException {
        Path tmp = Path.of(System.getProperty("java.io.tmpdir"));
        Pattern ours = Pattern.compile(Pattern.quote(PREFIX) + "(\\d+)-.*");
        Predicate<Path> dead = p -> {
            Matcher m = ours.matcher(p.getFileName().toString());
            return m.matches() && ProcessHandle.of(Long.parseLong(m.group(1)))
                    .map(h -> !h.isAlive()).orElse(true);
        };
        List<Path> leftovers = new ArrayList<>();
        try (DirectoryStream<Path> s = Files.newDirectoryStream(tmp, PREFIX + "*")) {
            s.forEach(p -> {
                if (dead.test(p)) {
                    leftovers.add(p);
                }
            });
        } catch (IOException e) {
            return;
        }
        for (Path p : leftovers) {
            stop(p, new ArrayList<>());
            deleteTree(p);
        }
    }

    private static void requireRootAndPackages() throws IOException, InterruptedException {
        String how = "; the Slurm test starts a real single-node Slurm (munged, slurmctld, "
                + "slurmd) as root: run it as root (CI does), after tools/test-env/need.sh "
                + String.join(" ", COMMANDS);
        List<String> need = new ArrayList<>(List.of("bash", Path.of("..", "tools", "test-env",
                "need.sh").toString()));
        need.addAll(COMMANDS);
        Process p = new ProcessBuilder(need).redirectErrorStream(true).start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        if (p.waitFor() != 0) {
            throw new IllegalStateException("Slurm, munge or GNU parallel is missing ("
                    + tailOf(out) + ")" + how);
        }
        Process id = new ProcessBuilder("id", "-u").start();
        String uid = new String(id.getInputStream().readAllBytes(), StandardCharsets.UTF_8)
                .trim();
        id.waitFor();
        if (!uid.equals("0")) {
            throw new IllegalStateException("not root (uid " + uid + ")" + how);
        }
    }

    private static int freePort() throws IOException {
        try (ServerSocket s = new ServerSocket(0)) {
            return s.getLocalPort();
        }
    }

    /** Returns the last lines of {@code file}, or why there are none. */
    static String tail(Path file) {
        try {
            return tailOf(Files.readString(file));
        } catch (IOException e) {
            return "(no " + file.getFileName() + ": " + e.getMessage() + ")";
        }
    }

    private static String tailOf(String text) {
        List<String> lines = text.lines().toList();
        return String.join("\n", lines.subList(Math.max(0, lines.size() - 20), lines.size()));
    }

    private static void deleteTree(Path root) {
        try (Stream<Path> s = Files.walk(root)) {
            s.sorted(Comparator.reverseOrder()).forEach(p -> p.toFile().delete());
        } catch (IOException e) {
            // Nothing left to remove, or a file a daemon still held: the tmp cleaner's.
        }
    }
}
