package org.mbcap.uav;

import java.io.IOException;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import java.util.function.Consumer;
import org.mbcap.beacon.BeaconVerifier;
import org.mbcap.control.ControlAgent;

/**
 * Keeps a UAV's {@link ReplayState} in its state folder while it flies: at start it takes the
 * beacons' epoch (saved before the first beacon goes out) and gives the receivers what they
 * accepted before the restart; then every second it saves what they accept, and once more at
 * the end. A state that cannot be saved is reported once to {@link LogHealth} and retried; the
 * flight goes on. Thread-safe.
 */
final class ReplayKeeper implements AutoCloseable {

    private final Path file;
    private final long uavId;
    private final LogHealth health;
    private final String name;
    private final Thread saver;
    private ReplayState saved;
    private BeaconVerifier verifier;
    private ControlAgent agent;
    private volatile boolean closed;

    private ReplayKeeper(Path file, long uavId, LogHealth health, ReplayState state) {
        this.file = file;
        this.uavId = uavId;
        this.health = health;
        this.name = "the replay state " + file;
        this.saved = state;
        this.saver = new Thread(this::saveEverySecond, "state-save");
        saver.setDaemon(true);
    }

    /**
     * Loads UAV {@code uavId}'s state from {@code dir}, takes this start's beacon epoch on the
     * wall clock {@code wallSeconds}, and saves it at once; {@code warn} gets a line if the
     * old state could not be read.
     */
    static ReplayKeeper start(Path dir, long uavId, long wallSeconds, LogHealth health,
            Consumer<String> warn) {
        Path file = ReplayState.file(dir, uavId);
        ReplayState.Loaded loaded = ReplayState.load(file);
        if (!loaded.warning().isEmpty()) {
            warn.accept("warning: " + loaded.warning());
        }
        ReplayState state = loaded.state();
        ReplayKeeper k = new ReplayKeeper(file, uavId, health,
                state.withEpoch(state.nextEpoch(wallSeconds)));
        k.save(k.saved);
        k.saver.start();
        return k;
    }

    /** Returns the epoch of this start's beacons. */
    synchronized int epoch() {
        return (int) saved.beaconEpoch();
    }

    /** Returns the state as last saved (or to be saved). */
    synchronized ReplayState state() {
        return saved;
    }

    /** Gives {@code v} what the beacons' receiver accepted before, and saves from it on. */
    synchronized void keep(BeaconVerifier v) {
        v.restore(saved.beacons());
        verifier = v;
    }

    /** Gives {@code a} what the control inbox accepted before, and saves from it on. */
    synchronized void keep(ControlAgent a) {
        a.restoreReplayState(saved.commands());
        agent = a;
    }

    /** Saves once more and stops saving. */
    @Override
    public void close() {
        closed = true;
        saver.interrupt();
        saveNow();
    }

    private void saveEverySecond() {
        while (!closed) {
            try {
                TimeUnit.SECONDS.sleep(1);
            } catch (InterruptedException e) {
                return;
            }
            saveNow();
        }
    }

    private void saveNow() {
        ReplayState next;
        synchronized (this) {
            next = saved.with(verifier != null ? verifier.snapshot() : saved.beacons(),
                    agent != null ? agent.replaySnapshot() : saved.commands());
            if (next.equals(saved) && !health.failures().containsKey(name)) {
                return;
            }
        }
        save(next);
    }

    private void save(ReplayState next) {
        try {
            next.save(file, uavId);
            synchronized (this) {
                saved = next;
            }
            health.recovered(name, -1, "");
        } catch (IOException | RuntimeException e) {
            synchronized (this) {
                saved = next;  // kept in memory: the next second tries again
            }
            health.failed(name, LogFile.describe(e));
        }
    }
}
