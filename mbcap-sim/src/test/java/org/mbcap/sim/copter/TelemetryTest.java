package org.mbcap.sim.copter;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import org.mbcap.copter.FlightMode;
import org.mbcap.copter.Telemetry;
import org.mbcap.geo.UtmPoint;

class TelemetryTest {

    private static final VehicleProfile PROFILE = VehicleProfile.ARDUCOPTER_3_5;
    private static final CopterConfig DEFAULTS = PROFILE.defaults().withWpSpeed(10);
    private static final long PERIOD = DEFAULTS.telemetryPeriodNanos();

    private static CopterMission mission() {
        return CopterMission.simple(Flight.HOME, 20, List.of(Flight.at(300, 0),
                Flight.at(300, 200)), true);
    }

    /**
     * Flies a scripted sequence (arm, start, brake, resume, speed change) with telemetry at
     * 4 Hz and returns every sample plus the true positions at sample times.
     */
    private static List<Telemetry> script(VirtualCopter c, List<UtmPoint> truth) {
        List<Telemetry> out = new ArrayList<>();
        Flight f = new Flight(c, 0.05);
        c.addTelemetryListener(out::add);
        c.arm();
        c.startMission();
        for (int i = 0; i < 4 * 120; i++) {
            f.run(PERIOD * 1e-9);
            c.sample(f.now);
            truth.add(c.truePosition());
            if (i == 4 * 30) {
                c.brake();
            } else if (i == 4 * 40) {
                c.resumeMission();
            } else if (i == 4 * 45) {
                c.setSpeed(6);
            }
        }
        return out;
    }

    private static VirtualCopter copter(GpsErrorModel gps, long seed) {
        return new VirtualCopter(3, PROFILE, DEFAULTS, mission(), new Wind(30, 3), gps,
                new SplittableRandom(seed), 0);
    }

    @Test
    void sampleNotifiesListenersAndBecomesTheLatestTelemetry() {
        VirtualCopter c = copter(GpsErrorModel.NONE, 1);
        List<Telemetry> seen = new ArrayList<>();
        c.addTelemetryListener(seen::add);
        assertThat(c.telemetry()).isEmpty();
        Telemetry t = c.sample(250_000_000L);
        assertThat(seen).containsExactly(t);
        assertThat(c.telemetry()).contains(t);
        assertThat(t.timeNanos()).isEqualTo(250_000_000L);
        assertThat(t.mode()).isEqualTo(FlightMode.STABILIZE);
        assertThat(t.armed()).isFalse();
        assertThat(t.position()).isEqualTo(Flight.HOME);
        assertThat(t.battery()).isEmpty();
    }

    @Test
    void twoCoptersWithTheSameSeedAndInputsGiveBitIdenticalTelemetry() {
        GpsErrorModel gps = new GpsErrorModel(1.5, 0.5, 0.1);
        List<Telemetry> a = script(copter(gps, 42), new ArrayList<>());
        List<Telemetry> b = script(copter(gps, 42), new ArrayList<>());
        assertThat(a).hasSize(480).isEqualTo(b);
        assertThat(a.get(479).lastReachedSeq()).isGreaterThanOrEqualTo(2);
    }

    @Test
    void theAutopilotFliesItsBiasedEstimateSoItStopsWhereItBelievesTheTargetIs() {
        VirtualCopter c = copter(GpsErrorModel.of(3.0, 0), 5);
        Flight f = new Flight(c, 0.05);
        f.takeOff();
        UtmPoint target = new UtmPoint(120, -40, 25);
        c.goTo(target);
        f.run(90);
        UtmPoint estimate = c.estimatedPosition();
        UtmPoint truth = c.truePosition();
        double bx = estimate.x() - truth.x();
        double by = estimate.y() - truth.y();
        // It reports, and flies to, the target in its own estimate...
        assertThat(Math.hypot(bx, by)).isGreaterThan(0.5);
        assertThat(estimate.distance2d(target)).isLessThan(0.05);
        assertThat(c.sample(f.now).position().distance2d(target)).isLessThan(0.05);
        // ...so where it truly stands is off by the bias, constant through the flight.
        assertThat(truth.distance2d(new UtmPoint(target.x() - bx, target.y() - by, 0)))
                .isLessThan(0.05);
        VirtualCopter same = copter(GpsErrorModel.of(3.0, 0), 5);
        UtmPoint start = same.estimatedPosition();
        assertThat(start.x() - same.truePosition().x()).isCloseTo(bx, within(1e-9));
        assertThat(start.y() - same.truePosition().y()).isCloseTo(by, within(1e-9));
    }

