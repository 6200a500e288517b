package org.mbcap.sim.sweep;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Path;
import java.util.List;
import java.util.Objects;
import org.mbcap.sim.scenario.Scenario;

/**
 * A parameter sweep, read and checked (scenarios/README.md, "Sweeps"): a scenario, the axes of
 * its grid, and the seeds each grid point flies with.
 *
 * @param file the sweep file
 * @param name names the outputs
 * @param description one sentence for the report
 * @param scenarioFile the scenario the grid changes
 * @param axes the grid's axes, in the file's order (the first varies slowest)
 * @param seeds the seeds every grid point flies with
 * @param points every grid point, first axis slowest, each as the scenario it flies
 * @param fingerprint a hash of the sweep file and the scenario file's bytes
 */
public record Sweep(Path file, String name, String description, Path scenarioFile,
        List<Axis> axes, List<Long> seeds, List<Point> points, String fingerprint) {

    /** Copies the lists. */
    public Sweep {
        Objects.requireNonNull(file, "file");
        axes = List.copyOf(axes);
        seeds = List.copyOf(seeds);
        points = List.copyOf(points);
    }

    /**
     * One axis of the grid: a field of the scenario, as a dotted path ({@code
     * faults.beaconLoss}, {@code uavs.1.speed}), and the values it takes.
     */
    public record Axis(String field, List<JsonNode> values) {

        /** Copies the values. */
        public Axis {
            values = values.stream().<JsonNode>map(JsonNode::deepCopy).toList();
        }
    }

    /**
     * One point of the grid.
     *
     * @param id the point in run ids: {@code field=value,...}, or {@code field#i} (the i-th
     *     value, from 1) where a value is an object or holds other characters
     * @param values the value of each axis at this point
     * @param scenario the scenario with the point's overrides, before its seed is set
     */
    public record Point(String id, List<JsonNode> values, Scenario scenario) {

        /** Copies the values. */
        public Point {
            values = values.stream().<JsonNode>map(JsonNode::deepCopy).toList();
        }
    }
}
