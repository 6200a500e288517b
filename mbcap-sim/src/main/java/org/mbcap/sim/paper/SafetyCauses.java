package org.mbcap.sim.paper;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;

/**
 * Classifies each hard collision of a run by its cause (issue 20), from the run's own event
 * log ({@code events.jsonl}: {@code state}, {@code risk} and {@code collision} lines). The rules
 * look at the two UAVs' protocol states when the hard event starts, first match wins:
 *
 * <ol>
 *   <li>a landing UAV is involved (the collision line says so);
 *   <li>one resumed ("overtaken") within {@value #FALSE_OVERTAKEN} s from the other while
 *       the other's last state change was about a third UAV: a false "overtaken";
 *   <li>one of them is, or was within {@value #AFTER_OVERTAKING} s, Overtaking a partner P that
 *       is not the other: the other was stopped (Stand still, Moving aside, Go on please, or
 *       braking after a risk within {@value #BRAKING} s) for the overtaker itself, for P, or for
 *       a fourth UAV, or it was moving;
 *   <li>one was Overtaking the other, which had moved aside for it: the spot was too close;
 *   <li>the two had finished a situation with each other within {@value #RECHECK} s (the
 *       recheck window);
 *   <li>one returned to Normal within {@value #RESUMING} s and the other was stopped for a
 *       third UAV;
 *   <li>a risk between the two was detected within {@value #RISK_WINDOW} s, or one has the
 *       other as partner: detected too late (turns, one-sided detection);
 *   <li>else neither detected the other.
 * </ol>
 */
public final class SafetyCauses {

    /** After Overtaking ends, how long a collision still counts as the overtaker's [s]. */
    static final double AFTER_OVERTAKING = 10;
    /** How long after a risk a UAV still in Normal counts as braking for it [s]. */
    static final double BRAKING = 5;
    /** The recheck window after a situation ends (MBCAP's 5 s) [s]. */
    static final double RECHECK = 5;
    /** How long after a false "overtaken" a collision is put down to it [s]. */
    static final double FALSE_OVERTAKEN = 20;
    /** How long after a return to Normal a UAV counts as resuming [s]. */
    static final double RESUMING = 10;
    /** How far back a risk between the two counts [s]. */
    static final double RISK_WINDOW = 30;

    /** A cause of a hard collision; {@link #key()} is its CSV name. */
    public enum Cause {
        /** Paper §5.4.2: the overtaker runs into a third UAV stopped for the overtaker. */
        BLIND_STOPPED_FOR_OVERTAKER("blind-stopped-for-overtaker", "overtaker blind to a third "
                + "UAV stopped for the overtaker itself (the paper's Section 5.4.2 case)"),
        /** The overtaker runs into a UAV stopped for the UAV being overtaken. */
        BLIND_STOPPED_FOR_SAME("blind-stopped-for-same", "overtaker blind to a UAV stopped for "
                + "the same UAV being overtaken"),
        /** The overtaker runs into a UAV stopped for a fourth UAV. */
        BLIND_STOPPED_FOR_FOURTH("blind-stopped-for-fourth", "overtaker blind to a UAV stopped "
                + "for a fourth UAV"),
        /** The overtaker runs into a moving third UAV. */
        BLIND_MOVING("blind-moving", "overtaker blind to a moving third UAV"),
        /** A landing UAV is involved (the protocol is off while landing). */
        LANDING("landing", "landing UAV involved (protocol off while landing)"),
        /** A resuming UAV runs into a third UAV stopped nearby. */
        RESUMING_INTO_STOPPED("resuming-into-stopped", "resuming UAV runs into a third UAV "
                + "stopped nearby"),
        /** A UAV resumed because its partner finished with a third UAV. */
        FALSE_OVERTAKEN("false-overtaken", "false \"overtaken\": a UAV resumes because its "
                + "partner finished with a third UAV"),
        /** The two meet again inside the recheck window. */
        MET_AGAIN("met-again", "two UAVs meet again inside the 5 s recheck window"),
        /** The two detected each other too late. */
        DETECTED_TOO_LATE("detected-too-late", "two UAVs detected too late (turns, one-sided "
                + "detection)"),
        /** The moved-aside UAV's spot was too close to the overtaker's path. */
        MOVE_ASIDE_TOO_CLOSE("move-aside-too-close", "move-aside spot too close"),
        /** Neither UAV detected the other. */
        NOT_DETECTED("not-detected", "neither UAV detected the other"),
        /** The run flew without protocol. */
        NO_PROTOCOL("no-protocol", "no protocol flown");

