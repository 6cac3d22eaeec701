#!/usr/bin/env bash
# Reproduces the default models models/healthy.json and models/patient.json: simulates the cohorts
# with fixed seeds (28 wearers x 10 trials per group, as the paper's healthy cohort, each once on
# the clean rig and once on the noisy consumer insole; the paper had only 4 patients, too few to
# generalise from; plus, per insole, 3 longer walks with turns per wearer, as in real corridors
# and homes: an ANN that has never seen a turn calls its slow, two-footed pivot steps standing),
# trains with fixed seeds, and records the figures on fresh simulated cohorts of other wearers and
# on every folder of ../shared/data/real/ (and, where a folder mixes groups, on each group's
# recordings apart) in the model files. The generated cohorts go to a scratch folder and are not
# kept. Takes about a minute.
#   usage: scripts/train-default-models.sh [--out DIR] [EXTRA TRAIN OPTIONS...]
# --out DIR writes the two models there instead of models/; the extra options are added to
# train_opts below (a variant to measure, e.g. with scripts/classifier-targets.py --models DIR).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out_dir="$root/models"
if [ "${1:-}" = --out ]; then
  out_dir="$(mkdir -p "$2" && cd "$2" && pwd)"
  shift 2
fi
extra_opts=("$@")
insoled="${INSOLED_BUILD_DIR:-$root/build}/server/insoled"
[ -x "$insoled" ] || "$root/scripts/build.sh"
real="$root/../shared/data/real"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT

# Factor and training settings of both models (docs/classifiers.md explains each).
# The COP_W threshold reads COPs low-passed at 2 Hz (the noisy insole needs it); the ANN reads them
# unfiltered (it does not need it, and the filter's delay would make it late).
# Each sensor's preload is learnt from the swings and taken off (--swing-zero-ratio): a real insole
# in a shoe reads some newtons with the foot in the air, which the simulator's insoles do not.
# The ANN trains on its max-abs inputs as in the paper (--ann-paper-scaling), not standardised
# (insoled train's default since issue 13 part 2): retrained standardised, the simulated test
# sets moved within the spread of a retrain (patients 99.32 -> 99.37 %) while the real figures
# part 3 was tuned on moved both ways (PD walking called standing, tuning part 0.32 -> 0.72 %,
# held out 0.06 -> 0.06 %; Moticon x1.4 walking 99.6 -> 96.6 %, healthy model), and the stop delay
# 12.7 ms (docs/classifiers.md, issue 13 part 2).
train_opts=(--seed 1 --lowpass-hz 0 --cop-w-lowpass-hz 2 --window 10 --contact-n 5 --swing-zero-ratio 0.3 --grf-gain-spread 0.4 --transition-guard-s 0 --no-class-balance --ann-paper-scaling)

scale_forces() {  # FOLDER OUT GAIN [OFFSET_N]: every recording of FOLDER with its ten forces times GAIN plus OFFSET_N
  mkdir -p "$2"
  python3 - "$1" "$2" "$3" "${4:-0}" <<'PY'
import glob, os, sys
src, out, gain, offset = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
for path in sorted(glob.glob(os.path.join(src, "*.csv"))):
    with open(path) as f, open(os.path.join(out, os.path.basename(path)), "w") as g:
        header = True
        for line in f:
            if header:
                g.write(line)
                header = line.startswith("#")
                continue
            p = line.rstrip("\n").split(",")
            g.write(",".join([p[0]] + ["%.3f" % (float(x) * gain + offset) for x in p[1:11]] + p[11:]) + "\n")
PY
}

sim() {  # GROUP SUBJECTS TRIALS SEED INSOLE OUT [EXTRA OPTIONS]
  "$insoled" simulate trials --group "$1" --subjects "$2" --trials "$3" --seed "$4" --insole "$5" --out "$6" "${@:7}" >/dev/null
}

for group in healthy patient; do
  subjects=28
  if [ "$group" = healthy ]; then base=100; turns=(--distance-m 15 --turn-every-m 5)
  else base=200; turns=(--distance-m 6 --turn-every-m 3); fi
  sim "$group" "$subjects" 10 $((base + 1)) clean "$scratch/$group/clean"
  sim "$group" "$subjects" 10 $((base + 2)) noisy "$scratch/$group/noisy"
  sim "$group" "$subjects" 3 $((base + 5)) clean "$scratch/$group/turns_clean" "${turns[@]}"
  sim "$group" "$subjects" 3 $((base + 6)) noisy "$scratch/$group/turns_noisy" "${turns[@]}"
  sim "$group" 8 5 $((base + 3)) clean "$scratch/$group/fresh_clean"
  sim "$group" 8 5 $((base + 4)) noisy "$scratch/$group/fresh_noisy"
  model="$out_dir/$group.json"
  echo "== $group"
  "$insoled" train --out "$model" "${train_opts[@]}" ${extra_opts[@]+"${extra_opts[@]}"} "$scratch/$group/clean" "$scratch/$group/noisy" \
    "$scratch/$group/turns_clean" "$scratch/$group/turns_noisy"
  # The held-out test recordings of each insole apart (the paper's rig is the clean one), and of
  # those the straight trials alone (the paper's protocol: stand, walk 5 m, stop, stand).
  for insole in clean noisy; do
    mkdir -p "$scratch/$group/test_$insole" "$scratch/$group/test_straight_$insole"
    python3 - "$model" "$scratch/$group" "$insole" <<'PY'
