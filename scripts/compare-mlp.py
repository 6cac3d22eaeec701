#!/usr/bin/python3
"""Issue 13 part 2: `insoled train`'s ANN against a plain scikit-learn MLP on the same factors.

For each insole, a model is trained by `insoled train` (the default models' options, read from
scripts/train-default-models.sh) on that insole's labelled recordings, and an
`MLPClassifier(hidden_layer_sizes=(20,))` (standardised inputs, otherwise scikit-learn's defaults,
fixed seed) on the factors of the same recordings as the model's ANN reads them (`insoled factors
--model`: window, contact threshold, low-pass, swing zero). Both are scored on recordings neither
saw, by METHOD.md section 4 (mean of the standing and the walking accuracy over every labelled
sample; walking called off feet counts as wrong):
  - simulated: each of the simulator's insole settings (clean rig, noisy consumer insole, clean
    with the initiation dip of issue 13 part 1), both groups, fresh seeds; the test set is the
    model's own held-out split (80/280 of the recordings, by recording);
  - real: each folder of ../shared/data/real/, by recording-level cross-validation (gaitpdb-ga 5
    folds, each with 2 controls and 2 patients; moticon leave-one-out), `insoled train
    --test-fraction 0` on the other recordings; the held-out predictions of all folds pooled.
The ANN is scored by `insoled evaluate --json` (post-filtered as the daemon runs it, and
unfiltered), i.e. the project's own evaluation; the MLP here, by the same rule.

Debian's python3-sklearn is installed with apt-get when missing (only this script needs it).
  usage: scripts/compare-mlp.py [--only NAME[,NAME...]] [--keep DIR] [--first-seed N] [--train-extra=OPTIONS]
                                [--as-shipped]
The ANN is trained with the default models' options less --ann-paper-scaling (insoled train's own
ANN training); --as-shipped keeps it (the shipped models' way).
--first-seed: the simulated cohorts' seeds are N, N+10, ... (default 601, the table in
docs/classifiers.md; take others for a tuning set, and fresh ones for figures nobody tuned on).
--train-extra=OPTIONS: options added to the default models' for `insoled train` (a variant to measure;
with the "=", since they begin with "--").
With --keep DIR, cohorts already in DIR are reused (not simulated again).
Prints a markdown table (docs/classifiers.md, "Issue 13 part 2"). About 25 minutes on the shared 2-core machine.
"""
import argparse
import glob
import io
import json
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
INSOLED = os.path.join(os.environ.get("INSOLED_BUILD_DIR", os.path.join(ROOT, "build")), "server", "insoled")
REAL = os.path.join(ROOT, "..", "shared", "data", "real")


def ensure_sklearn():
    try:
        import sklearn  # noqa: F401
    except ImportError:
        apt = ["apt-get", "install", "-y", "--no-install-recommends", "python3-sklearn"]
        if os.geteuid() != 0:
            apt = ["sudo"] + apt
        print("installing python3-sklearn: " + " ".join(apt), file=sys.stderr)
        subprocess.run(apt, check=True, stdout=sys.stderr)


AS_SHIPPED = False  # --as-shipped


def default_train_options():
    """The `train_opts=(...)` of scripts/train-default-models.sh: one list of options, not two.
    Without --as-shipped, less --ann-paper-scaling: the comparison is of `insoled train`'s own ANN
    training (standardised inputs), which the default models do not use."""
    text = open(os.path.join(ROOT, "scripts", "train-default-models.sh")).read()
    m = re.search(r"^train_opts=\((.*)\)$", text, re.M)
    if not m:
        sys.exit("compare-mlp: no train_opts=(...) line in scripts/train-default-models.sh")
    return [o for o in shlex.split(m.group(1)) if AS_SHIPPED or o != "--ann-paper-scaling"]


def run(args):
    return subprocess.run([INSOLED] + args, check=True, capture_output=True, text=True).stdout


def labels_of(path):
    """The reference of every sample of a recording: 0, 1, 2 or -1 (none)."""
    out = []
    with open(path) as f:
        header = True
        for line in f:
            if header:
                header = line.startswith("#")  # the column line is the first one after the comments
                continue
            s = line.rstrip("\n").rsplit(",", 1)[-1]
            out.append(int(s) if s else -1)
    return out