    @Test
    void whiteNoiseIsOnTheReportedPositionOnly() {
        List<UtmPoint> truthClean = new ArrayList<>();
        List<UtmPoint> truthNoisy = new ArrayList<>();
        List<Telemetry> clean = script(copter(GpsErrorModel.NONE, 5), truthClean);
        List<Telemetry> noisy = script(copter(GpsErrorModel.of(0, 0.5), 5), truthNoisy);
        assertThat(truthNoisy).isEqualTo(truthClean);
        double sum = 0;
        for (int i = 0; i < clean.size(); i++) {
            double d = clean.get(i).position().distance2d(noisy.get(i).position());
            assertThat(d).isGreaterThan(0);
            assertThat(noisy.get(i).groundSpeed()).isEqualTo(clean.get(i).groundSpeed());
            sum += d;
        }
        assertThat(sum / clean.size()).isBetween(0.3, 1.0);
    }

    @Test
    void gpsErrorIsReproducibleForTheSameSeedAndDiffersForAnother() {
        GpsErrorModel gps = GpsErrorModel.of(2.0, 0.5);
        List<Telemetry> a = script(copter(gps, 9), new ArrayList<>());
        List<Telemetry> b = script(copter(gps, 9), new ArrayList<>());
        List<Telemetry> other = script(copter(gps, 10), new ArrayList<>());
        assertThat(a).isEqualTo(b);
        assertThat(a.get(100).position()).isNotEqualTo(other.get(100).position());
    }

    @Test
    void driftingBiasGrowsTheErrorOverTime() {
        GpsErrorModel drifting = new GpsErrorModel(0, 0, 0.5);
        VirtualCopter c = copter(drifting, 3);
        double early = 0;
        double late = 0;
        for (int i = 1; i <= 4000; i++) {
            c.advance(i * PERIOD, PERIOD * 1e-9);
            double e = c.sample(i * PERIOD).position().distance2d(Flight.HOME);
            if (i <= 40) {
                early += e / 40;
            } else if (i > 3960) {
                late += e / 40;
            }
        }
        // A random walk of 0.5 m/√s: after 1000 s, tens of metres; after 10 s, about 2 m.
        assertThat(late).isGreaterThan(3 * early);
    }

    @Test
    void telemetryReportsThePositionAsItWasOneLatencyAgo() {
        VirtualCopter c = new VirtualCopter(3, PROFILE, DEFAULTS, CopterMission.simple(
                Flight.HOME, 20, List.of(Flight.at(2000, 0)), true), new Wind(30, 3),
                GpsErrorModel.NONE, new SplittableRandom(1), 0);
        Flight f = new Flight(c, 0.05);
        f.takeOff();
        f.run(60);
        double speed = c.trueGroundSpeed();
        Telemetry t = c.sample(f.now);
        double lag = c.truePosition().distance2d(t.position());
        assertThat(speed).isCloseTo(10, within(0.01));
        assertThat(lag).isCloseTo(speed * DEFAULTS.telemetryLatency(), within(0.01));
        assertThat(t.groundSpeed()).isCloseTo(speed, within(0.01));
        assertThat(Math.toDegrees(t.heading())).isCloseTo(90, within(0.5));
        assertThat(t.lastReachedSeq()).isEqualTo(1);
        assertThat(t.mode()).isEqualTo(FlightMode.AUTO);
        assertThat(t.armed()).isTrue();
    }

    @Test
    void reportedClimbRateIsPositiveUpDuringTakeOff() {
        VirtualCopter c = copter(GpsErrorModel.NONE, 1);
        Flight f = new Flight(c, 0.05);
        c.arm();
        c.startMission();
        // 2.65 s of spool-up, then the climb at about WPNAV_SPEED_UP (2.5 m/s).
        f.run(7);
        assertThat(c.sample(f.now).verticalSpeed()).isBetween(1.5, 2.6);
    }
}
