package org.mbcap.companion;

import java.nio.file.Path;
import java.security.SecureRandom;
import java.util.concurrent.Callable;
import org.mbcap.control.FleetKey;
import org.mbcap.control.FleetKeyException;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code keygen}: writes a new fleet key file (docs/protocol.md, "Authentication"). */
@Command(name = "keygen", mixinStandardHelpOptions = true,
        versionProvider = VersionProvider.class,
        description = {"Writes a new random fleet key, readable by its owner only.",
            "Copy the file to every UAV and keep it with the companion: only its holders can "
                + "command the fleet."})
final class KeygenCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Parameters(index = "0", paramLabel = "FILE", description = "Where to write the key, for "
            + "example fleet.key.")
    private Path file;

    @Option(names = "--force", description = "Replace an existing file (every UAV then needs "
            + "the new key).")
    private boolean force;

    @Option(names = "--json", description = "Print the result as JSON.")
    private boolean json;

    @Override
    public Integer call() {
        FleetKey key = FleetKey.generate(new SecureRandom());
        try {
            key.write(file, force);
        } catch (FleetKeyException e) {
            spec.commandLine().getErr().println("mbcap-companion: " + e.getMessage());
            return ExitCodes.BAD_INPUT;
        }
        if (json) {
            spec.commandLine().getOut().println(Json.object().put("file", file.toString())
                    .put("keyId", key.idHex()));
        } else {
            spec.commandLine().getOut().println("Wrote fleet key " + key.idHex() + " to " + file
                    + ". Copy it to every UAV (--fleet-key " + file.getFileName()
                    + ") and keep it secret.");
        }
        return ExitCodes.OK;
    }
}
