#!/usr/bin/env python3
"""Prints the critical-scenario table of docs/results.md from a sweep's summary.csv.

Usage: scripts/results_tables.py docs/results/summary.csv
Each row: scenario, model, mean success with its 95 % bootstrap interval, the SD across type
combinations, the crash rate with its interval, and the number of rollouts (docs/engine.md,
"Sweeps", states how the intervals are drawn).
"""
import csv, sys

def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__.strip().splitlines()[2])
    with open(sys.argv[1], newline="") as f:
        rows = list(csv.DictReader(f))
    print("| scenario | model | mean success [95 % CI] | SD across types | crash rate [95 % CI] | rollouts |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        num = lambda k: float(r[k])
        print("| %s | %s | %.3f [%.3f, %.3f] | %.3f | %.3f [%.3f, %.3f] | %s |" % (
            r["scenario"].upper(), r["population"], num("mean_success"), num("success_ci_low"),
            num("success_ci_high"), num("sd_success"), num("crash_rate"), num("crash_ci_low"),
            num("crash_ci_high"), r["count"]))

main()
