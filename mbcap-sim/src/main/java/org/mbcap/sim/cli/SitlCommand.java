package org.mbcap.sim.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.net.InetAddress;
import java.net.UnknownHostException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.TreeSet;
import java.util.concurrent.Callable;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.mbcap.runtime.Clock;
import org.mbcap.sim.sitl.BootTimeline;
import org.mbcap.sim.sitl.FirmwareProfile;
import org.mbcap.sim.sitl.HomeLocation;
import org.mbcap.sim.sitl.ParameterFile;
import org.mbcap.sim.sitl.SitlOptions;
import org.mbcap.sim.sitl.SitlServer;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * {@code mbcap-sim sitl}: serves virtual copters behind MAVLink on SITL's port layout, for a
 * ground station, pymavlink or {@code MavlinkCopter} (docs/sitl.md).
 */
@Command(name = "sitl", mixinStandardHelpOptions = true,
        versionProvider = VersionProvider.class,
        header = "Serves virtual copters over MAVLink, the way ArduPilot SITL does.",
        description = {"Copter i (from 0) listens on TCP port BASE + 10*i as sysid i+1, "
                + "compid 1, and answers as ArduCopter 3.5.7 (--vehicle arducopter-3.5, the "
                + "default: MAVLink1) or 4.x (--vehicle arducopter-4: MAVLink2): heartbeat at "
                + "1 Hz, telemetry once requested, commands, modes, missions, parameters. Like "
                + "SITL, a copter boots when its first client connects, and starts up as the "
                + "real one does: armable after about 41 s, arming refused with PreArm texts "
                + "until then (--boot-scale 0.1 is ten times quicker, 0 ready at once). Runs "
                + "until Ctrl-C, or for --duration seconds. See docs/sitl.md.", ""})
