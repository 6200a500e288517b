package org.mbcap.sim.e2e;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;

/**
 * A small real file system for a UAV's logs (a 1 MB tmpfs mounted for the test; needs root),
 * to make the disasters of issue 23, attack 3 happen for real: full (a file fills it),
 * read-only (remounted so), and the log folder removed while the jar writes in it.
 */
final class Disk implements AutoCloseable {

    private final Path root;
    private final Path filler;

    private Disk(Path root) {
        this.root = root;
        this.filler = root.resolve("filler");
    }

    /** Mounts a 1 MB tmpfs on {@code root} (created). */
    static Disk mount(Path root) throws IOException, InterruptedException {
        Files.createDirectories(root);
        TestNetwork.run(List.of("mount", "-t", "tmpfs", "-o", "size=1m", "mbcap-test-disk",
                root.toString()));
        return new Disk(root);
    }

    /** Returns the mount point. */
    Path root() {
        return root;
    }

    /** Fills the disk: no byte more fits. */
    void fill() throws IOException {
        byte[] block = new byte[4096];
        try (OutputStream out = Files.newOutputStream(filler)) {
            while (true) {
                out.write(block);
            }
        } catch (IOException full) {
            // No space left on device: what was wanted.
        }
    }

    /**
     * Starts the disasters of a flight, on a thread: 20 s after now the room comes back, 10 s
     * later the disk turns read-only, 10 s later it is writable again but {@code flight} (the
     * log folder) is gone.
     */
    Thread inFlight(Path flight) {
        Thread t = new Thread(() -> {
            try {
                TimeUnit.SECONDS.sleep(20);
                Files.deleteIfExists(filler);
                TimeUnit.SECONDS.sleep(10);
                TestNetwork.run(List.of("mount", "-o", "remount,ro", root.toString()));
                TimeUnit.SECONDS.sleep(10);
                TestNetwork.run(List.of("mount", "-o", "remount,rw", root.toString()));
                try (Stream<Path> all = Files.walk(flight)) {
                    for (Path p : all.sorted(Comparator.reverseOrder()).toList()) {
                        Files.deleteIfExists(p);
                    }
                }
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            } catch (IOException | RuntimeException e) {
                System.err.println("disk disasters: " + e);
            }
        }, "disk-disasters");
        t.setDaemon(true);
        t.start();
        return t;
    }

    /** Unmounts it (lazily: a jar may still hold a file open). */
    @Override
    public void close() throws IOException, InterruptedException {
        TestNetwork.run(List.of("umount", "-l", root.toString()));
    }
}
