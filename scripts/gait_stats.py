#!/usr/bin/env python3
"""Gait statistics of recordings in the PROTOCOL.md section 5 format, real or simulated.

Standard library only, so it runs anywhere. Usage: gait_stats.py [--json] FILE.csv...
Prints one block per group of files (by `# group:`): standing sums, swing-foot sums, stance and
swing durations, per-site peak loads and loading onset order in stance, COP_W in standing and
walking (METHOD.md section 1: N = 10, contact 2 N, no low-pass), sample-to-sample noise, and the
robust stride-time CV per foot and recording (stride_cv_pct).
"""
import json
import math
import statistics as st
import sys

SITES = ["toe", "met1", "met5", "mid", "heel"]
CONTACT_N = 2.0


def read(path):
    head, rows = {}, []
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                k, _, v = line[1:].partition(":")
                head[k.strip()] = v.split("(")[0].strip()
                continue
            if line.startswith("t_s"):
                continue
            p = line.rstrip("\n").split(",")
            st_ = p[11] if len(p) > 11 and p[11] != "" else None
            rows.append(([float(x) for x in p[1:11]], None if st_ is None else int(st_)))
    return head, rows


def geometry(h):
    l, w, L = 0.152 * h, 0.055 * h, 0.191 * h
    y = [l * 0.85, l * 0.73, l * 0.64, l * 0.50, l * 0.15]
    return y, L


def cop_w(rows, h, n=10):
    y, L = geometry(h)
    ly = ry = sum(y) / 5
    prev, win, out = None, [], []
    for f, _ in rows:
        sl, sr = sum(f[:5]), sum(f[5:])
        if sl >= CONTACT_N:
            ly = sum(a * b for a, b in zip(f[:5], y)) / sl
        if sr >= CONTACT_N:
            ry = sum(a * b for a, b in zip(f[5:], y)) / sr
        th = math.degrees(math.atan((ry - ly) / L))
        d = 0.0 if prev is None else (th - prev) * 100.0
        prev = th
        win.append(abs(d))
        if len(win) > n:
            win.pop(0)
        out.append(sum(win))
    return out


def mode(vals, bins):
    if not vals:
        return float("nan")
    lo, hi = min(vals), max(vals)
    if hi <= lo:
        return lo
    w = (hi - lo) / bins
    cnt = [0] * bins
    for v in vals:
        cnt[min(bins - 1, int((v - lo) / w))] += 1
    i = max(range(bins), key=lambda k: cnt[k])
    return lo + (i + 0.5) * w


def q(vals, p):
    if not vals:
        return float("nan")
    s = sorted(vals)
    return s[min(len(s) - 1, int(p * len(s)))]


def analyse(paths):
    acc = {k: [] for k in ["stand_sum", "swing_sum", "stance_s", "swing_s", "cycle_s",
                           "copw_stand", "copw_walk", "noise_stand", "walk_sum_mean", "double_s",
                           "stride_cv_pct"]}
    peaks = {s: [] for s in SITES}
    onset = {s: [] for s in SITES}
    for p in paths:
        head, rows = read(p)
        h = float(head.get("height_m", "1.7"))
        cw = cop_w(rows, h)
        walk = [r[1] == 1 for r in rows]
        for i, (f, s) in enumerate(rows):
            if s == 0:
                acc["stand_sum"].append(sum(f))
                acc["copw_stand"].append(cw[i])
                if i > 0 and rows[i - 1][1] == 0:
                    acc["noise_stand"].extend(abs(a - b) for a, b in zip(f, rows[i - 1][0]))
            elif s == 1:
                acc["copw_walk"].append(cw[i])
                acc["walk_sum_mean"].append(sum(f))
        # per-foot contact phases inside walking, threshold = TAM eq. 14 on this recording
        for side in (0, 5):
            sums = [sum(f[side:side + 5]) for f, _ in rows]
            lo, hi = min(sums), max(sums)
            th = lo + 0.10 * (hi - lo)
            on = [x >= th for x in sums]
            other = [sum(f[5 - side:10 - side]) >= th for f, _ in rows]
            edges = [i for i in range(1, len(on)) if on[i] != on[i - 1]]
            for a, b in zip(edges, edges[1:]):
                if not all(walk[a:b]):
                    continue
                dur = (b - a) / 100.0
                if on[a]:
                    acc["stance_s"].append(dur)
                    seg = rows[a:b]
                    for k, s in enumerate(SITES):
                        vals = [f[side + k] for f, _ in seg]
                        peaks[s].append(max(vals))
                        pk = max(vals)
                        t_on = next((j for j, v in enumerate(vals) if v >= 0.2 * pk), len(vals))
                        onset[s].append(t_on / 100.0)
                    acc["double_s"].append(sum(1 for j in range(a, b) if other[j]) / 100.0)
                else:
                    acc["swing_s"].append(dur)
                    acc["swing_sum"].extend(sums[a:b])
            starts = [e for e in edges if on[e]]
            cycles = []
            for a, b in zip(starts, starts[1:]):
                if all(walk[a:b]) and (b - a) < 400:
                    cycles.append((b - a) / 100.0)
            acc["cycle_s"].extend(cycles)
            if len(cycles) >= 4:
                # Stride-time CV of this foot in this recording, robust to the odd turn or split
                # swing: 1.4826 x median absolute deviation over the median.
                med = st.median(cycles)
                acc["stride_cv_pct"].append(100 * 1.4826 * st.median([abs(c - med) for c in cycles]) / med)
    res = {}
    for k, v in acc.items():
        if v:
            res[k] = {"n": len(v), "mean": st.fmean(v), "sd": st.pstdev(v), "p05": q(v, .05),
                      "median": q(v, .5), "p95": q(v, .95)}
    res["copw_stand"]["mode"] = mode([x for x in acc["copw_stand"] if x < 2000], 100)
    res["copw_walk"]["mode"] = mode([x for x in acc["copw_walk"] if x < 3000], 60)
    res["stand_sum"]["mode"] = mode(acc["stand_sum"], 60)
    if acc["swing_sum"]:
        res["swing_sum"]["mode"] = mode(acc["swing_sum"], 60)
    res["peak_n"] = {s: st.fmean(v) for s, v in peaks.items() if v}
    res["onset_s"] = {s: st.fmean(v) for s, v in onset.items() if v}
    if acc["cycle_s"]:
        res["cadence_steps_min"] = 120.0 / st.fmean(acc["cycle_s"])
    return res


def main(argv):
    as_json = "--json" in argv
    paths = [a for a in argv if a != "--json"]
    groups = {}
    for p in paths:
        g = read(p)[0].get("group", "?")
        groups.setdefault(g, []).append(p)
    out = {g: analyse(ps) for g, ps in groups.items()}
    if as_json:
        print(json.dumps(out, indent=1))
        return
    for g, r in out.items():
        print(f"== {g} ({len(groups[g])} files)")
        for k, v in r.items():
            if isinstance(v, dict) and "mean" in v:
                extra = f" mode {v['mode']:.2f}" if "mode" in v else ""
                print(f"  {k:14s} n={v['n']:7d} mean {v['mean']:8.3f} sd {v['sd']:7.3f} "
                      f"p05 {v['p05']:8.3f} med {v['median']:8.3f} p95 {v['p95']:8.3f}{extra}")
            else:
                print(f"  {k:14s} {v if not isinstance(v, dict) else {a: round(b, 3) for a, b in v.items()}}")


if __name__ == "__main__":
    main(sys.argv[1:])
