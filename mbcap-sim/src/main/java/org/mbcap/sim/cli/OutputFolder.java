package org.mbcap.sim.cli;

import java.io.IOException;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Optional;

/**
 * Checks an output folder before anything runs (issue 23, item 10: a file or an unwritable
 * folder as {@code --out} failed with a stack trace after the whole run, and {@code
 * robustness} flew all 420 runs first): it must be a folder, or creatable as one, that takes a
 * file. The caller exits with {@link ExitCodes#UNAVAILABLE} and the one line returned.
 */
final class OutputFolder {

    private OutputFolder() {
    }

    /** Creates {@code dir} if needed; returns why it cannot take outputs, or empty. */
    static Optional<String> prepare(Path dir) {
        if (Files.exists(dir) && !Files.isDirectory(dir)) {
            return Optional.of("--out " + dir + " is a file, not a folder");
        }
        try {
            Files.createDirectories(dir);
            Path probe = Files.createTempFile(dir, ".mbcap-write-check", ".tmp");
            Files.delete(probe);
            return Optional.empty();
        } catch (IOException | SecurityException e) {
            return Optional.of("--out " + dir + " cannot take the outputs: " + reason(e));
        }
    }

    private static String reason(Exception e) {
        String m = e.getMessage();
        if (e instanceof FileSystemException f && f.getReason() != null) {
            return f.getReason();
        }
        return m == null ? e.getClass().getSimpleName() : m;
    }
}
