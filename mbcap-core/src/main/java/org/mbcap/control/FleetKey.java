package org.mbcap.control;

import java.io.IOException;
import java.nio.charset.MalformedInputException;
import java.nio.charset.StandardCharsets;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.nio.file.attribute.FileAttribute;
import java.nio.file.attribute.PosixFilePermission;
import java.nio.file.attribute.PosixFilePermissions;
import java.security.GeneralSecurityException;
import java.security.MessageDigest;
import java.security.SecureRandom;
import java.util.HexFormat;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import javax.crypto.Mac;
import javax.crypto.spec.SecretKeySpec;
import org.mbcap.beacon.BeaconKey;

/**
 * The secret every UAV of a fleet and its companion share: 32 random bytes that key the
 * HMAC-SHA256 of every control message (docs/protocol.md, "Authentication"). The file is text:
 * comment lines starting with {@code #} and one line of 64 hex digits; {@code mbcap-companion
 * keygen} writes it readable by its owner only.
 *
 * <p>Immutable and thread-safe; {@link #toString()} shows the key id, never the key.
 */
public final class FleetKey {

    /** Key length [bytes]. */
    public static final int BYTES = 32;
    /** HMAC-SHA256 output length [bytes]. */
    public static final int MAC_BYTES = 32;
    /** The largest key file read [bytes]: a key and its comment take about 150. */
    public static final int MAX_FILE_BYTES = 4096;

    private static final String ALGORITHM = "HmacSHA256";
    private static final byte[] ID_LABEL = "mbcap fleet key id\0".getBytes(
            StandardCharsets.US_ASCII);
    private static final System.Logger LOG = System.getLogger(FleetKey.class.getName());

    private final byte[] key;
    private final int id;
    private final SecretKeySpec spec;
    /**
     * One HMAC per thread: making one costs microseconds, which a flood of forged commands
     * (each checked) turned into a core's worth (issue 23, attack 7).
     */
    private final ThreadLocal<Mac> macs = ThreadLocal.withInitial(this::newMac);

    private FleetKey(byte[] key) {
        if (key.length != BYTES) {
            throw new IllegalArgumentException("a fleet key is " + BYTES + " bytes, not "
                    + key.length);
        }
        this.key = key.clone();
        this.spec = new SecretKeySpec(this.key, ALGORITHM);
        this.id = computeId(this.key);
    }

    /** Returns a key of 32 bytes from {@code random}. */
    public static FleetKey generate(SecureRandom random) {
        byte[] k = new byte[BYTES];
        random.nextBytes(k);
        return new FleetKey(k);
    }

    /** Returns the key made of these 32 bytes (for tests and tools). */
    public static FleetKey of(byte[] bytes) {
        return new FleetKey(bytes);
    }

    /**
     * Reads the key file {@code file}; warns in the log if others may read it.
     *
     * @throws FleetKeyException if the file is missing, unreadable, or not one key of 64 hex
     *     digits
     */
    public static FleetKey read(Path file) throws FleetKeyException {
        List<String> lines;
        try {
            // A device or a huge file (--fleet-key /dev/zero) is refused before it is read.
            if (!Files.isRegularFile(file) && Files.exists(file)) {
                throw new FleetKeyException(file + " is not a fleet key: not a regular file");
            }
            long size = Files.exists(file) ? Files.size(file) : 0;
            if (size > MAX_FILE_BYTES) {
                throw new FleetKeyException(file + " is not a fleet key: " + size
                        + " bytes, a key file has at most " + MAX_FILE_BYTES
                        + " (make one with mbcap-companion keygen)");
            }
            lines = Files.readAllLines(file, StandardCharsets.UTF_8);
        } catch (MalformedInputException e) {
            throw new FleetKeyException(file + " is not a fleet key: not UTF-8 text (make one "
                    + "with mbcap-companion keygen)", e);
        } catch (IOException e) {
            throw new FleetKeyException("cannot read the fleet key " + file + ": "
                    + describe(e), e);
        }
        String hex = null;
        for (String raw : lines) {
            String line = raw.strip();
            if (line.isEmpty() || line.startsWith("#")) {
                continue;
            }
            if (hex != null) {
                throw new FleetKeyException(file + " is not a fleet key: more than one key line "
                        + "(make one with mbcap-companion keygen)");
            }
            hex = line;
        }
        if (hex == null || hex.length() != 2 * BYTES || !hex.chars().allMatch(c ->
                Character.digit(c, 16) >= 0)) {
            throw new FleetKeyException(file + " is not a fleet key: expected one line of "
                    + 2 * BYTES + " hex digits (make one with mbcap-companion keygen)");
        }
        warnIfShared(file);
        return new FleetKey(HexFormat.of().parseHex(hex.toLowerCase(Locale.ROOT)));
    }

