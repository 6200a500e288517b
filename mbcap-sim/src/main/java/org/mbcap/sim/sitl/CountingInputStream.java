package org.mbcap.sim.sitl;

import java.io.FilterInputStream;
import java.io.IOException;
import java.io.InputStream;

/** Counts the bytes read from a stream into {@link LinkStats}. */
final class CountingInputStream extends FilterInputStream {

    private final LinkStats stats;

    CountingInputStream(InputStream in, LinkStats stats) {
        super(in);
        this.stats = stats;
    }

    @Override
    public int read() throws IOException {
        int b = super.read();
        if (b >= 0) {
            stats.countBytes(1);
        }
        return b;
    }

    @Override
    public int read(byte[] b, int off, int len) throws IOException {
        int n = super.read(b, off, len);
        if (n > 0) {
            stats.countBytes(n);
        }
        return n;
    }

    @Override
    public long skip(long n) throws IOException {
        long s = super.skip(n);
        if (s > 0) {
            stats.countBytes(s);
        }
        return s;
    }
}
