package org.mbcap.companion;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.logging.Handler;
import java.util.logging.LogRecord;
import java.util.logging.Logger;

/** Collects what the UAVs' control inboxes log (System.Logger goes to java.util.logging). */
final class ControlLog extends Handler implements AutoCloseable {

    private final Logger logger = Logger.getLogger("org.mbcap.control");
    private final List<String> lines = new CopyOnWriteArrayList<>();

    ControlLog() {
        logger.addHandler(this);
    }

    @Override
    public void publish(LogRecord r) {
        lines.add(r.getMessage());
    }

    /** Returns the lines logged that contain every one of {@code parts}. */
    List<String> containing(String... parts) {
        return lines.stream().filter(l -> {
            for (String p : parts) {
                if (!l.contains(p)) {
                    return false;
                }
            }
            return true;
        }).toList();
    }

    @Override
    public void flush() {
    }

    @Override
    public void close() {
        logger.removeHandler(this);
    }
}
