#!/usr/bin/env python3
"""Prints the accuracy tables of docs/classifiers.md from the reports stored in the model files.
usage: scripts/model-tables.py models/healthy.json models/patient.json"""
import json, sys

def pct(x):
    return "-" if x is None else f"{100 * x:.2f}"

def delay(d):
    return "-" if not d or not d.get("count") else f"{d['mean']:.1f} ± {d['sd']:.1f}"

def filter_text(f):
    parts = []
    if f.get("hysteresis", 0) > 0: parts.append(f"hysteresis {f['hysteresis']:.2f}")
    if f.get("min_duration_samples", 1) > 1: parts.append(f"min {f['min_duration_samples']}")
    if f.get("bridge_samples", 0) > 1: parts.append(f"bridge {f['bridge_samples']}")
    if f.get("stop_advance_samples", 0) > 0: parts.append(f"stop advance {f['stop_advance_samples']}")
    if f.get("step_veto_samples", 0) > 0: parts.append(f"step veto {f['step_veto_samples']}")
    if f.get("step_gate_back_samples", 0) > 0 or f.get("step_gate_ahead_samples", 0) > 0:
        parts.append(f"step gate {f.get('step_gate_back_samples', 0)} + {f.get('step_gate_ahead_samples', 0)}")
    return ", ".join(parts)

for path in sys.argv[1:]:
    m = json.load(open(path))
    filters = m["post_filters"]
    print(f"### {m['group'].capitalize()} model ({path})\n")
    print("| data | method | filter | standing % | walking % | mean % | delay start ms | delay stop ms | missed | samples / recordings |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in m["provenance"]["reports"]:
        f = filters[r["method"]]
        post = f"post ({filter_text(f)})" if r["filtered"] else "none (paper)"
        print(f"| {r['data']} | {r['method']} | {post} | {pct(r['standing'])} | {pct(r['walking'])} | **{pct(r['mean'])}** | "
              f"{delay(r['delay_start_ms'])} | {delay(r['delay_stop_ms'])} | {r['missed']} | {r['samples']} / {r['recordings']} |")
    print()
