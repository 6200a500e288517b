package org.mbcap.sim.export;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmPoint;
import org.mbcap.geo.UtmProjection;

/** Runs made up for the tests: a two-UAV encounter and fleets of any size. */
final class SyntheticRuns {

    /** Valencia, UTM zone 30N, reference altitude 20 m, as the paper's experiments. */
    static final GeoReference GEO = new GeoReference(UtmProjection.of(30, true), 20.0);
    static final UtmPoint ORIGIN = origin();

    /** The tracks and events of a run. */
    record Run(List<UavTrack> tracks, List<Marker> markers) {
    }

    private SyntheticRuns() {
    }

    private static UtmPoint origin() {
        UtmPoint p = GEO.projection().toUtm(new GeoPoint(39.4820, -0.3470, 0));
        return new UtmPoint(Math.rint(p.x()), Math.rint(p.y()), 0);
    }

    /** Returns the UTM point (dx, dy) metres from {@link #ORIGIN}, z metres up. */
    static UtmPoint at(double dx, double dy, double z) {
        return new UtmPoint(ORIGIN.x() + dx, ORIGIN.y() + dy, z);
    }

    /**
     * Two UAVs fly face to face along one line at 10 m/s; at t = 20 s both detect the risk and
     * stop; UAV 1 (lower id, lower priority) steps 7.6 m aside and grants the way; UAV 2
     * overtakes; both then finish their missions (paper §4.2, Fig. 2).
     */
    static Run faceToFace() {
        UtmPoint a0 = at(-300, 0, 30);
        UtmPoint a1 = at(300, 0, 30);
        FlightScript one = new FlightScript(1, a0, 0, 3.5).plan(a0, a1)
                .towardsUntil(a1, 10, 20, ProtocolState.NORMAL);
        FlightScript two = new FlightScript(2, a1, 0, 3.5).plan(a1, a0)
                .towardsUntil(a0, 10, 20, ProtocolState.NORMAL);
        UtmPoint risk1 = one.position();
        UtmPoint risk2 = two.position();
        one.holdUntil(23.5, ProtocolState.STAND_STILL);
        two.holdUntil(23.5, ProtocolState.STAND_STILL);
        UtmPoint stop1 = one.position();
        UtmPoint stop2 = two.position();
        one.offset(0, -7.6, 2.5, ProtocolState.MOVING_ASIDE);
        double goOn = one.now();
        two.holdUntil(goOn + 0.5, ProtocolState.STAND_STILL)
                .passThrough(at(one.position().x() - ORIGIN.x() - 25, 0, 30), 10,
                        ProtocolState.OVERTAKING);
        double passed = two.now();
        two.goTo(a0, 10, ProtocolState.NORMAL);
        one.holdUntil(passed, ProtocolState.GO_ON_PLEASE).goTo(a1, 10, ProtocolState.NORMAL);
        List<Marker> markers = List.of(
                new Marker(MarkerKind.RISK, 20, risk1, List.of(1L, 2L), "predicted paths meet"),
                new Marker(MarkerKind.RISK, 20, risk2, List.of(2L, 1L), "predicted paths meet"),
                new Marker(MarkerKind.STOP, 23.5, stop1, List.of(1L), "braked"),
                new Marker(MarkerKind.STOP, 23.5, stop2, List.of(2L), "braked"));
        return new Run(List.of(one.track(10), two.track(10)), markers);
    }

