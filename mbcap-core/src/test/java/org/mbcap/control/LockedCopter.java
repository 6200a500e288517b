package org.mbcap.control;

import java.util.List;
import java.util.Optional;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.Consumer;
import org.mbcap.copter.Copter;
import org.mbcap.copter.FlightMode;
import org.mbcap.copter.Telemetry;
import org.mbcap.geo.UtmPoint;
import org.mbcap.testkit.ScriptedCopter;

/**
 * A {@link ScriptedCopter} that the agent's threads and the test thread may share: every call
 * takes its lock, and telemetry is handed to listeners outside it (as the simulator's
 * SynchronizedCopter does), so the protocol's lock is never taken under the copter's.
 */
final class LockedCopter implements Copter {

    private final ScriptedCopter copter;
    private final List<Consumer<Telemetry>> listeners = new CopyOnWriteArrayList<>();

    LockedCopter(ScriptedCopter copter) {
        this.copter = copter;
    }

    /** Samples the telemetry at {@code now} and hands it to the listeners. */
    void emit(long now) {
        Telemetry t;
        synchronized (this) {
            copter.emitTelemetry(now);
            t = copter.telemetry().orElseThrow();
        }
        listeners.forEach(l -> l.accept(t));
    }

    synchronized FlightMode mode() {
        return copter.mode();
    }

    synchronized List<String> commands() {
        return copter.commands();
    }

    synchronized UtmPoint position() {
        return copter.position();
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

    @Override
    public synchronized boolean setSpeed(double speed) {
        return copter.setSpeed(speed);
    }
}
