package org.mbcap.sim.cli;

import java.io.IOException;
import java.io.InputStream;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.EnumSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.TreeSet;
import java.util.concurrent.Callable;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.function.Consumer;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.control.FleetKeyException;
import org.mbcap.log.AtomicFiles;
import org.mbcap.geo.UtmProjection;
import org.mbcap.log.JsonlEventLog;
import org.mbcap.sim.export.StateSpan;
import org.mbcap.sim.fleet.FleetBuilder;
import org.mbcap.sim.fleet.SimUav;
import org.mbcap.sim.run.Output;
import org.mbcap.sim.run.ProgressLine;
import org.mbcap.sim.run.RealTimeSimulation;
import org.mbcap.sim.run.RunMetrics;
import org.mbcap.sim.run.RunOptions;
import org.mbcap.sim.run.RunOutputs;
import org.mbcap.sim.run.Simulation;
import org.mbcap.sim.run.SimulationResult;
import org.mbcap.sim.run.ViaMavlinkOptions;
import org.mbcap.sim.run.ViaMavlinkSimulation;
import org.mbcap.sim.scenario.ControlSettings;
import org.mbcap.sim.scenario.Protocol;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.scenario.ScenarioException;
import org.mbcap.sim.scenario.ScenarioLoader;
import org.mbcap.sim.sitl.FirmwareProfile;
import org.mbcap.sim.sitl.SitlOptions;
import org.mbcap.sim.sitl.SitlProcesses;
import org.mbcap.uav.mavlink.gcs.GcsEndpoint;
import org.mbcap.uav.mavlink.gcs.LiveFleet;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code mbcap-sim run SCENARIO.json}: flies a scenario and writes its outputs. */
@Command(name = "run", mixinStandardHelpOptions = true,
        versionProvider = VersionProvider.class,
        header = "Flies a scenario (fast time, real time, or over MAVLink) and writes its "
                + "outputs.",
        description = {"Loads SCENARIO.json (see scenarios/README.md), flies it on a virtual "
                + "clock and writes run.json, metrics.json, events.jsonl and the --outputs "
                + "chosen (report.html, KMZ, GeoJSON, paths, NS-2 and BonnMotion traces, "
                + "beacon and prediction-error CSVs) to --out. Without SCENARIO.json it flies "
                + "the built-in demo and says so. The same scenario and seed give the same "
                + "results to the bit. Ctrl-C stops the run and still writes every output. "
                + "--realtime and --via-mavlink fly on the wall clock instead "
                + "(docs/via-mavlink.md).", ""})
public final class RunCommand implements Callable<Integer> {

    private static final String DEMO = "/org/mbcap/sim/scenarios/demo.json";
    /** From this fleet size writing the outputs takes long enough to say so. */
    static final int WRITING_NOTE_FROM = 200;
    /** The progress on stderr: a live line on a terminal, a few lines a minute in a file. */
    private ProgressLine progressLine;

    @Spec
    private CommandSpec spec;

    @Parameters(index = "0", arity = "0..1", paramLabel = "SCENARIO.json",
            description = "The scenario to fly.")
    private Path scenarioFile;

    @Option(names = "--demo", description = "Fly the built-in demo scenario instead.")
    private boolean demo;

    @Option(names = "--protocol", paramLabel = "mbcap-e|mbcap-i|mbcap-e+|none",
            description = "Override the scenario's protocol.")
    private String protocol;

    @Option(names = "--seed", paramLabel = "N", description = "Override the scenario's seed.")
    private Long seed;

    @Option(names = "--time-limit", paramLabel = "SECONDS",
            description = "Override the scenario's time limit.")
    private Double timeLimit;

    @Option(names = "--out", paramLabel = "DIR",
            description = "Output folder (default: mbcap-out/<scenario name>).")
    private Path out;

    @Option(names = "--realtime", description = "Fly in real time on threads and the system "
            + "clock (three threads per UAV, as on a Raspberry Pi) instead of fast time.")
    private boolean realtime;

    @Option(names = "--udp", description = "With --realtime or --via-mavlink: beacons over "
            + "real UDP broadcast on the loopback network instead of the simulated channel.")
    private boolean udp;

