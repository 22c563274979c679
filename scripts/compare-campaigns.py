#!/usr/bin/env python3
"""Compares two campaign outputs (freefloat campaign ... --out DIR): every number of
summary.json but the timings, and sets.csv per set. Usage: compare-campaigns.py OLD NEW [LIMIT]
(relative, default 0.002); exit 1 when a summary number moved past LIMIT."""
import csv, json, sys

from campaign_json import leaves  # scripts/campaign_json.py, beside this one


def rel(a, b):
    return abs(a - b) / max(abs(a), abs(b), 1e-300)

old_dir, new_dir = sys.argv[1], sys.argv[2]
limit = float(sys.argv[3]) if len(sys.argv) > 3 else 0.002
old = dict(leaves(json.load(open(f"{old_dir}/summary.json"))))
new = dict(leaves(json.load(open(f"{new_dir}/summary.json"))))
worst, bad = ("", 0.0), 0
for k, a in old.items():
    if "wall" in k or "per_wall" in k:
        continue
    r = rel(a, new[k])
    if r > worst[1]:
        worst = (k, r)
    if r > limit:
        bad += 1
        print(f"summary {k}: {a:.6g} -> {new[k]:.6g} ({100 * r:.3f} %)")
print(f"summary.json: {len(old)} numbers, worst {worst[0]} {100 * worst[1]:.4f} %, {bad} past {100 * limit} %")
try:
    rows_old = list(csv.reader(open(f"{old_dir}/sets.csv")))
    rows_new = list(csv.reader(open(f"{new_dir}/sets.csv")))
    rs = []
    for ro, rn in zip(rows_old[1:], rows_new[1:]):
        for c, (a, b) in enumerate(zip(ro, rn)):
            try:
                rs.append((rel(float(a), float(b)), ro[0], ro[3], rows_old[0][c]))
            except ValueError:
                pass
    rs.sort(reverse=True)
    print("sets.csv worst per-set:", [(f"{100 * r:.3f} %", s, sc, col) for r, s, sc, col in rs[:5]])
    print("sets.csv per-set past the limit:", sum(1 for r in rs if r[0] > limit), "of", len(rs))
except FileNotFoundError:
    pass
sys.exit(1 if bad else 0)
