package org.mbcap.control;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.security.SecureRandom;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Fleet key files: written private, read back, refused with a clear message when wrong. */
class FleetKeyTest {

    @TempDir
    Path dir;

    @Test
    void aWrittenKeyReadsBackAndIsPrivate() throws Exception {
        FleetKey k = FleetKey.generate(new SecureRandom());
        Path f = dir.resolve("keys/fleet.key");
        k.write(f, false);
        assertThat(FleetKey.read(f)).isEqualTo(k);
        assertThat(PosixFilePermissions.toString(Files.getPosixFilePermissions(f)))
                .isEqualTo("rw-------");
        var lines = Files.readAllLines(f);
        assertThat(lines).hasSize(2);
        assertThat(lines.get(0)).startsWith("# mbcap fleet key " + k.idHex());
        assertThat(lines.get(1)).matches("[0-9a-f]{64}");
        assertThat(k.toString()).isEqualTo("FleetKey[" + k.idHex() + "]");
    }

    @Test
    void anExistingFileIsReplacedOnlyWhenAsked() throws Exception {
        Path f = dir.resolve("fleet.key");
        FleetKey first = FleetKey.generate(new SecureRandom());
        first.write(f, false);
        FleetKey second = FleetKey.generate(new SecureRandom());
        assertThatThrownBy(() -> second.write(f, false)).isInstanceOf(FleetKeyException.class)
                .hasMessageContaining("--force");
        assertThat(FleetKey.read(f)).isEqualTo(first);
        second.write(f, true);
        assertThat(FleetKey.read(f)).isEqualTo(second);
    }

    @Test
    void badKeyFilesAreRefusedNamingTheFile() throws Exception {
        checkRefused(dir.resolve("missing.key"), null, "no such file");
        checkRefused(dir.resolve("short.key"), "abcd\n", "64 hex digits");
        checkRefused(dir.resolve("junk.key"), "zz".repeat(32) + "\n", "64 hex digits");
        checkRefused(dir.resolve("two.key"), "ab".repeat(32) + "\n" + "cd".repeat(32) + "\n",
                "more than one key line");
        checkRefused(dir.resolve("empty.key"), "# only a comment\n", "64 hex digits");
    }

    /** Issue 23, item 10: {@code --fleet-key /dev/zero} read forever and crashed. */
    @Test
    void aDeviceAHugeFileAndBinaryAreRefusedBeforeTheyAreRead() throws Exception {
        assertThatThrownBy(() -> FleetKey.read(Path.of("/dev/zero")))
                .isInstanceOf(FleetKeyException.class)
                .hasMessage("/dev/zero is not a fleet key: not a regular file");
        Path huge = dir.resolve("huge.key");
        Files.write(huge, new byte[10_000_000]);
        assertThatThrownBy(() -> FleetKey.read(huge)).isInstanceOf(FleetKeyException.class)
                .hasMessageContaining("10000000 bytes, a key file has at most 4096");
        Path binary = dir.resolve("binary.key");
        Files.write(binary, new byte[] {(byte) 0xC3, (byte) 0x28, 10});
        assertThatThrownBy(() -> FleetKey.read(binary)).isInstanceOf(FleetKeyException.class)
                .hasMessageContaining("not UTF-8 text");
    }

    @Test
    void theKeyIdIsStableAndTellsKeysApart() throws Exception {
        Path f = dir.resolve("k");
        Files.writeString(f, "\n# a comment\n  " + "AB".repeat(32) + "  \n",
                StandardCharsets.UTF_8);
        FleetKey k = FleetKey.read(f);
        assertThat(k.id()).isEqualTo(FleetKey.of(hex("ab".repeat(32))).id());
        assertThat(k.idHex()).hasSize(8);
        assertThat(Messages.KEY.id()).isNotEqualTo(Messages.OTHER_KEY.id());
        byte[] data = {1, 2, 3};
        assertThat(k.verify(data, 0, 3, k.mac(data, 0, 3))).isTrue();
        assertThat(Messages.KEY.verify(data, 0, 3, k.mac(data, 0, 3))).isFalse();
    }

    private void checkRefused(Path f, String content, String message) throws Exception {
        if (content != null) {
            Files.writeString(f, content, StandardCharsets.UTF_8);
        }
        assertThatThrownBy(() -> FleetKey.read(f)).isInstanceOf(FleetKeyException.class)
                .hasMessageContaining(f.toString()).hasMessageContaining(message);
    }

    private static byte[] hex(String s) {
        return java.util.HexFormat.of().parseHex(s);
    }
}
