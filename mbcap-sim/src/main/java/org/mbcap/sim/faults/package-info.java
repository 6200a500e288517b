/**
 * Injected faults (scenario {@code "faults"}, the robustness matrix): beacon loss and bursts,
 * latency, dead radios, flight-controller link outages, clock jumps and non-cooperative UAVs,
 * applied to a running fleet by {@link org.mbcap.sim.faults.FaultInjector} from the run's own
 * seeded random stream.
 */
package org.mbcap.sim.faults;
