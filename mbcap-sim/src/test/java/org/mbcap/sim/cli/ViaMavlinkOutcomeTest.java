package org.mbcap.sim.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.mbcap.sim.cli.CliRun.run;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Issue 17 §4, {@code run --via-mavlink} as a user runs it: a UAV whose autopilot never arms
 * makes the run end non-zero (exit 6), naming it and why in the summary, metrics.json, run.json
 * and events.jsonl, while the other flies its mission; the in-process options are checked in
 * one line. Two short legs, the 3.5 start-up ten times quicker, at 10x: about 10 s.
 */
class ViaMavlinkOutcomeTest {

    static final String SCENARIO = """
            {"name": "two-short", "seed": 1, "protocol": "mbcap-e", "altitude": 10,
             "timeLimit": 300, "uavs": [
              {"id": 1, "speed": 10, "waypoints": [{"east": 0, "north": 0},
                                                   {"east": 60, "north": 0}]},
              {"id": 2, "speed": 10, "waypoints": [{"east": 0, "north": 300},
                                                   {"east": -60, "north": 300}]}]}
            """;

    @Test
    void aUavWhoseAutopilotNeverArmsEndsTheRunNonZeroNamingIt(@TempDir Path dir)
            throws Exception {
        Path scenario = dir.resolve("two.json");
        Files.writeString(scenario, SCENARIO);
        Path out = dir.resolve("out");
        CliRun o = run("run", scenario.toString(), "--via-mavlink", "--speedup", "10",
                "--base-port", "0", "--boot-scale", "0.1", "--unarmable", "2",
                "--startup-timeout", "20", "--no-report", "--out", out.toString());

        assertThat(o.code()).as(o.out() + o.err()).isEqualTo(ExitCodes.UAV_NOT_FLOWN);
        String why = "the autopilot did not take off within 20 s: arming refused (FAILED); "
                + "its last word: \"PreArm: Compass not calibrated\"";
        assertThat(o.out()).contains("UAV 2 could not fly; ended after")
                .contains("  UAV 2: COULD NOT FLY: " + why)
                .containsPattern("  UAV 1: finished in [0-9.]+ s")
                .contains("UAV 2: waiting for the autopilot: PreArm: Compass not calibrated (");

        ObjectMapper json = new ObjectMapper();
        JsonNode metrics = json.readTree(out.resolve("metrics.json").toFile());
        assertThat(metrics.get("fleet").get("couldNotFly").asInt()).isEqualTo(1);
        assertThat(metrics.get("uavs").get(0).has("failure")).isFalse();
        assertThat(metrics.get("uavs").get(1).get("failure").asText()).isEqualTo(why);
        JsonNode manifest = json.readTree(out.resolve("run.json").toFile());
        assertThat(manifest.get("run").get("couldNotFly").get("2").asText()).isEqualTo(why);
        assertThat(manifest.get("run").get("speedup").get("asked").asDouble()).isEqualTo(10);

        List<JsonNode> events = new ArrayList<>();
        for (String line : Files.readAllLines(out.resolve("events.jsonl"))) {
            events.add(json.readTree(line));
        }
        assertThat(events).anyMatch(e -> e.get("uav").asLong() == 2
                && e.get("event").asText().equals("flight_failed")
                && e.get("reason").asText().equals(why));
        assertThat(events).anyMatch(e -> e.get("uav").asLong() == 2
                && e.get("event").asText().equals("statustext")
                && e.get("text").asText().equals("PreArm: Compass not calibrated"));
        assertThat(events).anyMatch(e -> e.get("uav").asLong() == 1
                && e.get("event").asText().equals("finished"));
    }

    @Test
    void theInProcessCoptersOptionsAreCheckedInOneLine(@TempDir Path dir) throws Exception {
        Path scenario = dir.resolve("two.json");
        Files.writeString(scenario, SCENARIO);
        CliRun alone = run("run", scenario.toString(), "--vehicle", "arducopter-4");
        assertThat(alone.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(alone.err()).contains("need --via-mavlink");
        CliRun unknown = run("run", scenario.toString(), "--via-mavlink", "--vehicle",
                "px4");
        assertThat(unknown.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(unknown.err().strip()).isEqualTo("mbcap-sim: --vehicle 'px4': known "
                + "vehicles are arducopter-3.5, arducopter-4");
        CliRun noSuchUav = run("run", scenario.toString(), "--via-mavlink", "--unarmable",
                "9");
        assertThat(noSuchUav.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(noSuchUav.err().strip()).isEqualTo("mbcap-sim: --unarmable 9: the scenario "
                + "has no UAV with that id");
        CliRun scale = run("run", scenario.toString(), "--via-mavlink", "--boot-scale", "-1");
        assertThat(scale.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(scale.err()).contains("--boot-scale must be in [0, 1]");
        Path binary = dir.resolve("arducopter");
        Files.writeString(binary, "#!/bin/sh\n");
        binary.toFile().setExecutable(true);
        CliRun real = run("run", scenario.toString(), "--sitl-binary", binary.toString(),
                "--unarmable", "1");
        assertThat(real.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(real.err()).contains("a --sitl-binary is what it is");
    }
}
