#!/usr/bin/env bash
# The merge of an mbcap study's shards, as a Slurm job that starts once every task of the
# array succeeded (docs/cluster.md):
#
#   MBCAP_JAR=/shared/mbcap-sim.jar sbatch --dependency=afterok:ARRAY_JOB_ID \
#       tools/slurm/merge.sbatch DIR [--out OUTPUTS]
#
# It prints the study's status, then builds its tables, CSVs, SVGs and reports from the
# records in DIR: the bytes the unsharded study writes. It fails, writing nothing, while a run
# has no record or the records come from another build than MBCAP_JAR.
#SBATCH --job-name=mbcap-merge
#SBATCH --cpus-per-task=1
set -euo pipefail
: "${MBCAP_JAR:?set MBCAP_JAR to mbcap-sim.jar on the shared file system}"
"${MBCAP_JAVA:-java}" -jar "$MBCAP_JAR" status "$1" || true
exec "${MBCAP_JAVA:-java}" -jar "$MBCAP_JAR" merge "$@"