        private final String key;
        private final String label;

        Cause(String key, String label) {
            this.key = key;
            this.label = label;
        }

        /** Returns the CSV name. */
        public String key() {
            return key;
        }

        /** Returns the description for tables. */
        public String label() {
            return label;
        }
    }

    /** One hard collision and its cause. */
    public record Classified(long uavA, long uavB, double start, Cause cause) {
    }

    private record Change(double t, String from, String to, long other, String reason) {
    }

    private record Risk(double t, long other) {
    }

    /** What a UAV was doing at a moment: its state and partner. */
    private record Doing(String state, long other) {
        boolean stopped() {
            return state.equals("STAND_STILL") || state.equals("MOVING_ASIDE")
                    || state.equals("GO_ON_PLEASE") || state.equals("BRAKING")
                    || state.equals("EMERGENCY_LAND");
        }
    }

    private final Map<Long, List<Change>> changes = new HashMap<>();
    private final Map<Long, List<Risk>> risks = new HashMap<>();
    private final List<JsonNode> hard = new ArrayList<>();

    private SafetyCauses(List<JsonNode> lines) {
        for (JsonNode l : lines) {
            long uav = l.path("uav").asLong();
            double t = l.path("t").asDouble();
            switch (l.path("event").asText()) {
                case "state" -> changes.computeIfAbsent(uav, k -> new ArrayList<>()).add(
                        new Change(t, l.path("from").asText(), l.path("to").asText(),
                                l.path("other").asLong(-1), l.path("reason").asText("")));
                case "risk" -> risks.computeIfAbsent(uav, k -> new ArrayList<>()).add(
                        new Risk(t, l.path("other").asLong(-1)));
                case "collision" -> {
                    if (l.path("severity").asText().equals("HARD")) {
                        hard.add(l);
                    }
                }
                default -> {
                }
            }
        }
        // The log is written in time order per UAV; sort anyway, stably, for crafted logs.
        changes.values().forEach(c -> c.sort(Comparator.comparingDouble(Change::t)));
        risks.values().forEach(r -> r.sort(Comparator.comparingDouble(Risk::t)));
        hard.sort(Comparator.comparingDouble((JsonNode l) -> l.path("start").asDouble())
                .thenComparingLong(l -> l.path("uav").asLong())
                .thenComparingLong(l -> l.path("other").asLong()));
    }

    /**
     * Classifies every hard collision in {@code lines} (parsed event-log lines), in order of
     * start; with {@code protocolOn} false each is {@link Cause#NO_PROTOCOL}.
     */
    public static List<Classified> classify(List<JsonNode> lines, boolean protocolOn) {
        SafetyCauses c = new SafetyCauses(lines);
        List<Classified> out = new ArrayList<>();
        for (JsonNode l : c.hard) {
            long a = l.path("uav").asLong();
            long b = l.path("other").asLong();
            double ts = l.path("start").asDouble();
            Cause cause = !protocolOn ? Cause.NO_PROTOCOL
                    : l.path("landing").asBoolean() ? Cause.LANDING : c.cause(a, b, ts);
            out.add(new Classified(a, b, ts, cause));
        }
        return out;
    }

    private Cause cause(long a, long b, double ts) {
        for (long[] xy : new long[][] {{a, b}, {b, a}}) {
            if (falseOvertaken(xy[0], xy[1], ts)) {
                return Cause.FALSE_OVERTAKEN;
            }
        }
        for (long[] xy : new long[][] {{a, b}, {b, a}}) {
            Optional<Cause> c = overtaker(xy[0], xy[1], ts);
            if (c.isPresent()) {
                return c.get();
            }
        }
        for (long[] xy : new long[][] {{a, b}, {b, a}}) {
            if (movedAsideFor(xy[0], xy[1], ts)) {
                return Cause.MOVE_ASIDE_TOO_CLOSE;
            }
        }
        if (finishedWith(a, b, ts) || finishedWith(b, a, ts)) {
            return Cause.MET_AGAIN;
        }
        for (long[] xy : new long[][] {{a, b}, {b, a}}) {
            Optional<Change> back = lastTo(xy[0], "NORMAL", ts, RESUMING);
            Doing other = doing(xy[1], ts);
            if (back.isPresent() && other.stopped() && other.other() != xy[0]) {
                return Cause.RESUMING_INTO_STOPPED;
            }
        }
        if (riskBetween(a, b, ts) || riskBetween(b, a, ts) || doing(a, ts).other() == b
                || doing(b, ts).other() == a) {
            return Cause.DETECTED_TOO_LATE;
        }
        return Cause.NOT_DETECTED;
    }

