package org.mbcap.uav;

import java.io.IOException;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;

/**
 * Picks the folder of one flight's logs so that no flight overwrites another's (issue 23,
 * item 10: reusing {@code --log} wiped the previous flight's logs): the folder asked for if it
 * does not exist or is empty, else the first of {@code DIR-2}, {@code DIR-3}, ... that does
 * not exist, claimed by creating it (so two jars never take the same one).
 */
final class FlightFolder {

    /** How many suffixes are tried before giving up. */
    static final int MAX_SUFFIX = 9_999;

    private FlightFolder() {
    }

    /**
     * Returns the folder for a flight asked to log in {@code asked}, created when that is
     * possible (when not, the recorder reports it and retries).
     *
     * @throws IllegalArgumentException if {@code asked} is a file, or every suffix is taken
     */
    static Path claim(Path asked) {
        if (Files.exists(asked) && !Files.isDirectory(asked)) {
            throw new IllegalArgumentException("--log " + asked + " is a file, not a folder");
        }
        if (!Files.exists(asked) || isEmpty(asked)) {
            tryCreate(asked);
            return asked;
        }
        for (int k = 2; k <= MAX_SUFFIX; k++) {
            Path next = asked.resolveSibling(asked.getFileName() + "-" + k);
            if (Files.exists(next)) {
                continue;
            }
            try {
                Files.createDirectories(next.toAbsolutePath().getParent());
                Files.createDirectory(next);
                return next;
            } catch (FileAlreadyExistsException raced) {
                // Another jar took it just now: try the next.
            } catch (IOException e) {
                return next;  // cannot create it: the recorder reports that and retries
            }
        }
        throw new IllegalArgumentException("--log " + asked + ": " + asked.getFileName()
                + "-2 to -" + MAX_SUFFIX + " are all taken; give a new folder");
    }

    private static boolean isEmpty(Path dir) {
        try (Stream<Path> entries = Files.list(dir)) {
            return entries.findAny().isEmpty();
        } catch (IOException e) {
            return false;
        }
    }

    private static void tryCreate(Path dir) {
        try {
            Files.createDirectories(dir);
        } catch (IOException e) {
            // The recorder reports it and retries.
        }
    }
}
