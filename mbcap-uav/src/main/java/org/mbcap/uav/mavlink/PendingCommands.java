package org.mbcap.uav.mavlink;

import io.dronefleet.mavlink.common.CommandLong;
import io.dronefleet.mavlink.common.MavCmd;
import io.dronefleet.mavlink.util.EnumValue;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CompletableFuture;
import java.util.function.Predicate;

/**
 * COMMAND_LONGs waiting for their COMMAND_ACK: each is sent again (with {@code confirmation}
 * counting up, as MAVLink's command protocol asks) when no ACK came within a second, and
 * given up as {@link CommandResult#NO_ACK} after the last try. An IN_PROGRESS answer keeps it
 * waiting without resending. A second command with the same id supersedes the first.
 *
 * <p>Owned by {@link MavlinkCopter} and called under its lock; completions are returned as
 * actions for the caller to run after releasing it.
 */
final class PendingCommands {

    /** What {@link #onAck} and {@link #tick} finished, for events and futures. */
    record Done(int command, CommandResult result, CompletableFuture<CommandResult> future) {
        void complete() {
            future.complete(result);
        }
    }

    private static final class Pending {
        final int command;
        final float[] params;
        final CompletableFuture<CommandResult> future = new CompletableFuture<>();
        int attempts;
        long deadline;

        Pending(int command, float[] params) {
            this.command = command;
            this.params = params;
        }
    }

    private final Predicate<Object> out;
    private final long ackTimeoutNanos;
    private final int maxAttempts;
    private final Map<Integer, Pending> pending = new LinkedHashMap<>();
    private long resends;

    /**
     * Creates the table.
     *
     * @param out sends a message, false if it could not be queued
     * @param ackTimeoutNanos how long to wait for an ACK before resending [ns]
     * @param maxAttempts how often a command is sent at most
     */
    PendingCommands(Predicate<Object> out, long ackTimeoutNanos, int maxAttempts) {
        this.out = out;
        this.ackTimeoutNanos = ackTimeoutNanos;
        this.maxAttempts = maxAttempts;
    }

    /**
     * Sends command {@code command} with up to seven {@code params} to {@code vehicle};
     * returns the future of its result and, in {@code done}, a command it superseded.
     */
    CompletableFuture<CommandResult> send(VehicleId vehicle, int command, float[] params,
            long now, List<Done> done) {
        Pending old = pending.remove(command);
        if (old != null) {
            done.add(new Done(command, CommandResult.CANCELLED, old.future));
        }
        Pending p = new Pending(command, params.clone());
        if (!transmit(vehicle, p, now)) {
            p.future.complete(CommandResult.LINK_DOWN);
            return p.future;
        }
        pending.put(command, p);
        return p.future;
    }

    /** Handles a COMMAND_ACK for {@code command}. */
    void onAck(int command, CommandResult result, long now, List<Done> done) {
        Pending p = pending.get(command);
        if (p == null) {
            return;
        }
        if (result == CommandResult.IN_PROGRESS) {
            p.deadline = now + 3 * ackTimeoutNanos;  // the vehicle is working on it
            return;
        }
        pending.remove(command);
        done.add(new Done(command, result, p.future));
    }

    /** Resends what is overdue and gives up what has had every try. */
    void tick(VehicleId vehicle, long now, List<Done> done) {
        for (Iterator<Pending> it = pending.values().iterator(); it.hasNext();) {
            Pending p = it.next();
            if (now < p.deadline) {
                continue;
            }
            if (p.attempts >= maxAttempts) {
                it.remove();
                done.add(new Done(p.command, CommandResult.NO_ACK, p.future));
            } else {
                resends++;
                if (!transmit(vehicle, p, now)) {
                    it.remove();
                    done.add(new Done(p.command, CommandResult.LINK_DOWN, p.future));
                }
            }
        }
    }

    /** Ends every pending command with {@code result} (the link was lost). */
    void failAll(CommandResult result, List<Done> done) {
        for (Pending p : new ArrayList<>(pending.values())) {
            done.add(new Done(p.command, result, p.future));
        }
        pending.clear();
    }

    /** Returns how many resends there have been. */
    long resends() {
        return resends;
    }

    /** Builds a COMMAND_LONG (mavlink-notes §2.4), {@code confirmation} 0 on the first send. */
    static CommandLong commandLong(VehicleId vehicle, int command, int confirmation,
            float... params) {
        float[] p = new float[7];
        System.arraycopy(params, 0, p, 0, Math.min(7, params.length));
        return CommandLong.builder()
                .targetSystem(vehicle.systemId())
                .targetComponent(vehicle.componentId())
                .command(EnumValue.create(MavCmd.class, command))
                .confirmation(confirmation)
                .param1(p[0]).param2(p[1]).param3(p[2]).param4(p[3])
                .param5(p[4]).param6(p[5]).param7(p[6])
                .build();
    }

    private boolean transmit(VehicleId vehicle, Pending p, long now) {
        p.deadline = now + ackTimeoutNanos;
        boolean sent = out.test(commandLong(vehicle, p.command, p.attempts, p.params));
        p.attempts++;
        return sent;
    }
}