def factors_of(model, paths):
    import numpy as np
    xs, ys = [], []
    for p in paths:
        x = np.loadtxt(io.StringIO(run(["factors", "--model", model, p])), delimiter=",", skiprows=1, ndmin=2)[:, 1:]
        y = np.array(labels_of(p))
        if len(y) != len(x):
            sys.exit(f"compare-mlp: {p}: {len(x)} factor rows for {len(y)} samples")
        keep = (y == 0) | (y == 1)
        xs.append(x[keep])
        ys.append(y[keep])
    return np.concatenate(xs), np.concatenate(ys)


class tally:
    """Correct and total labelled samples per state, pooled over folds."""

    def __init__(self):
        self.right = [0.0, 0.0]
        self.total = [0, 0]

    def add(self, right_standing, n_standing, right_walking, n_walking):
        self.right[0] += right_standing
        self.total[0] += n_standing
        self.right[1] += right_walking
        self.total[1] += n_walking

    def acc(self, k):
        return self.right[k] / self.total[k] if self.total[k] else float("nan")

    def mean(self):
        a = [self.acc(k) for k in (0, 1) if self.total[k]]
        return sum(a) / len(a)


def ann_scores(model, test_paths, into_post, into_paper):
    for flags, into in (([], into_post), (["--unfiltered"], into_paper)):
        j = json.loads(run(["evaluate", "--model", model, "--method", "ann", "--json"] + flags + test_paths))["methods"]["ann"]
        ns, nw = j["standing_samples"], j["walking_samples"]
        into.add((j["standing"] or 0) * ns, ns, (j["walking"] or 0) * nw, nw)


def mlp_scores(model, train_paths, test_paths, into, seed, cache=None):
    """The MLP's counts on test_paths, added to `into`. With `cache` (a file path), a result stored
    there for the same recordings, seed and factor settings is reused: the MLP does not depend
    on the ANN's training options, so a variant of those need not refit it."""
    key = {"train": train_paths, "test": test_paths, "seed": seed,
           "factors": json.load(open(model))["factors"]}
    if cache and os.path.exists(cache):
        stored = json.load(open(cache))
        if stored["key"] == key:
            into.add(*stored["counts"])
            return
    from sklearn.neural_network import MLPClassifier
    from sklearn.pipeline import make_pipeline
    from sklearn.preprocessing import StandardScaler
    x, y = factors_of(model, train_paths)
    tx, ty = factors_of(model, test_paths)
    mlp = make_pipeline(StandardScaler(), MLPClassifier(hidden_layer_sizes=(20,), random_state=seed))
    mlp.fit(x, y)
    p = mlp.predict(tx)
    counts = [float(((p == 0) & (ty == 0)).sum()), int((ty == 0).sum()), float(((p == 1) & (ty == 1)).sum()),
              int((ty == 1).sum())]
    into.add(*counts)
    if cache:
        json.dump({"key": key, "counts": counts}, open(cache, "w"))


TRAIN_EXTRA = []  # --train-extra
MLP_CACHE = False  # with --keep: MLP results kept beside the models and reused


def train_options():
    """The default models' options with --train-extra's: an option given in both takes the extra's value."""
    given = {o for o in TRAIN_EXTRA if o.startswith("--")}
    out, skip = [], False
    for o in default_train_options():
        if skip and not o.startswith("--"):
            skip = False
            continue
        skip = o in given
        if not skip:
            out.append(o)
    return out + TRAIN_EXTRA


def one_fold(work, name, train_paths, test_paths, extra, post, paper, mlp, seed):
    model = os.path.join(work, name + ".json")
    run(["train", "--out", model] + train_options() + extra + train_paths)
    ann_scores(model, test_paths, post, paper)
    mlp_scores(model, train_paths, test_paths, mlp, seed, MLP_CACHE and os.path.join(work, name + ".mlp.json"))
    return model


def simulated(work, group, insole, dip, seed):
    """An insole's cohort: 16 wearers x 10 straight trials + 3 longer walks with turns."""
    out = os.path.join(work, f"sim-{group}-{insole}-{dip}-{seed}")
    turns = ["--distance-m", "15", "--turn-every-m", "5"] if group == "healthy" else ["--distance-m", "6", "--turn-every-m", "3"]
    common = ["--group", group, "--subjects", "16", "--insole", insole, "--initiation-dip", str(dip)]
    if os.path.isdir(out + "/straight") and os.path.isdir(out + "/turns"):  # kept from an earlier run
        return sorted(glob.glob(out + "/*/*.csv"))
    run(["simulate", "trials"] + common + ["--trials", "10", "--seed", str(seed), "--out", out + "/straight"])
    run(["simulate", "trials"] + common + ["--trials", "3", "--seed", str(seed + 1), "--out", out + "/turns"] + turns)
    return sorted(glob.glob(out + "/*/*.csv"))


