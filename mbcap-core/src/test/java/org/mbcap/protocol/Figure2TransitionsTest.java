package org.mbcap.protocol;

import static org.assertj.core.api.Assertions.assertThat;
import static org.mbcap.protocol.Fixtures.SECOND;
import static org.mbcap.protocol.Fixtures.at;
import static org.mbcap.protocol.Fixtures.plan;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.OptionalDouble;
import java.util.OptionalInt;
import java.util.OptionalLong;
import java.util.Set;
import java.util.TreeSet;
import java.util.stream.Collectors;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.mbcap.beacon.Beacon;
import org.mbcap.beacon.HeardBeacon;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.copter.FlightMode;
import org.mbcap.copter.Telemetry;
import org.mbcap.geo.UtmPoint;
import org.mbcap.mission.FlightPlan;

/**
 * Paper Fig. 2 as a table ({@code figure2-transitions.txt}, beside this class): a row per
 * transition a-k, per timeout and per input that must change nothing, each (state, input) ->
 * (next state, commands) for one step of {@link Figure2} under MBCAP-e, its effects applied as
 * a node applies them (a refused attempt leaves its {@code ifRefused} state). The file's head
 * says how to read and write a row.
 */
class Figure2TransitionsTest {

    private static final String TABLE = "figure2-transitions.txt";
    private static final long NOW = 1_000 * SECOND;
    /** The own mission: it ends at waypoint 2. */
    private static final FlightPlan PLAN = plan(at(-100, 0), at(1000, 0));
    private static final MbcapParams E = MbcapParams.MBCAP_E;

    /** One row of the table. */
    record Row(int line, String fig, String name, long me, String before, String input,
            String heard, String after, String commands) {

        @Override
        public String toString() {
            return fig + ": " + name;
        }
    }

