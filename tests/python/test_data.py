"""Recorded traffic: games extracted from a synthetic recording (gdch synth) and matched, as the CLI does."""
import os

import pytest

import gdch


@pytest.fixture(scope="module")
def recording(tmp_path_factory, request):
    from conftest import CLI
    import subprocess

    out = tmp_path_factory.mktemp("synth")
    subprocess.run([CLI, "synth", "--format", "interaction", "--games", "12", "--seed", "2", "--models", "ac,nac",
                    "--out", str(out / "rec")], check=True, capture_output=True)
    subprocess.run([CLI, "extract", str(out / "rec"), "--format", "interaction", "--out", str(out / "games")],
                   check=True, capture_output=True)
    return out


def test_extract_finds_the_games_the_cli_writes(recording):
    games = gdch.extract(recording / "rec", "interaction")
    files = sorted(os.listdir(recording / "games" / "games"))
    assert len(games) == len(files) == 12
    assert all(g.observed and len(g.vehicles) == 2 for g in games)
    loaded = gdch.load_games(str(recording / "games"))
    assert {g.name for g in loaded} == {f[:-5] for f in files}  # named by their files
    # the same games as the CLI's files, but for the name
    by_source = {g.source: g for g in loaded}
    assert set(by_source) == {g.source for g in games}
    for g in games:
        same = by_source[g.source].copy()
        same.name = g.name
        assert same.to_json() == g.to_json()


def test_match_writes_the_cli_files_byte_for_byte(cli, recording, tmp_path):
    code, _, err = cli("match", recording / "games", "--models", "ac,nac,l1", "--out", tmp_path / "cli")
    assert code == 0, err
    r = gdch.match(str(recording / "games"), models=["ac", "nac", "l1"])
    r.write(str(tmp_path / "py"))
    for name in ["match.csv", "match.json", "match.md", "games.csv"]:
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name
    assert len(r) == 12 and r.errors == [] and not r.interrupted
    table = gdch.read_table(r.table_csv())
    assert set(table["model"]) == {"ac", "nac", "l1"}
    # the drivers are AC and NAC: each game is matched by one of them
    assert r.markdown() == (tmp_path / "cli" / "match.md").read_text()


def test_match_of_games_in_memory_and_wrong_options(recording):
    games = gdch.extract(recording / "rec", "interaction")
    r = gdch.match(games, models=["ac"], counting="decision", ambiguous="strict")
    assert len(r) == len(games)
    assert len(gdch.match(games, models=["ac"], one_game_per_vehicle=True)) <= len(games)
    with pytest.raises(ValueError, match="counting"):
        gdch.match(games, counting="often")
    with pytest.raises(ValueError, match='format: expected "ind", "interaction", "ngsim" or "commonroad"'):
        gdch.extract(recording / "rec", "highd")
    with pytest.raises(ValueError, match="no such file or folder"):
        gdch.load_games(str(recording / "nowhere"))
    with pytest.raises(ValueError, match="no games"):
        gdch.match([])


def test_commonroad_recordings_read_as_a_dataset(root):
    # the two shipped CommonRoad scenarios (4 and 6 s of NGSIM traffic) hold no game
    assert gdch.extract(os.path.join(root, "tests", "data", "commonroad"), "commonroad") == []
    broken = os.path.join(root, "tests", "data", "commonroad", "README.md")
    with pytest.raises(ValueError, match="not a CommonRoad file|malformed XML"):
        gdch.extract(broken, "commonroad")


def test_estimate_writes_the_cli_files_byte_for_byte(cli, recording, tmp_path):
    code, _, err = cli("estimate", recording / "games", "--models", "ac,nac,impatient", "--bootstrap", "30",
                       "--out", tmp_path / "cli")
    assert code == 0, err
    r = gdch.estimate(str(recording / "games"), models=["ac", "nac", "impatient"], bootstrap=30)
    r.write(str(tmp_path / "py"))
    for name in ["estimate.json", "weights.csv", "model_weights.csv", "cells.csv", "posterior.csv", "fits.csv",
                 "match.csv", "match.json", "games.csv"]:
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name
    assert len(r) == 12 and r.errors == [] and not r.interrupted
    assert r.models == ["ac", "nac", "impatient:patience=1", "impatient:patience=2"]
    # the drivers are AC and NAC: their two models hold (nearly) all the weight
    weights = gdch.read_table(r.model_weights_csv())
    held = {m: float(w) for m, w in zip(weights["model"], weights["weight"])}
    assert held["ac"] + held["nac"] > 0.8, held
    assert abs(sum(held.values()) - 1) < 1e-9
    assert r.tremble >= 0 and r.log_likelihood < 0


def test_estimate_wrong_options(recording):
    games = gdch.extract(recording / "rec", "interaction")
    with pytest.raises(ValueError, match="roles"):
        gdch.estimate(games, models=["ac"], roles="each")
    with pytest.raises(ValueError, match="tremble"):
        gdch.estimate(games, models=["ac"], tremble="often")
    with pytest.raises(ValueError, match="unknown model"):
        gdch.estimate(games, models=["lk9"])
    with pytest.raises(ValueError, match="no games"):
        gdch.estimate([])
    r = gdch.estimate(games, models=["ac", "nac"], roles="separate", tremble=0.05, bootstrap=0)
    assert set(gdch.read_table(r.weights_csv())["role"]) == {"turner", "other"}
    assert r.tremble == 0.05
