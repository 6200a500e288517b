#!/usr/bin/env bash
# Submits an mbcap study to Slurm (docs/cluster.md): N shards as one job array, then the merge
# as a job that waits for the whole array to succeed (afterok). Prints the two job ids.
#
#   tools/slurm/submit.sh N DIR STUDY ARGS...
#   e.g. tools/slurm/submit.sh 16 /shared/runs/paper paper all --reps 12
#
# DIR gets the records, the tasks' logs (DIR/logs) and, after the merge, the outputs; DIR and
# the jar must be on a file system every node shares. MBCAP_JAR is the jar (default: this
# checkout's mbcap-sim/target/mbcap-sim.jar), MBCAP_CPUS the CPUs a task (default 2).
# Other sbatch options go in sbatch's own variables: SBATCH_PARTITION, SBATCH_ACCOUNT,
# SBATCH_TIMELIMIT, SBATCH_QOS, ...
set -euo pipefail
if [ $# -lt 3 ] || ! [[ "$1" =~ ^[1-9][0-9]*$ ]]; then
    echo "usage: $0 N DIR STUDY ARGS... (e.g. $0 8 /shared/out robustness)" >&2
    exit 2
fi
n="$1"
mkdir -p "$2/logs"
dir="$(cd "$2" && pwd)"
shift 2
here="$(cd "$(dirname "$0")" && pwd)"
export MBCAP_JAR="${MBCAP_JAR:-$(cd "$here/../.." && pwd)/mbcap-sim/target/mbcap-sim.jar}"
[ -f "$MBCAP_JAR" ] || { echo "$0: no jar at $MBCAP_JAR (set MBCAP_JAR)" >&2; exit 2; }
export MBCAP_SHARDS="$n"
array=$(sbatch --parsable --array="0-$((n - 1))" --cpus-per-task="${MBCAP_CPUS:-2}" \
    --output="$dir/logs/study-%A_%a.out" "$here/study.sbatch" "$@" --out "$dir")
array="${array%%;*}"
merge=$(sbatch --parsable --dependency="afterok:$array" --kill-on-invalid-dep=yes \
    --output="$dir/logs/merge-%j.out" "$here/merge.sbatch" "$dir")
merge="${merge%%;*}"
echo "array $array merge $merge"
