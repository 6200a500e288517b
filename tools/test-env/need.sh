#!/usr/bin/env bash
# Makes sure the named commands exist, installing their Debian packages when run as root.
# Usage: need.sh socat [ip ...]. Fails with what to install when it cannot.
# Packages come without their recommends: the tests need none of them.
set -euo pipefail
declare -A package=([socat]=socat [ip]=iproute2 [slurmctld]=slurmctld [slurmd]=slurmd
    [sbatch]=slurm-client [scontrol]=slurm-client [sinfo]=slurm-client [munged]=munge
    [mungekey]=munge [parallel]=parallel [script]=bsdutils)
missing=()
for cmd in "$@"; do
    command -v "$cmd" >/dev/null || missing+=("${package[$cmd]:-$cmd}")
done
[ ${#missing[@]} -eq 0 ] && exit 0
if command -v apt-get >/dev/null && [ "$(id -u)" = 0 ]; then
    export DEBIAN_FRONTEND=noninteractive
    apt-get install -y -q --no-install-recommends "${missing[@]}" >&2 || {
        apt-get update -q >&2 && apt-get install -y -q --no-install-recommends "${missing[@]}" >&2; }
else
    echo "missing: ${missing[*]}; install them (Debian: apt-get install -y" \
        "--no-install-recommends ${missing[*]})" >&2
    exit 1
fi
