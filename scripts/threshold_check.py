#!/usr/bin/env python3
"""The paper's two threshold methods on recordings, as a realism check (standard library only).

TAM (METHOD.md eq. 14): GRF_TH = min + 10 % (max - min) of the per-foot sums over all files of the
group; a sample is walking when either foot is below it. No post-filter, so double support counts
as standing. COP_W (eq. 15): walking iff COP_W >= TH, TH where the standing and walking
histograms cross (the paper's Fig. 4). Usage: threshold_check.py FILE.csv...
"""
import sys

from gait_stats import cop_w, read


def crossing(stand, walk, bins=200, hi=1500.0):
    w = hi / bins
    hs, hw = [0] * bins, [0] * bins
    for v in stand:
        hs[min(bins - 1, int(v / w))] += 1
    for v in walk:
        hw[min(bins - 1, int(v / w))] += 1
    ps = [c / max(1, len(stand)) for c in hs]
    pw = [c / max(1, len(walk)) for c in hw]
    ms = max(range(bins), key=lambda i: ps[i])
    mw = max(range(bins), key=lambda i: pw[i])
    for i in range(ms, bins):  # first bin right of the standing mode where walking dominates
        if pw[i] >= ps[i] and i <= max(mw, ms + 1):
            return (i + 0.5) * w
        if pw[i] >= ps[i]:
            return (i + 0.5) * w
    return (mw + 0.5) * w


def main(paths):
    data = []
    for p in paths:
        head, rows = read(p)
        data.append((rows, cop_w(rows, float(head.get("height_m", "1.7")))))
    sums = [s for rows, _ in data for f, _ in rows for s in (sum(f[:5]), sum(f[5:]))]
    lo, hi = min(sums), max(sums)
    th = lo + 0.10 * (hi - lo)
    stand_w = [c for rows, cw in data for (f, s), c in zip(rows, cw) if s == 0]
    walk_w = [c for rows, cw in data for (f, s), c in zip(rows, cw) if s == 1]
    cth = crossing(stand_w, walk_w)
    tam = {0: [0, 0], 1: [0, 0]}
    cop = {0: [0, 0], 1: [0, 0]}
    swing_above = [0, 0]
    for rows, cw in data:
        for (f, s), c in zip(rows, cw):
            if s not in (0, 1):
                continue
            walking = sum(f[:5]) < th or sum(f[5:]) < th
            tam[s][0] += (walking == (s == 1))
            tam[s][1] += 1
            cop[s][0] += ((c >= cth) == (s == 1))
            cop[s][1] += 1
    acc = lambda d, s: 100.0 * d[s][0] / max(1, d[s][1])
    print(f"GRF_TH {th:.1f} N (per-foot sums {lo:.1f}..{hi:.1f} N); COP_W.TH {cth:.0f} deg/s")
    print(f"TAM   standing {acc(tam, 0):6.2f} %  walking {acc(tam, 1):6.2f} %  mean {(acc(tam, 0) + acc(tam, 1)) / 2:6.2f} %")
    print(f"COP_W standing {acc(cop, 0):6.2f} %  walking {acc(cop, 1):6.2f} %  mean {(acc(cop, 0) + acc(cop, 1)) / 2:6.2f} %")


if __name__ == "__main__":
    main(sys.argv[1:])
