package org.mbcap.uav;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.HashMap;
import java.util.Map;
import org.mbcap.beacon.BeaconTrailer;
import org.mbcap.log.AtomicFiles;

/**
 * What a UAV must remember from one start to the next so that nothing it heard can be
 * replayed to it, and nothing it sends is taken for a replay (issue 23, attacks 4-6;
 * docs/security.md, "Replays across restarts"): the epoch its beacons carried last, and the
 * last (epoch, counter) it accepted from each other UAV's beacons and the last counter from
 * each companion's commands. One file per UAV id in the state folder ({@code
 * uav-<id>.state.json}, beside the flights' folders), rewritten whole under a temporary name
 * and renamed, forced to the storage device first: a power cut leaves the old state or the new.
 *
 * <p>A file that cannot be read (corrupt, or too large) is moved aside and named in the
 * warning; the UAV then starts as if new, which reopens replays of what it heard before until
 * it hears the real senders again. Immutable.
 *
 * @param beaconEpoch the epoch of the last start's beacons, 0 for none
 * @param beacons sender id to the last beacon sequence accepted ({@link BeaconTrailer})
 * @param commands commander id to the last control counter accepted
 */
record ReplayState(long beaconEpoch, Map<Long, Long> beacons, Map<Long, Long> commands) {

    /** The largest state file read [bytes]: 4096 + 1024 senders take about 300 kB. */
    static final long MAX_FILE_BYTES = 4 << 20;
    /** A state that remembers nothing. */
    static final ReplayState EMPTY = new ReplayState(0, Map.of(), Map.of());

    private static final String FORMAT = "mbcap-uav replay state 1";
    private static final ObjectMapper JSON = new ObjectMapper();

    /** Copies the maps. */
    ReplayState {
        beacons = Map.copyOf(beacons);
        commands = Map.copyOf(commands);
    }

    /** Returns the file of UAV {@code uavId} in {@code dir}. */
    static Path file(Path dir, long uavId) {
        return dir.resolve("uav-" + uavId + ".state.json");
    }

    /** What {@link #load} found. */
    record Loaded(ReplayState state, String warning) {
    }

    /**
     * Reads {@code file}: empty if there is none, and empty with a warning (the file moved
     * aside to {@code .corrupt}) if it cannot be read.
     */
    static Loaded load(Path file) {
        try {
            if (!Files.exists(file)) {
                return new Loaded(EMPTY, "");  // a first start (or a folder that is no folder)
            }
            if (Files.size(file) > MAX_FILE_BYTES) {
                return aside(file, Files.size(file) + " bytes, more than a state file holds");
            }
            JsonNode root = JSON.readTree(file.toFile());
            if (root == null || !FORMAT.equals(root.path("format").asText())) {
                return aside(file, "not a replay state file");
            }
            return new Loaded(new ReplayState(root.path("beaconEpoch").asLong(0),
                    sequences(root.path("beacons")), counters(root.path("commands"))), "");
        } catch (NoSuchFileException e) {
            return new Loaded(EMPTY, "");
        } catch (IOException | RuntimeException e) {
            return aside(file, LogFile.describe(e));
        }
    }

    /** Writes this state to {@code file}, whole or not at all, durably. */
    void save(Path file, long uavId) throws IOException {
        ObjectNode root = JSON.createObjectNode();
        root.put("format", FORMAT);
        root.put("uav", uavId);
        root.put("beaconEpoch", beaconEpoch);
        ObjectNode b = root.putObject("beacons");
        beacons.forEach((id, s) -> b.putObject(Long.toString(id))
                .put("epoch", BeaconTrailer.epochOf(s)).put("counter",
                        BeaconTrailer.counterOf(s)));
        ObjectNode c = root.putObject("commands");
        commands.forEach((id, n) -> c.put(Long.toString(id), n));
        Files.createDirectories(file.toAbsolutePath().getParent());
        AtomicFiles.writeString(file, JSON.writeValueAsString(root) + "\n", true);
    }

    /**
     * Returns the epoch for this start: above the last one, and the wall clock in seconds
     * when that is higher (so a UAV that lost its state still starts above its old epochs
     * while its clock is right). An unsigned 32-bit number, good to 2106.
     */
    long nextEpoch(long wallSeconds) {
        long next = Math.max(beaconEpoch + 1, wallSeconds);
        if (next > 0xFFFF_FFFFL) {
            throw new IllegalStateException("beacon epoch " + next + " beyond 32 bits");
        }
        return next;
    }

    /** Returns this state with {@code epoch} as the beacons' epoch. */
    ReplayState withEpoch(long epoch) {
        return new ReplayState(epoch, beacons, commands);
    }

    /** Returns this state with what the receivers accepted so far. */
    ReplayState with(Map<Long, Long> heardBeacons, Map<Long, Long> obeyedCommands) {
        return new ReplayState(beaconEpoch, heardBeacons, obeyedCommands);
    }

    private static Map<Long, Long> sequences(JsonNode node) {
        Map<Long, Long> out = new HashMap<>();
        for (Map.Entry<String, JsonNode> e : node.properties()) {
            long epoch = e.getValue().path("epoch").asLong(-1);
            long counter = e.getValue().path("counter").asLong(-1);
            if (epoch < 0 || epoch > 0xFFFF_FFFFL || counter < 0 || counter > 0xFFFF_FFFFL) {
                throw new IllegalArgumentException("sender " + e.getKey() + ": bad sequence");
            }
            out.put(Long.parseLong(e.getKey()), BeaconTrailer.sequence((int) epoch,
                    (int) counter));
        }
        return out;
    }

    private static Map<Long, Long> counters(JsonNode node) {
        Map<Long, Long> out = new HashMap<>();
        for (Map.Entry<String, JsonNode> e : node.properties()) {
            if (!e.getValue().canConvertToLong()) {
                throw new IllegalArgumentException("commander " + e.getKey() + ": bad counter");
            }
            out.put(Long.parseLong(e.getKey()), e.getValue().asLong());
        }
        return out;
    }

    private static Loaded aside(Path file, String why) {
        Path corrupt = file.resolveSibling(file.getFileName() + ".corrupt");
        String where;
        try {
            Files.move(file, corrupt, StandardCopyOption.REPLACE_EXISTING);
            where = "moved aside to " + corrupt;
        } catch (IOException e) {
            where = "left in place (" + LogFile.describe(e) + ")";
        }
        return new Loaded(EMPTY, "cannot read the replay state " + file + " (" + why + "); "
                + where + "; starting as a UAV that has heard nobody");
    }
}
