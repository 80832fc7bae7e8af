"""Sweeps: the tables equal gdch sweep's files byte for byte; shards merge into the whole."""
import os

import pytest

import gdch
from conftest import scenario_path

FILES = ["runs.csv", "runs_vehicles.csv", "state_values.csv", "summary.csv", "summary.json", "states.csv"]


def read(folder, name):
    with open(os.path.join(folder, name), "rb") as f:
        return f.read()


def test_a_sweep_writes_the_cli_files_byte_for_byte(cli, tmp_path):
    cli_out, py_out = tmp_path / "cli", tmp_path / "py"
    code, _, err = cli("sweep", scenario_path("pp"), scenario_path("mbi"), "--models", "ac,l1,qlk:lambda=0.5",
                       "--speeds", "6:14:3", "--threads", "2", "--out", cli_out)
    assert code == 0, err
    r = gdch.sweep([scenario_path("pp"), scenario_path("mbi")], models=["ac", "l1", "qlk:lambda=0.5"],
                   speeds=(6, 14, 3), threads=2, out=py_out)
    for name in FILES:
        assert read(py_out, name) == read(cli_out, name), name
    assert r.runs_csv().encode() == read(cli_out, "runs.csv")
    assert r.summary_csv().encode() == read(cli_out, "summary.csv")
    # (pp: its one speed axis at 3 speeds; mbi: both of its speed axes, 3 x 3) x 25 type
    # combinations x 3 models
    assert len(r) == (3 + 9) * 25 * 3 and not r.interrupted


def test_tables_read_into_pandas_one_value_per_cell():
    pandas = pytest.importorskip("pandas")
    r = gdch.sweep(scenario_path("pp"), models=["ac"], types=[0, 0])
    runs = gdch.read_table(r.runs_csv())
    assert isinstance(runs, pandas.DataFrame)
    assert r.runs.equals(runs) and r.summary.shape[0] == 1 and len(r.states) == 5
    assert list(runs.columns) == ["run", "scenario", "state", "population", "mode", "outcomes", "success", "crash",
                                  "expected_min_gap_m", "min_gap_m", "avoidable", "best_min_gap_m"]
    assert len(runs) == 5 and runs["success"].dtype.kind == "f" and (runs["population"] == "ac").all()
    vehicles = gdch.read_table(r.vehicles_csv())
    assert len(vehicles) == 2 * len(runs)
    assert set(vehicles["vehicle"]) == {1, 2}


def test_shards_merge_into_the_unsharded_sweep(tmp_path):
    whole = gdch.sweep(scenario_path("pp"), models=["ac", "nac"], types=[0.5, 0.5], out=tmp_path / "whole")
    for k in (1, 2, 3):
        gdch.sweep(scenario_path("pp"), models=["ac", "nac"], types=[0.5, 0.5], shard=(k, 3), out=tmp_path / str(k))
    merged = gdch.merge([tmp_path / "1", tmp_path / "2", tmp_path / "3"], out=tmp_path / "merged")
    assert merged.runs_csv() == whole.runs_csv()
    for name in FILES:
        assert read(tmp_path / "merged", name) == read(tmp_path / "whole", name), name
    with pytest.raises(ValueError, match="appears twice"):
        gdch.merge([tmp_path / "1", tmp_path / "1"])
    with pytest.raises(ValueError, match="runs.csv"):
        gdch.merge([tmp_path / "nowhere"])


def test_wrong_sweep_arguments_raise_value_error():
    with pytest.raises(ValueError, match='models: unknown model "nope"'):
        gdch.sweep(scenario_path("pp"), models=["nope"])
    with pytest.raises(ValueError, match="types: pp has 2 vehicles, got 3 types"):
        gdch.sweep(scenario_path("pp"), types=[0, 0, 0])
    with pytest.raises(ValueError, match="shard"):
        gdch.sweep(scenario_path("pp"), shard=(4, 3))
    with pytest.raises(ValueError, match="population"):
        gdch.sweep(scenario_path("pp"), population="everyone")


def test_trajectories_of_a_sweep_equal_the_cli_file(cli, tmp_path):
    code, _, err = cli("sweep", scenario_path("pp"), "--models", "ac,qlk", "--types", "0,0.5", "--trajectories",
                       "--out", tmp_path / "cli")
    assert code == 0, err
    r = gdch.sweep(scenario_path("pp"), models=["ac", "qlk"], types=[0, 0.5], trajectories=True, out=tmp_path / "py")
    assert (tmp_path / "py" / "trajectories.csv").read_bytes() == (tmp_path / "cli" / "trajectories.csv").read_bytes()
    table = gdch.read_table(r.trajectories_csv())
    assert list(table.columns) == ["run", "outcome", "weight", "vehicle", "t_s", "x_m", "y_m", "heading_rad", "speed_mps"]
    assert set(table["run"]) == set(range(len(r)))
    assert gdch.sweep(scenario_path("pp"), models=["ac"], types=[0, 0]).trajectories_csv().count("\n") == 1
