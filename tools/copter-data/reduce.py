#!/usr/bin/env python3
"""Reduces the ArduCopter SITL measurements (arducopter-measured.json, see
docs/copter-test/README.md) to the figures `mbcap-sim copter-test` compares with: per quantity
its mean, standard deviation, min, max and run count; per data set the parameters read back.

Usage: tools/copter-data/reduce.py MEASURED.json OUT.json
"""
import json
import sys

STATS = ("unit", "n", "mean", "sd", "min", "max")
SECTIONS = ("stop", "accel_from_hover", "corner", "takeoff_guided_30m", "landing_LAND_mode",
            "guided_20m", "params_read_back", "params_overridden_for_this_set")


def reduce(node):
    if isinstance(node, dict):
        if "mean" in node and "values" in node:
            return {k: node[k] for k in STATS if k in node}
        out = {}
        for k, v in node.items():
            if k in ("profiles_csv", "paths_csv", "values", "_fit"):
                continue
            r = reduce(v)
            if r is not None:
                out[k] = r
        return out
    return node


def main(src, dst):
    data = json.load(open(src))
    out = {"description": "Reduced from arducopter-measured.json by tools/copter-data/reduce.py; "
                          "see docs/copter-test/README.md.",
           "source_description": data.get("description"),
           "setup": data.get("setup"),
           "versions": {}}
    for ver, v in data["versions"].items():
        out["versions"][ver] = {k: reduce(v[k]) for k in SECTIONS if k in v}
    with open(dst, "w") as f:
        json.dump(out, f, indent=1, sort_keys=True)
        f.write("\n")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
