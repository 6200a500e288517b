#!/usr/bin/env bash
# One shard of an mbcap study, as one task of a Slurm job array (docs/cluster.md):
#
#   MBCAP_JAR=/shared/mbcap-sim.jar sbatch --array=0-(N-1) tools/slurm/study.sbatch \
#       STUDY ARGS... --out DIR
#
# Task K of N flies the runs whose index is K modulo N and records each in DIR (on a file
# system every node shares). A task that failed or was killed is submitted again alone with
# MBCAP_SHARDS=N and --array=K (and the same arguments): it flies only the runs it has no
# record of. MBCAP_JAR (required) is the jar, MBCAP_JAVA (default: java on the PATH) the JVM,
# MBCAP_SHARDS (default: the array's task count) N.
#SBATCH --job-name=mbcap-study
#SBATCH --cpus-per-task=2
set -euo pipefail
: "${SLURM_ARRAY_TASK_ID:?submit me as an array: sbatch --array=0-(N-1)}"
: "${SLURM_ARRAY_TASK_COUNT:?submit me as an array: sbatch --array=0-(N-1)}"
: "${MBCAP_JAR:?set MBCAP_JAR to mbcap-sim.jar on the shared file system}"
# One JVM a task, flying its runs side by side on the CPUs Slurm gave the task.
exec "${MBCAP_JAVA:-java}" -jar "$MBCAP_JAR" "$@" \
    --shard "$SLURM_ARRAY_TASK_ID/${MBCAP_SHARDS:-$SLURM_ARRAY_TASK_COUNT}" \
    --threads "${SLURM_CPUS_PER_TASK:-1}"
