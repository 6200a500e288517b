package org.mbcap.sim.scenario;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.Optional;
import java.util.Set;
import java.util.TreeSet;

/**
 * Reads a scenario's {@code "faults"} object (scenarios/README.md, "Faults"):
 * <pre>{@code
 * "faults": {
 *   "beaconLoss": 0.3,
 *   "burstLoss": {"meanLoss": 0.2, "meanBurstFrames": 10},
 *   "latency": {"extra": 0.25, "jitter": 0.1},
 *   "radioDeath": {"uav": 1, "afterFirstRisk": 2},
 *   "linkDrop": {"uav": 2, "afterFirstRisk": 0, "duration": 10},
 *   "clockJump": {"uav": 1, "at": 60, "jump": -10},
 *   "nonCooperative": [3]
 * }
 * }</pre>
 * A trigger is {@code "at"} (seconds into the run) or {@code "afterFirstRisk"} (seconds after
 * the first UAV leaves NORMAL).
 */
final class FaultFields {

    private FaultFields() {
    }

    static FaultSpec faults(JsonFields root) throws ScenarioException {
        Optional<JsonFields> o = root.object("faults");
        if (o.isEmpty()) {
            return FaultSpec.NONE;
        }
        JsonFields f = o.get();
        f.allowOnly("beaconLoss", "burstLoss", "latency", "radioDeath", "linkDrop", "clockJump",
                "nonCooperative", "spoofer");
        double loss = f.number("beaconLoss", 0, 0, 1, "");
        Optional<FaultSpec.BurstLoss> burst = Optional.empty();
        if (f.has("burstLoss")) {
            JsonFields b = f.object("burstLoss").orElseThrow();
            b.allowOnly("meanLoss", "meanBurstFrames");
            burst = Optional.of(new FaultSpec.BurstLoss(b.requiredNumber("meanLoss", 0, 0.95, ""),
                    b.number("meanBurstFrames", 10, 1, 1e6, " frames")));
        }
        Optional<FaultSpec.Latency> latency = Optional.empty();
        if (f.has("latency")) {
            JsonFields l = f.object("latency").orElseThrow();
            l.allowOnly("extra", "jitter");
            latency = Optional.of(new FaultSpec.Latency(l.number("extra", 0, 0, 60, " s"),
                    l.number("jitter", 0, 0, 60, " s")));
        }
        Optional<FaultSpec.Outage> death = outage(f, "radioDeath", false);
        Optional<FaultSpec.Outage> drop = outage(f, "linkDrop", true);
        Optional<FaultSpec.ClockJump> jump = Optional.empty();
        if (f.has("clockJump")) {
            JsonFields j = f.object("clockJump").orElseThrow();
            j.allowOnly("uav", "at", "afterFirstRisk", "jump");
            jump = Optional.of(new FaultSpec.ClockJump(uav(j), trigger(j),
                    j.requiredNumber("jump", -86_400, 86_400, " s")));
        }
        Set<Long> nonCooperative = new TreeSet<>();
        if (f.has("nonCooperative")) {
            for (JsonNode n : f.array("nonCooperative")) {
                if (!n.canConvertToLong()) {
                    throw f.fail("nonCooperative", "must list UAV ids, found " + n);
                }
                nonCooperative.add(n.asLong());
            }
        }
        Optional<FaultSpec.Spoofer> spoofer = Optional.empty();
        if (f.has("spoofer")) {
            JsonFields sp = f.object("spoofer").orElseThrow();
            sp.allowOnly("target", "claimId", "ahead");
            if (!sp.has("target")) {
                throw sp.fail("target", "is required: the id of the UAV the spoofer lies to");
            }
            spoofer = Optional.of(new FaultSpec.Spoofer(sp.integer("target", 0),
                    sp.integer("claimId", Long.MAX_VALUE), sp.number("ahead", 30, 0, 700,
                    " m")));
        }
        return new FaultSpec(loss, burst, latency, death, drop, jump, nonCooperative, spoofer);
    }

    /** Reads {@code "beaconAuth": {"signed": true, "required": false, "unsigned": [ids]}}. */
    static BeaconAuthSpec beaconAuth(JsonFields root) throws ScenarioException {
        Optional<JsonFields> o = root.object("beaconAuth");
        if (o.isEmpty()) {
            return BeaconAuthSpec.OFF;
        }
        JsonFields a = o.get();
        a.allowOnly("signed", "required", "unsigned");
        boolean signed = a.bool("signed", true);
        boolean required = a.bool("required", false);
        if (required && !signed) {
            throw a.fail("required", "needs \"signed\": true");
        }
        Set<Long> unsigned = new TreeSet<>();
        if (a.has("unsigned")) {
            for (JsonNode n : a.array("unsigned")) {
                if (!n.canConvertToLong()) {
                    throw a.fail("unsigned", "must list UAV ids, found " + n);
                }
                unsigned.add(n.asLong());
            }
        }
        return new BeaconAuthSpec(signed, required, unsigned);
    }

    private static Optional<FaultSpec.Outage> outage(JsonFields f, String key,
            boolean hasDuration) throws ScenarioException {
        if (!f.has(key)) {
            return Optional.empty();
        }
        JsonFields o = f.object(key).orElseThrow();
        if (hasDuration) {
            o.allowOnly("uav", "at", "afterFirstRisk", "duration");
        } else {
            o.allowOnly("uav", "at", "afterFirstRisk");
        }
        double duration = hasDuration ? o.requiredNumber("duration", 0.001, 86_400, " s")
                : Double.POSITIVE_INFINITY;
        return Optional.of(new FaultSpec.Outage(uav(o), trigger(o), duration));
    }

    private static long uav(JsonFields o) throws ScenarioException {
        if (!o.has("uav")) {
            throw o.fail("uav", "is required: the id of the UAV the fault hits");
        }
        return o.integer("uav", 0);
    }

    private static FaultSpec.Trigger trigger(JsonFields o) throws ScenarioException {
        boolean at = o.has("at");
        boolean after = o.has("afterFirstRisk");
        if (at == after) {
            throw o.fail("", "give either \"at\" (s into the run) or \"afterFirstRisk\" (s "
                    + "after the first UAV leaves NORMAL), not " + (at ? "both" : "neither"));
        }
        return at ? new FaultSpec.Trigger(false, o.requiredNumber("at", 0, 1e7, " s"))
                : new FaultSpec.Trigger(true, o.requiredNumber("afterFirstRisk", 0, 1e7, " s"));
    }
}
