package org.mbcap.protocol;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.function.Consumer;
import org.mbcap.copter.Copter;
import org.mbcap.copter.FlightMode;
import org.mbcap.copter.Telemetry;
import org.mbcap.geo.UtmPoint;

/**
 * A copter that only records the commands it gets and takes each mode at once, for tests
 * that drive {@link CollisionDetector} sample by sample, so the timing is exact. It refuses
 * the first {@code refusedResumes} resumes, then accepts but loses the next {@code
 * lostResumes}: a request lost on the link, or given up unconfirmed, so the mode stays. It
 * loses the first {@code lostLands} landings the same way.
 */
final class RecordingCopter implements Copter {
    final List<String> commands = new ArrayList<>();
    int refusedResumes;
    int lostResumes;
    int lostLands;
    FlightMode mode = FlightMode.AUTO;

    @Override
    public Optional<Telemetry> telemetry() {
        return Optional.empty();
    }

    @Override
    public void addTelemetryListener(Consumer<Telemetry> listener) {
    }

    @Override
    public boolean brake() {
        commands.add("brake");
        mode = FlightMode.BRAKE;
        return true;
    }

    @Override
    public boolean goTo(UtmPoint target) {
        commands.add("goto");
        mode = FlightMode.GUIDED;
        return true;
    }

    @Override
    public boolean resumeMission() {
        if (refusedResumes > 0) {
            refusedResumes--;
            commands.add("resume refused");
            return false;
        }
        commands.add("resume");
        if (lostResumes > 0) {
            lostResumes--;
        } else {
            mode = FlightMode.AUTO;
        }
        return true;
    }

    @Override
    public boolean land() {
        commands.add("land");
        if (lostLands > 0) {
            lostLands--;
        } else {
            mode = FlightMode.LAND;
        }
        return true;
    }

    @Override
    public boolean returnToLaunch() {
        commands.add("rtl");
        mode = FlightMode.RTL;
        return true;
    }

    @Override
    public boolean loiter() {
        commands.add("loiter");
        mode = FlightMode.LOITER;
        return true;
    }

    @Override
    public boolean arm() {
        return true;
    }

    @Override
    public boolean startMission() {
        return true;
    }

    @Override
    public boolean setSpeed(double speed) {
        return true;
    }
}