    /**
     * Returns {@code uavs} UAVs flying random missions over about 2 x 1.4 km, a third of them
     * going through a risk episode, with a few collisions and one emergency landing.
     */
    static Run fleet(int uavs, long seed) {
        SplittableRandom random = new SplittableRandom(seed);
        List<UavTrack> tracks = new ArrayList<>();
        List<Marker> markers = new ArrayList<>();
        for (int i = 0; i < uavs; i++) {
            long id = i + 1;
            UtmPoint start = at(random.nextDouble(-1000, 1000), random.nextDouble(-700, 700),
                    30 + 5 * (i % 5));
            double speed = random.nextDouble(6, 12);
            FlightScript f = new FlightScript(id, start, random.nextDouble(0, 20), 3.0);
            List<UtmPoint> waypoints = new ArrayList<>(List.of(start));
            int legs = random.nextInt(3, 6);
            for (int leg = 0; leg < legs; leg++) {
                waypoints.add(at(random.nextDouble(-1000, 1000), random.nextDouble(-700, 700),
                        start.z()));
            }
            f.plan(waypoints.toArray(new UtmPoint[0]));
            f.goTo(waypoints.get(1), speed, ProtocolState.NORMAL);
            boolean episode = i % 3 == 0;
            boolean emergency = i == 3 * (uavs / 6) && uavs > 3;
            for (int leg = 2; leg < waypoints.size(); leg++) {
                if (episode && leg == 2) {
                    double mid = f.now() + random.nextDouble(5, 20);
                    f.towardsUntil(waypoints.get(leg), speed, mid, ProtocolState.NORMAL);
                    markers.add(new Marker(MarkerKind.RISK, f.now(), f.position(),
                            List.of(id, id % uavs + 1), ""));
                    f.holdUntil(f.now() + random.nextDouble(2.5, 4), ProtocolState.STAND_STILL);
                    markers.add(new Marker(MarkerKind.STOP, f.now(), f.position(),
                            List.of(id), ""));
                    if (emergency) {
                        f.holdUntil(f.now() + 12, ProtocolState.EMERGENCY_LAND);
                        markers.add(new Marker(MarkerKind.EMERGENCY_LAND, f.now(),
                                f.position(), List.of(id), "deadlock not solved"));
                        break;
                    }
                    if (random.nextBoolean()) {
                        f.offset(7.6, 0, 2.5, ProtocolState.MOVING_ASIDE)
                                .holdUntil(f.now() + random.nextDouble(5, 14),
                                        ProtocolState.GO_ON_PLEASE);
                    } else {
                        f.holdUntil(f.now() + random.nextDouble(2, 6), ProtocolState.STAND_STILL)
                                .towardsUntil(waypoints.get(leg), speed,
                                        f.now() + random.nextDouble(8, 15),
                                        ProtocolState.OVERTAKING);
                    }
                }
                f.goTo(waypoints.get(leg), speed, ProtocolState.NORMAL);
            }
            UavTrack track = f.track(speed);
            tracks.add(track);
            if (i % 37 == 5 || i % 97 == 11) {
                TrackPoint p = track.flown().get(track.flown().size() / 2);
                MarkerKind kind = i % 97 == 11 ? MarkerKind.HARD_COLLISION
                        : MarkerKind.SOFT_COLLISION;
                markers.add(new Marker(kind, p.t(), p.position(), List.of(id, id % uavs + 1),
                        "closest 3.1 m"));
            }
        }
        return new Run(tracks, markers);
    }

    /**
     * Returns {@code uavs} UAVs wandering for {@code seconds} with a random-walk heading,
     * sampled at 1 Hz: long, wiggly tracks that no simplification can collapse.
     */
    static Run wanderingFleet(int uavs, int seconds, long seed) {
        SplittableRandom random = new SplittableRandom(seed);
        List<UavTrack> tracks = new ArrayList<>(uavs);
        List<Marker> markers = new ArrayList<>();
        for (int i = 0; i < uavs; i++) {
            double x = random.nextDouble(-5000, 5000);
            double y = random.nextDouble(-5000, 5000);
            double heading = random.nextDouble(0, 2 * Math.PI);
            List<TrackPoint> flown = new ArrayList<>(seconds + 1);
            List<UtmPoint> planned = new ArrayList<>();
            List<StateSpan> states = new ArrayList<>();
            double from = 0;
            for (int s = 0; s <= seconds; s++) {
                heading += random.nextDouble(-0.25, 0.25);
                x += 8 * Math.sin(heading);
                y += 8 * Math.cos(heading);
                if (Math.abs(x) > 5000 || Math.abs(y) > 5000) {
                    heading += Math.PI;
                }
                UtmPoint p = at(x, y, 40);
                flown.add(new TrackPoint(s, p, heading, 8, 0));
                if (s % 60 == 0) {
                    planned.add(p);
                }
                if (s % 600 == 300 && random.nextInt(4) == 0) {
                    states.add(new StateSpan(from, s, ProtocolState.NORMAL));
                    states.add(new StateSpan(s, s + 5, ProtocolState.STAND_STILL));
                    from = s + 5;
                    markers.add(new Marker(MarkerKind.RISK, s, p, List.of(i + 1L), ""));
                }
            }
            states.add(new StateSpan(from, Math.max(from, seconds), ProtocolState.NORMAL));
            tracks.add(new UavTrack(i + 1, "UAV " + (i + 1), 8, planned, flown, states));
        }
        return new Run(tracks, markers);
    }

    /** Returns the position of {@code track} at sample time {@code t}, the closest sample. */
    static UtmPoint positionAt(UavTrack track, double t) {
        TrackPoint best = track.flown().get(0);
        for (TrackPoint p : track.flown()) {
            if (Math.abs(p.t() - t) < Math.abs(best.t() - t)) {
                best = p;
            }
        }
        return best.position();
    }
}
