/**
 * The simulated wireless channel of fast-time runs (reference §7.4; paper §4.1: beacons travel
 * by 802.11a broadcast): a {@link org.mbcap.sim.radio.Channel} per run, an {@link
 * org.mbcap.sim.radio.Endpoint} per UAV (its {@link org.mbcap.net.Radio}), frames that occupy
 * the air for their {@link org.mbcap.sim.radio.Airtime}, carrier sense with 802.11 DCF timing,
 * half duplex, collisions, receive buffers and the reference's counters ({@link
 * org.mbcap.sim.radio.ChannelStats}), under one of three {@link
 * org.mbcap.sim.radio.RangeModel}s set in {@link org.mbcap.sim.radio.ChannelConfig}.
 *
 * <p>Everything happens as events on the run's {@link org.mbcap.sim.engine.EventScheduler}:
 * nothing sleeps or polls, and every random draw comes from a seeded stream per consumer and
 * UAV, so a run with a given seed is reproducible to the bit.
 */
package org.mbcap.sim.radio;
