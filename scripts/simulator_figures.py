#!/usr/bin/python3
"""Figures of docs/simulator.md: simulated trials like the paper's Figs. 7-9, side by side with
the real recordings. Usage: simulator_figures.py SIMDIR REALDIR OUTDIR (SIMDIR holds h/, p/, hn/)."""
import glob
import math
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(__file__))
from gait_stats import cop_w, read  # noqa: E402

SIM, REAL, OUT = sys.argv[1:4]


def gradient(rows, h):
    l, L = 0.152 * h, 0.191 * h
    y = [l * 0.85, l * 0.73, l * 0.64, l * 0.50, l * 0.15]
    ly = ry = sum(y) / 5
    th, prev, dot = [], None, []
    for f, _ in rows:
        sl, sr = sum(f[:5]), sum(f[5:])
        if sl >= 2:
            ly = sum(a * b for a, b in zip(f[:5], y)) / sl
        if sr >= 2:
            ry = sum(a * b for a, b in zip(f[5:], y)) / sr
        t = math.degrees(math.atan((ry - ly) / L))
        dot.append(0 if prev is None else (t - prev) * 100)
        prev = t
        th.append(t)
    return th, dot


def trial_figure(path, title, out):
    head, rows = read(path)
    h = float(head["height_m"])
    t = [i / 100 for i in range(len(rows))]
    th, dot = gradient(rows, h)
    cw = cop_w(rows, h)
    fig, ax = plt.subplots(5, 1, figsize=(7, 8), sharex=True)
    ax[0].plot(t, [sum(f[:5]) for f, _ in rows], lw=0.8, label="left")
    ax[0].plot(t, [sum(f[5:]) for f, _ in rows], lw=0.8, label="right")
    ax[0].set_ylabel("GRF (N)")
    ax[0].legend(fontsize=7, loc="upper right")
    ax[1].plot(t, th, lw=0.8)
    ax[1].set_ylabel("COP_gradient (deg)")
    ax[2].plot(t, dot, lw=0.6)
    ax[2].set_ylabel("COP_dot (deg/s)")
    ax[3].plot(t, cw, lw=0.8)
    ax[3].set_ylabel("COP_W (deg/s)")
    ax[4].step(t, [s for _, s in rows], where="post")
    ax[4].set_yticks([0, 1])
    ax[4].set_yticklabels(["stand", "walk"])
    ax[4].set_xlabel("t (s)")
    ax[0].set_title(title)
    fig.tight_layout()
    fig.savefig(out, dpi=80)
    plt.close(fig)


def swing_sums(paths):
    out = []
    for p in paths:
        _, rows = read(p)
        for side in (0, 5):
            sums = [sum(f[side:side + 5]) for f, _ in rows]
            out += [x for x, (_, s) in zip(sums, rows) if s == 1]
    return out


def stance_profile(paths):
    B = 20
    acc = [[0.0] * 5 for _ in range(B)]
    n = [0] * B
    for p in paths:
        _, rows = read(p)
        for side in (0, 5):
            sums = [sum(f[side:side + 5]) for f, _ in rows]
            lo, hi = min(sums), max(sums)
            th = lo + 0.1 * (hi - lo)
            on = [x >= th for x in sums]
            edges = [i for i in range(1, len(on)) if on[i] != on[i - 1]]
            for a, b in zip(edges, edges[1:]):
                if not on[a] or not all(r[1] == 1 for r in rows[a:b]):
                    continue
                for j in range(a, b):
                    k = min(B - 1, int((j - a) / (b - a) * B))
                    for s in range(5):
                        acc[k][s] += rows[j][0][side + s]
                    n[k] += 1
    return [(k + 0.5) / B for k in range(B)], [[acc[k][s] / max(1, n[k]) for k in range(B)] for s in range(5)]


def durations(paths):
    st, sw = [], []
    for p in paths:
        _, rows = read(p)
        walk = [s == 1 for _, s in rows]
        for side in (0, 5):
            sums = [sum(f[side:side + 5]) for f, _ in rows]
            lo, hi = min(sums), max(sums)
            on = [x >= lo + 0.1 * (hi - lo) for x in sums]
            edges = [i for i in range(1, len(on)) if on[i] != on[i - 1]]
            for a, b in zip(edges, edges[1:]):
                if all(walk[a:b]):
                    (st if on[a] else sw).append((b - a) / 100)
    return st, sw


