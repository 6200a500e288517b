package org.mbcap.sim.copter;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import java.util.function.BooleanSupplier;
import java.util.function.Consumer;
import org.mbcap.copter.Copter;
import org.mbcap.copter.Telemetry;
import org.mbcap.geo.UtmPoint;

/**
 * A copter seen through a flight-controller link that can drop (issue 7, fault injection):
 * while {@code linkUp} says false, telemetry freezes at the last sample that came through,
 * listeners hear nothing and every command fails, as over a dead MAVLink link; the flight
 * controller itself goes on with what it was doing (ArduCopter keeps flying its mode).
 */
public final class LinkOutageCopter implements Copter {

    private final Copter inner;
    private final BooleanSupplier linkUp;
    private final List<Consumer<Telemetry>> listeners = new ArrayList<>();
    private Optional<Telemetry> last = Optional.empty();

    /** Wraps {@code inner}, whose link is up while {@code linkUp} says so. */
    public LinkOutageCopter(Copter inner, BooleanSupplier linkUp) {
        this.inner = Objects.requireNonNull(inner, "inner");
        this.linkUp = Objects.requireNonNull(linkUp, "linkUp");
        inner.addTelemetryListener(t -> {
            if (linkUp.getAsBoolean()) {
                last = Optional.of(t);
                for (Consumer<Telemetry> l : listeners) {
                    l.accept(t);
                }
            }
        });
    }

    /** Tells whether commands reach the flight controller now. */
    @Override
    public boolean linkUp() {
        return linkUp.getAsBoolean();
    }

    @Override
    public Optional<Telemetry> telemetry() {
        if (linkUp.getAsBoolean()) {
            last = inner.telemetry();
        }
        return last;
    }

    @Override
    public void addTelemetryListener(Consumer<Telemetry> listener) {
        listeners.add(Objects.requireNonNull(listener, "listener"));
    }

    @Override
    public boolean brake() {
        return linkUp() && inner.brake();
    }

    @Override
    public boolean goTo(UtmPoint target) {
        return linkUp() && inner.goTo(target);
    }

    @Override
    public boolean resumeMission() {
        return linkUp() && inner.resumeMission();
    }

    @Override
    public boolean land() {
        return linkUp() && inner.land();
    }

    @Override
    public boolean returnToLaunch() {
        return linkUp() && inner.returnToLaunch();
    }

    @Override
    public boolean loiter() {
        return linkUp() && inner.loiter();
    }

    @Override
    public boolean arm() {
        return linkUp() && inner.arm();
    }

    @Override
    public boolean startMission() {
        return linkUp() && inner.startMission();
    }

    @Override
    public boolean setSpeed(double speed) {
        return linkUp() && inner.setSpeed(speed);
    }
}
