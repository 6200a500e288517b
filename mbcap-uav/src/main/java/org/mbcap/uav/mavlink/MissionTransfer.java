package org.mbcap.uav.mavlink;

import java.util.List;

/**
 * A mission upload or download in progress: a state machine fed with the vehicle's mission
 * messages and a clock tick, finishing with a result or a one-line failure. Owned by {@link
 * MavlinkCopter} and called under its lock; completions are added to {@code done} to run
 * after the lock is released.
 */
interface MissionTransfer {

    /** Starts it: sends the first message. */
    void start(long now, List<Runnable> done);

    /** Handles a mission message from the vehicle. */
    void onMessage(Object payload, long now, List<Runnable> done);

    /** Resends what is overdue; fails on a timeout. */
    void tick(long now, List<Runnable> done);

    /** Fails it now (for example, the link was lost). */
    void fail(String reason, List<Runnable> done);

    /** Tells whether it has finished, well or not. */
    boolean finished();
}