def copw_by_state(paths):
    s0, s1 = [], []
    for p in paths:
        head, rows = read(p)
        for c, (_, s) in zip(cop_w(rows, float(head.get("height_m", "1.7"))), rows):
            if s == 0:
                s0.append(c)
            elif s == 1:
                s1.append(c)
    return s0, s1


sim_h = sorted(glob.glob(f"{SIM}/h/*.csv"))
sim_p = sorted(glob.glob(f"{SIM}/p/*.csv"))
sim_hn = sorted(glob.glob(f"{SIM}/hn/*.csv"))
real_c = sorted(glob.glob(f"{REAL}/gaitpdb-ga/GaCo*.csv"))
real_p = sorted(glob.glob(f"{REAL}/gaitpdb-ga/GaPt*.csv"))
real_m = sorted(glob.glob(f"{REAL}/moticon/*.csv"))

trial_figure(sim_h[0], "Simulated healthy trial (cf. paper Fig. 8)", f"{OUT}/sim_trial_healthy.png")
trial_figure(sim_p[0], "Simulated patient trial (cf. paper Fig. 9)", f"{OUT}/sim_trial_patient.png")

# Fig. 7-like: GRF of each foot in walking (swing-foot mass near 0) and both feet in standing.
fig, ax = plt.subplots(1, 2, figsize=(9, 3.2))
for a, paths, name in ((ax[0], sim_h, "healthy"), (ax[1], sim_p, "patient")):
    stand = [sum(f) for p in paths[:60] for f, s in read(p)[1] if s == 0]
    a.hist(swing_sums(paths[:60]), bins=120, range=(0, 120), density=True, alpha=0.6, label="per foot, walking")
    a.hist(stand, bins=120, range=(0, 120), density=True, alpha=0.6, label="both feet, standing")
    a.set_yscale("log")
    a.set_title(f"simulated {name} (cf. paper Fig. 7)")
    a.set_xlabel("GRF (N)")
    a.legend(fontsize=7)
fig.tight_layout()
fig.savefig(f"{OUT}/sim_grf_histograms.png", dpi=80)
plt.close(fig)

# Stance profile per site, simulated vs real controls.
fig, ax = plt.subplots(1, 2, figsize=(9, 3.2), sharey=True)
names = ["toe", "met1", "met5", "mid", "heel"]
for a, paths, name in ((ax[0], real_c, "real gaitpdb controls"), (ax[1], sim_h[:60], "simulated healthy")):
    x, prof = stance_profile(paths)
    for s in range(5):
        a.plot(x, prof[s], label=names[s])
    a.set_title(name)
    a.set_xlabel("stance phase")
ax[0].set_ylabel("mean site load (N)")
ax[0].legend(fontsize=7)
fig.tight_layout()
fig.savefig(f"{OUT}/sim_vs_real_stance_profile.png", dpi=80)
plt.close(fig)

# Stance and swing durations; COP_W by state, clean (gaitpdb) and noisy (moticon).
fig, ax = plt.subplots(2, 2, figsize=(9, 6))
for a, idx, name in ((ax[0][0], 0, "stance (s)"), (ax[0][1], 1, "swing (s)")):
    for paths, lab in ((real_c, "real controls"), (sim_h, "sim healthy"), (real_p, "real PD"), (sim_p, "sim patient")):
        a.hist(durations(paths)[idx], bins=40, range=(0, 2), density=True, histtype="step", label=lab)
    a.set_xlabel(name)
    a.legend(fontsize=7)
for a, sets, name in ((ax[1][0], ((real_c, "real controls"), (sim_h, "sim healthy, clean")), "clean insole"),
                      (ax[1][1], ((real_m, "real moticon"), (sim_hn, "sim healthy, noisy")), "noisy insole")):
    for paths, lab in sets:
        s0, s1 = copw_by_state(paths)
        a.hist(s0, bins=80, range=(0, 4000), density=True, histtype="step", label=lab + " standing")
        a.hist(s1, bins=80, range=(0, 4000), density=True, histtype="step", ls="--", label=lab + " walking")
    a.set_xlabel(f"COP_W (deg/s), {name}")
    a.legend(fontsize=6)
fig.tight_layout()
fig.savefig(f"{OUT}/sim_vs_real_durations_copw.png", dpi=80)
plt.close(fig)
print("figures written to", OUT)