    @Option(names = "--udp-port", paramLabel = "PORT", description = "With --udp: the UDP "
            + "port the beacons go to (default: a free one, printed; mbcap-companion beacons "
            + "--port PORT hears them).")
    private Integer udpPort;

    @Option(names = "--via-mavlink", description = "Fly in real time the ArduSim way: each "
            + "UAV's protocol node drives its copter over MAVLink (MavlinkCopter, as the "
            + "Raspberry Pi jar does) on TCP 5760 + 10*i of an in-process SITL-style copter "
            + "booted at the UAV's start (docs/via-mavlink.md).")
    private boolean viaMavlink;

    @Option(names = "--speedup", paramLabel = "S", description = "With --via-mavlink: run the "
            + "copters, the MAVLink drivers and the protocol S times faster than the wall "
            + "clock, every period and timeout kept in vehicle time (SITL's --speedup; "
            + "default 1, real time).")
    private Double speedup;

    @Option(names = "--base-port", paramLabel = "PORT", description = "With --via-mavlink: "
            + "the first copter's TCP port (default 5760; 0 takes free ports). With "
            + "--sitl-binary, 5760 + 10*k starts the instances at -I<k>.")
    private Integer basePort;

    @Option(names = "--sitl-binary", paramLabel = "PATH", description = "Implies "
            + "--via-mavlink: start one real ArduPilot SITL process (arducopter) per UAV as "
            + "ArduSim does (-S -I<i> --model + --speedup S --defaults FILE --home ...), on TCP "
            + "5760 + 10*i, instead of the in-process copters. The binary must exist and be "
            + "executable.")
    private Path sitlBinary;

    @Option(names = "--sitl-defaults", paramLabel = "FILE", description = "With "
            + "--sitl-binary: the parameter file for arducopter --defaults (default: "
            + "copter.parm next to the binary, if there).")
    private Path sitlDefaults;

    @Option(names = "--vehicle", paramLabel = "NAME", description = "With --via-mavlink: the "
            + "in-process copters' flight controller, arducopter-3.5 (ArduCopter 3.5.7, the "
            + "paper's: armable ~41 s after the connect, MAVLink1; default) or arducopter-4 "
            + "(docs/sitl.md).")
    private String vehicle;

    @Option(names = "--boot-scale", paramLabel = "F", description = "With --via-mavlink: the "
            + "in-process copters' start-up times times F, in [0, 1]: 1 as measured (default), "
            + "0.1 ten times quicker, 0 ready at once.")
    private Double bootScale;

    @Option(names = "--startup-timeout", paramLabel = "SECONDS", description = "With "
            + "--via-mavlink: how long each UAV waits for its autopilot to be ready, and again "
            + "to arm and take off, in vehicle seconds; 0 for ever (default 120).")
    private Double startupTimeout;

    @Option(names = "--unarmable", paramLabel = "ID", description = "With --via-mavlink: "
            + "UAV ID's in-process autopilot refuses to arm for ever (\""
            + FirmwareProfile.UNARMABLE_TEXT + "\"), to try what a run does then; "
            + "repeatable.")
    private List<Long> unarmable = new ArrayList<>();

    @Option(names = "--gcs", paramLabel = "udp:HOST:PORT", description = "With --realtime or "
            + "--via-mavlink: show the whole fleet live to a ground station listening there "
            + "(QGroundControl, or MAVProxy --master=udp:HOST:PORT), one system id per UAV, "
            + "with MBCAP's neighbours as ADSB_VEHICLE and its state changes as STATUSTEXT "
            + "(docs/live-view.md); repeatable.")
    private List<String> gcs = new ArrayList<>();

    @Option(names = "--tlog", paramLabel = "DIR", description = "With --via-mavlink (or "
            + "--realtime): write each UAV's MAVLink telemetry log DIR/uav-ID.tlog, as "
            + "MAVProxy does (MAVExplorer, UAV Log Viewer, pymavlink read it).")
    private Path tlog;

    @Option(names = "--no-report", description = "Write only run.json, metrics.json and "
            + "events.jsonl (--outputs none).")
    private boolean noReport;

    @Option(names = "--outputs", paramLabel = "LIST", description = "What to write besides "
            + "run.json, metrics.json and events.jsonl: a comma-separated list of report, kmz, "
            + "geojson, paths, mobility (NS-2 and BonnMotion traces), beacons; or all, or "
            + "none. Default: report,kmz,geojson,paths,beacons; report,kmz from "
            + Output.LARGE_FLEET + " UAVs.")
    private String outputs;