    /**
     * Writes this key to {@code file}, readable and writable by its owner only where the file
     * system has POSIX permissions.
     *
     * @throws FleetKeyException if the file exists (unless {@code replace}) or cannot be written
     */
    public void write(Path file, boolean replace) throws FleetKeyException {
        String text = "# mbcap fleet key " + idHex() + ": keep it secret; copy it to every UAV "
                + "and to the companion.\n" + HexFormat.of().formatHex(key) + "\n";
        try {
            Path parent = file.toAbsolutePath().getParent();
            if (parent != null) {
                Files.createDirectories(parent);
            }
            if (replace) {
                Files.deleteIfExists(file);
            }
            Files.createFile(file, ownerOnlyIfPosix(file));
            Files.writeString(file, text, StandardCharsets.UTF_8,
                    StandardOpenOption.WRITE, StandardOpenOption.TRUNCATE_EXISTING);
        } catch (FileAlreadyExistsException e) {
            throw new FleetKeyException(file + " exists; give --force to replace it (every UAV "
                    + "then needs the new key)", e);
        } catch (IOException e) {
            throw new FleetKeyException("cannot write the fleet key " + file + ": "
                    + describe(e), e);
        }
    }

    /** Returns the key id: 4 bytes of SHA-256 over a label and the key, as an int. */
    public int id() {
        return id;
    }

    /** Returns the key id as 8 hex digits, safe to show and compare. */
    public String idHex() {
        return String.format(Locale.ROOT, "%08x", id);
    }

    /** Returns the HMAC-SHA256 of {@code length} bytes of {@code data} from {@code offset}. */
    public byte[] mac(byte[] data, int offset, int length) {
        Mac mac = macs.get();
        mac.update(data, offset, length);
        return mac.doFinal();
    }

    private Mac newMac() {
        try {
            Mac mac = Mac.getInstance(ALGORITHM);
            mac.init(spec);
            return mac;
        } catch (GeneralSecurityException e) {
            throw new IllegalStateException("HmacSHA256 is part of every Java 17 runtime", e);
        }
    }

    /**
     * Returns the key that signs beacons (docs/security.md): HMAC-SHA256 of {@link
     * BeaconKey#LABEL} under this key, named by this key's id, so no tag signs both a beacon
     * and a command.
     */
    public BeaconKey beaconKey() {
        byte[] label = BeaconKey.LABEL.getBytes(StandardCharsets.US_ASCII);
        return BeaconKey.of(id, mac(label, 0, label.length));
    }

    /** Tells whether {@code expected} is the MAC of the data, in constant time. */
    public boolean verify(byte[] data, int offset, int length, byte[] expected) {
        return MessageDigest.isEqual(mac(data, offset, length), expected);
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof FleetKey k && MessageDigest.isEqual(key, k.key);
    }

    @Override
    public int hashCode() {
        return id;
    }

    @Override
    public String toString() {
        return "FleetKey[" + idHex() + "]";
    }

    private static int computeId(byte[] key) {
        try {
            MessageDigest sha = MessageDigest.getInstance("SHA-256");
            sha.update(ID_LABEL);
            byte[] d = sha.digest(key);
            return ((d[0] & 0xFF) << 24) | ((d[1] & 0xFF) << 16) | ((d[2] & 0xFF) << 8)
                    | (d[3] & 0xFF);
        } catch (GeneralSecurityException e) {
            throw new IllegalStateException("SHA-256 is part of every Java 17 runtime", e);
        }
    }

    private static FileAttribute<?>[] ownerOnlyIfPosix(Path file) {
        if (!file.getFileSystem().supportedFileAttributeViews().contains("posix")) {
            return new FileAttribute<?>[0];
        }
        return new FileAttribute<?>[] {
            PosixFilePermissions.asFileAttribute(PosixFilePermissions.fromString("rw-------"))};
    }

    private static void warnIfShared(Path file) {
        try {
            Set<PosixFilePermission> p = Files.getPosixFilePermissions(file);
            if (p.contains(PosixFilePermission.GROUP_READ)
                    || p.contains(PosixFilePermission.OTHERS_READ)) {
                LOG.log(System.Logger.Level.WARNING, "fleet key " + file + " is readable by "
                        + "others; chmod 600 it");
            }
        } catch (UnsupportedOperationException | IOException ignored) {
            // No POSIX permissions here (or the check failed): nothing to warn about.
        }
    }

    private static String describe(IOException e) {
        return e instanceof NoSuchFileException ? "no such file"
                : e.getClass().getSimpleName() + (e.getMessage() == null ? ""
                        : ": " + e.getMessage());
    }
}
