package org.mbcap.uav;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.time.LocalDateTime;
import java.time.format.DateTimeFormatter;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.mbcap.log.OneLineLogs;
import org.mbcap.mission.Mission;
import org.mbcap.mission.MissionFiles;
import org.mbcap.mission.MissionReadOptions;
import org.mbcap.mission.MissionFormatException;
import org.mbcap.protocol.MbcapParams;
import org.mbcap.uav.mavlink.LinkSpec;
import org.mbcap.uav.mavlink.LinkSpecParser;
import org.mbcap.uav.mavlink.gcs.GcsEndpoint;
import org.mbcap.uav.mavlink.gcs.LiveFleet;
import org.mbcap.control.FleetKey;
import org.mbcap.control.FleetKeyException;
import picocli.CommandLine;
import picocli.CommandLine.ArgGroup;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * {@code java -jar mbcap-uav.jar}: flies one mission on a real UAV under MBCAP, the Raspberry
 * Pi wired to the flight controller (docs/deploy-raspberry-pi.md). Every argument is checked
 * before anything is opened, and a bad one fails with one line naming it.
 */
@Command(name = "mbcap-uav", mixinStandardHelpOptions = true,
        versionProvider = UavMain.Version.class,
        header = "Flies a mission on a real UAV under MBCAP, driving its flight controller "
                + "over MAVLink and beaconing over UDP broadcast.",
        description = {"Connects to the flight controller (--fc), waits for its heartbeat, home "
                + "and GPS fix, checks that the copter is disarmed on the ground and the "
                + "mission starts near its home, uploads the mission, starts the protocol and, "
                + "once started (--autostart), waits for the autopilot to say it can fly "
                + "(retrying a refused arm every 2 s, showing its PreArm reason), switches to "
                + "GUIDED, arms, takes off and flies the mission in AUTO at the planned speed "
                + "until it has landed and disarmed. Logs (run.json, events.jsonl, path.csv) "
                + "are synced every second. SIGINT/SIGTERM stop it cleanly; in the air the "
                + "flight controller goes on with its mission.", ""})
