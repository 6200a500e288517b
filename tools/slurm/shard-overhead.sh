#!/usr/bin/env bash
# Measures what sharding costs on one machine (docs/performance.md, "Sharding a study"): the
# study flown unsharded, then in N shards one after the other plus their merge, alternating
# for R rounds, each pair checked to give the same output bytes. Prints per measurement the
# wall and CPU seconds (user + system, every process), the load average when it started and
# the share of CPU time the hypervisor stole meanwhile.
#
#   tools/slurm/shard-overhead.sh JAR N R STUDY ARGS...
#   e.g. tools/slurm/shard-overhead.sh mbcap-sim/target/mbcap-sim.jar 4 3 robustness
set -euo pipefail
if [ $# -lt 4 ]; then
    echo "usage: $0 JAR N ROUNDS STUDY ARGS..." >&2
    exit 2
fi
jar="$1"; n="$2"; rounds="$3"; shift 3
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
java="${MBCAP_JAVA:-java}"

cpu() { awk '/^cpu /{t = 0; for (i = 2; i <= NF; i++) t += $i; print t, $9}' /proc/stat; }

# measure NAME COMMAND...: runs the command, prints one line of figures.
measure() {
    local name="$1"; shift
    local load t0 s0 t1 s1 start end times
    load="$(cut -d' ' -f1 /proc/loadavg)"
    read -r t0 s0 < <(cpu)
    times="$(cat /proc/$$/stat | awk '{print $16 + $17}')"
    start="$(date +%s.%N)"
    "$@" >"$work/$name.log" 2>&1
    end="$(date +%s.%N)"
    read -r t1 s1 < <(cpu)
    local after
    after="$(cat /proc/$$/stat | awk '{print $16 + $17}')"
    awk -v n="$name" -v s="$start" -v e="$end" -v c0="$times" -v c1="$after" -v l="$load" \
        -v hz="$(getconf CLK_TCK)" -v st="$((s1 - s0))" -v tt="$((t1 - t0))" \
        'BEGIN { printf "%-10s wall %7.2f s  cpu %7.2f s  load %5s  steal %4.1f %%\n",
                 n, e - s, (c1 - c0) / hz, l, tt ? 100 * st / tt : 0 }'
}

unsharded() {
    rm -rf "$work/a"
    "$java" -jar "$jar" "$@" --out "$work/a"
}

sharded() {
    rm -rf "$work/b"
    for ((k = 0; k < n; k++)); do
        "$java" -jar "$jar" "$@" --shard "$k/$n" --out "$work/b"
    done
    "$java" -jar "$jar" merge "$work/b"
}

for ((r = 1; r <= rounds; r++)); do
    measure "unsharded" unsharded "$@"
    measure "$n-shards" sharded "$@"
    if diff -r -x records "$work/a" "$work/b" >/dev/null; then
        echo "round $r: the same output bytes"
    else
        echo "round $r: THE OUTPUTS DIFFER" >&2
        exit 1
    fi
done
