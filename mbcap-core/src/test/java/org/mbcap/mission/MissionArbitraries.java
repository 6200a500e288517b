package org.mbcap.mission;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import org.mbcap.geo.GeoPoint;
import org.mbcap.mission.KmlMissionOptions.MissionEnd;

/** Generates valid missions for the round-trip properties. */
final class MissionArbitraries {

    private static final MissionFrame RELATIVE = MissionFrame.GLOBAL_RELATIVE_ALT;
    private static final GeoPoint NO_POSITION = new GeoPoint(0, 0, 0);

    private MissionArbitraries() {
    }

    /** Holds missions together with the KML options they were made for. */
    record KmlCase(KmlMissionOptions options, List<Mission> missions) {
    }

    /**
     * Generates missions as WPL can carry them: a home, a take-off, 1..50 waypoints or spline
     * waypoints in any frame with any parameters, and an optional LAND or RTL.
     */
    static Arbitrary<Mission> wplMissions() {
        Arbitrary<MissionItem> middle = Combinators.combine(
                Arbitraries.of(MissionCommand.WAYPOINT, MissionCommand.SPLINE_WAYPOINT),
                Arbitraries.of(MissionFrame.class), positions(), params().list().ofSize(4),
                Arbitraries.of(true, false))
                .as((command, frame, position, p, autocontinue) -> new MissionItem(command,
                        frame, position, p.get(0), p.get(1), p.get(2), p.get(3), autocontinue));
        Arbitrary<Optional<MissionItem>> end = Combinators.combine(
                Arbitraries.of(MissionCommand.LAND, MissionCommand.RETURN_TO_LAUNCH),
                Arbitraries.of(MissionFrame.MISSION, RELATIVE, MissionFrame.GLOBAL),
                Arbitraries.of(true, false))
                .as((command, frame, autocontinue) -> new MissionItem(command, frame,
                        NO_POSITION, 0, 0, 0, 0, autocontinue))
                .optional(0.6);
        return Combinators.combine(positions(), takeoffs(), middle.list().ofMinSize(1)
                .ofMaxSize(50), end)
                .as((home, takeoff, waypoints, last) -> new Mission(Optional.of(home),
                        items(takeoff, waypoints, last), Optional.empty()));
    }

    /**
     * Generates 1..3 missions as KML carries them: a take-off and 1..50 waypoints in frame
     * GLOBAL_RELATIVE_ALT, with the hover delay and the end the options say.
     */
    static Arbitrary<KmlCase> kmlCases() {
        Arbitrary<KmlMissionOptions> options = Combinators.combine(
                Arbitraries.of(MissionEnd.class),
                Arbitraries.doubles().between(0, 60).ofScale(2))
                .as((end, delay) -> new KmlMissionOptions(1, end, delay));
        return options.flatMap(kml -> kmlMission(kml).list().ofMinSize(1).ofMaxSize(3)
                .map(missions -> new KmlCase(kml, missions)));
    }

    private static Arbitrary<Mission> kmlMission(KmlMissionOptions options) {
        Arbitrary<MissionItem> waypoint = positions().map(position -> new MissionItem(
                MissionCommand.WAYPOINT, RELATIVE, position, options.waypointDelay(), 0, 0, 0,
                true));
        Optional<MissionItem> end = switch (options.missionEnd()) {
            case UNMODIFIED -> Optional.empty();
            case LAND -> Optional.of(new MissionItem(MissionCommand.LAND, RELATIVE, NO_POSITION,
                    0, 0, 0, 0, false));
            case RTL -> Optional.of(new MissionItem(MissionCommand.RETURN_TO_LAUNCH, RELATIVE,
                    NO_POSITION, 0, 0, 0, 0, false));
        };
        return Combinators.combine(takeoffs(), waypoint.list().ofMinSize(1).ofMaxSize(50))
                .as((takeoff, waypoints) -> new Mission(items(takeoff, waypoints, end)));
    }

    private static Arbitrary<MissionItem> takeoffs() {
        return positions().map(position -> MissionItem.of(MissionCommand.TAKEOFF, RELATIVE,
                position));
    }

    /** Generates positions with coarse and full-precision degrees and altitudes 1..500 m. */
    private static Arbitrary<GeoPoint> positions() {
        return Combinators.combine(degrees(90), degrees(180),
                Arbitraries.doubles().between(1, 500).ofScale(4))
                .as(GeoPoint::new);
    }

    private static Arbitrary<Double> degrees(double limit) {
        return Arbitraries.oneOf(
                Arbitraries.doubles().between(-limit, limit).ofScale(7),
                Arbitraries.doubles().between(-limit, limit).ofScale(17));
    }

    private static Arbitrary<Double> params() {
        return Arbitraries.oneOf(Arbitraries.just(0.0),
                Arbitraries.doubles().between(-1000, 1000).ofScale(6));
    }

    private static List<MissionItem> items(MissionItem takeoff, List<MissionItem> waypoints,
            Optional<MissionItem> end) {
        List<MissionItem> items = new ArrayList<>();
        items.add(takeoff);
        items.addAll(waypoints);
        end.ifPresent(items::add);
        return items;
    }
}
