/**
 * What a run flies, as data: the scenario JSON ({@link org.mbcap.sim.scenario.ScenarioLoader}
 * reads it into an immutable {@link org.mbcap.sim.scenario.Scenario}), its UAVs or random fleet,
 * protocol and parameter overrides, copter settings, beacon authentication and injected faults.
 *
 * <p>Nothing here runs anything: every other simulator package reads these values, and this
 * package depends only on mbcap-core and the simulator's model configurations.
 */
package org.mbcap.sim.scenario;