    static List<Row> rows() throws IOException {
        List<Row> rows = new ArrayList<>();
        try (InputStream in = Figure2TransitionsTest.class.getResourceAsStream(TABLE);
                BufferedReader r = new BufferedReader(new InputStreamReader(in,
                        StandardCharsets.UTF_8))) {
            int n = 0;
            for (String line = r.readLine(); line != null; line = r.readLine()) {
                n++;
                if (line.isBlank() || line.startsWith("#")) {
                    continue;
                }
                String[] c = line.split("\\|", -1);
                if (c.length != 8) {
                    throw new IllegalArgumentException(TABLE + ":" + n + ": 8 columns expected, "
                            + c.length + " found");
                }
                rows.add(new Row(n, c[0].trim(), c[1].trim(), Long.parseLong(c[2].trim()),
                        c[3].trim(), c[4].trim(), c[5].trim(), c[6].trim(), c[7].trim()));
            }
        }
        return rows;
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("rows")
    void row(Row row) {
        Map<Long, HeardBeacon> heard = heard(row.heard());
        DetectorState before = state(row.before(), heard);
        Options in = Options.parse(row.input());
        Step step = new Figure2(row.me(), E, PLAN).step(before, input(in, before, heard));
        List<String> commands = new ArrayList<>();
        DetectorState after = apply(step, in.has("refuse"), commands);
        String where = TABLE + ":" + row.line() + " (" + row.name() + ")";
        assertThat(String.join(",", commands)).as(where + ": commands")
                .isEqualTo(row.commands().equals("-") ? "" : row.commands().replace(" ", ""));
        check(after, row.after(), where);
    }

    /** Every letter of Fig. 2 has its row, and so do the timeouts. */
    @Test
    void everyTransitionOfFigure2HasARow() throws IOException {
        Set<String> letters = rows().stream().map(Row::fig).collect(Collectors.toCollection(
                TreeSet::new));
        assertThat(letters).containsExactly("-", "a", "b", "c", "d", "e", "f", "g", "h", "i",
                "j", "k");
        assertThat(rows()).extracting(Row::name).doesNotHaveDuplicates();
    }

    /**
     * The end of overtaking (row i) is {@code overtakenDistance} from the other, not the risk
     * distance it used to borrow: the other 31.6 m away ends it at the paper's 20 m, and at a
     * 25 m risk distance, but not at a 40 m overtaken distance.
     */
    @Test
    void theEndOfOvertakingHasItsOwnDistance() throws IOException {
        Row i = rows().stream().filter(r -> r.fig().equals("i")).findFirst().orElseThrow();
        Map<Long, HeardBeacon> heard = heard(i.heard());
        DetectorState before = state(i.before(), heard);
        DetectorInput in = input(Options.parse(i.input()), before, heard);
        MbcapParams wideRisk = MbcapParamsJson.withOverrides(E, MbcapParamsJson.toTree(E)
                .removeAll().put("riskDistance", 40));
        MbcapParams farEnd = MbcapParamsJson.withOverrides(E, MbcapParamsJson.toTree(E)
                .removeAll().put("overtakenDistance", 40));
        assertThat(new Figure2(i.me(), wideRisk, PLAN).step(before, in).next().stage())
                .isInstanceOf(Stage.Normal.class);
        assertThat(new Figure2(i.me(), farEnd, PLAN).step(before, in).next().stage())
                .isInstanceOf(Stage.Overtaking.class);
    }

    // ---- applying a step as a node does ---------------------------------------------------

    private static DetectorState apply(Step step, boolean refuse, List<String> commands) {
        DetectorState next = step.next();
        for (Step.Effect e : step.effects()) {
            if (e instanceof Step.Effect.Order o) {
                commands.add(name(o.command()));
            } else if (e instanceof Step.Effect.Attempt a) {
                commands.add(name(a.command()));
                if (refuse) {
                    next = a.ifRefused();
                    break;
                }
            }
        }
        return next;
    }

    private static String name(CopterCommand c) {
        if (c instanceof CopterCommand.GoTo) {
            return "goto";
        }
        return c.getClass().getSimpleName().toLowerCase();
    }

    // ---- reading the columns ------------------------------------------------------------------

    /** Space-separated {@code key=value} options and bare flags, after a leading word. */
    private record Options(String word, Map<String, String> values) {

        static Options parse(String text) {
            String[] tokens = text.trim().split("\\s+");
            Map<String, String> values = new LinkedHashMap<>();
            for (int i = 1; i < tokens.length; i++) {
                int eq = tokens[i].indexOf('=');
                if (eq < 0) {
                    values.put(tokens[i], "");
                } else {
                    values.put(tokens[i].substring(0, eq), tokens[i].substring(eq + 1));
                }
            }
            return new Options(tokens[0], values);
        }

        boolean has(String key) {
            return values.containsKey(key);
        }

        String get(String key, String otherwise) {
            return values.getOrDefault(key, otherwise);
        }

        long id(String key) {
            return Long.parseLong(values.get(key));
        }

        /** A time in seconds relative to the step, as node nanoseconds. */
        long time(String key) {
            return NOW + Math.round(Double.parseDouble(values.get(key)) * SECOND);
        }

        OptionalLong optionalTime(String key) {
            return has(key) ? OptionalLong.of(time(key)) : OptionalLong.empty();
        }
    }

    private static Map<Long, HeardBeacon> heard(String column) {
        Map<Long, HeardBeacon> out = new LinkedHashMap<>();
        if (column.equals("-")) {
            return out;
        }
        for (String spec : column.split(";")) {
            String[] idAndRest = spec.trim().split(":", 2);
            long id = Long.parseLong(idAndRest[0]);
            Options o = Options.parse(idAndRest[1]);
            Beacon b = new Beacon(id, Integer.parseInt(o.get("event", "0")),
                    ProtocolState.valueOf(o.word()), o.has("landing"),
                    o.has("avoiding") ? o.id("avoiding") : Beacon.NO_UAV, 10f, 10f, 0,
                    path(o.get("path", "crossing")));
            out.put(id, HeardBeacon.received(b, NOW));
        }
        return out;
    }

    private static List<UtmPoint> path(String name) {
        List<UtmPoint> pts = new ArrayList<>();
        switch (name) {
            case "crossing" -> {
                for (int j = 0; j < 12; j++) {
                    pts.add(at(30, -30 + 5 * j));
                }
            }
            case "far" -> {
                for (int j = 0; j < 12; j++) {
                    pts.add(at(1000 + 5 * j, 1000));
                }
            }
            case "headon" -> pts.addAll(List.of(at(60, 0), at(-500, 0)));
            case "beside" -> pts.addAll(List.of(at(60, 100), at(60, 600)));
            case "behind" -> pts.add(at(-30, 10));
            case "near" -> pts.add(at(-10, 5));
            default -> throw new IllegalArgumentException("unknown path " + name);
        }
        return pts;
    }

    /** The partner's beacon before the step: the heard one, or a crossing one heard 1 s ago. */
    private static Optional<HeardBeacon> partnerBeacon(Options o, String key,
            Map<Long, HeardBeacon> heard) {
        if (o.has("silent")) {
            return Optional.empty();
        }
        long id = o.id(key);
        HeardBeacon h = heard.get(id);
        Beacon b = h != null ? h.beacon() : new Beacon(id, 0, ProtocolState.NORMAL, false,
                Beacon.NO_UAV, 10f, 10f, 0, path("crossing"));
        if (o.has("partnerEvent")) {
            b = new Beacon(id, Integer.parseInt(o.get("partnerEvent", "0")), b.state(),
                    b.landing(), b.idAvoiding(), b.plannedSpeed(), b.speed(), b.ageNanos(),
                    b.points());
        }
        return Optional.of(HeardBeacon.received(b, NOW - SECOND));
    }

    private static DetectorState state(String column, Map<Long, HeardBeacon> heard) {
        Options o = Options.parse(column);
        Stage stage = switch (o.word()) {
            case "Idle" -> new Stage.Idle();
            case "Normal" -> new Stage.Normal(o.time("since"), o.has("partner")
                    ? partnerBeacon(o, "partner", heard) : Optional.empty());
            case "Braking" -> new Stage.Braking(o.has("normalSince") ? o.time("normalSince")
                    : NOW - 30 * SECOND, partnerBeacon(o, "risky", heard).orElseThrow(),
                    o.time("since"));
            case "StandStill" -> new Stage.StandStill(o.time("since"), o.id("partner"),
                    partnerBeacon(o, "partner", heard));
            case "MovingAside" -> {
                String[] xy = o.get("spot", "0,-8").split(",");
                yield new Stage.MovingAside(o.time("since"), o.id("partner"),
                        partnerBeacon(o, "partner", heard), at(Double.parseDouble(xy[0]),
                        Double.parseDouble(xy[1])), o.optionalTime("arrived"),
                        o.optionalTime("asked"));
            }
            case "GoOnPlease" -> new Stage.GoOnPlease(o.time("since"), o.id("partner"),
                    partnerBeacon(o, "partner", heard));
            case "Overtaking" -> new Stage.Overtaking(o.time("since"), o.id("partner"),
                    partnerBeacon(o, "partner", heard));
            case "EmergencyLand" -> new Stage.EmergencyLand(o.time("since"),
                    o.optionalTime("asked"));
            default -> throw new IllegalArgumentException("unknown stage " + o.word());
        };
        Optional<DetectorState.Ignored> ignored = Optional.empty();
        if (o.has("ignored")) {
            String[] idAt = o.get("ignored", "").split("@");
            ignored = Optional.of(new DetectorState.Ignored(Long.parseLong(idAt[0]),
                    NOW + Math.round(Double.parseDouble(idAt[1]) * SECOND)));
        }
        return new DetectorState(stage, Integer.parseInt(o.get("event", "0")), ignored,
                Map.of(), o.has("hidden") ? OptionalInt.of(Integer.parseInt(o.get("hidden",
                "1"))) : OptionalInt.empty(), o.optionalTime("resumeAsked"),
                ProtocolActivity.valueOf(o.get("activity", "ACTIVE")),
                new DetectorState.Counts(0, 0, 0));
    }

    private static DetectorInput input(Options o, DetectorState before,
            Map<Long, HeardBeacon> heard) {
        return switch (o.word()) {
            case "tick" -> new DetectorInput.Tick(NOW, Optional.of(motion(o)), o.has("own")
                    ? Optional.empty() : Optional.of(ownPrediction(before)),
                    !o.get("link", "up").equals("down"), List.copyOf(heard.values()));
            case "sample" -> new DetectorInput.Sample(NOW, motion(o));
            case "resume" -> new DetectorInput.ResumeFromHold(NOW);
            case "hold" -> new DetectorInput.Overridden(NOW, ProtocolActivity.PAUSED);
            default -> throw new IllegalArgumentException("unknown input " + o.word());
        };
    }

    private static MotionState motion(Options o) {
        String[] xy = o.get("at", "0,0").split(",");
        UtmPoint here = at(Double.parseDouble(xy[0]), Double.parseDouble(xy[1]));
        Telemetry t = new Telemetry(NOW, here, Double.parseDouble(o.get("speed", "10")), 0,
                Math.PI / 2, FlightMode.valueOf(o.get("mode", "AUTO")),
                !o.get("armed", "yes").equals("no"), Integer.parseInt(o.get("reached", "1")),
                OptionalDouble.empty());
        return new MotionState(t, 0, List.of(at(-10, 0), at(-5, 0), here));
    }

    /** Twelve points 5 m apart heading east from the own position, captured now. */
    private static OwnPrediction ownPrediction(DetectorState before) {
        List<UtmPoint> pts = new ArrayList<>();
        for (int k = 0; k < 12; k++) {
            pts.add(at(5 * k, 0));
        }
        return new OwnPrediction(NOW, before.stage().published(), 10, pts);
    }

    // ---- checking the expected state ----------------------------------------------------------

    private static void check(DetectorState s, String column, String where) {
        Options o = Options.parse(column);
        Stage stage = s.stage();
        assertThat(stage.getClass().getSimpleName()).as(where + ": stage").isEqualTo(o.word());
        Map<String, Object> actual = new HashMap<>();
        Map<String, Object> expected = new HashMap<>();
        for (Map.Entry<String, String> e : o.values().entrySet()) {
            String v = e.getValue();
            Object want;
            Object got;
            switch (e.getKey()) {
                case "partner" -> {
                    want = v.equals("none") ? Beacon.NO_UAV : Long.parseLong(v);
                    got = stage.partnerId();
                }
                case "since" -> {
                    want = o.time("since");
                    got = since(stage);
                }
                case "silent" -> {
                    want = true;
                    got = stage.partner().isEmpty();
                }
                case "event" -> {
                    want = Integer.parseInt(v);
                    got = s.event();
                }
                case "risks" -> {
                    want = Integer.parseInt(v);
                    got = s.counts().risksDetected();
                }
                case "solved" -> {
                    want = Integer.parseInt(v);
                    got = s.counts().deadlocksSolved();
                }
                case "failed" -> {
                    want = Integer.parseInt(v);
                    got = s.counts().deadlocksFailed();
                }
                case "resumeAsked" -> {
                    want = v.equals("none") ? OptionalLong.empty() : o.optionalTime(e.getKey());
                    got = s.resumeAskedAt();
                }
                case "asked" -> {
                    want = v.equals("none") ? OptionalLong.empty() : o.optionalTime(e.getKey());
                    got = stage instanceof Stage.MovingAside m ? m.goToAskedAt()
                            : ((Stage.EmergencyLand) stage).landAskedAt();
                }
                case "hidden" -> {
                    want = true;
                    got = s.pathHiddenAt().isPresent();
                }
                case "projected" -> {
                    want = true;
                    got = s.pathHiddenAt().isEmpty();
                }
                case "activity" -> {
                    want = ProtocolActivity.valueOf(v);
                    got = s.activity();
                }
                case "ignored" -> {
                    want = v.equals("none") ? Optional.empty() : Optional.of(Long.parseLong(v));
                    got = s.ignored().map(DetectorState.Ignored::uav);
                }
                default -> throw new IllegalArgumentException(where + ": unknown field "
                        + e.getKey());
            }
            expected.put(e.getKey(), want);
            actual.put(e.getKey(), got);
        }
        assertThat(actual).as(where + ": " + s).isEqualTo(expected);
    }

    private static long since(Stage s) {
        if (s instanceof Stage.Normal x) {
            return x.since();
        }
        if (s instanceof Stage.Braking x) {
            return x.since();
        }
        if (s instanceof Stage.StandStill x) {
            return x.since();
        }
        if (s instanceof Stage.MovingAside x) {
            return x.since();
        }
        if (s instanceof Stage.GoOnPlease x) {
            return x.since();
        }
        if (s instanceof Stage.Overtaking x) {
            return x.since();
        }
        return ((Stage.EmergencyLand) s).since();
    }
}
