#!/usr/bin/env python3
"""COP_W of the walking samples by gait phase, with the factor settings of a model.

Usage: copw_phases.py INSOLED_BINARY THRESHOLD_DEG_S LOWPASS_HZ FILE.csv...
COP_W comes from `insoled factors --lowpass LOWPASS_HZ` (N = 10). Phases: double support (both
feet above 8 N), else single support on the affected or unaffected foot (header `affected_side`,
left when absent), split by whether the other foot still reads above 2 N (drag, pivot). Prints per
phase its share of the walking samples, the median COP_W and the share below THRESHOLD_DEG_S.
"""
import subprocess
import sys

from gait_stats import read


def main(argv):
    binary, th, lp, paths = argv[0], float(argv[1]), argv[2], argv[3:]
    cat = {}
    for p in paths:
        head, rows = read(p)
        aff = head.get("affected_side", "left")
        out = subprocess.run([binary, "factors", "--lowpass", lp, p], capture_output=True, text=True,
                             check=True).stdout.splitlines()[1:]
        cw = [float(line.rsplit(",", 1)[1]) for line in out]
        for (f, s), c in zip(rows, cw):
            if s != 1:
                continue
            left, right = sum(f[:5]), sum(f[5:])
            if left > 8 and right > 8:
                k = "double support"
            else:
                on_affected = (left > right) == (aff == "left")
                k = ("single, affected foot" if on_affected else "single, unaffected foot") + \
                    (", other > 2 N" if min(left, right) > 2 else "")
            cat.setdefault(k, []).append(c)
    total = sum(len(v) for v in cat.values())
    for k, v in sorted(cat.items()):
        v.sort()
        below = sum(1 for x in v if x < th)
        print(f"  {k:36s} {100 * len(v) / total:5.1f} % of walking, COP_W median {v[len(v) // 2]:6.0f}, "
              f"below {th:.0f}: {100 * below / len(v):5.1f} %")


if __name__ == "__main__":
    main(sys.argv[1:])
