package org.mbcap.uav.mavlink;

import java.util.concurrent.atomic.AtomicLong;

/** The live counters behind {@link LinkStats}; written by the link's threads, read by any. */
final class LinkCounters {

    final AtomicLong bytesReceived = new AtomicLong();
    final AtomicLong messagesReceived = new AtomicLong();
    final AtomicLong bytesSkipped = new AtomicLong();
    final AtomicLong crcErrors = new AtomicLong();
    final AtomicLong unknownMessages = new AtomicLong();
    final AtomicLong decodeErrors = new AtomicLong();
    final AtomicLong handlerErrors = new AtomicLong();
    final AtomicLong messagesSent = new AtomicLong();
    final AtomicLong sendErrors = new AtomicLong();
    final AtomicLong connects = new AtomicLong();
    final AtomicLong disconnects = new AtomicLong();

    LinkStats snapshot() {
        return new LinkStats(bytesReceived.get(), messagesReceived.get(), bytesSkipped.get(),
                crcErrors.get(), unknownMessages.get(), decodeErrors.get(), handlerErrors.get(),
                messagesSent.get(), sendErrors.get(), connects.get(), disconnects.get());
    }
}
