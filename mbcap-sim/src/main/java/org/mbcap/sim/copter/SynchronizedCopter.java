package org.mbcap.sim.copter;

import java.util.List;
import java.util.Optional;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.Consumer;
import org.mbcap.copter.Copter;
import org.mbcap.copter.FlightMode;
import org.mbcap.copter.Telemetry;
import org.mbcap.geo.UtmPoint;

/**
 * A {@link VirtualCopter} shared by threads, for real-time runs: the physics thread steps it
 * while the protocol's threads command it. Every call takes the copter's lock, except that
 * telemetry is handed to the listeners after the lock is released: a listener (the protocol
 * node) may take its own lock and then command the copter from another thread, and holding
 * the copter's lock while calling it could deadlock.
 */
public final class SynchronizedCopter implements Copter {

    private final VirtualCopter copter;
    private final List<Consumer<Telemetry>> listeners = new CopyOnWriteArrayList<>();

    /** Wraps {@code copter}, which nobody else may touch from now on. */
    public SynchronizedCopter(VirtualCopter copter) {
        this.copter = copter;
    }

    /** Advances the physics (see {@link VirtualCopter#advance}). */
    public synchronized void advance(long now, double dt) {
        copter.advance(now, dt);
    }

    /** Samples the telemetry under the lock, then hands it to the listeners outside it. */
    public Telemetry sampleAndDispatch(long now) {
        Telemetry t;
        synchronized (this) {
            t = copter.sample(now);
        }
        for (Consumer<Telemetry> l : listeners) {
            l.accept(t);
        }
        return t;
    }

    /** Returns the true position. */
    public synchronized UtmPoint truePosition() {
        return copter.truePosition();
    }

    /** Returns the wrapped copter; only for reading after the run, when no thread steps it. */
    public VirtualCopter unwrapAfterRun() {
        return copter;
    }

    @Override
    public synchronized Optional<Telemetry> telemetry() {
        return copter.telemetry();
    }

    @Override
    public void addTelemetryListener(Consumer<Telemetry> listener) {
        listeners.add(listener);
    }

    @Override
    public synchronized boolean brake() {
        return copter.brake();
    }

    @Override
    public synchronized boolean goTo(UtmPoint target) {
        return copter.goTo(target);
    }

    @Override
    public synchronized boolean resumeMission() {
        return copter.resumeMission();
    }

    @Override
    public synchronized boolean land() {
        return copter.land();
    }

    @Override
    public synchronized boolean returnToLaunch() {
        return copter.returnToLaunch();
    }

    @Override
    public synchronized boolean loiter() {
        return copter.loiter();
    }

    @Override
    public synchronized boolean arm() {
        return copter.arm();
    }

    @Override
    public synchronized boolean startMission() {
        return copter.startMission();
    }

    /** See {@link VirtualCopter#takeoffThenMission}. */
    public synchronized boolean takeoffThenMission(double z) {
        return copter.takeoffThenMission(z);
    }

    @Override
    public synchronized boolean setSpeed(double speed) {
        return copter.setSpeed(speed);
    }

    /** Returns the flight mode. */
    public synchronized FlightMode mode() {
        return copter.mode();
    }

    /** Tells whether it is armed. */
    public synchronized boolean armed() {
        return copter.armed();
    }

    /** Tells whether it is on the ground. */
    public synchronized boolean landed() {
        return copter.landed();
    }

    /** Returns the sequence number of the last mission item reached. */
    public synchronized int lastReachedSeq() {
        return copter.lastReachedSeq();
    }

    /** Tells whether it finished its mission (landed and disarmed). */
    public synchronized boolean finished() {
        return copter.finished();
    }
}
