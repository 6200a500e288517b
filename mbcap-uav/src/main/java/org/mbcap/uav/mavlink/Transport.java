package org.mbcap.uav.mavlink;

import java.io.Closeable;
import java.io.InputStream;
import java.io.OutputStream;

/**
 * An open byte pipe to the flight controller. Closing it makes a read blocked on {@link
 * #input()} end with an IOException (mavlink-notes §1.6: a blocked read cannot be
 * interrupted otherwise). The output sends one packet per {@code flush()}, which the UDP
 * transport turns into one datagram (notes §1.7).
 */
interface Transport extends Closeable {

    /** Returns the stream of received bytes. */
    InputStream input();

    /** Returns the stream to write packets to; each packet ends with a flush. */
    OutputStream output();

    /** Describes the open transport for logs, for example {@code tcp 127.0.0.1:5760}. */
    String describe();

    @Override
    void close();
}