def sim_row(work, group, insole, dip, seed):
    paths = simulated(work, group, insole, dip, seed)
    post, paper, mlp = tally(), tally(), tally()
    model = os.path.join(work, f"sim-{group}-{insole}-{dip}-{seed}.json")
    run(["train", "--out", model] + train_options() + paths)
    split = json.load(open(model))["provenance"]["split"]
    ann_scores(model, split["test"], post, paper)
    mlp_scores(model, split["train"] + split["validation"], split["test"], mlp, seed,
               MLP_CACHE and model[:-len(".json")] + ".mlp.json")
    label = f"sim {group}, {insole}" + (f", initiation dip {dip}" if dip else "") + f" (16 x 13, seed {seed}/{seed + 1})"
    return label, len(split["test"]), post, paper, mlp


def real_folds(folder):
    paths = sorted(glob.glob(os.path.join(REAL, folder, "*.csv")))
    if folder == "gaitpdb-ga":  # 5 folds, each 2 controls and 2 patients
        groups = {}
        for p in paths:
            groups.setdefault(os.path.basename(p)[:4], []).append(p)
        folds = [[] for _ in range(5)]
        for members in groups.values():
            for i, p in enumerate(members):
                folds[i % 5].append(p)
        return paths, folds
    return paths, [[p] for p in paths]  # leave one out


def real_row(work, folder, seed):
    paths, folds = real_folds(folder)
    post, paper, mlp = tally(), tally(), tally()
    for k, test in enumerate(folds):
        train = [p for p in paths if p not in test]
        one_fold(work, f"real-{folder}-{k}", train, test, ["--test-fraction", "0"], post, paper, mlp, seed)
    return f"real {folder}, {len(folds)}-fold by recording", len(paths), post, paper, mlp


def pct(x):
    return "-" if x != x else f"{100 * x:.2f}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--only", help="comma-separated subset: sim-healthy-clean, sim-patient-noisy, ..., real-gaitpdb-ga, real-moticon")
    ap.add_argument("--keep", help="keep the cohorts and models in this folder (cohorts in it are reused)")
    ap.add_argument("--first-seed", type=int, default=601, help="seed of the first simulated cohort (default 601)")
    ap.add_argument("--train-extra", default="", help="options added to the default models' for insoled train")
    ap.add_argument("--as-shipped", action="store_true",
                    help="the default models' options as they are (their ANN on max-abs inputs); by default less "
                         "--ann-paper-scaling, i.e. insoled train's own ANN training")
    a = ap.parse_args()
    TRAIN_EXTRA.extend(shlex.split(a.train_extra))
    global MLP_CACHE, AS_SHIPPED
    MLP_CACHE = bool(a.keep)
    AS_SHIPPED = a.as_shipped
    ensure_sklearn()
    if not os.access(INSOLED, os.X_OK):
        sys.exit(f"compare-mlp: {INSOLED} not built (scripts/build.sh)")
    work = a.keep or tempfile.mkdtemp()
    os.makedirs(work, exist_ok=True)
    jobs = []
    seed = a.first_seed
    for group in ("healthy", "patient"):
        for insole, dip in (("clean", 0), ("noisy", 0), ("clean", 0.4)):
            name = f"sim-{group}-{insole}" + ("-dip" if dip else "")
            jobs.append((name, lambda g=group, i=insole, d=dip, s=seed: sim_row(work, g, i, d, s)))
            seed += 10
    for folder in sorted(os.listdir(REAL)):
        if os.path.isdir(os.path.join(REAL, folder)):
            jobs.append(("real-" + folder, lambda f=folder: real_row(work, f, 1)))
    only = set(a.only.split(",")) if a.only else None
    print("| held-out data | recordings | ANN post: standing / walking | **ANN post mean** | ANN paper mean | MLP(20): standing / walking | **MLP mean** | ANN post - MLP |")
    print("|---|---|---|---|---|---|---|---|")
    try:
        for name, job in jobs:
            if only and name not in only:
                continue
            label, n, post, paper, mlp = job()
            print(f"| {label} | {n} | {pct(post.acc(0))} / {pct(post.acc(1))} | **{pct(post.mean())}** | {pct(paper.mean())} | "
                  f"{pct(mlp.acc(0))} / {pct(mlp.acc(1))} | **{pct(mlp.mean())}** | {100 * (post.mean() - mlp.mean()):+.2f} |",
                  flush=True)
    finally:
        if not a.keep:
            shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
