package org.mbcap.sim.study;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.net.URISyntaxException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.CodeSource;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.ArrayList;
import java.util.Enumeration;
import java.util.HexFormat;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import java.util.stream.Stream;
import java.util.zip.ZipEntry;
import java.util.zip.ZipFile;

/**
 * Which build flies a run: the version and a hash of the code that flies, so records of two
 * builds are never merged into one table. In the jar the hash covers every entry outside
 * META-INF (classes, the paper's scenarios and numbers, the libraries) by name, size and CRC-32
 * from the jar's directory, which costs a millisecond; outside a jar (tests, an IDE) it hashes
 * the content of the class folders of mbcap-sim, mbcap-uav and mbcap-core. Two packagings of
 * the same sources give the same id; a rebuilt jar's manifest and timestamps do not count.
 */
public final class BuildId {

    private static final String CURRENT = compute();

    private BuildId() {
    }

    /** Returns this build's id: {@code VERSION/HASH} (16 hex digits). */
    public static String current() {
        return CURRENT;
    }

    private static String compute() {
        String v = BuildId.class.getPackage().getImplementationVersion();
        Set<Path> sources = new LinkedHashSet<>();
        // Anchors in each module that flies: sim (this), uav (MAVLink), core (the protocol).
        for (String anchor : List.of("org.mbcap.sim.study.BuildId",
                "org.mbcap.protocol.MbcapParams", "org.mbcap.uav.mavlink.MavlinkCopter")) {
            codeSource(anchor).ifPresent(sources::add);
        }
        try {
            MessageDigest sha = MessageDigest.getInstance("SHA-256");
            for (Path p : sources) {
                if (Files.isDirectory(p)) {
                    hashFolder(p, sha);
                } else {
                    hashJar(p, sha);
                }
            }
            String hash = HexFormat.of().formatHex(sha.digest()).substring(0, 16);
            return (v == null ? "dev" : v) + "/" + hash;
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read the build's classes to identify it", e);
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException("SHA-256 is missing from this JDK", e);
        }
    }

    private static java.util.Optional<Path> codeSource(String className) {
        try {
            CodeSource cs = Class.forName(className, false, BuildId.class.getClassLoader())
                    .getProtectionDomain().getCodeSource();
            return cs == null || cs.getLocation() == null ? java.util.Optional.empty()
                    : java.util.Optional.of(Path.of(cs.getLocation().toURI()));
        } catch (ClassNotFoundException | URISyntaxException e) {
            return java.util.Optional.empty();
        }
    }

    private static void hashJar(Path jar, MessageDigest sha) throws IOException {
        try (ZipFile zip = new ZipFile(jar.toFile())) {
            List<ZipEntry> entries = new ArrayList<>();
            for (Enumeration<? extends ZipEntry> e = zip.entries(); e.hasMoreElements();) {
                ZipEntry z = e.nextElement();
                if (!z.isDirectory() && !z.getName().startsWith("META-INF/")) {
                    entries.add(z);
                }
            }
            entries.sort((a, b) -> a.getName().compareTo(b.getName()));
            for (ZipEntry z : entries) {
                sha.update((z.getName() + "\0" + z.getSize() + "\0" + z.getCrc() + "\n")
                        .getBytes(StandardCharsets.UTF_8));
            }
        }
    }

    private static void hashFolder(Path dir, MessageDigest sha) throws IOException {
        List<Path> files;
        try (Stream<Path> s = Files.walk(dir)) {
            files = s.filter(Files::isRegularFile).sorted().toList();
        }
        for (Path f : files) {
            sha.update((dir.relativize(f).toString().replace('\\', '/') + "\0")
                    .getBytes(StandardCharsets.UTF_8));
            try (InputStream in = Files.newInputStream(f)) {
                sha.update(in.readAllBytes());
            }
        }
    }
}
