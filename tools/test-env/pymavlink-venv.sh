#!/usr/bin/env bash
# Creates (once) a Python venv with a pinned pymavlink, the MAVLink implementation nobody here
# wrote, for the interoperability tests. Usage: pymavlink-venv.sh DIR; prints DIR/bin/python.
# Idempotent: a venv that already imports pymavlink is reused. Fails loudly, so a test that
# needs it fails instead of skipping.
set -euo pipefail
dir="${1:?usage: pymavlink-venv.sh DIR}"
# Test JVMs may ask at once (surefire forks): one creates the venv, the others wait for it.
mkdir -p "$(dirname "$dir")"
exec 9>"$dir.lock"
flock 9
pin="pymavlink==2.4.50"
serial_pin="pyserial==3.5"   # pymavlink opens serial devices (the socat pty tests) with it
if [ -x "$dir/bin/python" ] && "$dir/bin/python" -c "import pymavlink, serial" 2>/dev/null; then
    echo "$dir/bin/python"
    exit 0
fi
python=$(command -v python3 || true)
if [ -z "$python" ]; then
    echo "python3 is missing: install it (Debian: apt-get install -y python3 python3-venv)" >&2
    exit 1
fi
rm -rf "$dir"
if ! "$python" -m venv "$dir" >&2; then
    if command -v apt-get >/dev/null && [ "$(id -u)" = 0 ]; then
        DEBIAN_FRONTEND=noninteractive apt-get install -y -q python3-venv >&2
        "$python" -m venv "$dir" >&2
    else
        echo "python3 -m venv failed: install python3-venv" >&2
        exit 1
    fi
fi
"$dir/bin/pip" install -q --disable-pip-version-check "$pin" "$serial_pin" >&2
"$dir/bin/python" -c "import pymavlink, serial" >&2
echo "$dir/bin/python"
