package org.mbcap.companion;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.TreeMap;
import org.mbcap.control.Ack;
import org.mbcap.control.Action;
import picocli.CommandLine.ArgGroup;
import picocli.CommandLine.Option;

/**
 * What the seven commands (setup, start, hold, resume, land, rtl, recover) share: the target,
 * the retries, and printing who confirmed and who did not. Each subclass names its action.
 */
abstract class ActionCommand extends LinkCommand {

    @ArgGroup(exclusive = true, multiplicity = "1")
    TargetOptions target;

    @Option(names = "--timeout", paramLabel = "SECONDS", description = "How long to wait for "
            + "the acks (default: ${DEFAULT-VALUE}).", defaultValue = "5")
    double timeout;

    @Option(names = "--retry", paramLabel = "SECONDS", description = "Send again every this "
            + "long until acknowledged (default: ${DEFAULT-VALUE}).", defaultValue = "0.5")
    double retry;

    /** Returns the action this command sends. */
    abstract Action action();

    @Override
    Optional<String> invalid() {
        if (target.id != null && target.id <= 0) {
            return Optional.of("--id " + target.id + ": UAV ids are positive");
        }
        Optional<String> t = Seconds.check("--timeout", timeout, Seconds.HOUR);
        return t.isPresent() ? t : Seconds.check("--retry", retry, timeout);
    }

    @Override
    int run(FleetLink l) throws IOException {
        CommandReport r = new Commander(l, Math.round(retry * 1000), Math.round(timeout * 1000))
                .send(action(), target.target());
        if (json) {
            out().println(json(r));
        } else {
            print(r);
        }
        out().flush();
        return r.exitCode();
    }

    private void print(CommandReport r) {
        Map<Long, String> lines = new TreeMap<>();
        for (Map.Entry<Long, Ack> e : r.acks().entrySet()) {
            Ack a = e.getValue();
            lines.put(e.getKey(), String.format(Locale.ROOT, "  UAV %-5d %-8s %-10s %s",
                    e.getKey(), a.outcome().name().toLowerCase(Locale.ROOT), a.state().label(),
                    a.detail()));
        }
        for (long id : r.silent()) {
            lines.put(id, String.format(Locale.ROOT, "  UAV %-5d %-8s", id, "NO ACK"));
        }
        long done = r.acks().size() - r.refused().size();
        out().printf(Locale.ROOT, "%s %s: %d done, %d refused, %d did not answer "
                + "(sent %d time(s))%n", action().label(), r.target(), done, r.refused().size(),
                r.silent().size(), r.sends());
        lines.values().forEach(out()::println);
        if (r.acks().isEmpty() && r.silent().isEmpty()) {
            out().println("  no UAV answered or was heard (same fleet key? same network?)");
        }
    }

    private ObjectNode json(CommandReport r) {
        ObjectNode o = Json.object();
        o.put("command", action().label());
        o.put("target", r.target().all() ? "all" : String.valueOf(r.target().uavId()));
        o.put("requestId", r.requestId());
        o.put("sends", r.sends());
        ArrayNode acks = o.putArray("acks");
        new TreeMap<>(r.acks()).forEach((id, a) -> acks.add(Json.object().put("id", id)
                .put("outcome", a.outcome().name()).put("state", a.state().name())
                .put("detail", a.detail())));
        ArrayNode silent = o.putArray("silent");
        r.silent().forEach(silent::add);
        o.put("exitCode", r.exitCode());
        return o;
    }
}
