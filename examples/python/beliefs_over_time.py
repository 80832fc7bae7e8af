"""What a level-1 driver believes about the other over the game: the other's types still
consistent with what it did, for each level-0 automaton (AC, NAC), along the most probable
rollout.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/beliefs_over_time.py --out beliefs.png
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import gdch  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default=os.path.join(HERE, "..", "..", "scenarios", "lt.json"))
    parser.add_argument("--types", default="0.5,-0.5", help="one type per vehicle")
    parser.add_argument("--out", default="beliefs.png")
    args = parser.parse_args()
    types = [float(x) for x in args.types.split(",")]
    tree = gdch.tree(gdch.load(args.scenario))
    solved = gdch.solve(tree, "l1", types)
    sim = gdch.simulate(tree, "l1", types)
    path = sim.outcomes[sim.most_probable]
    observer, dt_p = 0, tree.scenario.game.dt_p_s
    fig, ax = plt.subplots(figsize=(6, 3.4))
    for k, joint in enumerate(path.nodes):
        belief = solved.find(k, joint).beliefs[observer][0]
        for m, model in enumerate(belief.models):
            consistent = np.array(belief.type_grid)[belief.consistent[m]]
            ax.scatter(np.full(len(consistent), k * dt_p + (m - 0.5) * 0.15), consistent, marker="os"[m],
                       color="C%d" % m, label=model if k == 0 else None)
    ax.set_xlabel("time [s] (decision levels)")
    ax.set_ylabel("consistent type of V%d" % tree.scenario.vehicles[1].id)
    ax.set_title("V%d (l1) about V%d, played: %s" % (tree.scenario.vehicles[0].id, tree.scenario.vehicles[1].id,
                                                     " ".join("V%d %s" % kv for kv in path.maneuvers.items())))
    ax.set_xticks([k * dt_p for k in range(tree.levels)])
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.out, dpi=150)
    print("wrote", args.out)


if __name__ == "__main__":
    main()
