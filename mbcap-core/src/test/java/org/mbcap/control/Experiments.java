package org.mbcap.control;

import java.util.concurrent.atomic.AtomicInteger;

/** Experiment hooks for agent tests: they count their calls and do what they are told. */
final class Experiments implements Experiment {

    final AtomicInteger setups = new AtomicInteger();
    final AtomicInteger starts = new AtomicInteger();
    private final boolean setupWorks;

    private Experiments(boolean setupWorks) {
        this.setupWorks = setupWorks;
    }

    static Experiments always() {
        return new Experiments(true);
    }

    static Experiments failingSetup() {
        return new Experiments(false);
    }

    @Override
    public ActionResult setup() {
        setups.incrementAndGet();
        return setupWorks ? ActionResult.done("ready") : ActionResult.refused("no mission");
    }

    @Override
    public ActionResult start() {
        starts.incrementAndGet();
        return ActionResult.done("started");
    }
}
