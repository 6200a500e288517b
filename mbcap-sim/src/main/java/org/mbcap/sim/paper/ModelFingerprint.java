package org.mbcap.sim.paper;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.ArrayList;
import java.util.HexFormat;
import java.util.List;
import java.util.Optional;
import java.util.Properties;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;

/**
 * What the committed paper results were flown with (issue 18): the commit and a SHA-256 over
 * the model sources, the protocol (mbcap-core), the virtual copter and the channel. A results
 * folder carries them in {@value #FILE}; {@link #check} tells when the sources have changed
 * since, so that results that no longer describe the code cannot stay committed unnoticed.
 */
public final class ModelFingerprint {

    /** The file in a results folder that records the commit and the fingerprint. */
    public static final String FILE = "provenance.properties";

    /** The folders, relative to the repository root, whose files make up the model. */
    public static final List<String> MODEL_SOURCES = List.of("mbcap-core/src/main/java",
            "mbcap-sim/src/main/java/org/mbcap/sim/copter",
            "mbcap-sim/src/main/java/org/mbcap/sim/radio");

    private ModelFingerprint() {
    }

    /**
     * Returns the fingerprint of the model sources under repository root {@code root}: SHA-256
     * over every file's path relative to the root and its bytes, in path order.
     */
    public static String of(Path root) {
        MessageDigest sha;
        try {
            sha = MessageDigest.getInstance("SHA-256");
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException(e);
        }
        List<String> files = new ArrayList<>();
        for (String dir : MODEL_SOURCES) {
            Path d = root.resolve(dir);
            if (!Files.isDirectory(d)) {
                throw new IllegalArgumentException("no model sources at " + d);
            }
            try (Stream<Path> s = Files.walk(d)) {
                s.filter(Files::isRegularFile)
                        .map(p -> root.relativize(p).toString().replace('\\', '/'))
                        .forEach(files::add);
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        }
        files.sort(null);
        for (String f : files) {
            sha.update(f.getBytes(StandardCharsets.UTF_8));
            sha.update((byte) 0);
            try {
                sha.update(Files.readAllBytes(root.resolve(f)));
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
            sha.update((byte) 0);
        }
        return HexFormat.of().formatHex(sha.digest());
    }

    /** Returns the repository root at or above {@code from}: where the model sources are. */
    public static Optional<Path> findRoot(Path from) {
        for (Path p = from.toAbsolutePath().normalize(); p != null; p = p.getParent()) {
            Path at = p;
            if (MODEL_SOURCES.stream().allMatch(d -> Files.isDirectory(at.resolve(d)))) {
                return Optional.of(p);
            }
        }
        return Optional.empty();
    }

    /** Returns the commit checked out at {@code root}, with "+changes" when the tree differs. */
    static String commit(Path root) {
        String head = git(root, "rev-parse", "HEAD");
        if (head.isEmpty()) {
            return "unknown";
        }
        return git(root, "status", "--porcelain", "--untracked-files=no").isEmpty() ? head
                : head + "+changes";
    }

    private static String git(Path root, String... args) {
        List<String> cmd = new ArrayList<>(List.of("git", "-C", root.toString()));
        cmd.addAll(List.of(args));
        try {
            Process p = new ProcessBuilder(cmd).redirectErrorStream(true).start();
            String out;
            try (InputStream in = p.getInputStream()) {
                out = new String(in.readAllBytes(), StandardCharsets.UTF_8).trim();
            }
            if (!p.waitFor(20, TimeUnit.SECONDS) || p.exitValue() != 0) {
                return "";
            }
            return out;
        } catch (IOException e) {
            return "";
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return "";
        }
    }

    /**
     * Writes {@value #FILE} into {@code results}: {@code commit} and the fingerprint of the
     * sources at {@code root}.
     */
    public static void write(Path results, Path root, String commit) throws IOException {
        String text = "# What these results were flown with (ModelFingerprint);\n"
                + "# a test fails when the model sources differ\n"
                + "commit=" + commit + "\n"
                + "fingerprint=" + of(root) + "\n"
                + "sources=" + String.join(",\\\n    ", MODEL_SOURCES) + "\n";
        Files.createDirectories(results);
        Files.writeString(results.resolve(FILE), text);
    }

    /**
     * Records what a run in the working directory was flown with, when the sources are there
     * (a run from the repository); returns whether it could.
     */
    static boolean record(Path results) throws IOException {
        Optional<Path> root = findRoot(Path.of(""));
        if (root.isEmpty()) {
            return false;
        }
        write(results, root.get(), commit(root.get()));
        return true;
    }

    /**
     * Returns why the results in {@code results} do not describe the model sources at
     * {@code root}, or empty when they do.
     */
    public static Optional<String> check(Path results, Path root) throws IOException {
        Path file = results.resolve(FILE);
        if (!Files.isRegularFile(file)) {
            return Optional.of(file + " is missing: the results do not say what flew them");
        }
        Properties p = new Properties();
        try (InputStream in = Files.newInputStream(file)) {
            p.load(in);
        }
        String recorded = p.getProperty("fingerprint", "");
        String now = of(root);
        if (!now.equals(recorded)) {
            return Optional.of("the model sources (" + String.join(", ", MODEL_SOURCES)
                    + ") changed since the results in " + results + " were flown at commit "
                    + p.getProperty("commit", "?") + " (fingerprint " + recorded + ", now "
                    + now + "): regenerate them with `java -jar mbcap-sim/target/mbcap-sim.jar "
                    + "paper all --out " + results + "`");
        }
        return Optional.empty();
    }

    /**
     * {@code ModelFingerprint RESULTS [COMMIT]}: records the fingerprint of the sources under
     * the working directory into RESULTS, for results flown at COMMIT (default: the checkout).
     */
    public static void main(String[] args) throws IOException {
        if (args.length < 1 || args.length > 2) {
            System.err.println("usage: ModelFingerprint RESULTS_DIR [COMMIT]");
            System.exit(2);
        }
        Path root = findRoot(Path.of("")).orElseThrow(() -> new IllegalStateException(
                "run it inside the repository: no model sources found"));
        write(Path.of(args[0]), root, args.length == 2 ? args[1] : commit(root));
        System.out.println("wrote " + Path.of(args[0]).resolve(FILE));
    }
}
