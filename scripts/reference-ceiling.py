#!/usr/bin/python3
"""Issue 13 part 2: the best mean accuracy any insole classifier can reach against a reference.

The reference of a recording (PROTOCOL.md section 5) follows the motion-capture rule: walking from
when the trunk starts to move to when it comes to rest. The insole sees the feet, not the trunk:
what it can time are the gait events, the first foot-off and the last heel strike of each walk.
Where the trunk's start and rest scatter about those events (the simulator draws them so:
core/sim/sim_walk_plan.cpp, patients' rest 0.28 +- 0.10 s after the last heel strike), that
scatter is lost to every classifier, however good, causal or not.

This script measures the loss. For each labelled walking run [start, end) of each recording it
finds, from the forces alone, the last heel strike before the end (a foot's force sum rising
through that foot's TAM threshold, METHOD.md eq. 14: min + 10 % of max - min over the recording).
An oracle then calls walking from the reference's own start (given to it: the starts' scatter
about the first foot-off, smaller, is not counted against it) to (last heel strike + b), and
standing elsewhere, with the constant b chosen to maximise the set's mean accuracy (METHOD.md
section 4, pooled over every labelled standing and walking sample of the set; off feet and
unlabelled samples are not scored). It is told every start, sees the whole recording and is
fitted on the very set it is scored on, so where nothing in the forces tells when the trunk
comes to rest (the simulator: the rest is drawn apart from everything the insole measures), its
mean accuracy bounds from above that of any classifier of the insole's data: the ceiling.

  usage: scripts/reference-ceiling.py DIR_OR_CSV [...]    (folders are read for *.csv, recursively)
Prints the ceiling at the best b and at the b that puts the stops on time in mean, and the scatter of the reference's ends about the last heel strikes, in markdown.
A walk with no heel strike found is skipped (counted in the table): its samples still count, as the
oracle's standing.
"""
import glob
import os
import statistics
import sys

from gait_stats import read as read_recording  # the scripts' reader of PROTOCOL.md section 5


def read(path):
    """(fs_hz, per-sample (left sum, right sum), per-sample state or None)."""
    head, rows = read_recording(path)
    return float(head.get("fs_hz", 100)), [(sum(f[:5]), sum(f[5:])) for f, _ in rows], [s for _, s in rows]


def light_feet(sums):
    """Per foot, per sample: below that foot's TAM threshold (min + 10 % of max - min)."""
    out = []
    for side in (0, 1):
        values = [s[side] for s in sums]
        threshold = min(values) + 0.10 * (max(values) - min(values))
        out.append([v < threshold for v in values])
    return out


def runs(states, value):
    """[start, end) index pairs of the runs of `value`."""
    out, start = [], None
    for i, s in enumerate(states + [None]):
        if s == value and start is None:
            start = i
        elif s != value and start is not None:
            out.append((start, i))
            start = None
    return out


def last_heel_strike(fs_hz, light, walk):
    """The sample index of the last heel strike of the walking run `walk`, or None; `light` is
    light_feet() of the recording."""
    n = len(light[0])
    start, end = walk
    # The last heel strike: the last sample up to 0.1 s past the label's end where a light foot
    # is loaded again.
    hi = min(n - 1, end + int(0.1 * fs_hz))
    strike = next((i for i in range(hi, max(start, 1) - 1, -1)
                   if any(light[k][i - 1] and not light[k][i] for k in (0, 1))), None)
    return strike if strike is not None and strike > start else None


def main(argv):
    if not argv or argv[0] in ("-h", "--help"):
        print(__doc__)
        return 0 if argv else 2
    paths = []
    for a in argv:
        paths += sorted(glob.glob(os.path.join(a, "**", "*.csv"), recursive=True)) if os.path.isdir(a) else [a]
    # Per recording: its labels, its timed walks [(label start, last heel strike)], and running
    # counts of its labelled standing and walking samples, so that an oracle's walk [p0, p1) costs
    # O(1): walking inside it is right, standing inside it wrong.
    recordings, end_lag_s, skipped = [], [], 0
    total = {0: 0, 1: 0}
    for p in paths:
        fs_hz, sums, states = read(p)
        light = light_feet(sums)
        timed = []
        for w in runs(states, 1):
            strike = last_heel_strike(fs_hz, light, w)
            if strike is None:
                skipped += 1
                continue
            timed.append((w[0], strike))
            end_lag_s.append((w[1] - strike) / fs_hz)
        counts = {0: [0], 1: [0]}
        for s in states:
            for k in (0, 1):
                counts[k].append(counts[k][-1] + (s == k))
            if s in (0, 1):
                total[s] += 1
        recordings.append((fs_hz, len(states), timed, counts))
    if not end_lag_s or not total[0] or not total[1]:
        print("no labelled walk with a heel strike, or no standing, found", file=sys.stderr)
        return 1

    def accuracy(b_s):
        walking_right, standing_wrong = 0, 0
        for fs_hz, n, timed, counts in recordings:
            for start, strike in timed:
                p1 = min(n, strike + round(b_s * fs_hz))
                if p1 > start:
                    walking_right += counts[1][p1] - counts[1][start]
                    standing_wrong += counts[0][p1] - counts[0][start]
        return (total[0] - standing_wrong) / total[0], walking_right / total[1]

    # b over every lag from 0 to 1 s, in samples of the first recording's rate; and b at the
    # lags' mean, where the oracle's stops come on time in mean (the delay targets of issue 13:
    # within 10 ms of the reference), which the best b, early, is not where standing is scarcer.
    fs = recordings[0][0]
    mean_acc, b = max(((sum(accuracy(k / fs)) / 2, k / fs) for k in range(0, int(fs) + 1)))
    standing, walking = accuracy(b)
    b_on_time = round(statistics.mean(end_lag_s) * fs) / fs
    standing_on_time, walking_on_time = accuracy(b_on_time)
    sd = statistics.pstdev
    print("| recordings | walks timed (skipped) | reference end after the last heel strike: mean / SD (s) "
          "| best b (s): **ceiling** (standing / walking) | b on time (s): **ceiling** (standing / walking) |")
    print("|---|---|---|---|---|")
    print(f"| {len(paths)} | {len(end_lag_s)} ({skipped}) | {statistics.mean(end_lag_s):.3f} / {sd(end_lag_s):.3f} "
          f"| {b:.2f}: **{100 * mean_acc:.2f} %** ({100 * standing:.2f} / {100 * walking:.2f}) "
          f"| {b_on_time:.2f}: **{50 * (standing_on_time + walking_on_time):.2f} %** "
          f"({100 * standing_on_time:.2f} / {100 * walking_on_time:.2f}) |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
