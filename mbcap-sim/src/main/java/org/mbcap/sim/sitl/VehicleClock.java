package org.mbcap.sim.sitl;

import org.mbcap.runtime.Clock;

/**
 * The vehicles' clock: the wall clock sped up {@code speedup} times, as SITL's {@code
 * --speedup} runs ArduPilot's clock (AP_HAL::millis) faster than the wall. Stream rates,
 * heartbeats and the mission protocol's timeouts all run on it. Thread-safe.
 */
public final class VehicleClock implements Clock {

    private final Clock wall;
    private final double speedup;
    private final long wallStart;

    /**
     * Starts a clock reading 0 now.
     *
     * @param wall the wall clock it follows
     * @param speedup how many times faster it runs, in (0, 100]
     */
    public VehicleClock(Clock wall, double speedup) {
        if (!(speedup > 0 && speedup <= 100)) {
            throw new IllegalArgumentException("speedup must be in (0, 100]: " + speedup);
        }
        this.wall = wall;
        this.speedup = speedup;
        this.wallStart = wall.nanoTime();
    }

    /** Returns how many times faster than the wall it runs. */
    public double speedup() {
        return speedup;
    }

    @Override
    public long nanoTime() {
        return Math.round((wall.nanoTime() - wallStart) * speedup);
    }

    @Override
    public long wallNanos(long nanos) {
        return (long) Math.ceil(nanos / speedup);
    }
}