    @Mixin
    private ControlOptions control;

    @Override
    public Integer call() throws IOException {
        PrintWriter err = spec.commandLine().getErr();
        PrintWriter stdout = spec.commandLine().getOut();
        Scenario scenario;
        try {
            scenario = load();
        } catch (ScenarioException e) {
            err.println("mbcap-sim: " + e.getMessage());
            err.println("The scenario format is described in scenarios/README.md.");
            return ExitCodes.BAD_INPUT;
        } catch (IllegalArgumentException e) {
            err.println("mbcap-sim: " + e.getMessage());
            return ExitCodes.USAGE;
        }
        viaMavlink |= sitlBinary != null;
        Optional<ViaMavlinkOptions> via;
        try {
            via = viaMavlinkOptions(scenario, stdout);
        } catch (IllegalArgumentException e) {
            err.println("mbcap-sim: " + e.getMessage());
            return ExitCodes.USAGE;
        }
        if (udp && !realtime && !viaMavlink) {
            err.println("mbcap-sim: --udp needs --realtime or --via-mavlink");
            return ExitCodes.USAGE;
        }
        LiveFleet.Settings liveSettings;
        try {
            liveSettings = liveSettings();
        } catch (IllegalArgumentException e) {
            err.println("mbcap-sim: " + e.getMessage());
            return ExitCodes.USAGE;
        }
        if (udpPort != null && (!udp || udpPort < 1 || udpPort > 65535)) {
            err.println("mbcap-sim: --udp-port needs --udp and a port in 1-65535: " + udpPort);
            return ExitCodes.USAGE;
        }
        Optional<ControlSettings> controlSettings;
        try {
            controlSettings = control.open(realtime, VersionProvider.version());
        } catch (ControlOptions.UsageException e) {
            err.println("mbcap-sim: " + e.getMessage());
            return ExitCodes.USAGE;
        } catch (FleetKeyException e) {
            err.println("mbcap-sim: " + e.getMessage());
            return ExitCodes.BAD_INPUT;
        } catch (IOException e) {
            err.println("mbcap-sim: " + e.getMessage());
            return ExitCodes.UNAVAILABLE;
        }
        Set<Output> chosen;
        try {
            chosen = noReport ? EnumSet.noneOf(Output.class) : outputs != null
                    ? Output.parse(outputs) : Output.defaults(scenario.randomFleet()
                            .map(f -> f.uavs()).orElse(scenario.uavs().size()));
        } catch (IllegalArgumentException e) {
            err.println("mbcap-sim: " + e.getMessage());
            return ExitCodes.USAGE;
        }
        if (noReport && outputs != null) {
            err.println("mbcap-sim: give --no-report or --outputs, not both");
            return ExitCodes.USAGE;
        }
        Path dir = out != null ? out : Path.of("mbcap-out", demo ? "demo" : scenario.name());
        Optional<String> unwritable = OutputFolder.prepare(dir);
        if (unwritable.isPresent()) {
            controlSettings.ifPresent(c -> c.socket().close());
            err.println("mbcap-sim: " + unwritable.get());
            return ExitCodes.UNAVAILABLE;
        }
        // As given, so that run.json's commandLine pastes back after "java -jar mbcap-sim.jar".
        List<String> commandLine = new ArrayList<>(spec.commandLine().getParseResult()
                .originalArgs());
        if (commandLine.isEmpty() || !commandLine.get(0).equals("run")) {
            commandLine.add(0, "run");
        }
        stdout.printf(Locale.ROOT, "mbcap-sim %s: scenario %s, protocol %s, seed %d, %s%n",
                VersionProvider.version(), scenario.name(), scenario.protocol().label(),
                scenario.seed(), scenario.randomFleet().map(f -> f.uavs() + " random UAVs")
                        .orElse(scenario.uavs().size() + " UAVs"));
        controlSettings.ifPresent(c -> stdout.println(control.describe(c)));
        MissionNotes.print(scenario, stdout);
        CollectorTip.forRun(scenario.randomFleet().map(f -> f.uavs())
                .orElse(scenario.uavs().size()), !realtime && via.isEmpty(),
                BenchFork.collector(), BenchFork.hugePagesOffered()).ifPresent(err::println);
        int beaconPort = 0;
        if (udp) {
            beaconPort = udpPort != null ? udpPort : RealTimeSimulation.freeUdpPort();
            int beacons = beaconPort;
            if (controlSettings.map(c -> c.socket().localPort() == beacons).orElse(false)) {
                controlSettings.get().socket().close();
                err.println("mbcap-sim: --udp-port " + beaconPort + " is the control port; "
                        + "beacons and the control protocol need a port each");
                return ExitCodes.USAGE;
            }
            UtmProjection plane = FleetBuilder.projection(scenario);
            stdout.printf(Locale.ROOT, "  beacons: real UDP broadcast to 127.255.255.255:%d "
                    + "(mbcap-companion beacons --port %d --zone %d%s hears them)%n",
                    beaconPort, beaconPort, plane.zone(), plane.north() ? "N" : "S");
        }
        stdout.flush();
        RunOutputs.writeManifest(scenario, VersionProvider.version(), commandLine, dir);

        AtomicBoolean interrupted = new AtomicBoolean();
        CountDownLatch written = new CountDownLatch(1);
        Thread hook = new Thread(() -> {
            interrupted.set(true);
            try {
                // Let the main thread stop the run and write its outputs before the JVM goes.
                written.await(60, TimeUnit.SECONDS);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }, "mbcap-sim-shutdown");
        Runtime.getRuntime().addShutdownHook(hook);
        // Written under a temporary name and renamed once complete (issue 23): a full disk
        // or a crash leaves events.jsonl.part, never a cut events.jsonl.
        Path eventsFile = dir.resolve("events.jsonl");
        try (JsonlEventLog events = JsonlEventLog.create(AtomicFiles.temporary(eventsFile), 0,
                JsonlEventLog.Flush.BUFFERED)) {
            int trackEvery = scenario.randomFleet().map(f -> f.uavs() > 50 ? 4 : 1).orElse(1);
            boolean beacons = scenario.randomFleet().map(f -> f.uavs() <= 10).orElse(true);
            RunOptions options = new RunOptions(trackEvery, beacons, Optional.of(events),
                    Optional.of(this::progress), interrupted::get);
            SimulationResult result;
            LiveFleet live;
            try {
                live = LiveFleet.open(liveSettings, l -> err.println("mbcap-sim: " + l));
            } catch (IOException e) {
                err.println("mbcap-sim: --gcs: " + e.getMessage());
                return ExitCodes.UNAVAILABLE;
            }
            if (live.enabled()) {
                stdout.println("  live: " + live.describe());
                stdout.flush();
            }
            try (live) {
                if (via.isPresent()) {
                    ViaMavlinkSimulation run = new ViaMavlinkSimulation(scenario, options, udp,
                            beaconPort, via.get()).showTo(live);
                    try {
                        result = run.run();
                    } catch (IOException e) {
                        err.println("\rmbcap-sim: --via-mavlink: " + e.getMessage());
                        return ExitCodes.UNAVAILABLE;
                    }
                    run.linkReports().forEach(l -> stdout.println("  " + l));
                } else if (realtime) {
                    result = new RealTimeSimulation(scenario, options, udp, beaconPort,
                            controlSettings).showTo(live).run();
                } else {
                    result = new Simulation(scenario, options).run();
                }
            }
            events.close();
            AtomicFiles.commit(eventsFile);
            endProgress(dir, !chosen.isEmpty() && result.uavs().size() >= WRITING_NOTE_FROM,
                    chosen);
            RunMetrics metrics;
            try {
                metrics = chosen.isEmpty()
                        ? RunOutputs.writeMetricsOnly(result, VersionProvider.version(),
                                commandLine, dir)
                        : RunOutputs.write(result, VersionProvider.version(), commandLine, dir,
                                chosen);
            } catch (IOException e) {
                err.println("mbcap-sim: cannot write the outputs: " + e.getMessage()
                        + "; the others are in " + dir + " (free the path, or give --out)");
                return ExitCodes.UNAVAILABLE;
            }
            summarise(result, metrics, dir, stdout, chosen.contains(Output.REPORT));
            if (result.interrupted()) {
                return ExitCodes.INTERRUPTED;
            }
            return result.failures().isEmpty() ? ExitCodes.OK : ExitCodes.UAV_NOT_FLOWN;
        } finally {
            written.countDown();
            if (!interrupted.get()) {
                try {
                    Runtime.getRuntime().removeShutdownHook(hook);
                } catch (IllegalStateException shuttingDown) {
                    // The JVM is already exiting; the hook is released by the latch.
                }
            }
        }
    }

    /** Checks --gcs and --tlog: real-time runs only, endpoints that parse. */
    private LiveFleet.Settings liveSettings() {
        if ((!gcs.isEmpty() || tlog != null) && !realtime && !viaMavlink) {
            throw new IllegalArgumentException("--gcs and --tlog need --realtime or "
                    + "--via-mavlink (a fast-time run is over before a ground station sees it)");
        }
        List<GcsEndpoint> endpoints = new ArrayList<>();
        for (String g : gcs) {
            endpoints.add(GcsEndpoint.parse(g));
        }
        return new LiveFleet.Settings(endpoints, Optional.ofNullable(tlog), "");
    }

    /**
     * Checks the --via-mavlink options before anything runs: one-line errors for a missing or
     * non-executable --sitl-binary, options without --via-mavlink, a scenario it cannot fly.
     */
    private Optional<ViaMavlinkOptions> viaMavlinkOptions(Scenario scenario, PrintWriter stdout) {
        boolean inProcessOnly = vehicle != null || bootScale != null || !unarmable.isEmpty();
        if (!viaMavlink) {
            if (speedup != null || basePort != null || sitlDefaults != null
                    || startupTimeout != null || inProcessOnly) {
                throw new IllegalArgumentException("--speedup, --base-port, --sitl-defaults, "
                        + "--vehicle, --boot-scale, --startup-timeout and --unarmable need "
                        + "--via-mavlink");
            }
            return Optional.empty();
        }
        if (sitlBinary != null && inProcessOnly) {
            throw new IllegalArgumentException("--vehicle, --boot-scale and --unarmable are the "
                    + "in-process copters'; a --sitl-binary is what it is");
        }
        if (realtime) {
            throw new IllegalArgumentException("give --via-mavlink or --realtime, not both "
                    + "(--via-mavlink runs in real time)");
        }
        if (sitlBinary != null) {
            SitlProcesses.check(sitlBinary);
            if (basePort != null) {
                SitlProcesses.firstInstance(basePort);
            }
        } else if (sitlDefaults != null) {
            throw new IllegalArgumentException("--sitl-defaults needs --sitl-binary");
        }
        Optional<Path> defaults = Optional.ofNullable(sitlDefaults);
        if (sitlDefaults != null && !Files.isRegularFile(sitlDefaults)) {
            throw new IllegalArgumentException("--sitl-defaults " + sitlDefaults
                    + ": no such file");
        }
        if (sitlBinary != null && defaults.isEmpty()) {
            Path parm = sitlBinary.toAbsolutePath().resolveSibling("copter.parm");
            defaults = Files.isRegularFile(parm) ? Optional.of(parm) : Optional.empty();
        }
        ViaMavlinkSimulation.homes(scenario);
        int port = basePort == null ? SitlOptions.SITL_BASE_PORT : basePort;
        if (port != 0 && (port < 1 || port + 10L * (scenario.uavs().size() - 1) > 65_535)) {
            throw new IllegalArgumentException("--base-port " + port + " leaves no room for "
                    + scenario.uavs().size() + " copters 10 ports apart");
        }
        double s = speedup == null ? 1 : speedup;
        Path dir = out != null ? out : Path.of("mbcap-out", demo ? "demo" : scenario.name());
        Consumer<String> log = line -> {
            synchronized (stdout) {
                stdout.println("  " + line);
                stdout.flush();
            }
        };
        stdout.printf(Locale.ROOT, "--via-mavlink runs in real time%s: %s%n", s == 1 ? ""
                : String.format(Locale.ROOT, " sped up %sx (--speedup)", s), sitlBinary == null
                ? "in-process SITL-style copters (" + (vehicle == null
                        ? FirmwareProfile.defaults().id() : vehicle.trim()) + ")"
                : "arducopter processes from " + sitlBinary);
        FirmwareProfile firmware = vehicle == null ? FirmwareProfile.defaults()
                : FirmwareProfile.byName(vehicle);
        ViaMavlinkOptions options = new ViaMavlinkOptions(s, port,
                Optional.ofNullable(sitlBinary), defaults, dir.resolve("sitl"), log)
                .withFirmware(firmware, bootScale == null ? 1 : bootScale);
        if (startupTimeout != null) {
            options = options.withStartupTimeout(startupTimeout);
        }
        Set<Long> ids = new TreeSet<>();
        for (long id : unarmable) {
            if (scenario.uavs().stream().noneMatch(u -> u.id() == id)) {
                throw new IllegalArgumentException("--unarmable " + id + ": the scenario has no "
                        + "UAV with that id");
            }
            ids.add(id);
        }
        return Optional.of(options.withUnarmable(ids));
    }

    private Scenario load() throws ScenarioException, IOException {
        Scenario s;
        if (demo || scenarioFile == null) {
            if (scenarioFile != null) {
                throw new IllegalArgumentException("give a SCENARIO.json or --demo, not both");
            }
            if (!demo) {
                spec.commandLine().getErr().println("mbcap-sim: no SCENARIO.json given: flying"
                        + " the built-in demo (two UAVs face to face, --demo); give a scenario"
                        + " file to fly your own (scenarios/README.md)");
            }
            try (InputStream in = RunCommand.class.getResourceAsStream(DEMO)) {
                if (in == null) {
                    throw new IllegalStateException("the demo scenario is missing from the jar");
                }
                s = ScenarioLoader.parse(Path.of("built-in demo"), new String(in.readAllBytes(),
                        StandardCharsets.UTF_8));
            }
            demo = true;
        } else {
            s = ScenarioLoader.load(scenarioFile);
        }
        if (protocol != null) {
            s = s.withProtocol(Protocol.parse(protocol).orElseThrow(() ->
                    new IllegalArgumentException("--protocol must be mbcap-e, mbcap-i or "
                            + "none, was " + protocol)));
        }
        if (seed != null) {
            s = s.withSeed(seed);
        }
        if (timeLimit != null) {
            if (!(timeLimit > 0)) {
                throw new IllegalArgumentException("--time-limit must be > 0 s");
            }
            s = s.withTimeLimit(timeLimit);
        }
        return s;
    }

    /**
     * Ends the progress line, if one was shown, so it stays readable above the summary, and
     * says where the outputs go when writing them takes a while (a few seconds at 1000 UAVs),
     * rather than leaving the last progress line standing still.
     */
    private void endProgress(Path dir, boolean writingTakesAWhile, Set<Output> written) {
        PrintWriter err = spec.commandLine().getErr();
        progressLine().end();
        if (writingTakesAWhile) {
            StringBuilder what = new StringBuilder();
            for (Output o : written) {
                what.append(what.length() == 0 ? "" : ", ").append(o.key());
            }
            err.println("  writing " + what + " to " + dir + " ...");
        }
        err.flush();
    }

    private synchronized ProgressLine progressLine() {
        if (progressLine == null) {
            progressLine = ProgressLine.on(spec.commandLine().getErr());
        }
        return progressLine;
    }

    private void progress(double sim, double limit, double factor, long soft, long hard,
            int flying) {
        if (sim == 0 && flying == 0 && control.waitsForStart()) {
            progressLine().show("  waiting for the companion's start (mbcap-companion start"
                    + " --all); the time limit counts from it");
            return;
        }
        progressLine().show(String.format(Locale.ROOT, "  t = %7.0f s of %.0f s  %6.0fx real "
                + "time  %d UAV%s flying  collisions %d soft / %d hard", sim, limit, factor,
                flying, flying == 1 ? "" : "s", soft, hard));
    }

    /** Describes a UAV's protocol states: the sequence if short, counts if long. */
    private static String describe(SimUav u) {
        List<StateSpan> spans = u.states();
        if (u.node().isEmpty()) {
            return "no protocol";
        }
        if (spans.size() <= 6) {
            StringBuilder b = new StringBuilder();
            for (StateSpan span : spans) {
                b.append(b.length() == 0 ? "" : " > ").append(span.state().label());
            }
            return b.length() == 0 ? "never left Normal" : b.toString();
        }
        long stops = spans.stream().filter(x -> x.state() == ProtocolState.STAND_STILL).count();
        long aside = spans.stream().filter(x -> x.state() == ProtocolState.MOVING_ASIDE).count();
        long over = spans.stream().filter(x -> x.state() == ProtocolState.OVERTAKING).count();
        return String.format(Locale.ROOT, "%d stops: %d moved aside, %d overtook%s", stops,
                aside, over, u.emergencyLanded() ? ", emergency landing" : "");
    }

    /** Says what speed-up the autopilots kept, and warns when they lagged (issue 17 §3). */
    static String pace(SimulationResult.Pace p) {
        if (Double.isNaN(p.achieved())) {
            return String.format(Locale.ROOT, "Speed-up: asked %s; no autopilot clock was "
                    + "heard (SYSTEM_TIME)", trim(p.asked()));
        }
        StringBuilder each = new StringBuilder();
        for (Map.Entry<Long, Double> e : p.perUav().entrySet()) {
            each.append(each.length() == 0 ? "" : ", ").append(String.format(Locale.ROOT,
                    "UAV %d %.2fx", e.getKey(), e.getValue()));
        }
        String line = String.format(Locale.ROOT, "Speed-up: asked %sx, the autopilots' clocks "
                + "ran %.2fx (%s)", trim(p.asked()), p.achieved(), each);
        if (p.lagging()) {
            line += String.format(Locale.ROOT, "%nWARNING: the autopilots ran %.0f %% behind the "
                    + "%sx asked; %s", 100 * (1 - p.achieved() / p.asked()), trim(p.asked()),
                    p.followed() ? "the run kept their time (try a lower --speedup)"
                            : "this machine cannot keep up (try a lower --speedup)");
        }
        return line;
    }

    private static String trim(double v) {
        return v == Math.rint(v) ? Long.toString((long) v) : Double.toString(v);
    }

    private void summarise(SimulationResult r, RunMetrics m, Path dir, PrintWriter out,
            boolean report) {
        RunMetrics.Fleet f = m.fleet();
        Map<Long, String> failed = r.failures();
        out.printf(Locale.ROOT, "%s after %.1f s simulated in %.2f s wall time (%.0fx real "
                + "time).%n", r.interrupted() ? "Interrupted" : r.allFinished()
                        ? "All UAVs finished" : !failed.isEmpty() ? (failed.size() == 1
                                ? "UAV " : "UAVs ") + String.join(", ", failed.keySet().stream()
                                        .map(String::valueOf).toList()) + " could not fly; "
                                + "ended" : r.simulatedSeconds() < r.scenario().timeLimit()
                                ? "All UAVs on the ground" : "Time limit reached",
                r.simulatedSeconds(),
                r.wallSeconds(), r.realTimeFactor());
        int shown = 0;
        for (SimUav u : r.uavs()) {
            if (shown++ == 10) {
                out.println("  ... " + (r.uavs().size() - 10) + " more UAVs in metrics.json");
                break;
            }
            Optional<String> why = u.failure();
            if (why.isPresent()) {
                out.printf(Locale.ROOT, "  UAV %d: COULD NOT FLY: %s%n", u.id(), why.get());
                continue;
            }
            out.printf(Locale.ROOT, "  UAV %d: %s; %s%n", u.id(), Double.isNaN(u.finishedAt())
                    ? "did not finish" : String.format(Locale.ROOT, "finished in %.1f s",
                            u.finishedAt() - u.takeoffAt()), describe(u));
        }
        r.pace().ifPresent(p -> out.println(pace(p)));
        out.printf(Locale.ROOT, "Collisions: %d soft (< 5 m), %d hard (< 4 m)%s; minimum "
                + "separation %s; risks detected %d; deadlocks %d avoided, %d failed.%n",
                f.softCollisions(), f.hardCollisions(), RunOutputs.withoutLanding(f),
                f.minSeparation() == null ? "n/a"
                        : String.format(Locale.ROOT, "%.2f m", f.minSeparation()),
                f.risksDetected(), f.deadlocksSolved(), f.deadlocksFailed());
        out.println("Outputs in " + dir.toAbsolutePath().normalize() + (report
                ? " (open report.html)" : ""));
        out.flush();
    }
}
