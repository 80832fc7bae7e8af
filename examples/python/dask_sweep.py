"""A sweep across a Dask cluster: the sweep's units split into shards, each shard a task that
runs gdch.sweep on a worker and writes its folder, the folders merged as gdch merge does. The
merged files equal an unsharded run's byte for byte.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/dask_sweep.py --out merged/ \\
        [--scheduler tcp://host:8786] [--shards 8] [SCENARIO.json ...]

Without --scheduler it starts a LocalCluster of --workers single-threaded worker processes.
On a real cluster every worker needs gdch importable (the same PYTHONPATH) and the shard
folders on storage that the client can read (--work).
"""
import argparse
import os
import tempfile

from dask.distributed import Client, LocalCluster

import gdch

HERE = os.path.dirname(os.path.abspath(__file__))


def run_shard(scenarios, models, k, n, folder):
    # on a worker: this shard's rows, written to its own folder
    gdch.sweep(scenarios, models=models, shard=(k, n), threads=1, out=folder)
    return folder


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenarios", nargs="*", default=[os.path.join(HERE, "..", "..", "scenarios", "pp.json")])
    parser.add_argument("--models", default="l1,sspe,mspe,qlk,robust")
    parser.add_argument("--shards", type=int, default=4)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--scheduler", help="address of a running scheduler (default: a LocalCluster)")
    parser.add_argument("--work", help="folder for the shards' folders (default: a temporary one)")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    scenarios = [os.path.abspath(s) for s in args.scenarios]
    models = args.models.split(",")
    cluster = None if args.scheduler else LocalCluster(n_workers=args.workers, threads_per_worker=1,
                                                       processes=True, dashboard_address=None)
    with Client(args.scheduler or cluster) as client, tempfile.TemporaryDirectory() as tmp:
        work = args.work or tmp
        futures = [client.submit(run_shard, scenarios, models, k, args.shards, os.path.join(work, "shard-%d" % k),
                                 pure=False) for k in range(1, args.shards + 1)]
        folders = client.gather(futures)
        merged = gdch.merge(folders, out=args.out)
    if cluster is not None:
        cluster.close()
    print("merged %d rows from %d shards into %s" % (len(merged), args.shards, args.out))


if __name__ == "__main__":
    main()
