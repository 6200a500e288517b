package org.mbcap.control;

import java.util.concurrent.atomic.AtomicInteger;

/** Experiment hooks for agent tests: they count their calls and do what they are told. */
final class CountingHooks implements ExperimentHooks {

    final AtomicInteger setups = new AtomicInteger();
    final AtomicInteger starts = new AtomicInteger();
    private final boolean setupWorks;

    private CountingHooks(boolean setupWorks) {
        this.setupWorks = setupWorks;
    }

    static CountingHooks always() {
        return new CountingHooks(true);
    }

    static CountingHooks failingSetup() {
        return new CountingHooks(false);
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
