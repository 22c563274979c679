#!/usr/bin/env python3
"""ABA from Python on the 19-joint spatial testbed (models/spatial_testbed.urdf, fixed, nv = 19):
the time per call of freefloat.aba, beside the C++ call's (`freefloat eval --bench`, the same
library), and the difference, which is what the binding costs. docs/benchmarks.md, "From Python".

    PYTHONPATH=build/release/python /usr/bin/python3 bench/python_aba.py [--cli build/release/apps/freefloat]

Each time is the median of 21 batches (timeit.repeat) of calls lasting >= 20 ms a batch.
"""

import argparse
import json
import pathlib
import statistics
import subprocess
import timeit

import numpy as np

import freefloat as ff

SOURCE = pathlib.Path(__file__).resolve().parents[1]


def median_ns(stmt, batch_seconds, batches):
    timer = timeit.Timer(stmt)
    number, took = timer.autorange()  # calls for >= 0.2 s
    number = max(1, int(number * batch_seconds / took))
    return statistics.median(timer.repeat(repeat=batches, number=number)) / number * 1e9


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cli", default=str(SOURCE / "build/release/apps/freefloat"))
    parser.add_argument("--quick", action="store_true", help="a smoke run (the tests'): numbers mean nothing")
    args = parser.parse_args()
    batch, batches, cli_runs = (0.001, 3, 1) if args.quick else (0.02, 21, 3)
    urdf = SOURCE / "models/spatial_testbed.urdf"

    model = ff.load_urdf(str(urdf))
    data = ff.Data(model)
    rng = np.random.default_rng(42)
    q, v, tau = (rng.uniform(-1.0, 1.0, model.nv) for _ in range(3))
    lists = [x.tolist() for x in (q, v, tau)]
    python = {
        "numpy float64 arrays (read in place)": median_ns(lambda: ff.aba(model, data, q, v, tau), batch, batches),
        "Python lists (converted each call)": median_ns(lambda: ff.aba(model, data, *lists), batch, batches),
        "crba, numpy arrays (nv x nv result)": median_ns(lambda: ff.crba(model, data, q), batch, batches),
        "rnea, numpy arrays": median_ns(lambda: ff.rnea(model, data, q, v, tau), batch, batches),
    }
    # The C++ side: the CLI's own median of 21 batches (of >= 2 ms), the median of three runs of it.
    cpp = []
    for _ in range(cli_runs):
        out = subprocess.run([args.cli, "eval", str(urdf), "--bench", "--json"], capture_output=True, text=True,
                             check=True)
        cpp.append(json.loads(out.stdout)["bench_ns"])
    cpp_ns = {key: statistics.median(run[key] for run in cpp) for key in ("aba", "crba", "rnea")}

    print(f"{model.name}: nq {model.nq}, nv {model.nv}; freefloat {ff.__version__}")
    print(f"{'call':40s} {'Python ns':>10s} {'C++ ns':>8s} {'overhead ns':>12s}")
    for name, ns in python.items():
        base = cpp_ns["crba" if name.startswith("crba") else "rnea" if name.startswith("rnea") else "aba"]
        print(f"{name:40s} {ns:10.0f} {base:8.0f} {ns - base:12.0f}")


if __name__ == "__main__":
    main()
