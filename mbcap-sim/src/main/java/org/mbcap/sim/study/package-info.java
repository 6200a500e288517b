/**
 * Studies as lists of runs (issue 21): a {@link org.mbcap.sim.study.Study} (the paper's, the
 * robustness matrix, a sweep, ...) expands to a stable, ordered list of
 * {@link org.mbcap.sim.study.StudyRun}s with ids; {@link org.mbcap.sim.study.ShardRunner} flies
 * the runs of one shard (index K modulo N) and writes one {@link org.mbcap.sim.study.RunRecord}
 * per run into a {@link org.mbcap.sim.study.RecordFolder}; {@link
 * org.mbcap.sim.study.RecordMerge} builds the study's outputs from the records, and {@link
 * org.mbcap.sim.study.StudyStatus} says which runs are done, missing or failed. An unsharded
 * run goes the same way (every run, records, merge), so a merge of shards gives the same bytes
 * by construction. docs/cluster.md says how a new study plugs in.
 */
package org.mbcap.sim.study;
