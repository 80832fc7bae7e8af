"""Figures: the bytes gdch render writes for the same arguments, PNG decoded to its size."""
import struct

import pytest

import gdch
from conftest import scenario_path


def png_size(data):
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return struct.unpack(">II", data[16:24])


def test_svg_equals_the_cli_file(cli, tmp_path):
    t = gdch.tree(gdch.load(scenario_path("ic")))
    for args, kwargs in [([], {}), (["--model", "robust", "--types", "0.5,0,-0.5"], {"model": "robust", "types": [0.5, 0, -0.5]}),
                         (["--level", "1", "--node", "3", "--fit", "road"], {"level": 1, "node": 3, "fit": "road"}),
                         (["--preset", "publication"], {"publication": True})]:
        out = tmp_path / "f.svg"
        code, _, err = cli("render", scenario_path("ic"), *args, "--out", out)
        assert code == 0, err
        assert gdch.render(t, format="svg", **kwargs) == out.read_bytes(), args


def test_png_is_a_png_of_the_asked_size(cli, tmp_path):
    data = gdch.render(scenario_path("lt"), format="png", width=640, height=480)
    assert png_size(data) == (640, 480)
    out = tmp_path / "f.png"
    assert cli("render", scenario_path("lt"), "--size", "640x480", "--out", out)[0] == 0
    assert data == out.read_bytes()
    assert png_size(gdch.render(scenario_path("lt"), publication=True)) == (1004, 753)


def test_a_palette_file_recolours_and_a_broken_one_is_refused(tmp_path):
    magenta = tmp_path / "magenta.txt"
    magenta.write_text("wait = #ff00ff\nproceed = #ff00ff\n")
    svg = gdch.render(scenario_path("lt"), format="svg", palette=magenta)
    assert b'stroke="rgb(255,0,255)"' in svg and b'stroke="rgb(214,96,0)"' not in svg
    broken = tmp_path / "broken.txt"
    broken.write_text("lane = #ffffff\n")
    with pytest.raises(ValueError, match=str(broken) + ':1: unknown name "lane"'):
        gdch.render(scenario_path("lt"), palette=broken)


def test_wrong_figure_arguments_raise_value_error():
    t = gdch.tree(gdch.load(scenario_path("lt")))
    with pytest.raises(ValueError, match="format"):
        gdch.render(t, format="gif")
    with pytest.raises(ValueError, match="level: expected 0 to 2"):
        gdch.render(t, level=3)
    with pytest.raises(ValueError, match="node: level 1 has nodes 0 to 63"):
        gdch.render(t, level=1, node=64)
    with pytest.raises(ValueError, match="fit"):
        gdch.render(t, fit="all")
    with pytest.raises(ValueError, match="size"):
        gdch.render(t, width=4)
    with pytest.raises(ValueError, match="width_cm"):
        gdch.render(t, publication=True, width_cm=0.1)


def test_a_broken_assets_palette_warns_and_draws_in_the_built_in_colours(tmp_path):
    import os
    import subprocess
    import sys
    (tmp_path / "palette.txt").write_text("wiat = #ff00ff\n")
    script = ("import warnings, gdch\n"
              "with warnings.catch_warnings(record=True) as w:\n"
              "    warnings.simplefilter('always')\n"
              f"    svg = gdch.render({scenario_path('lt')!r}, format='svg')\n"
              "print(w[0].category.__name__, w[0].message)\n"
              "print(b'stroke=\"rgb(214,96,0)\"' in svg)\n")
    env = dict(os.environ, GDCH_ASSETS_DIR=str(tmp_path))
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=env).stdout
    assert out.splitlines()[0].startswith("RuntimeWarning " + str(tmp_path / "palette.txt") + ":1: unknown name")
    assert out.splitlines()[1] == "True"
