#!/usr/bin/env bash
# Flies a fixed set of fast-time comparison runs and keeps, or compares against a baseline,
# what must not change when the code is only rearranged: each run's metrics.json (without
# wall times) and events.jsonl, and the robustness matrix's robustness.csv.
#
#   tools/compare-outputs.sh record DIR    # fly the set with the built jar, keep it in DIR
#   tools/compare-outputs.sh check DIR     # fly it again, compare with DIR, exit 1 on a change
#
# Build first (./mvnw -B -q -pl mbcap-sim -am package -DskipTests). JAR=path overrides the
# jar, SKIP_ROBUSTNESS=1 leaves the robustness matrix out (it is most of the time: the set
# alone takes about 5 minutes on 2 cores, the matrix about as long again).
# docs/architecture.md ("Checking a rearrangement") says what the set covers and why.
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
repo="$(dirname "$here")"
jar="${JAR:-$repo/mbcap-sim/target/mbcap-sim.jar}"
set_dir="$here/compare-outputs"

usage() {
    echo "usage: $0 record|check DIR" >&2
    exit 2
}
[[ $# -eq 2 ]] || usage
mode="$1"
base="$2"
[[ "$mode" == record || "$mode" == check ]] || usage
[[ -f "$jar" ]] || { echo "compare-outputs: no jar at $jar (build first)" >&2; exit 2; }
command -v jq >/dev/null || { echo "compare-outputs: needs jq" >&2; exit 2; }

if [[ "$mode" == record ]]; then
    out="$base"
    mkdir -p "$out"
else
    [[ -d "$base" ]] || { echo "compare-outputs: no baseline folder $base" >&2; exit 2; }
    out="$(mktemp -d /tmp/compare-outputs.XXXXXX)"
fi

# name|scenario file|extra run options
runs=()
for s in s1-perpendicular s2-takeover s3-face-to-face s4-angled s5-angled-opposite \
        s6-crop-field; do
    runs+=("$s-e|$repo/scenarios/paper/$s.json|--protocol mbcap-e")
    runs+=("$s-i|$repo/scenarios/paper/$s.json|--protocol mbcap-i")
done
for s in s1-crosswind-headwind s1-crosswind-tailwind s2-headwind-headwind \
        s2-tailwind-tailwind; do
    runs+=("$s|$repo/scenarios/paper/$s.json|")
done
# fleet-300: builds before issue 19 fly it on two threads, so a baseline of theirs checks
# that the one-thread engine gives the two-thread engine's outputs too.
for s in random-100 random-200 random-100-5ghz random-100-unrestricted dense-60 \
        faults-burst-latency-clock faults-link-radio signed-30 emergency-landing fleet-300; do
    runs+=("$s|$set_dir/$s.json|")
done
runs+=("dense-60-i|$set_dir/dense-60.json|--protocol mbcap-i")

# Keeps what is compared: metrics.json without any wall-clock field, events.jsonl as is.
normalise() {
    local from="$1" to="$2"
    mkdir -p "$to"
    jq -S 'walk(if type == "object" then with_entries(select(.key | test("wall"; "i")
        | not)) else . end)' "$from/metrics.json" >"$to/metrics.json"
    cp "$from/events.jsonl" "$to/events.jsonl"
}

jvm=(-XX:+UseParallelGC)
start=$SECONDS
for r in "${runs[@]}"; do
    IFS='|' read -r name file opts <<<"$r"
    tmp="$(mktemp -d /tmp/compare-run.XXXXXX)"
    # shellcheck disable=SC2086  # opts is a word list on purpose
    if ! java "${jvm[@]}" -jar "$jar" run "$file" $opts --no-report --out "$tmp" \
            >"$tmp/stdout" 2>&1; then
        echo "compare-outputs: run $name failed:" >&2
        tail -5 "$tmp/stdout" >&2
        exit 1
    fi
    normalise "$tmp" "$out/$name"
    rm -rf "$tmp"
    echo "flown: $name ($((SECONDS - start)) s)"
done
if [[ "${SKIP_ROBUSTNESS:-0}" != 1 ]]; then
    tmp="$(mktemp -d /tmp/compare-robustness.XXXXXX)"
    java "${jvm[@]}" -jar "$jar" robustness --out "$tmp" >"$tmp.log" 2>&1 || {
        # exit 3 says a check of the study fails: still a result to compare
        rc=$?
        [[ $rc -eq 3 ]] || { echo "compare-outputs: robustness failed ($rc)" >&2;
            tail -5 "$tmp.log" >&2; exit 1; }
    }
    mkdir -p "$out/robustness"
    cp "$tmp/robustness.csv" "$out/robustness/robustness.csv"
    rm -rf "$tmp" "$tmp.log"
    echo "flown: robustness matrix ($((SECONDS - start)) s)"
fi

if [[ "$mode" == record ]]; then
    echo "recorded ${#runs[@]} runs in $out"
    exit 0
fi
different=0
compared=0
for d in "$out"/*/; do
    name="$(basename "$d")"
    for f in "$d"*; do
        compared=$((compared + 1))
        if ! cmp -s "$f" "$base/$name/$(basename "$f")"; then
            echo "DIFFERENT: $name/$(basename "$f")"
            different=$((different + 1))
        fi
    done
done
if [[ $different -eq 0 ]]; then
    echo "identical: $compared files of ${#runs[@]} runs$( [[ "${SKIP_ROBUSTNESS:-0}" != 1 ]] \
        && echo " and the robustness matrix") (new outputs in $out)"
    exit 0
fi
echo "$different of $compared files differ (new outputs in $out)"
exit 1