public final class UavMain implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Option(names = "--fc", required = true, paramLabel = "LINK",
            description = "The flight controller: " + LinkSpecParser.FORMS + ".")
    private String fc;

    @Option(names = "--mission", required = true, paramLabel = "FILE",
            description = "The mission: .waypoints/.txt (QGC WPL 110), .plan or .kml.")
    private Path mission;

    @ArgGroup(exclusive = true)
    private BeaconChoice beacon;

    /** --iface and --broadcast exclude each other. */
    static final class BeaconChoice {
        @Option(names = "--iface", paramLabel = "NAME", description = "Broadcast beacons on "
                + "this interface's broadcast address, port 14650 (e.g. wlan0).")
        String iface;

        @Option(names = "--broadcast", paramLabel = "ADDRESS[:PORT]",
                description = "Broadcast beacons to this address (default 192.168.1.255:14650).")
        String broadcast;
    }

    @Option(names = "--id", defaultValue = "auto", paramLabel = "auto|N",
            description = "The UAV id; auto (default) takes the largest MAC address of the up "
                    + "interfaces. Higher ids have priority.")
    private String id;

    @Option(names = "--protocol", defaultValue = "mbcap-e", paramLabel = "mbcap-e|mbcap-i|mbcap-e+",
            description = "The protocol preset (default mbcap-e).")
    private String protocol;

    @Option(names = "--log", paramLabel = "DIR",
            description = "The log folder (default mbcap-logs/<date-time>); one that holds an "
                    + "earlier flight is never overwritten: this flight goes to DIR-2 (-3, ...). "
                    + "What the UAV must remember between flights (docs/security.md) is kept "
                    + "beside it, in DIR's parent folder.")
    private Path log;

    @Option(names = "--gcs", paramLabel = "udp:HOST:PORT", description = "Forward the "
            + "autopilot's MAVLink to a ground station listening there (QGroundControl on "
            + "14550, or MAVProxy --master=udp:HOST:PORT), with the neighbours MBCAP hears as "
            + "ADSB_VEHICLE and its state changes as STATUSTEXT; it may read parameters, not "
            + "command (docs/live-view.md); repeatable.")
    private List<String> gcs = new ArrayList<>();

    @Option(names = "--tlog", paramLabel = "DIR", description = "Write the autopilot link's "
            + "MAVLink telemetry log, both ways and with MBCAP's messages, to "
            + "DIR/uav-ID-<date-time>.tlog (MAVProxy's format: MAVExplorer, UAV Log Viewer, "
            + "pymavlink read it).")
    private Path tlog;

    @Option(names = "--config", paramLabel = "uav.json",
            description = "Further settings (see docs/deploy-raspberry-pi.md).")
    private Path config;

    @Option(names = "--autostart", description = "Take off as soon as the set-up is done. "
            + "Without it the UAV waits, beaconing on the ground, for a start command.")
    private boolean autostart;

    @Mixin
    private FleetKeyOptions keys;

    @Option(names = "--require-auth", description = "Accepted for old command lines: with "
            + "--fleet-key, signed beacons are required by default (docs/security.md).")
    private boolean requireAuth;

    @Option(names = "--control-port", paramLabel = "PORT", defaultValue = "14655",
            description = "UDP port of the control protocol, 1-65535 and not the beacon port "
                    + "(default ${DEFAULT-VALUE}).")
    private int controlPort;

    @Option(names = "--startup-timeout", paramLabel = "SECONDS", description = "How long to "
            + "wait for the flight controller to be ready, and again, once started, for it to "
            + "arm and take off, in seconds of its own clock; 0 waits for ever (default: "
            + "uav.json's startupTimeout, else 120).")
    private Double startupTimeout;

    @Option(names = "--force", description = "Fly a mission whose first waypoint is farther "
            + "from the flight controller's home than maxHomeDistance (default 1 km). An "
            + "armed or flying copter is refused all the same.")
    private boolean force;

    /** Runs the command line and exits with its code; out of memory, it exits at once. */
    public static void main(String[] args) {
        HeapGuard.install(System.err);
        OneLineLogs.install();
        System.exit(commandLine().execute(args));
    }

    /** Returns the command line, for in-process tests (picocli's setOut / execute). */
    public static CommandLine commandLine() {
        CommandLine cmd = new CommandLine(new UavMain());
        ExitCodes.describe(cmd);
        cmd.setParameterExceptionHandler((e, args) -> {
            e.getCommandLine().getErr().println("mbcap-uav: " + e.getMessage()
                    + " (see --help)");
            return ExitCodes.USAGE;
        });
        cmd.setExecutionExceptionHandler((e, c, parsed) -> {
            c.getErr().println("mbcap-uav: internal error: " + e);
            e.printStackTrace(c.getErr());
            return ExitCodes.INTERNAL;
        });
        return cmd;
    }

    /** Returns the version from the jar's manifest, or "dev". */
    public static String version() {
        String v = UavMain.class.getPackage().getImplementationVersion();
        return v == null ? "dev" : v;
    }

    @Override
    public Integer call() {
        PrintWriter err = spec.commandLine().getErr();
        LinkSpec link;
        BeaconTarget target;
        LiveFleet.Settings live;
        long uavId;
        String idSource;
        MbcapParams params;
        try {
            link = LinkSpecParser.parse(fc);
            target = beaconTarget();
            params = MbcapParams.preset(protocol.trim());
            idSource = "auto".equalsIgnoreCase(id.trim()) ? "mac" : "option";
            uavId = idSource.equals("mac") ? UavIds.fromNetworkInterfaces() : parseId(id);
            List<GcsEndpoint> endpoints = new ArrayList<>();
            for (String g : gcs) {
                endpoints.add(GcsEndpoint.parse(g));
            }
            live = new LiveFleet.Settings(endpoints, Optional.ofNullable(tlog), "-"
                    + LocalDateTime.now().format(DateTimeFormatter.ofPattern("yyyyMMdd-HHmmss",
                            Locale.ROOT)));
        } catch (IllegalArgumentException | IllegalStateException e) {
            err.println("mbcap-uav: " + (e.getMessage().startsWith("unknown preset")
                    ? "--protocol: " + e.getMessage() : e.getMessage()));
            return ExitCodes.USAGE;
        }
        if (keys.missing().isPresent()) {
            err.println("mbcap-uav: no fleet key: give " + keys.missing().get());
            return ExitCodes.USAGE;
        }
        if (requireAuth && !keys.hasKey()) {
            err.println("mbcap-uav: --require-auth needs --fleet-key");
            return ExitCodes.USAGE;
        }
        if (requireAuth && keys.insecure()) {
            err.println("mbcap-uav: give --require-auth or --insecure, not both");
            return ExitCodes.USAGE;
        }
        if (controlPort < 1 || controlPort > 65535) {
            err.println("mbcap-uav: --control-port " + controlPort + ": expected a UDP port "
                    + "1-65535");
            return ExitCodes.USAGE;
        }
        if (controlPort == target.port()) {
            err.println("mbcap-uav: --control-port " + controlPort + " is the beacon port; "
                    + "the control protocol needs its own (default 14655)");
            return ExitCodes.USAGE;
        }
        Optional<FleetKey> key;
        try {
            key = keys.read();
        } catch (FleetKeyException e) {
            err.println("mbcap-uav: --fleet-key " + e.getMessage());
            return ExitCodes.BAD_INPUT;
        }
        Mission read;
        UavConfig settings;
        try {
            settings = config == null ? UavConfig.DEFAULTS : UavConfig.load(config);
            params = settings.params(params);
            // The jar always takes off in GUIDED; a mission without a take-off item needs the
            // altitude for it, asked for with takeoffAltitude (else refused, as ArduCopter).
            read = MissionFiles.read(mission, MissionReadOptions.DEFAULTS
                    .withGuidedTakeoff(settings.takeoffAltitude().isPresent()));
            Optional<String> unfit = MissionChecks.check(read);
            if (unfit.isPresent()) {
                err.println("mbcap-uav: --mission " + mission + ": " + unfit.get());
                return ExitCodes.BAD_INPUT;
            }
        } catch (MissionFormatException e) {
            err.println("mbcap-uav: --mission " + e.getMessage());
            return ExitCodes.BAD_INPUT;
        } catch (IllegalArgumentException e) {
            err.println("mbcap-uav: --config " + e.getMessage());
            return ExitCodes.BAD_INPUT;
        }
        for (String warning : read.warnings()) {
            spec.commandLine().getOut().println("mbcap-uav: warning: " + warning);
        }
        if (startupTimeout != null) {
            if (!(startupTimeout >= 0) || startupTimeout.isInfinite()) {
                err.println("mbcap-uav: --startup-timeout must be a number of seconds >= 0 "
                        + "(0 for ever): " + startupTimeout);
                return ExitCodes.USAGE;
            }
            settings = settings.withStartupTimeout(startupTimeout);
        }
        Path dir;
        try {
            dir = FlightFolder.claim(log != null ? log : Path.of("mbcap-logs",
                    LocalDateTime.now().format(DateTimeFormatter.ofPattern("yyyyMMdd-HHmmss",
                            Locale.ROOT))));
        } catch (IllegalArgumentException e) {
            err.println("mbcap-uav: " + e.getMessage());
            return ExitCodes.USAGE;
        }
        List<String> args = new ArrayList<>(spec.commandLine().getParseResult().originalArgs());
        Deployment deployment = new Deployment(new DeploymentSettings(link, mission, read,
                target, uavId, idSource, params, dir, settings, autostart, args, key,
                key.isPresent() && !keys.insecure(), controlPort, force, live),
                spec.commandLine().getOut());
        Thread hook = new Thread(() -> stopAndWait(deployment), "mbcap-uav-stop");
        Runtime.getRuntime().addShutdownHook(hook);
        int code = deployment.run();
        try {
            Runtime.getRuntime().removeShutdownHook(hook);
        } catch (IllegalStateException shuttingDown) {
            // The JVM is exiting on a signal; the hook is running or ran.
        }
        return code;
    }

    /** On SIGINT/SIGTERM: ends the flight's waits and lets it sync and close the logs. */
    private static void stopAndWait(Deployment deployment) {
        deployment.requestStop("a signal (SIGINT/SIGTERM)");
        long deadline = System.nanoTime() + 10_000_000_000L;
        while (!deployment.finished() && System.nanoTime() < deadline) {
            try {
                Thread.sleep(20);
            } catch (InterruptedException e) {
                return;
            }
        }
    }

    private BeaconTarget beaconTarget() {
        if (beacon != null && beacon.iface != null) {
            return BeaconTarget.ofInterface(beacon.iface);
        }
        if (beacon != null && beacon.broadcast != null) {
            return BeaconTarget.parse(beacon.broadcast);
        }
        return BeaconTarget.defaults();
    }

    private static long parseId(String text) {
        try {
            long v = Long.parseLong(text.trim());
            if (v > 0) {
                return v;
            }
        } catch (NumberFormatException e) {
            // reported below
        }
        throw new IllegalArgumentException("--id '" + text + "': expected auto or a positive "
                + "whole number");
    }

    /** Reads the version from the jar's manifest (Implementation-Version). */
    static final class Version implements CommandLine.IVersionProvider {
        @Override
        public String[] getVersion() {
            return new String[] {"mbcap-uav " + version(),
                "Java " + System.getProperty("java.version")};
        }
    }
}
