"""The paper's Table 1 from recorded games: each model's match rate with its 95 % bootstrap
interval, by kind of game (left and right turns), as a pandas table.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/match_table.py GAMES_DIR [--out table.csv]

GAMES_DIR is a folder of gdch extract (or use --recording DIR --format F to extract first).
"""
import argparse

import pandas as pd

import gdch


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("games", nargs="?")
    parser.add_argument("--recording")
    parser.add_argument("--format", default="interaction")
    parser.add_argument("--models", default="ac,nac,maxmax,l1,sspe,mspe,qlk,robust")
    parser.add_argument("--out")
    args = parser.parse_args()
    games = gdch.extract(args.recording, args.format) if args.recording else args.games
    result = gdch.match(games, models=args.models.split(","))
    table = gdch.read_table(result.table_csv())
    wide = table.pivot(index="model", columns="kind", values=["match_rate", "match_rate_ci_low", "match_rate_ci_high", "games"])
    wide = wide.reindex(args.models.split(","))
    pd.set_option("display.width", 120)
    print(wide.round(3).to_string())
    if args.out:
        table.to_csv(args.out, index=False)
        print("wrote", args.out)


if __name__ == "__main__":
    main()
