#!/usr/bin/python3
"""Issue 13's classifier targets of a pair of models, measured in one run (docs/classifiers.md).

Every figure goes through bench/core/classify/off_feet_targets, the daemon's path
(classify_recording: off feet, the ANN, the post-filter with its bridge and step veto, and with
--guard the sensor-fault guard before it). The data are split as docs/classifiers.md says, and
every table is printed for one part of the split only:
  tuning   the simulated cohorts and real recordings choices are made on:
           trials healthy seed 312 / patients 412 (clean, with turns), GaCo01-05, GaPt03-07 and
           Moticon 230927_102114;
  heldout  those no choice is tuned on: trials healthy 311 / patients 411 (part 4), the part 1
           sets (noisy trials 312 / 412 and Parkinsonian 413 with the initiation dip, 2 h days
           51-55), GaCo06-10, GaPt08, 09, 12, 13, 14 and Moticon 230927_102137, _102231.
Tables (markdown, on stdout):
  part 1   walking called off feet, off-feet samples detected after their first second
           (simulated sets with --dip 0.4; real at forces x1, x0.7, x1.4, both models);
  part 3   real walking called standing (PD and controls), real standing kept, both models;
  part 4   standing / walking % with one sensor dead, stuck at 40 N or noisy (sd 2 N), each of
           the ten in turn: simulated cohorts with the ANN alone and the guard kept (the fault
           known), real recordings with the ANN alone and a fresh guard per recording (found afresh).
  usage: scripts/classifier-targets.py [--models DIR] [--set tuning|heldout] [--parts 1,3,4]
DIR holds healthy.json and patient.json (default models/). About 5 minutes on a quiet 2-core
machine (the part 1 days are most of it).
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BENCH = os.path.join(os.environ.get("INSOLED_BUILD_DIR", os.path.join(ROOT, "build")), "bench", "off_feet_targets")
REAL = os.path.join(ROOT, "..", "shared", "data", "real")

REAL_SPLIT = {
    "tuning": {"controls": ["GaCo%02d_01" % i for i in range(1, 6)],
               "pd": ["GaPt%02d_01" % i for i in range(3, 8)],
               "moticon": ["230927_102114"]},
    "heldout": {"controls": ["GaCo%02d_01" % i for i in range(6, 11)],
                "pd": ["GaPt%02d_01" % i for i in (8, 9, 12, 13, 14)],
                "moticon": ["230927_102137", "230927_102231"]},
}
FAULT_TRIALS = {  # part 4's simulated cohorts, each with its group's model
    "tuning": {"healthy": "trials:healthy:10:5:312:clean:15:5", "patient": "trials:patient:10:5:412:clean:6:3"},
    "heldout": {"healthy": "trials:healthy:10:5:311:clean:15:5", "patient": "trials:patient:10:5:411:clean:6:3"},
}
PART1_SETS = {  # (data, model) with the initiation dip 0.4; tuning: the cohorts part 1 was tuned on
    "tuning": [("trials:healthy:6:3:301:clean:15:5", "healthy"), ("trials:healthy:6:3:302:noisy:15:5", "healthy"),
               ("trials:patient:6:3:401:clean:6:3", "patient"), ("trials:patient:6:3:402:noisy:6:3", "patient"),
               ("day:healthy:1:31:clean", "healthy"), ("day:patient:1:41:clean", "patient"),
               ("day:patient:1:42:noisy", "patient")],
    "heldout": [("trials:healthy:10:5:311:clean:15:5", "healthy"), ("trials:healthy:10:5:312:noisy:15:5", "healthy"),
                ("trials:patient:10:5:411:clean:6:3", "patient"), ("trials:patient:10:5:412:noisy:6:3", "patient"),
                ("trials:pd:10:5:413:clean:15:5", "patient"), ("day:healthy:2:51:clean", "healthy"),
                ("day:healthy:2:52:noisy", "healthy"), ("day:patient:2:53:clean", "patient"),
                ("day:patient:2:54:noisy", "patient"), ("day:pd:2:55:clean", "patient")],
}
LINE = re.compile(
    r"^(?P<name>\S+): (?P<recs>\d+) recordings; walking (?P<walk>\d+), off feet (?P<walk_off>\d+) .*?"
    r"after 1 s (?P<late>\d+) detected (?P<late_pct>[\d.]+) %; standing [\d.]+ % \((?P<stand_ok>\d+) of "
    r"(?P<stand>\d+)\), walking [\d.]+ % \((?P<walk_ok>\d+) of \d+\)")


def measure(model, data, *options):
    """The off_feet_targets line of each data set, as numbers."""
    out = subprocess.run([BENCH, "--model", model, *options, *data], check=True, capture_output=True, text=True).stdout
    rows = [m.groupdict() for m in map(LINE.match, out.splitlines()) if m]
    if len(rows) != len(data):
        sys.exit("off_feet_targets gave %d lines for %d data sets:\n%s" % (len(rows), len(data), out))
    return [{k: (v if k == "name" else float(v)) for k, v in r.items()} for r in rows]


def pct(a, b):
    return "-" if b == 0 else "%.2f" % (100.0 * a / b)


def folder_of(names, scratch, label):
    """A folder of links to the named shared recordings (off_feet_targets reads a folder as one set)."""
    path = os.path.join(scratch, label)
    os.makedirs(path, exist_ok=True)
    for n in names:
        sub = "moticon" if n.startswith("2309") else "gaitpdb-ga"
        os.symlink(os.path.join(REAL, sub, n + ".csv"), os.path.join(path, n + ".csv"))
    return path


def part1(models, split, real_all):
    print("\n### Part 1: off feet never steals a walk (%s; simulated with --dip 0.4)\n" % split)
    print("| data | model | walking called off feet | off-feet samples detected after their first second |")
    print("|---|---|---|---|")
    for data, group in PART1_SETS[split]:
        r = measure(models[group], [data], "--dip", "0.4")[0]
        print("| %s | %s | %d of %d = %s %% | %s |" % (data, group, r["walk_off"], r["walk"], pct(r["walk_off"], r["walk"]),
                                                    "-" if r["late"] == 0 else "%.2f %%" % r["late_pct"]))
    for group in ("healthy", "patient"):
        for scale in ("1", "0.7", "1.4"):
            r = measure(models[group], [real_all], "--scale", scale)[0]
            print("| real, %s (%d recordings), forces x%s | %s | %d of %d = %s %% | - |" % (
                split, r["recs"], scale, group, r["walk_off"], r["walk"], pct(r["walk_off"], r["walk"])))


def part3(models, split, folders):
    print("\n### Part 3: real walking called standing, real standing kept (%s; guard fresh)\n" % split)
    print("| model | PD walking called standing | controls' walking called standing | Moticon standing | Moticon walking |")
    print("|---|---|---|---|---|")
    for group in ("patient", "healthy"):
        pd, co, mo = measure(models[group], [folders["pd"], folders["controls"], folders["moticon"]], "--guard", "fresh")
        called = lambda r: r["walk"] - r["walk_ok"] - r["walk_off"]  # noqa: E731
        print("| %s | %d of %d = %s %% | %d of %d = %s %% | %d of %d = %s %% | %s %% |" % (
            group, called(pd), pd["walk"], pct(called(pd), pd["walk"]), called(co), co["walk"],
            pct(called(co), co["walk"]), mo["stand_ok"], mo["stand"], pct(mo["stand_ok"], mo["stand"]),
            pct(mo["walk_ok"], mo["walk"])))


def part4(models, split, real_all):
    print("\n### Part 4: one faulty sensor, standing / walking %% (%s)\n" % split)
    trials = FAULT_TRIALS[split]
    print("| fault | healthy %s: ANN alone | guard, kept | patients %s: ANN alone | guard, kept | real %s (healthy model): "
          "ANN alone | guard, fresh |" % (trials["healthy"], trials["patient"], split))
    print("|---|---|---|---|---|---|---|")
    sensors = ["l_toe", "l_met1", "l_met5", "l_mid", "l_heel", "r_toe", "r_met1", "r_met5", "r_mid", "r_heel"]
    faults = [("none", [])]
    for k, name in enumerate(sensors):
        faults += [(name + " dead", ["--fault", "dead:%d" % k]), (name + " stuck at 40 N", ["--fault", "stuck:%d:40" % k]),
                   (name + " noisy (sd 2 N)", ["--fault", "noisy:%d" % k])]
    met = {"kept": 0, "fresh": 0}
    for label, fault in faults:
        cells = []
        for model, data, guard in ((models["healthy"], trials["healthy"], "kept"),
                                   (models["patient"], trials["patient"], "kept"),
                                   (models["healthy"], real_all, "fresh")):
            for mode in ("none", guard):
                r = measure(model, [data], "--guard", mode, *fault)[0]
                s, w = 100.0 * r["stand_ok"] / r["stand"], 100.0 * r["walk_ok"] / r["walk"]
                cell = "%.2f / %.2f" % (s, w)
                cells.append(cell if min(s, w) >= 97 else "**%s**" % cell)
                if fault and mode == guard:
                    met[mode] += min(s, w) >= 97
        print("| %s | %s |" % (label, " | ".join(cells)))
    print("\nFaulty rows at 97 %% or more in both states with the guard: simulated (both cohorts, kept) %d of 60, "
          "real (fresh) %d of 30." % (met["kept"], met["fresh"]))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--models", default=os.path.join(ROOT, "models"))
    ap.add_argument("--set", choices=("tuning", "heldout"), default="heldout")
    ap.add_argument("--parts", default="1,3,4")
    a = ap.parse_args()
    if not os.access(BENCH, os.X_OK):
        sys.exit("%s not built: run scripts/build.sh" % BENCH)
    models = {g: os.path.join(a.models, g + ".json") for g in ("healthy", "patient")}
    for m in models.values():
        if not os.path.exists(m):
            sys.exit("no model " + m)
    parts = a.parts.split(",")
    with tempfile.TemporaryDirectory() as scratch:
        split = REAL_SPLIT[a.set]
        folders = {k: folder_of(v, scratch, k) for k, v in split.items()}
        real_all = folder_of(sum(split.values(), []), scratch, "all")
        print("Models: %s (%s part)" % (a.models, a.set))
        if "1" in parts:
            part1(models, a.set, real_all)
        if "3" in parts:
            part3(models, a.set, folders)
        if "4" in parts:
            part4(models, a.set, real_all)


if __name__ == "__main__":
    main()
