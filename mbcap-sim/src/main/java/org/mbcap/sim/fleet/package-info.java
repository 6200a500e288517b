/**
 * The fleet a run flies: {@link org.mbcap.sim.fleet.FleetBuilder} turns a scenario's UAVs (or
 * its random fleet, the paper's Algorithms 1-2, {@link org.mbcap.sim.fleet.RandomFleet}) into
 * one {@link org.mbcap.sim.fleet.SimUav} per UAV: virtual copter, protocol node and the records
 * the outputs are written from; {@link org.mbcap.sim.fleet.RunRecorder} logs the run's events.
 */
package org.mbcap.sim.fleet;
