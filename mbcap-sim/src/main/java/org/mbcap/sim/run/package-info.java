/**
 * The three ways to fly a scenario: {@link org.mbcap.sim.run.Simulation} in fast time on the
 * event scheduler, {@link org.mbcap.sim.run.RealTimeSimulation} on threads and the wall clock,
 * and {@link org.mbcap.sim.run.ViaMavlinkSimulation} over MAVLink as the deployment jar flies;
 * each gives a {@link org.mbcap.sim.run.SimulationResult}, which
 * {@link org.mbcap.sim.run.RunOutputs} writes as metrics, logs, exports and the report.
 */
package org.mbcap.sim.run;
