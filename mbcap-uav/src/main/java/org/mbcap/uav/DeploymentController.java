package org.mbcap.uav;

import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.mbcap.copter.Copter;

/**
 * The operator's handle on a deployed UAV: start the flight once it is ready, hold it, land
 * it or bring it home. Today {@code --autostart} calls {@link #start()}; a remote start
 * command (the companion) will call the same methods. Hold, land and RTL go straight to the
 * copter; the protocol may still command it afterwards (a resolved conflict resumes the
 * mission), except after a landing.
 */
public final class DeploymentController {

    private final Copter copter;
    private final CountDownLatch startSignal = new CountDownLatch(1);

    /** Controls {@code copter}. */
    public DeploymentController(Copter copter) {
        this.copter = copter;
    }

    /** Lets the deployment take off; returns false if it had been started already. */
    public boolean start() {
        boolean first = startSignal.getCount() > 0;
        startSignal.countDown();
        return first;
    }

    /** Tells whether {@link #start()} was called. */
    public boolean started() {
        return startSignal.getCount() == 0;
    }

    /** Waits up to {@code millis} for the start; returns whether it came. */
    boolean awaitStart(long millis) throws InterruptedException {
        return startSignal.await(millis, TimeUnit.MILLISECONDS);
    }

    /** Holds position in LOITER; returns whether the command was handed to the copter. */
    public boolean hold() {
        return copter.loiter();
    }

    /** Lands where the UAV is. */
    public boolean land() {
        return copter.land();
    }

    /** Returns to launch and lands there. */
    public boolean returnToLaunch() {
        return copter.returnToLaunch();
    }
}
