package org.mbcap.companion;

import java.io.IOException;
import java.util.Optional;
import org.mbcap.control.StatusReport;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/** {@code discover}: listens for status and lists every UAV heard. */
@Command(name = "discover", mixinStandardHelpOptions = true,
        versionProvider = VersionProvider.class,
        description = "Listens for the UAVs' status (sent every second) and lists every UAV "
                + "heard: id, address, state, protocol, software.")
final class DiscoverCommand extends LinkCommand {

    @Option(names = "--listen", paramLabel = "SECONDS", description = "How long to listen "
            + "(default: ${DEFAULT-VALUE}; status comes every second).", defaultValue = "2.5")
    double listen;

    @Override
    Optional<String> invalid() {
        return Seconds.check("--listen", listen, Seconds.HOUR);
    }

    @Override
    int run(FleetLink l) throws IOException {
        FleetView view = listen(l, Math.round(listen * 1000));
        long now = System.nanoTime();
        if (json) {
            out().println(Json.object().put("command", "discover").set("uavs",
                    StatusTable.json(view.rows(), now)));
        } else if (view.isEmpty()) {
            out().println("No UAV heard in " + listen + " s on UDP port " + l.port()
                    + " (same fleet key? same network?).");
        } else {
            out().print(StatusTable.discover(view.rows(), now));
            out().println(view.rows().size() + " UAV(s) heard.");
        }
        out().flush();
        return view.isEmpty() ? ExitCodes.NO_ANSWER : ExitCodes.OK;
    }

    /** Collects every status heard for {@code millis}. */
    static FleetView listen(FleetLink l, long millis) throws IOException {
        FleetView view = new FleetView();
        long end = System.nanoTime() + millis * 1_000_000L;
        while (true) {
            long left = (end - System.nanoTime()) / 1_000_000L;
            if (left <= 0) {
                return view;
            }
            Optional<FleetLink.Heard> h = l.receive(left);
            if (h.isPresent() && h.get().envelope().message() instanceof StatusReport s) {
                view.heard(h.get().envelope().senderId(), s, h.get().from(), h.get().atNanos());
            }
        }
    }
}
