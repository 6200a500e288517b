package org.mbcap.uav.mavlink;

import io.dronefleet.mavlink.common.SetMode;
import io.dronefleet.mavlink.util.EnumValue;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.function.Predicate;
import org.mbcap.copter.FlightMode;

/**
 * Changes the flight mode until the heartbeat confirms it (mavlink-notes §2.4, Copter
 * contract: "implementations confirm and retry mode changes themselves").
 *
 * <p>The first try is COMMAND_LONG DO_SET_MODE, which ArduCopter 4.x answers; the next ones
 * alternate with the SET_MODE message, the only way 3.5.7 accepts (it answers DO_SET_MODE with
 * UNSUPPORTED, which triggers a SET_MODE at once) and one 4.7 no longer acknowledges. A try is
 * repeated after a second without a confirming heartbeat, five tries at most. A DENIED or
 * FAILED answer is a refusal (for example AUTO on the ground without a take-off item) and ends
 * the request. A new request replaces the pending one.
 *
 * <p>Owned by {@link MavlinkCopter} and called under its lock.
 */
final class ModeChanger {

    /** A request that ended, for the caller to report after releasing its lock. */
    record Outcome(FlightMode wanted, boolean confirmed, String reason,
            CompletableFuture<FlightMode> future) {
        void complete() {
            if (confirmed) {
                future.complete(wanted);
            } else {
                future.completeExceptionally(new ModeChangeException(wanted, reason));
            }
        }
    }

    /** Why a mode change did not happen. */
    static final class ModeChangeException extends Exception {
        private static final long serialVersionUID = 1L;

        ModeChangeException(FlightMode wanted, String reason) {
            super("mode " + wanted + " not confirmed: " + reason);
        }
    }

    private static final int DO_SET_MODE = 176;
    private static final int SET_MODE_MESSAGE = 11;
    /** MAV_MODE_FLAG_CUSTOM_MODE_ENABLED: base_mode must carry it (notes §1.4). */
    private static final int CUSTOM_MODE_ENABLED = 1;

    private final Predicate<Object> out;
    private final long retryNanos;
    private final int maxAttempts;
    private FlightMode wanted;
    private CompletableFuture<FlightMode> future;
    private int attempts;
    private long nextTry;
    private long retries;

    ModeChanger(Predicate<Object> out, long retryNanos, int maxAttempts) {
        this.out = out;
        this.retryNanos = retryNanos;
        this.maxAttempts = maxAttempts;
    }

    /**
     * Asks for {@code mode}; returns false if nothing could be sent. {@code current} is the
     * mode the last heartbeat reported: asking for it again succeeds at once, unless another
     * request is still unconfirmed.
     */
    boolean request(VehicleId vehicle, FlightMode mode, FlightMode current, long now,
            CompletableFuture<FlightMode> result, List<Outcome> done) {
        FlightMode pending = wanted;
        if (pending != null) {
            done.add(new Outcome(pending, false, "replaced by " + mode, future));
        }
        wanted = mode;
        future = result;
        attempts = 0;
        // With a request unconfirmed the last heartbeat is stale: the vehicle may have taken
        // that mode since (a BRAKE, then AUTO back before the heartbeat showed BRAKE, left the
        // copter braked for good). Send it then, as the reference sends each mode change and
        // waits for its heartbeat (reference §7.2); asking again for the mode it is in is
        // harmless (ArduCopter's set_mode accepts it and changes nothing).
        if (current == mode && pending == null) {
            done.add(new Outcome(mode, true, "already in " + mode, result));
            clear();
            return true;
        }
        if (!send(vehicle, now)) {
            done.add(new Outcome(mode, false, "link down", result));
            clear();
            return false;
        }
        return true;
    }

    /** Returns the mode being asked for, or null. */
    FlightMode wanted() {
        return wanted;
    }

    /** Confirms the pending request when the heartbeat shows its mode. */
    void onHeartbeat(FlightMode current, List<Outcome> done) {
        if (wanted != null && current == wanted) {
            done.add(new Outcome(wanted, true, "confirmed by heartbeat", future));
            clear();
        }
    }

    /** Reacts to a COMMAND_ACK for DO_SET_MODE (176) or, on older firmware, SET_MODE (11). */
    void onAck(VehicleId vehicle, int command, CommandResult result, long now,
            List<Outcome> done) {
        if (wanted == null || (command != DO_SET_MODE && command != SET_MODE_MESSAGE)) {
            return;
        }
        if (result == CommandResult.UNSUPPORTED && command == DO_SET_MODE) {
            sendSetMode(vehicle);  // ArduCopter 3.5.7: only the SET_MODE message works
            nextTry = now + retryNanos;
        } else if (result == CommandResult.DENIED || result == CommandResult.FAILED) {
            done.add(new Outcome(wanted, false, "refused (" + result + ")", future));
            clear();
        }
    }

    /** Retries an unconfirmed request once a second; gives up after the last try. */
    void tick(VehicleId vehicle, long now, List<Outcome> done) {
        if (wanted == null || now < nextTry) {
            return;
        }
        if (attempts >= maxAttempts) {
            done.add(new Outcome(wanted, false, "no heartbeat confirmed it after " + attempts
                    + " tries", future));
            clear();
            return;
        }
        retries++;
        send(vehicle, now);
    }

    /** Ends the pending request (the link was lost). */
    void fail(String reason, List<Outcome> done) {
        if (wanted != null) {
            done.add(new Outcome(wanted, false, reason, future));
            clear();
        }
    }

    /** Returns how many retries there have been. */
    long retries() {
        return retries;
    }

    private boolean send(VehicleId vehicle, long now) {
        nextTry = now + retryNanos;
        boolean commandTurn = attempts % 2 == 0;
        attempts++;
        if (commandTurn) {
            return out.test(PendingCommands.commandLong(vehicle, DO_SET_MODE, 0,
                    CUSTOM_MODE_ENABLED, wanted.customMode()));
        }
        return sendSetMode(vehicle);
    }

    private boolean sendSetMode(VehicleId vehicle) {
        return out.test(SetMode.builder()
                .targetSystem(vehicle.systemId())
                .baseMode(EnumValue.create(CUSTOM_MODE_ENABLED))
                .customMode(wanted.customMode())
                .build());
    }

    private void clear() {
        wanted = null;
        future = null;
        attempts = 0;
    }
}
