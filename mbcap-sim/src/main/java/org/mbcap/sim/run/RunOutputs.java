package org.mbcap.sim.run;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.json.JsonMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.EnumSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CompletionException;
import java.util.concurrent.Executor;
import org.mbcap.log.AtomicFiles;
import org.mbcap.protocol.MbcapParamsJson;
import org.mbcap.sim.export.BeaconCsvWriter;
import org.mbcap.sim.export.BonnMotionWriter;
import org.mbcap.sim.export.GeoJsonWriter;
import org.mbcap.sim.export.GeoReference;
import org.mbcap.sim.export.KmzWriter;
import org.mbcap.sim.export.Ns2MobilityWriter;
import org.mbcap.sim.export.PathCsvWriter;
import org.mbcap.sim.export.PredictionError;
import org.mbcap.sim.export.PredictionErrorWriter;
import org.mbcap.sim.export.ReportWriter;
import org.mbcap.sim.export.RunReport;
import org.mbcap.sim.export.Table;
import org.mbcap.sim.export.UavTrack;
import org.mbcap.sim.fleet.FleetBuilder;
import org.mbcap.sim.fleet.SimUav;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.scenario.UavSpec;

/**
 * Writes everything a run leaves in its output folder: {@code run.json} (the manifest: version,
 * seed, every parameter, wall time), {@code metrics.json}, per-UAV path CSVs, KMZ, NS-2 and
 * OMNeT++ BonnMotion traces, GeoJSON, beacon and prediction-error CSVs, and {@code
 * report.html}.
 */
public final class RunOutputs {

    private static final ObjectMapper JSON = JsonMapper.builder()
            .enable(SerializationFeature.INDENT_OUTPUT).build();

    /** One daemon thread for the KMZ, so a run's JVM can exit without shutting it down. */
    private static final Executor KMZ_WRITER = task -> {
        Thread t = new Thread(task, "mbcap-kmz-writer");
        t.setDaemon(true);
        t.start();
    };

    private RunOutputs() {
    }

    /**
     * Writes the manifest {@code run.json} before the run starts, so even a killed run leaves
     * what it was.
     */
    public static void writeManifest(Scenario s, String version, List<String> commandLine,
            Path dir) throws IOException {
        Files.createDirectories(dir);
        AtomicFiles.writeString(dir.resolve("run.json"), JSON.writeValueAsString(manifest(s,
                version, commandLine, null)) + "\n", false);
    }

    /** Writes every output of {@code result} into {@code dir} and returns the metrics. */
    public static RunMetrics write(SimulationResult result, String version,
            List<String> commandLine, Path dir) throws IOException {
        return write(result, version, commandLine, dir, EnumSet.allOf(Output.class));
    }

    /**
     * Writes run.json, metrics.json and the chosen {@code outputs} of {@code result} into
     * {@code dir}, and returns the metrics.
     */
    public static RunMetrics write(SimulationResult result, String version,
            List<String> commandLine, Path dir, Set<Output> outputs) throws IOException {
        Files.createDirectories(dir);
        Scenario s = result.scenario();
        RunMetrics metrics = RunMetrics.of(result);
        AtomicFiles.writeString(dir.resolve("run.json"), JSON.writeValueAsString(manifest(s,
                version, commandLine, result)) + "\n", false);
        AtomicFiles.writeString(dir.resolve("metrics.json"), JSON.writeValueAsString(metrics)
                + "\n", false);

        GeoReference geo = new GeoReference(FleetBuilder.projection(s), s.origin().altitude());
        List<UavTrack> tracks = tracks(result);
        // The KMZ (its XML and deflate) takes as long as all the rest together, so it is
        // written on a second thread, with a projection of its own; the files do not depend
        // on each other, so their bytes do not depend on the order.
        CompletableFuture<Void> kmz = !outputs.contains(Output.KMZ)
                ? CompletableFuture.completedFuture(null) : CompletableFuture.runAsync(() -> {
                    try {
                        KmzWriter.write(s.name(), tracks, result.markers(), new GeoReference(
                                FleetBuilder.projection(s), s.origin().altitude()), dir.resolve(
                                        s.name() + ".kmz"));
                    } catch (IOException e) {
                        throw new UncheckedIOException(e);
                    }
                }, KMZ_WRITER);
        try {
            writeTheRest(result, metrics, tracks, geo, dir, outputs);
        } catch (IOException | RuntimeException e) {
            try {
                awaitKmz(kmz);  // the first failure is the one reported
            } catch (IOException | RuntimeException alsoKmz) {
                e.addSuppressed(alsoKmz);
            }
            throw e;
        }
        awaitKmz(kmz);
        return metrics;
    }

