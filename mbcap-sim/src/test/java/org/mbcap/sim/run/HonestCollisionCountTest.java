package org.mbcap.sim.run;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.mbcap.sim.fleet.FleetBuilder;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.scenario.ScenarioLoader;
import org.mbcap.sim.world.CollisionMonitor;
import org.mbcap.sim.world.LandingRule;
import org.mbcap.sim.world.UavSetup;

/**
 * Issue 20, item 3: metrics.json and the run summary count every collision, the paper's
 * count without landing UAVs is a figure apart, and a UAV holding at its mission end is not
 * landing.
 */
class HonestCollisionCountTest {

    /** UAV 1 flies 60 m east and stops there with {@code end}; UAV 2 flies through. */
    private static Scenario throughTheEnd(String end) throws Exception {
        String json = """
                {"name": "through-the-end", "seed": 1, "protocol": "none", "altitude": 10,
                 "timeLimit": 150,
                 "uavs": [
                  {"id": 1, "speed": 10, "end": "%s",
                   "waypoints": [{"east": 0, "north": 0}, {"east": 60, "north": 0}]},
                  {"id": 2, "speed": 5, "startDelay": 25,
                   "waypoints": [{"east": 60, "north": -150}, {"east": 60, "north": 150}]}
                 ]}
                """.formatted(end);
        return ScenarioLoader.parse(Path.of("through-the-end.json"), json);
    }

    @Test
    void aUavHoldingAtItsMissionEndIsNotLandingAndItsCollisionCounts() throws Exception {
        SimulationResult r = new Simulation(throughTheEnd("hold"), RunOptions.quiet()).run();
        RunMetrics.Fleet f = RunMetrics.of(r).fleet();

        assertThat(r.minSeparation()).isLessThan(2.0);
        assertThat(f.hardCollisions()).isPositive();
        // Hovering at its last waypoint is not landing: the paper's count keeps it too.
        assertThat(f.hardCollisionsLanding()).isZero();
        assertThat(f.hardCollisionsWithoutLanding()).isEqualTo(f.hardCollisions());
        assertThat(r.collisions()).filteredOn(e -> e.severity()
                == CollisionMonitor.Severity.HARD)
                .noneMatch(CollisionMonitor.Event::involvesLanding);
        assertThat(RunOutputs.withoutLanding(f)).isEmpty();
    }

    @Test
    void aCollisionWithALandingUavCountsAndThePapersFigureLeavesItOut() throws Exception {
        // UAV 2 hovers at its mission end; UAV 1 takes off 3 m from it and lands there.
        String json = """
                {"name": "landing-next-to-a-hovering-uav", "seed": 1, "protocol": "none",
                 "altitude": 10, "timeLimit": 120,
                 "uavs": [
                  {"id": 1, "speed": 5, "end": "land", "startDelay": 30,
                   "waypoints": [{"east": 0, "north": 0}, {"east": 0, "north": 1}]},
                  {"id": 2, "speed": 5, "end": "hold",
                   "waypoints": [{"east": 3, "north": -20}, {"east": 3, "north": 0}]}
                 ]}
                """;
        SimulationResult r = new Simulation(ScenarioLoader.parse(Path.of("landing.json"),
                json), RunOptions.quiet()).run();
        RunMetrics.Fleet f = RunMetrics.of(r).fleet();

        assertThat(f.hardCollisionsLanding()).isPositive();
        assertThat(f.hardCollisions()).isEqualTo(f.hardCollisionsWithoutLanding()
                + f.hardCollisionsLanding());
        assertThat(f.hardCollisionsWithoutLanding()).isLessThan(f.hardCollisions());
        assertThat(f.softCollisions()).isEqualTo(f.softCollisionsWithoutLanding()
                + f.softCollisionsLanding());
        assertThat(RunOutputs.withoutLanding(f)).isEqualTo(String.format(" (%d soft / %d hard "
                + "without landing UAVs, the paper's way)", f.softCollisionsWithoutLanding(),
                f.hardCollisionsWithoutLanding()));
        assertThat(r.allCollisions(CollisionMonitor.Severity.HARD)).isEqualTo(f.hardCollisions());
        assertThat(r.collisionsWithoutLanding(CollisionMonitor.Severity.HARD))
                .isEqualTo(f.hardCollisionsWithoutLanding());
    }

    @Test
    void everyMissionOfThePaperLandsAtItsEndSoItsCountsDoNotMove() throws Exception {
        // The landing rule changed only for missions that hold at their end: every paper
        // scenario and the random fleets land there, so the paper's tables count as before.
        List<Path> files;
        try (Stream<Path> s = Files.list(Path.of("../scenarios/paper"))) {
            files = s.filter(f -> f.toString().endsWith(".json")).sorted().toList();
        }
        assertThat(files).hasSizeGreaterThanOrEqualTo(10);
        List<Scenario> scenarios = new java.util.ArrayList<>();
        for (Path f : files) {
            scenarios.add(ScenarioLoader.load(f));
        }
        scenarios.add(ScenarioLoader.load(Path.of("../scenarios/examples/random-fleet-25.json")));
        for (Scenario s : scenarios) {
            for (UavSetup u : FleetBuilder.build(s)) {
                assertThat(LandingRule.landsAtEnd(u.copterMission(),
                        s.vehicle().defaults().missionEnd())).as(s.name() + " UAV " + u.id())
                        .isTrue();
            }
        }
        Scenario hold = throughTheEnd("hold");
        assertThat(LandingRule.landsAtEnd(FleetBuilder.build(hold).get(0).copterMission(),
                hold.vehicle().defaults().missionEnd())).isFalse();
    }
}
