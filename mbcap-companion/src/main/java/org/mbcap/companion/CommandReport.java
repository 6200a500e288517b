package org.mbcap.companion;

import java.util.List;
import java.util.Map;
import org.mbcap.control.Ack;
import org.mbcap.control.Action;
import org.mbcap.control.Outcome;
import org.mbcap.control.Target;

/**
 * Who confirmed one command and who did not.
 *
 * @param action the command
 * @param target whom it was for
 * @param requestId its request id
 * @param sends how many times it was sent (the first time and the retries)
 * @param acks the acks by UAV id
 * @param silent the UAVs meant (heard, or named) that sent no ack
 */
record CommandReport(Action action, Target target, long requestId, int sends,
        Map<Long, Ack> acks, List<Long> silent) {

    CommandReport {
        acks = Map.copyOf(acks);
        silent = List.copyOf(silent);
    }

    /** Returns the UAVs that refused. */
    List<Long> refused() {
        return acks.entrySet().stream().filter(e -> e.getValue().outcome() == Outcome.REFUSED)
                .map(Map.Entry::getKey).sorted().toList();
    }

    /** Returns the exit code: every UAV done, some silent, or some refused. */
    int exitCode() {
        if (!silent.isEmpty() || acks.isEmpty()) {
            return ExitCodes.NO_ANSWER;
        }
        return refused().isEmpty() ? ExitCodes.OK : ExitCodes.REFUSED;
    }
}
