package org.mbcap.log;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Issue 23, item 4: an output is written under a temporary name and renamed when complete, so
 * a write that fails half way (a full disk) leaves the previous file whole, or none, never a
 * cut one under the final name, and no temporary file behind.
 */
class AtomicFilesTest {

    @Test
    void aWriteThatFailsHalfWayLeavesThePreviousFileWholeAndNoTemporaryOne(@TempDir Path dir)
            throws Exception {
        Path file = dir.resolve("path.csv");
        AtomicFiles.writeString(file, "old,whole\n", false);
        assertThatThrownBy(() -> AtomicFiles.write(file, out -> {
            out.write("new,cut".getBytes(java.nio.charset.StandardCharsets.UTF_8));
            throw new IOException("No space left on device");
        }, false)).isInstanceOf(IOException.class).hasMessageContaining("No space left");
        assertThat(Files.readString(file)).isEqualTo("old,whole\n");
        assertThat(AtomicFiles.temporary(file)).doesNotExist();

        Path fresh = dir.resolve("track.kmz");
        assertThatThrownBy(() -> AtomicFiles.write(fresh, out -> {
            out.write(new byte[100]);
            throw new IOException("No space left on device");
        }, true)).isInstanceOf(IOException.class);
        assertThat(fresh).doesNotExist();
        assertThat(AtomicFiles.temporary(fresh)).doesNotExist();

        AtomicFiles.writeString(file, "new,whole\n", true);
        assertThat(Files.readString(file)).isEqualTo("new,whole\n");
        assertThat(AtomicFiles.temporary(file)).doesNotExist();
    }
}
