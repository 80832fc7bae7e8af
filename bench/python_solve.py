"""Python against C++ on the same work: solving LT for every model and all 25 type
combinations on a prebuilt tree, one gdch.solve call each, against the C++ loop of the same
Game::Solve calls (gdch_bench's ApiSolveLoop), rounds interleaved so that both meet the same
machine state; with the control kernel (FootprintGapKernel) of the same run.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_solve.py build/bench/gdch_bench [--rounds 7]
"""
import argparse
import itertools
import json
import os
import statistics
import subprocess
import time

import gdch

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")


def cpp_round(bench, pattern):
    out = subprocess.run([bench, "--benchmark_filter=" + pattern, "--benchmark_format=json",
                          "--benchmark_min_time=0.05"], capture_output=True, text=True, check=True).stdout
    return {b["name"]: b["real_time"] * {"ms": 1e-3, "ns": 1e-9, "us": 1e-6}[b["time_unit"]]
            for b in json.loads(out)["benchmarks"]}


def python_round(scenario, models, combos):
    tree = gdch.tree(scenario)  # prebuilt: its build is not timed
    start = time.perf_counter()
    reached = 0
    for m in models:
        for types in combos:
            reached += len(gdch.solve(tree, m, types))
    return time.perf_counter() - start, reached


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("bench", help="the gdch_bench binary")
    parser.add_argument("--rounds", type=int, default=7)
    args = parser.parse_args()
    scenario = gdch.load(os.path.join(ROOT, "scenarios", "lt.json"))
    grid = scenario.game.type_grid
    combos = [list(c) for c in itertools.product(grid, repeat=len(scenario.vehicles))]
    models = gdch.models()
    cpp, py, control = [], [], []
    for _ in range(args.rounds):
        c = cpp_round(args.bench, "^(ApiSolveLoop|FootprintGapKernel)$")
        cpp.append(c["ApiSolveLoop"])
        control.append(c["FootprintGapKernel"])
        seconds, reached = python_round(scenario, models, combos)
        py.append(seconds)
    c_med, p_med = statistics.median(cpp), statistics.median(py)
    print("LT, %d models x %d type combinations on a prebuilt tree (%d reached nodes), %d rounds:"
          % (len(models), len(combos), reached, args.rounds))
    print("  C++ (Game::Solve loop)   median %.1f ms" % (1e3 * c_med))
    print("  Python (gdch.solve loop) median %.1f ms" % (1e3 * p_med))
    print("  Python / C++             %.3f (%+.1f %%)" % (p_med / c_med, 100 * (p_med / c_med - 1)))
    print("  control kernel           median %.0f ns (C++ time = %.0f controls)"
          % (1e9 * statistics.median(control), c_med / statistics.median(control)))


if __name__ == "__main__":
    main()
