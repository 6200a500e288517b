package org.mbcap.sim.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.Callable;
import org.mbcap.sim.copter.CopterTest;
import org.mbcap.sim.copter.CopterTestReport;
import org.mbcap.sim.copter.VehicleProfile;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * {@code mbcap-sim copter-test}: flies every manoeuvre measured on real ArduCopter SITLs on the
 * virtual copter of each profile and prints ours beside the measured figure with a verdict per
 * row (docs/copter-test/README.md).
 */
@Command(name = "copter-test", mixinStandardHelpOptions = true,
        versionProvider = VersionProvider.class,
        header = "Compares the virtual copter with measured ArduCopter 3.5.7 and 4.7 SITLs.",
        description = {"Flies each measured manoeuvre (BRAKE and LOITER stops and the "
                + "acceleration before them at 2-15 m/s, corners of 45, 90 and 135 deg at 5, 10 "
                + "and 15 m/s, the take-off, LAND, a GUIDED 20 m move) on the virtual copter "
                + "of each --profile and prints our figure beside the measured one, with a "
                + "verdict per row: within 15 %% of the measured mean, inside the measured runs' "
                + "own range, or off. Writes copter-test-PROFILE.csv, .md and two SVGs per "
                + "profile.", ""})
public final class CopterTestCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Option(names = "--out", paramLabel = "DIR", defaultValue = "mbcap-out/copter-test",
            description = "Output folder (default: ${DEFAULT-VALUE}).")
    private Path out;

    @Option(names = "--profile", paramLabel = "NAME", split = ",",
            description = "Vehicle profiles: arducopter-3.5, arducopter-4 (default: both).")
    private List<String> profiles;

    @Option(names = "--step", paramLabel = "SECONDS", defaultValue = "0.05",
            description = "Physics step, the simulator's default (default: ${DEFAULT-VALUE} s).")
    private double step;

    @Override
    public Integer call() throws IOException {
        PrintWriter stdout = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        List<VehicleProfile> chosen = new ArrayList<>();
        for (String name : profiles == null ? List.of("arducopter-3.5", "arducopter-4")
                : profiles) {
            Optional<VehicleProfile> p = VehicleProfile.byName(name.trim());
            if (p.isEmpty()) {
                err.println("mbcap-sim: copter-test: unknown profile '" + name + "'; use "
                        + VehicleProfile.names());
                return ExitCodes.USAGE;
            }
            chosen.add(p.get());
        }
        if (!(step > 0 && step <= 0.1)) {
            err.println("mbcap-sim: copter-test: --step must be within 0-0.1 s, was " + step);
            return ExitCodes.USAGE;
        }
        Files.createDirectories(out);
        boolean ok = true;
        for (VehicleProfile p : chosen) {
            List<CopterTest.Row> rows = CopterTest.run(p, step);
            String base = "copter-test-" + p.name();
            Files.writeString(out.resolve(base + ".csv"), CopterTestReport.csv(p, rows));
            Files.writeString(out.resolve(base + ".md"), "# copter-test " + p.name() + "\n\n"
                    + CopterTestReport.summary(p, rows) + "\n\n" + CopterTestReport.markdown(rows));
            Files.writeString(out.resolve(base + ".svg"), CopterTestReport.ratioSvg(p, rows));
            Files.writeString(out.resolve(base + "-stops.svg"),
                    CopterTestReport.stopsSvg(p, rows));
            stdout.print(CopterTestReport.table(rows));
            stdout.println(CopterTestReport.summary(p, rows));
            stdout.println();
            ok &= rows.stream().allMatch(CopterTest.Row::passes);
        }
        stdout.println("Outputs in " + out.toAbsolutePath().normalize());
        return ok ? ExitCodes.OK : ExitCodes.CHECK_FAILED;
    }
}