    /** Waits for the KMZ and rethrows what failed it. */
    private static void awaitKmz(CompletableFuture<Void> kmz) throws IOException {
        try {
            kmz.join();
        } catch (CompletionException e) {
            if (e.getCause() instanceof UncheckedIOException io) {
                throw io.getCause();
            }
            throw e;
        }
    }

    private static void writeTheRest(SimulationResult result, RunMetrics metrics,
            List<UavTrack> tracks, GeoReference geo, Path dir, Set<Output> outputs)
            throws IOException {
        Scenario s = result.scenario();
        double end = result.simulatedSeconds();
        if (outputs.contains(Output.PATHS)) {
            Path paths = Files.createDirectories(dir.resolve("paths"));
            for (UavTrack t : tracks) {
                PathCsvWriter.write(t, s.origin().altitude(), paths.resolve(t.id()
                        + "_path.csv"));
            }
        }
        if (outputs.contains(Output.MOBILITY)) {
            Path mobility = Files.createDirectories(dir.resolve("mobility"));
            for (UavTrack t : tracks) {
                Ns2MobilityWriter.write2d(t, end, mobility.resolve(t.id()
                        + "_mobility_NS2.txt"));
                Ns2MobilityWriter.write3d(t, end, s.origin().altitude(),
                        mobility.resolve(t.id() + "_mobility_NS2_3D.txt"));
            }
            BonnMotionWriter.write2d(tracks, mobility.resolve(
                    "mobility_OMNeT-INET-BonnMotion.txt"));
            BonnMotionWriter.write3d(tracks, s.origin().altitude(),
                    mobility.resolve("mobility_OMNeT-INET-BonnMotion_3D.txt"));
        }
        if (outputs.contains(Output.GEOJSON)) {
            GeoJsonWriter.write(tracks, result.markers(), geo, dir.resolve(s.name()
                    + ".geojson"));
        }
        if (outputs.contains(Output.BEACONS) && s.params().isPresent()
                && result.uavs().stream().anyMatch(u -> !u.beacons().isEmpty())) {
            double hop = s.params().get().hopTime();
            Path beacons = Files.createDirectories(dir.resolve("beacons"));
            for (int i = 0; i < tracks.size(); i++) {
                SimUav u = result.uavs().get(i);
                if (u.beacons().isEmpty()) {
                    continue;
                }
                BeaconCsvWriter.write(u.beacons(), beacons.resolve(u.id() + "_beacons.csv"));
                PredictionErrorWriter.write(PredictionError.compute(tracks.get(i), u.beacons(),
                        hop), beacons);
            }
        }
        if (outputs.contains(Output.REPORT)) {
            ReportWriter.write(report(result, metrics, tracks), dir.resolve("report.html"));
        }
    }

    /** Writes only {@code run.json} and {@code metrics.json}, and returns the metrics. */
    public static RunMetrics writeMetricsOnly(SimulationResult result, String version,
            List<String> commandLine, Path dir) throws IOException {
        Files.createDirectories(dir);
        RunMetrics metrics = RunMetrics.of(result);
        AtomicFiles.writeString(dir.resolve("run.json"), JSON.writeValueAsString(manifest(
                result.scenario(), version, commandLine, result)) + "\n", false);
        AtomicFiles.writeString(dir.resolve("metrics.json"), JSON.writeValueAsString(metrics)
                + "\n", false);
        return metrics;
    }

