#!/usr/bin/env python3
"""How far each campaign output is from a converged reference, metric by metric (docs/benchmarks.md,
"Distance from converged"). Usage:

  campaign-deviations.py REF NAME=DIR [NAME=DIR ...] [--baseline NAME] [--limit 0.002]
                         [--converged NAME] [--metrics]

REF and each DIR are `freefloat campaign ... --out DIR` outputs. Every number of summary.json but
the timings and the set counts is a metric; its deviation is |x - x_ref| / |x_ref|. Prints one
Markdown row per variant: CPU and wall s (from DIR.time, `/usr/bin/time -v -o DIR.time`, when it
is there; else the wall s summary.json holds), the largest deviation and its metric, the median,
how many metrics are past LIMIT, and how many are past both LIMIT and the baseline variant's own
deviation (the first NAME unless --baseline): what a change may not do if "no farther from
converged than the baseline" is the bar. --converged NAME (a run one step looser than REF) adds
the largest deviation, and the count past both LIMIT and the baseline's, over only the metrics
NAME leaves within LIMIT / 10 of REF: the ones REF has converged. --metrics adds a table of every metric's deviations.
Exit 1 when a variant's set counts differ from the reference's."""
import csv, json, os, statistics, sys

from campaign_json import leaves  # scripts/campaign_json.py, beside this one


def is_count(k):
    return k.endswith("/sets") or k in ("/sets", "/duration_per_run", "/simulated_seconds")


def summary(d):
    return {k: v for k, v in leaves(json.load(open(f"{d}/summary.json"))) if "wall" not in k}


def times(d):
    """(cpu s, wall s) from DIR.time (GNU time -v), else (None, summary.json's wall_seconds)."""
    cpu, wall = None, json.load(open(f"{d}/summary.json")).get("wall_seconds")
    t = d.rstrip("/") + ".time"
    if os.path.exists(t):
        f = {}
        for line in open(t):
            k, _, v = line.strip().rpartition(": ")
            f[k] = v
        cpu = float(f["User time (seconds)"]) + float(f["System time (seconds)"])
        parts = [float(p) for p in f["Elapsed (wall clock) time (h:mm:ss or m:ss)"].split(":")]
        wall = sum(p * 60 ** i for i, p in enumerate(reversed(parts)))
    return cpu, wall


def rows(d):
    r = list(csv.reader(open(f"{d}/sets.csv")))
    return r[0], {(row[0], row[3]): row for row in r[1:]}


def per_set(ref_dir, d):
    """sets.csv against the reference's rows of the same set and scenario (a run of a few sets
    with --only has its own summary): the median and 95th percentile of the relative deviation
    over the defined cells, and per column the largest and where."""
    head, a = rows(ref_dir)
    _, b = rows(d)
    rs, worst = [], {}
    for key, rb in b.items():
        for c, (x, y) in enumerate(zip(a[key][4:], rb[4:]), start=4):
            try:
                x, y = float(x), float(y)
            except ValueError:
                continue
            if x != 0:
                r = abs(y - x) / abs(x)
                rs.append(r)
                if r > worst.get(head[c], (0.0,))[0]:
                    worst[head[c]] = (r, key)
    rs.sort()
    return statistics.median(rs), rs[int(0.95 * (len(rs) - 1))], worst


args = sys.argv[1:]
limit, baseline, show_metrics = 0.002, None, False
if "--limit" in args:
    i = args.index("--limit")
    limit = float(args[i + 1])
    del args[i : i + 2]
if "--baseline" in args:
    i = args.index("--baseline")
    baseline = args[i + 1]
    del args[i : i + 2]
converged = None
if "--converged" in args:
    i = args.index("--converged")
    converged = args[i + 1]
    del args[i : i + 2]
if "--metrics" in args:
    args.remove("--metrics")
    show_metrics = True
if len(args) < 2 or any("=" not in a for a in args[1:]):
    sys.exit(__doc__)
ref_dir, variants = args[0], [tuple(a.split("=", 1)) for a in args[1:]]
baseline = baseline or variants[0][0]
ref = summary(ref_dir)
metrics = [k for k, v in ref.items() if not is_count(k) and v != 0]
dev, subsets, status = {}, [], 0
for name, d in variants:
    s = summary(d)
    if s["/sets"] != ref["/sets"]:  # a few sets (--only): compared set by set below
        subsets.append((name, d))
        continue
    if any(s.get(k) != v for k, v in ref.items() if is_count(k)):
        print(f"{name}: set counts differ from the reference's", file=sys.stderr)
        status = 1
    dev[name] = {k: abs(s[k] - ref[k]) / abs(ref[k]) for k in metrics}
variants = [v for v in variants if v not in subsets]
base = dev.get(baseline, {k: 0.0 for k in metrics})
settled = [k for k in metrics if dev[converged][k] <= limit / 10] if converged else []

print(f"reference {ref_dir}: {len(metrics)} metrics; bar {100 * limit:g} %; baseline {baseline}")
if converged:
    print(f"converged ({converged} within {100 * limit / 10:g} % of the reference): {len(settled)} metrics; not:")
    for k in metrics:
        if k not in settled:
            print(f"  {k[1:]}: {100 * dev[converged][k]:.3f} %")
print()
print(f"| variant | CPU s | wall s | largest deviation (metric) | median | past {100 * limit:g} % "
      f"| past {100 * limit:g} % and {baseline}'s | sets.csv median / p95 |" + (" largest, converged metrics | past both, converged |" if converged else ""))
print("|---|---|---|---|---|---|---|---|" + ("---|---|" if converged else ""))
for name, d in variants:
    cpu, wall = times(d)
    worst = max(metrics, key=lambda k: dev[name][k])
    past = sum(1 for k in metrics if dev[name][k] > limit)
    farther = sum(1 for k in metrics if dev[name][k] > max(limit, base[k]))
    med_set, p95_set, _ = per_set(ref_dir, d)
    print(f"| {name} | {'–' if cpu is None else f'{cpu:.0f}'} | {'–' if wall is None else f'{wall:.0f}'} "
          f"| {100 * dev[name][worst]:.2f} % ({worst[1:]}) | {100 * statistics.median(dev[name].values()):.3f} % "
          f"| {past} | {farther} | {100 * med_set:.3f} % / {100 * p95_set:.2f} % |", end="")
    if converged:
        w = max(settled, key=lambda k: dev[name][k])
        n = sum(1 for k in settled if dev[name][k] > max(limit, base[k]))
        print(f" {100 * dev[name][w]:.3f} % ({w[1:]}) | {n} |", end="")
    print()
if show_metrics:
    print("\n| metric | reference | " + " | ".join(n for n, _ in variants) + " |")
    print("|---|---|" + "---|" * len(variants))
    for k in metrics:
        print(f"| {k[1:]} | {ref[k]:.4g} | " + " | ".join(f"{100 * dev[n][k]:.3f} %" for n, _ in variants) + " |")
for name, d in subsets:
    med_set, p95_set, worst = per_set(ref_dir, d)
    cpu, wall = times(d)
    print(f"\n{name} ({d}, {summary(d)['/sets']:g} sets; CPU {cpu} s, wall {wall:.0f} s) against the reference's "
          f"same sets: median {100 * med_set:.4f} %, p95 {100 * p95_set:.3f} %; per column the largest:")
    for col, (r, (st, sc)) in worst.items():
        print(f"  {col}: {100 * r:.4f} % (set {st}, {sc})")
sys.exit(status)