import json, os, shutil, sys
model, base, insole = sys.argv[1:]
for path in json.load(open(model))["provenance"]["split"]["test"]:
    folder = os.path.basename(os.path.dirname(path))
    name = folder + "_" + os.path.basename(path)
    if folder in (insole, "turns_" + insole):
        shutil.copy(path, os.path.join(base, "test_" + insole, name))
    if folder == insole:
        shutil.copy(path, os.path.join(base, "test_straight_" + insole, name))
PY
  done
  # Provenance: the cohorts by their generating command, not by scratch paths.
  sed -i "s|$scratch/$group/clean|simulate trials --group $group --subjects $subjects --trials 10 --seed $((base + 1)) --insole clean|; s|$scratch/$group/noisy|simulate trials --group $group --subjects $subjects --trials 10 --seed $((base + 2)) --insole noisy|; s|$scratch/$group/turns_clean|simulate trials --group $group --subjects $subjects --trials 3 --seed $((base + 5)) --insole clean ${turns[*]}|; s|$scratch/$group/turns_noisy|simulate trials --group $group --subjects $subjects --trials 3 --seed $((base + 6)) --insole noisy ${turns[*]}|; s|$scratch/$group/||g" "$model"
  for method_set in filtered unfiltered; do
    flag=(); [ "$method_set" = unfiltered ] && flag=(--unfiltered)
    for insole in clean noisy; do
      n="$(ls "$scratch/$group/test_$insole" | wc -l)"
      "$insoled" evaluate --model "$model" "${flag[@]}" --record "test: the $n held-out recordings of the $insole insole" "$scratch/$group/test_$insole" >/dev/null
      n="$(ls "$scratch/$group/test_straight_$insole" | wc -l)"
      "$insoled" evaluate --model "$model" "${flag[@]}" --record "test: the $n held-out straight trials of the $insole insole" "$scratch/$group/test_straight_$insole" >/dev/null
    done
    "$insoled" evaluate --model "$model" "${flag[@]}" --record "sim: fresh $group cohort, clean (8 x 5, seed $((base + 3)))" "$scratch/$group/fresh_clean" >/dev/null
    "$insoled" evaluate --model "$model" "${flag[@]}" --record "sim: fresh $group cohort, noisy (8 x 5, seed $((base + 4)))" "$scratch/$group/fresh_noisy" >/dev/null
    for d in "$real"/*/; do
      name="$(basename "$d")"
      "$insoled" evaluate --model "$model" "${flag[@]}" --record "real: $name" "$d" >/dev/null
      # The same recordings as a lighter and a heavier wearer would give them: FSRs carry 50-100 N
      # of a wearer's quiet standing (PROTOCOL.md section 4), the folders are scaled to about 70.
      for gain in 0.7 1.4; do
        scaled="$scratch/real/$name-x$gain"
        scale_forces "$d" "$scaled" "$gain"
        "$insoled" evaluate --model "$model" "${flag[@]}" --record "real: $name, forces x$gain" "$scaled" >/dev/null
      done
      # ... and as an insole with a preload of 1 N on every sensor (a shoe pressing on it).
      scaled="$scratch/real/$name-plus1"
      scale_forces "$d" "$scaled" 1 1
      "$insoled" evaluate --model "$model" "${flag[@]}" --record "real: $name, forces +1 N per sensor" "$scaled" >/dev/null
      # A folder of both groups: each group's recordings apart as well.
      groups="$(grep -h -m1 '^# group:' "$d"*.csv | awk '{print $3}' | sort -u)"
      [ "$(echo "$groups" | wc -w)" -gt 1 ] || continue
      for g in $groups; do
        subset="$scratch/real/$name-$g"
        mkdir -p "$subset"
        cp $(grep -l -m1 "^# group: $g\$" "$d"*.csv) "$subset/"
        "$insoled" evaluate --model "$model" "${flag[@]}" --record "real: $name, group $g only" "$subset" >/dev/null
      done
    done
  done
done
echo "models written to $out_dir/"