    /** Returns the UAVs' recorded tracks, in order of id. */
    public static List<UavTrack> tracks(SimulationResult result) {
        List<UavTrack> out = new ArrayList<>();
        for (SimUav u : result.uavs()) {
            out.add(new UavTrack(u.id(), "UAV " + u.id(), u.setup().speed(),
                    u.setup().plannedPath(), u.track(), u.states()));
        }
        return out;
    }

    private static ObjectNode manifest(Scenario s, String version, List<String> commandLine,
            SimulationResult result) {
        ObjectNode m = JSON.createObjectNode();
        m.put("tool", "mbcap-sim");
        m.put("version", version);
        m.put("java", System.getProperty("java.version"));
        ArrayNode cmd = m.putArray("commandLine");
        commandLine.forEach(cmd::add);
        m.put("scenario", s.source());
        m.put("name", s.name());
        m.put("description", s.description());
        m.put("seed", s.seed());
        m.put("protocol", s.protocol().label());
        s.params().ifPresent(p -> m.set("params", MbcapParamsJson.toTree(p)));
        m.set("paramOverrides", s.paramOverrides());
        ObjectNode origin = m.putObject("origin");
        origin.put("lat", s.origin().latitudeDeg());
        origin.put("lon", s.origin().longitudeDeg());
        origin.put("alt", s.origin().altitude());
        origin.put("utm", FleetBuilder.projection(s).toString());
        m.put("timeLimit", s.timeLimit());
        m.put("physicsStep", s.physicsStep());
        m.set("channel", JSON.valueToTree(s.channel()));
        m.set("wind", JSON.valueToTree(s.wind()));
        m.set("gpsError", JSON.valueToTree(s.gpsError()));
        s.randomFleet().ifPresent(f -> m.set("randomFleet", JSON.valueToTree(f)));
        ArrayNode uavs = m.putArray("uavs");
        for (UavSpec u : s.uavs()) {
            ObjectNode n = uavs.addObject();
            n.put("id", u.id());
            n.put("speed", u.speed());
            n.put("mission", u.missionSource());
            n.put("startDelay", u.startDelay());
            u.guidedTakeoff().ifPresent(a -> n.put("guidedTakeoff", a));
            if (!u.notes().isEmpty()) {
                ArrayNode notes = n.putArray("notes");
                u.notes().forEach(notes::add);
            }
        }
        if (result != null) {
            ObjectNode run = m.putObject("run");
            run.put("simulatedSeconds", result.simulatedSeconds());
            run.put("wallSeconds", result.wallSeconds());
            run.put("realTimeFactor", result.realTimeFactor());
            run.put("schedulerEvents", result.schedulerEvents());
            run.put("interrupted", result.interrupted());
            result.pace().ifPresent(p -> {
                // Issue 17 §3: the speed-up the autopilots really kept, not the one asked for.
                ObjectNode pace = run.putObject("speedup");
                pace.put("asked", p.asked());
                if (!Double.isNaN(p.achieved())) {
                    pace.put("achieved", p.achieved());
                }
                pace.put("runFollowedTheAutopilots", p.followed());
                pace.put("lagging", p.lagging());
                ObjectNode per = pace.putObject("autopilots");
                p.perUav().forEach((id, rate) -> per.put(Long.toString(id), rate));
            });
            if (!result.failures().isEmpty()) {
                ObjectNode failed = run.putObject("couldNotFly");
                result.failures().forEach((id, why) -> failed.put(Long.toString(id), why));
            }
        }
        return m;
    }

