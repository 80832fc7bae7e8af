"""The examples in examples/python run and make what they say; the Dask sweep equals an
unsharded gdch sweep byte for byte."""
import os
import subprocess
import sys

import pytest

from conftest import CLI, ROOT, scenario_path

EXAMPLES = os.path.join(ROOT, "examples", "python")
FILES = ["runs.csv", "runs_vehicles.csv", "state_values.csv", "summary.csv", "summary.json", "states.csv"]


def run(script, *args):
    env = dict(os.environ, MPLBACKEND="Agg")
    p = subprocess.run([sys.executable, os.path.join(EXAMPLES, script), *map(str, args)], capture_output=True,
                       text=True, env=env, timeout=300)
    assert p.returncode == 0, p.stderr
    return p.stdout


def is_png(path):
    with open(path, "rb") as f:
        return f.read(8) == b"\x89PNG\r\n\x1a\n"


def test_fig4_from_a_sweep(tmp_path):
    out = run("fig4_sweep.py", "--quick", "--out", tmp_path / "fig4.png")
    assert "wrote" in out and is_png(tmp_path / "fig4.png")


def test_beliefs_over_time(tmp_path):
    run("beliefs_over_time.py", "--out", tmp_path / "beliefs.png")
    assert is_png(tmp_path / "beliefs.png")


def test_match_table_with_pandas(tmp_path):
    subprocess.run([CLI, "synth", "--format", "ngsim", "--games", "8", "--seed", "4", "--models", "ac",
                    "--out", str(tmp_path / "rec")], check=True, capture_output=True)
    out = run("match_table.py", "--recording", tmp_path / "rec", "--format", "ngsim", "--models", "ac,nac",
              "--out", tmp_path / "table.csv")
    assert "match_rate" in out
    rows = (tmp_path / "table.csv").read_text().splitlines()
    assert rows[0].startswith("model,kind,games,score,match_rate")
    # the drivers are AC: it matches every game, NAC fewer
    ac = [r.split(",") for r in rows[1:] if r.startswith("ac,")]
    assert ac and all(float(r[4]) == 1.0 for r in ac)


def test_a_dask_sweep_on_a_local_cluster_equals_the_unsharded_run(cli, tmp_path):
    pytest.importorskip("dask.distributed")
    run("dask_sweep.py", scenario_path("pp"), scenario_path("mbi"), "--models", "ac,l1", "--shards", "5",
        "--workers", "2", "--work", tmp_path / "work", "--out", tmp_path / "merged")
    code, _, err = cli("sweep", scenario_path("pp"), scenario_path("mbi"), "--models", "ac,l1", "--out", tmp_path / "whole")
    assert code == 0, err
    for name in FILES:
        assert (tmp_path / "merged" / name).read_bytes() == (tmp_path / "whole" / name).read_bytes(), name
    assert sorted(os.listdir(tmp_path / "work")) == ["shard-%d" % k for k in range(1, 6)]