public final class SitlCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Option(names = "--count", paramLabel = "N", defaultValue = "1",
            description = "How many copters, 1..254 (default: ${DEFAULT-VALUE}).")
    private int count;

    @Option(names = "--home", paramLabel = "LAT,LON,ALT,HEADING",
            description = "Where the copters boot (altitude above sea level, heading in "
                    + "degrees); once for all, or once per copter. Default: SITL's CMAC, "
                    + "-35.363261,149.165230,584,353.")
    private List<String> homes = new ArrayList<>();

    @Option(names = "--spacing", paramLabel = "METRES", defaultValue = "0",
            description = "With one --home, place copter i that many metres times i east of "
                    + "it (default: ${DEFAULT-VALUE}: all on the home, as SITL).")
    private double spacing;

    @Option(names = "--speedup", paramLabel = "X", defaultValue = "1",
            description = "Run the vehicles' clock X times faster than the wall, like SITL's "
                    + "--speedup; rates and timeouts are in vehicle time (default: "
                    + "${DEFAULT-VALUE}).")
    private double speedup;

    @Option(names = "--base-port", paramLabel = "PORT", defaultValue = "5760",
            description = "Port of the first copter; the others follow 10 apart; 0 picks free "
                    + "ports (default: ${DEFAULT-VALUE}).")
    private int basePort;

    @Option(names = "--bind", paramLabel = "ADDRESS", defaultValue = "127.0.0.1",
            description = "Address to listen on; 0.0.0.0 for every interface (default: "
                    + "${DEFAULT-VALUE}).")
    private String bind;

    @Option(names = "--vehicle", paramLabel = "NAME", defaultValue = "arducopter-3.5",
            description = "The flight controller's behaviour: arducopter-3.5 (ArduCopter "
                    + "3.5.7, the paper's; default) or arducopter-4 (start-up, MAVLink version, "
                    + "acks and speed rules as measured, docs/sitl.md).")
    private String vehicle;

    @Option(names = "--boot-scale", paramLabel = "F", defaultValue = "1",
            description = "Every start-up time times F, in [0, 1]: 1 as measured (armable "
                    + "after about 41 s), 0.1 ten times quicker, 0 ready at once (default: "
                    + "${DEFAULT-VALUE}).")
    private double bootScale;

    @Option(names = "--unarmable", paramLabel = "N", description = "Copter N (from 1) refuses "
            + "to arm for ever (\"" + FirmwareProfile.UNARMABLE_TEXT + "\"), to try what a "
            + "client does then; repeatable.")
    private List<Integer> unarmable = new ArrayList<>();

    @Option(names = "--duration", paramLabel = "SECONDS",
            description = "Stop after this many wall-clock seconds (default: run until "
                    + "Ctrl-C).")
    private Double duration;

    @Option(names = "--tlog", paramLabel = "DIR", description = "Write each copter's MAVLink "
            + "telemetry log, DIR/copter-SYSID.tlog: every frame sent and received, as "
            + "MAVProxy writes them (MAVExplorer, UAV Log Viewer and pymavlink read them).")
    private Path tlogDir;

    @Option(names = "--defaults", paramLabel = "FILE", description = "Set the parameters of "
            + "FILE on every copter at boot, as ArduPilot's SITL --defaults: NAME VALUE lines "
            + "(ArduPilot, MAVProxy), NAME,VALUE (Mission Planner) or QGroundControl's format; "
            + "names the copter does not know are stored.")
    private Path defaultsFile;

    @Override
    public Integer call() throws InterruptedException {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        SitlOptions options;
        try {
            options = options(err);
        } catch (IllegalArgumentException e) {
            err.println("mbcap-sim sitl: " + e.getMessage());
            err.flush();
            return ExitCodes.USAGE;
        }
        Map<String, Float> defaults = Map.of();
        if (defaultsFile != null) {
            try {
                defaults = ParameterFile.read(defaultsFile);
            } catch (IOException e) {
                err.println("mbcap-sim sitl: cannot read --defaults " + defaultsFile + ": "
                        + e.getMessage());
                err.flush();
                return ExitCodes.BAD_INPUT;
            } catch (IllegalArgumentException e) {
                err.println("mbcap-sim sitl: " + e.getMessage());
                err.flush();
                return ExitCodes.BAD_INPUT;
            }
        }
        SitlServer server;
        try {
            server = SitlServer.start(options, Clock.system());
        } catch (IOException e) {
            err.println("mbcap-sim sitl: " + e.getMessage());
            err.flush();
            return ExitCodes.UNAVAILABLE;
        }
        CountDownLatch stopped = new CountDownLatch(1);
        Thread hook = new Thread(() -> {
            server.close();
            stopped.countDown();
        }, "mbcap-sim-sitl-shutdown");
        Runtime.getRuntime().addShutdownHook(hook);
        BootTimeline boot = options.bootTimeline();
        out.printf(Locale.ROOT, "mbcap-sim %s sitl: %d virtual cop%s, speedup %s, %s (%s), "
                + "armable %s after its first connection%n", VersionProvider.version(),
                server.count(), server.count() == 1 ? "ter" : "ters", trim(speedup),
                options.firmware().id(), options.firmware().mavlink1() ? "MAVLink1" : "MAVLink2",
                boot.armable() == 0 ? "at once" : String.format(Locale.ROOT, "%.1f s",
                        boot.armable()));
        for (int i = 0; i < server.count(); i++) {
            out.printf(Locale.ROOT, "copter %d: tcp:%s:%d sysid %d compid 1 home %s%n", i + 1,
                    options.bind().getHostAddress(), server.port(i), i + 1,
                    server.copter(i).home());
        }
        if (defaultsFile != null) {
            List<String> refused = new ArrayList<>();
            for (int i = 0; i < server.count(); i++) {
                for (Map.Entry<String, Float> p : defaults.entrySet()) {
                    Optional<String> why = server.copter(i).loadParameter(p.getKey(),
                            p.getValue());
                    if (i == 0) {
                        why.ifPresent(refused::add);
                    }
                }
            }
            out.printf(Locale.ROOT, "defaults: %d parameters from %s%s%n", defaults.size(),
                    defaultsFile, refused.isEmpty() ? "" : ", refused: " + String.join("; ",
                            refused));
        }
        out.println(duration == null ? "Serving; Ctrl-C stops." : "Serving for "
                + trim(duration) + " s.");
        out.flush();
        if (duration == null) {
            stopped.await();
            return ExitCodes.INTERRUPTED;
        }
        boolean signalled = stopped.await(Math.round(duration * 1000), TimeUnit.MILLISECONDS);
        if (!signalled) {
            try {
                Runtime.getRuntime().removeShutdownHook(hook);
            } catch (IllegalStateException shuttingDown) {
                // The JVM is exiting already; the hook closes the server.
            }
            server.close();
        }
        out.println("Stopped.");
        out.flush();
        return signalled ? ExitCodes.INTERRUPTED : ExitCodes.OK;
    }

    private SitlOptions options(PrintWriter err) {
        if (duration != null && !(duration > 0)) {
            throw new IllegalArgumentException("--duration must be > 0 s: " + duration);
        }
        List<HomeLocation> parsed = new ArrayList<>();
        for (String h : homes) {
            parsed.add(HomeLocation.parse(h));
        }
        if (parsed.isEmpty()) {
            parsed.add(HomeLocation.CMAC);
        }
        InetAddress address;
        try {
            address = InetAddress.getByName(bind);
        } catch (UnknownHostException e) {
            throw new IllegalArgumentException("--bind: unknown address '" + bind + "'");
        }
        FirmwareProfile firmware = FirmwareProfile.byName(vehicle);
        Set<Integer> refusing = new TreeSet<>();
        for (int n : unarmable) {
            refusing.add(n - 1);
        }
        Object lock = new Object();
        return new SitlOptions(count, parsed, spacing, speedup, address, basePort, line -> {
            synchronized (lock) {
                err.println(line);
                err.flush();
            }
        }, firmware, bootScale, refusing, tlogDir);
    }

    private static String trim(double v) {
        return v == Math.rint(v) ? Long.toString((long) v) : Double.toString(v);
    }
}