    /** X Overtaking (or just done overtaking) a partner P other than Y: why it hit Y. */
    private Optional<Cause> overtaker(long x, long y, double ts) {
        Doing dx = doing(x, ts);
        long p;
        if (dx.state().equals("OVERTAKING")) {
            p = dx.other();
        } else {
            Optional<Change> left = lastFrom(x, "OVERTAKING", ts, AFTER_OVERTAKING);
            if (left.isEmpty()) {
                return Optional.empty();
            }
            p = left.get().other();
        }
        if (p == y) {
            return Optional.empty();
        }
        Doing dy = doing(y, ts);
        if (!dy.stopped()) {
            return Optional.of(Cause.BLIND_MOVING);
        }
        return Optional.of(dy.other() == x ? Cause.BLIND_STOPPED_FOR_OVERTAKER
                : dy.other() == p ? Cause.BLIND_STOPPED_FOR_SAME
                : Cause.BLIND_STOPPED_FOR_FOURTH);
    }

    /** X is (or just was) Overtaking Y, and Y moved aside for X in the last two minutes. */
    private boolean movedAsideFor(long x, long y, double ts) {
        Doing dx = doing(x, ts);
        boolean overtakingY = dx.state().equals("OVERTAKING") && dx.other() == y
                || lastFrom(x, "OVERTAKING", ts, AFTER_OVERTAKING).map(c -> c.other() == y)
                        .orElse(false);
        if (!overtakingY) {
            return false;
        }
        for (Change c : changes.getOrDefault(y, List.of())) {
            if (c.t() <= ts && ts - c.t() <= 120 && c.to().equals("MOVING_ASIDE")
                    && c.other() == x) {
                return true;
            }
        }
        return false;
    }

    /**
     * X resumed on "overtaken" lately from partner Y, while Y's last change was about a third
     * UAV: Y had not overtaken X at all.
     */
    private boolean falseOvertaken(long x, long y, double ts) {
        for (Change c : changes.getOrDefault(x, List.of())) {
            if (c.t() > ts || ts - c.t() > FALSE_OVERTAKEN || !c.to().equals("NORMAL")
                    || !c.reason().equals("overtaken") || c.other() != y) {
                continue;
            }
            long p = c.other();
            Change last = null;
            for (Change pc : changes.getOrDefault(p, List.of())) {
                if (pc.t() <= c.t()) {
                    last = pc;
                }
            }
            if (last != null && last.other() != x) {
                return true;
            }
        }
        return false;
    }

    /** X finished a situation with Y (back to Normal) at most the recheck window ago. */
    private boolean finishedWith(long x, long y, double ts) {
        return lastTo(x, "NORMAL", ts, RECHECK).map(c -> c.other() == y).orElse(false);
    }

    private boolean riskBetween(long x, long y, double ts) {
        for (Risk r : risks.getOrDefault(x, List.of())) {
            if (r.other() == y && r.t() <= ts && ts - r.t() <= RISK_WINDOW) {
                return true;
            }
        }
        return false;
    }

    /** X's state and partner at {@code t}; Normal after a risk counts as braking for it. */
    private Doing doing(long x, double t) {
        Change last = null;
        for (Change c : changes.getOrDefault(x, List.of())) {
            if (c.t() <= t) {
                last = c;
            }
        }
        String state = last == null ? "NORMAL" : last.to();
        long other = last == null || state.equals("NORMAL") ? -1 : last.other();
        if (state.equals("NORMAL")) {
            double since = last == null ? Double.NEGATIVE_INFINITY : last.t();
            Risk braking = null;
            for (Risk r : risks.getOrDefault(x, List.of())) {
                if (r.t() <= t && r.t() >= since && t - r.t() <= BRAKING) {
                    braking = r;
                }
            }
            if (braking != null) {
                return new Doing("BRAKING", braking.other());
            }
        }
        return new Doing(state, other);
    }

    private Optional<Change> lastFrom(long x, String state, double ts, double window) {
        Change found = null;
        for (Change c : changes.getOrDefault(x, List.of())) {
            if (c.t() <= ts && ts - c.t() <= window && c.from().equals(state)) {
                found = c;
            }
        }
        return Optional.ofNullable(found);
    }

    private Optional<Change> lastTo(long x, String state, double ts, double window) {
        Change found = null;
        for (Change c : changes.getOrDefault(x, List.of())) {
            if (c.t() <= ts && ts - c.t() <= window && c.to().equals(state)) {
                found = c;
            }
        }
        return Optional.ofNullable(found);
    }
}
