/**
 * The simulator's ArduCopter-like virtual multicopter: {@link org.mbcap.sim.copter.VirtualCopter}
 * implements {@link org.mbcap.copter.Copter} with fixed-step physics that the fast-time engine
 * advances.
 *
 * <p>What it reproduces, and from where: the modes and commands of ArduCopter
 * (mavlink-notes §2.4-2.6), WPNAV S-curves on straight legs and the corner cut that MBCAP
 * predicts with (reference §1.5-1.6, {@link org.mbcap.protocol.CornerModel}), a stop that
 * matches the brake fit of the MBCAP-e preset (reference §1.3 and Decision 2, {@link
 * org.mbcap.protocol.BrakeModel#LOITER_FIT}), constant wind (reference §7.6) and GPS error on
 * the reported position only. Everything is deterministic for a given seed and input.
 */
package org.mbcap.sim.copter;
