/**
 * The simulator's ArduCopter-like virtual multicopter: {@link org.mbcap.sim.copter.VirtualCopter}
 * implements {@link org.mbcap.copter.Copter} with fixed-step physics that the fast-time engine
 * advances.
 *
 * <p>It flies like one of two measured autopilots, a {@link
 * org.mbcap.sim.copter.VehicleProfile}: ArduCopter 3.5 (the paper's: AC_WPNav's leash-based
 * straight-line controller with "fast" waypoints, {@link org.mbcap.sim.copter.Guidance35}) or
 * 4.x (S-curves with jerk limits, {@link org.mbcap.sim.copter.Guidance4}), each with the
 * BRAKE, LOITER, LAND and take-off of its generation and the drag and attitude response of the
 * SITL airframe it was measured on. Its navigation is its own, written from ArduPilot's
 * behaviour, never from the protocol's models (reference Decision 2 as revised): how close it
 * comes to the real ones is {@link org.mbcap.sim.copter.CopterTest}'s job (docs/copter-test).
 * The autopilot flies on its own position estimate, the true position plus the GPS bias; the
 * true position is kept for collisions. Everything is deterministic for a given seed and input.
 */
package org.mbcap.sim.copter;
