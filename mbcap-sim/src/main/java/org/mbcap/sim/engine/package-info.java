/**
 * The fast-time engine's two deterministic parts: {@link org.mbcap.sim.engine.EventScheduler},
 * which runs events on a virtual clock in (time, {@link org.mbcap.sim.engine.Phase}, insertion)
 * order, and {@link org.mbcap.sim.engine.RandomStreams}, one random stream per consumer and UAV
 * derived from the run seed (style.md §6.6-6.7), so the same seed gives the same run.
 */
package org.mbcap.sim.engine;
