package org.mbcap.sim.study;

import com.fasterxml.jackson.core.JsonProcessingException;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.Optional;
import java.util.concurrent.atomic.AtomicLong;
import java.util.regex.Pattern;

/**
 * A folder of a study's records, shared by its shards (on a cluster, on the shared file
 * system): {@code study.json} (the {@link Manifest}), and {@code records/SCOPE/RUN.jsonl}, one
 * JSON line a run. Every file is written whole to a temporary file in the same folder and then
 * renamed over its name, so a reader, or a rerun after a kill, sees a complete record or none.
 */
public final class RecordFolder {

    private static final String MANIFEST = "study.json";
    private static final Pattern NAME = Pattern.compile("[A-Za-z0-9][A-Za-z0-9._=,+#~-]*");
    private static final AtomicLong TEMP = new AtomicLong();

    private final Path dir;

    /** A record folder at {@code dir} (it may not exist yet). */
    public RecordFolder(Path dir) {
        this.dir = dir;
    }

    /** Returns the folder. */
    public Path dir() {
        return dir;
    }

    /** Returns the manifest, if the folder has one. */
    public Optional<Manifest> manifest() throws StudyException {
        Path file = dir.resolve(MANIFEST);
        String text;
        try {
            text = Files.readString(file, StandardCharsets.UTF_8);
        } catch (NoSuchFileException e) {
            return Optional.empty();
        } catch (IOException e) {
            throw new StudyException(file + ": cannot read: " + e.getMessage());
        }
        try {
            return Optional.of(Manifest.fromJson(ResultJson.parse(text)).orElseThrow(() ->
                    new StudyException(file + ": not a study manifest")));
        } catch (JsonProcessingException e) {
            throw new StudyException(file + ": not a study manifest (" + e.getOriginalMessage()
                    + ")");
        }
    }

    /** Writes (or replaces) the manifest. */
    public void writeManifest(Manifest m) throws IOException {
        writeAtomically(dir.resolve(MANIFEST), m.toJson().toPrettyString() + "\n");
    }

    /**
     * Returns the record of run {@code id} in {@code scope}; empty if there is none, or only
     * a file that is not a whole record.
     */
    public Optional<RunRecord> read(String scope, String id) throws IOException {
        String text;
        try {
            text = Files.readString(file(scope, id), StandardCharsets.UTF_8);
        } catch (NoSuchFileException e) {
            return Optional.empty();
        }
        return RunRecord.parse(text.trim()).filter(r -> r.scope().equals(scope)
                && r.run().equals(id));
    }

    /** Writes (or replaces) a record. */
    public void write(RunRecord r) throws IOException {
        writeAtomically(file(r.scope(), r.run()), r.toLine() + "\n");
    }

    /** Returns the file of run {@code id}'s record. */
    Path file(String scope, String id) {
        if (!NAME.matcher(scope).matches() || !NAME.matcher(id).matches()) {
            throw new IllegalArgumentException("not a record name: " + scope + "/" + id);
        }
        return dir.resolve("records").resolve(scope).resolve(id + ".jsonl");
    }

    private static void writeAtomically(Path file, String text) throws IOException {
        Files.createDirectories(file.getParent());
        Path temp = file.resolveSibling(file.getFileName() + "." + ProcessHandle.current().pid()
                + "-" + TEMP.incrementAndGet() + ".tmp");
        try {
            Files.writeString(temp, text, StandardCharsets.UTF_8);
            Files.move(temp, file, StandardCopyOption.ATOMIC_MOVE,
                    StandardCopyOption.REPLACE_EXISTING);
        } finally {
            Files.deleteIfExists(temp);
        }
    }

    @Override
    public String toString() {
        return dir.toString();
    }
}