    private static RunReport report(SimulationResult r, RunMetrics metrics,
            List<UavTrack> tracks) {
        Scenario s = r.scenario();
        RunMetrics.Fleet f = metrics.fleet();
        Map<String, String> summary = new LinkedHashMap<>();
        summary.put("Scenario", s.name() + (s.description().isEmpty() ? ""
                : " - " + s.description()));
        summary.put("Protocol", s.protocol().label());
        summary.put("Seed", Long.toString(s.seed()));
        summary.put("UAVs", f.uavs() + " (" + f.finished() + " finished)");
        summary.put("Collisions", f.softCollisions() + " soft (< 5 m), " + f.hardCollisions()
                + " hard (< 4 m)" + withoutLanding(f));
        summary.put("Minimum separation", f.minSeparation() == null ? "n/a"
                : fmt("%.2f m", f.minSeparation()));
        summary.put("Risks detected", Integer.toString(f.risksDetected()));
        summary.put("Deadlocks", f.deadlocksSolved() + " avoided, " + f.deadlocksFailed()
                + " failed");
        summary.put("Simulated time", fmt("%.1f s", r.simulatedSeconds()));
        summary.put("Wall time", fmt("%.2f s (%.0fx real time)", r.wallSeconds(),
                r.realTimeFactor()));
        if (r.interrupted()) {
            summary.put("Interrupted", "yes: results up to the interruption");
        }
        List<List<String>> rows = new ArrayList<>();
        for (RunMetrics.Uav u : metrics.uavs()) {
            rows.add(List.of(Long.toString(u.id()), fmt("%.1f", u.plannedSpeed()),
                    u.flightTime() == null ? "-" : fmt("%.1f", u.flightTime()),
                    fmt("%.0f", u.pathLength()), Integer.toString(u.risksDetected()),
                    Integer.toString(u.events()), u.deadlocksSolved() + " / "
                            + u.deadlocksFailed(), u.minSeparation() == null ? "-"
                            : fmt("%.2f", u.minSeparation()), Long.toString(u.beaconsSent()),
                    u.beaconsSent() == 0 ? "-" : u.beaconMinBytes() + "-" + u.beaconMaxBytes()));
        }
        Table perUav = new Table("UAVs", List.of("UAV", "speed (m/s)", "flight time (s)",
                "path (m)", "risks", "events", "deadlocks solved / failed",
                "min separation (m)", "beacons", "beacon bytes"), rows);
        var ch = f.channel();
        Table channel = new Table("Channel", List.of("sent", "received", "lost out of range",
                "lost while sending", "lost to collision", "buffer full", "delivery",
                "airtime"), List.of(List.of(Long.toString(ch.sent()),
                        Long.toString(ch.received()), Long.toString(ch.lostOutOfRange()),
                        Long.toString(ch.lostWhileSending()), Long.toString(ch.lostToCollision()),
                        Long.toString(ch.lostBufferFull()), fmt("%.1f %%", 100
                                * ch.inRangeDeliveryRatio()), fmt("%.1f %%", 100
                                * ch.airtimeUtilisation()))));
        return new RunReport("mbcap-sim: " + s.name(), summary, tracks, r.markers(),
                List.of(perUav, channel), List.of(), Optional.of(new GeoReference(
                        FleetBuilder.projection(s), s.origin().altitude())));
    }

    /**
     * Returns, after a count of every collision, the paper's count without landing UAVs
     * when it differs (", of which 1 soft / 0 hard without landing UAVs, the paper's way"),
     * else nothing: the run summary's main figure counts every collision (issue 20).
     */
    public static String withoutLanding(RunMetrics.Fleet f) {
        if (f.softCollisionsLanding() == 0 && f.hardCollisionsLanding() == 0) {
            return "";
        }
        return String.format(java.util.Locale.ROOT, " (%d soft / %d hard without landing UAVs,"
                + " the paper's way)", f.softCollisionsWithoutLanding(),
                f.hardCollisionsWithoutLanding());
    }

    private static String fmt(String format, Object... args) {
        return String.format(Locale.ROOT, format, args);
    }
}
