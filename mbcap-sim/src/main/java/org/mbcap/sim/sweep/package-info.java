/**
 * Parameter sweeps (issue 21): a sweep file names a scenario and a grid of overrides of its
 * fields (protocol, params, channel, faults, fleet size, speeds, ...) and the seeds;
 * {@link org.mbcap.sim.sweep.SweepStudy} flies every grid point with every seed as one study
 * (so it shards and merges like the paper's) and writes sweep.csv, sweep.md and sweep.svg.
 * The format is in scenarios/README.md, "Sweeps".
 */
package org.mbcap.sim.sweep;
