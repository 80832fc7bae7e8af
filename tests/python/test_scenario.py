"""Scenarios: loading from files, dicts and text, editing, checking, errors in the CLI's words."""
import json
import os

import pytest

import gdch
from conftest import scenario_path


def test_version_and_models():
    assert gdch.__version__ == ".".join(map(str, gdch.version_info))
    assert set(gdch.models()) == {"maxmax", "maxmin", "ac", "nac", "impatient", "l1", "qlk", "spne", "sspe", "mspe", "robust"}
    assert os.path.isfile(os.path.join(gdch.assets_dir(), "palette.txt"))


def test_load_from_a_path_a_dict_and_text_gives_the_same_scenario():
    s = gdch.load(scenario_path("lt"))
    d = json.load(open(scenario_path("lt")))
    assert gdch.load(d).to_json() == s.to_json()
    assert gdch.load(json.dumps(d)).to_json() == s.to_json()
    assert gdch.to_dict(s)["name"] == "lt"
    assert [v.id for v in s.vehicles] == [v["id"] for v in d["vehicles"]]
    assert s.game.type_grid == d["game"]["type_grid"]


def test_fields_are_editable_in_place_and_by_pointer():
    s = gdch.load(scenario_path("lt"))
    s.vehicles[1].speed_mps = 9.5
    s.vehicles[0].gamma = 0.5
    s.vehicles[0].options = {"level": 2}
    s.game.dt_h_s = 4.0
    s.set("/vehicles/0/s0_m", 12.0)
    assert s.get("/vehicles/1/speed_mps") == 9.5
    assert s.vehicles[0].s0_m == 12.0
    saved = gdch.to_dict(s)
    assert saved["vehicles"][1]["speed_mps"] == 9.5
    assert saved["vehicles"][0]["options"] == {"level": 2}
    assert saved["game"]["dt_h_s"] == 4.0
    gdch.validate(s)
    assert gdch.tree(s).levels == 2  # 4 s horizon / 2 s period
    copy = s.copy()
    copy.vehicles[0].speed_mps = 1.0
    assert s.vehicles[0].speed_mps != 1.0


def test_save_writes_what_load_reads(tmp_path):
    s = gdch.load(scenario_path("ic"))
    out = tmp_path / "ic.json"
    s.save(str(out))
    assert gdch.load(str(out)).to_json() == s.to_json()


def test_bad_input_raises_value_error_with_the_cli_message(cli, tmp_path):
    d = json.load(open(scenario_path("lt")))
    d["vehicles"][0]["gamma"] = 3
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(d))
    code, _, err = cli("validate", bad)
    assert code == 2
    with pytest.raises(ValueError) as e:
        gdch.load(str(bad))
    assert str(e.value) in err  # the CLI prints "gdch validate: " before the same text
    assert str(e.value).startswith(str(bad) + ": /vehicles/0/gamma")
    with pytest.raises(ValueError, match=r"^<dict>: /vehicles/0/gamma"):
        gdch.load(d)
    with pytest.raises(ValueError, match="line 1"):
        gdch.load("{not json")
    with pytest.raises(ValueError, match="no such file|cannot"):
        gdch.load(str(tmp_path / "missing.json"))
    with pytest.raises(TypeError):
        gdch.load(42)


def test_an_edit_that_breaks_the_scenario_is_refused_where_it_is_used():
    s = gdch.load(scenario_path("lt"))
    s.vehicles[0].path = "nowhere"
    with pytest.raises(ValueError, match=r"^scenario: /vehicles/0/path"):
        gdch.validate(s)
    with pytest.raises(ValueError, match=r"^lt-edited: /vehicles/0/path"):
        gdch.tree(s, source="lt-edited")
    with pytest.raises(ValueError, match=r"expected \[0, 60\]"):
        s.set("/vehicles/0/speed_mps", -5)
    with pytest.raises(ValueError, match="/vehicles/0/colour"):
        s.get("/vehicles/0/colour")


def test_settable_fields_are_listed():
    assert "speed_mps" in gdch.settable_vehicle_fields()
    assert "discount" in gdch.settable_game_fields()
