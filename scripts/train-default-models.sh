#!/usr/bin/env bash
# Reproduces the default models models/healthy.json and models/patient.json: simulates the cohorts
# with fixed seeds (the paper's 28 healthy wearers x 10 trials and 4 patients x 10 trials, each once
# on the clean rig and once on the noisy consumer insole; plus, per insole, 3 longer walks with turns
# per wearer, as in real corridors and homes: an ANN that has never seen a turn calls its slow,
# two-footed pivot steps standing), trains with fixed seeds, and records the
# figures on a fresh simulated cohort and on every folder of ../shared/data/real/ in the model
# files. The generated cohorts go to a scratch folder and are not kept. Takes about a minute.
#   usage: scripts/train-default-models.sh
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
insoled="${INSOLED_BUILD_DIR:-$root/build}/server/insoled"
[ -x "$insoled" ] || "$root/scripts/build.sh"
real="$root/../shared/data/real"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT

# Factor and training settings of both models (docs/classifiers.md explains each).
train_opts=(--seed 1 --lowpass-hz 3 --window 10 --grf-gain-spread 0.4 --transition-guard-s 0)

sim() {  # GROUP SUBJECTS TRIALS SEED INSOLE OUT [EXTRA OPTIONS]
  "$insoled" simulate trials --group "$1" --subjects "$2" --trials "$3" --seed "$4" --insole "$5" --out "$6" "${@:7}" >/dev/null
}

for group in healthy patient; do
  if [ "$group" = healthy ]; then subjects=28; base=100; turns=(--distance-m 15 --turn-every-m 5)
  else subjects=4; base=200; turns=(--distance-m 6 --turn-every-m 3); fi
  sim "$group" "$subjects" 10 $((base + 1)) clean "$scratch/$group/clean"
  sim "$group" "$subjects" 10 $((base + 2)) noisy "$scratch/$group/noisy"
  sim "$group" "$subjects" 3 $((base + 5)) clean "$scratch/$group/turns_clean" "${turns[@]}"
  sim "$group" "$subjects" 3 $((base + 6)) noisy "$scratch/$group/turns_noisy" "${turns[@]}"
  sim "$group" 8 5 $((base + 3)) clean "$scratch/$group/fresh_clean"
  sim "$group" 8 5 $((base + 4)) noisy "$scratch/$group/fresh_noisy"
  model="$root/models/$group.json"
  echo "== $group"
  "$insoled" train --out "$model" "${train_opts[@]}" "$scratch/$group/clean" "$scratch/$group/noisy" \
    "$scratch/$group/turns_clean" "$scratch/$group/turns_noisy"
  # Provenance: the cohorts by their generating command, not by scratch paths.
  sed -i "s|$scratch/$group/clean|simulate trials --group $group --subjects $subjects --trials 10 --seed $((base + 1)) --insole clean|; s|$scratch/$group/noisy|simulate trials --group $group --subjects $subjects --trials 10 --seed $((base + 2)) --insole noisy|; s|$scratch/$group/turns_clean|simulate trials --group $group --subjects $subjects --trials 3 --seed $((base + 5)) --insole clean ${turns[*]}|; s|$scratch/$group/turns_noisy|simulate trials --group $group --subjects $subjects --trials 3 --seed $((base + 6)) --insole noisy ${turns[*]}|; s|$scratch/$group/||g" "$model"
  for method_set in filtered unfiltered; do
    flag=(); [ "$method_set" = unfiltered ] && flag=(--unfiltered)
    "$insoled" evaluate --model "$model" "${flag[@]}" --record "sim: fresh $group cohort, clean (8 x 5, seed $((base + 3)))" "$scratch/$group/fresh_clean" >/dev/null
    "$insoled" evaluate --model "$model" "${flag[@]}" --record "sim: fresh $group cohort, noisy (8 x 5, seed $((base + 4)))" "$scratch/$group/fresh_noisy" >/dev/null
    for d in "$real"/*/; do
      name="$(basename "$d")"
      "$insoled" evaluate --model "$model" "${flag[@]}" --record "real: $name" "$d" >/dev/null
    done
  done
done
echo "models written to $root/models/"
