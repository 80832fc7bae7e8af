"""The paper's Fig. 4 from a sweep: per critical scenario, each model's mean success against
its spread across type combinations, with the success's 95 % bootstrap interval.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/fig4_sweep.py --out fig4.png [--quick]

--quick sweeps two scenarios at three approach speeds (about 20 s on two cores); without it,
every shipped critical scenario over its own sweep axes (minutes).
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import gdch  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
SCENARIOS = os.path.join(HERE, "..", "..", "scenarios")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="fig4.png")
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--threads", type=int, default=os.cpu_count() or 1)
    args = parser.parse_args()
    names = ["pp", "mbi"] if args.quick else ["ic", "mbi", "pp"]
    result = gdch.sweep([os.path.join(SCENARIOS, n + ".json") for n in names],
                        models=["l1", "sspe", "mspe", "qlk", "robust"],
                        speeds=(6, 12, 3) if args.quick else None, threads=args.threads)
    summary = gdch.read_table(result.summary_csv())
    fig, axes = plt.subplots(1, len(names), figsize=(4 * len(names), 3.6), sharey=True, squeeze=False)
    colour = {m: "C%d" % k for k, m in enumerate(sorted(set(summary["population"])))}  # one per model, every panel
    for ax, name in zip(axes[0], names):
        rows = summary[summary["scenario"] == name]
        for _, r in rows.iterrows():
            err = [[r["mean_success"] - r["success_ci_low"]], [r["success_ci_high"] - r["mean_success"]]]
            ax.errorbar(r["mean_success"], r["sd_success"], xerr=err, fmt="o", capsize=3, color=colour[r["population"]],
                        label=r["population"])
        ax.set_title(name)
        ax.set_xlabel("mean success")
        ax.set_xlim(0, 1)
    axes[0][0].set_ylabel("SD across type combinations")
    axes[0][-1].legend(loc="best", fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out, dpi=150)
    print("wrote %s (%d rollouts)" % (args.out, len(result)))


if __name__ == "__main__":
    main()
