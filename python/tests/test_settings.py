"""The settings reach the host port by value: errors name the argument (StatusError.field), the
variant level is chosen by simd= or TOPOGRID_SIMD as on the command line and reported, and the
version is the project's."""

import json
import re
import subprocess

import numpy as np
import pytest

import topogrid
from conftest import ROOT, cli_path, refusal

LEVELS = ("auto", "plain", "portable", "sse2", "avx2")


def test_errors_name_the_argument_by_its_keyword(house):
    grid = np.zeros((20, 30), np.int8)
    cases = [
        (lambda: topogrid.extract(house, -0.2), "bad_robot_radius", "robot_radius", "robot_radius: negative length"),
        (lambda: topogrid.extract(house, 0.01), "bad_robot_radius", "robot_radius", "robot_radius is under one pixel"),
        (lambda: topogrid.extract(house, 0.2, range=0), "bad_range", "range", "range: r must be positive"),
        (lambda: topogrid.extract(grid, 1, origin=(30, 0)), "origin_outside", "origin", "origin (30, 0) is outside"),
        (lambda: topogrid.extract(grid, 1, origin_world=(0.0, 0.0)), "bad_argument", "origin_world", "origin_world needs"),
        (lambda: topogrid.extract(house, 0.2, median=4), "bad_argument", "median", "median: kernel size"),
        (lambda: topogrid.extract(house, 0.2, keep="some"), "bad_argument", "keep", "keep='some': expected"),
        (lambda: topogrid.extract(house, 0.2, simd="fastest"), "bad_argument", "simd", "simd='fastest': expected"),
        (lambda: topogrid.extract(house, 0.2, workspace="int8"), "zone_too_large", None, "int8 workspace"),
    ]
    for call, status, field, words in cases:
        e = refusal(call)
        assert (e.status, e.field) == (status, field), str(e)
        assert words in str(e), str(e)
        assert "--" not in str(e).split(": ", 1)[1].replace("aws_small_house", ""), str(e)  # no option names


def test_every_level_runs_or_is_refused(house):
    ran = set()
    for level in LEVELS:
        try:
            g = topogrid.extract(house, 0.2, simd=level)
        except topogrid.StatusError as e:
            assert e.status == "bad_argument" and e.field == "simd" and level in str(e)
            continue
        assert g.simd != "auto" and (level == "auto" or g.simd == level)
        assert json.loads(g.to_json())["simd"] == g.simd
        assert len(g.simd_ran) == 3
        ran.add(g.simd)
    assert "plain" in ran  # the specification runs everywhere


def test_the_graph_is_the_same_at_every_level(house):
    plain = json.loads(topogrid.extract(house, 0.2, simd="plain").to_json())
    best = json.loads(topogrid.extract(house, 0.2).to_json())
    assert plain["vertices"] == best["vertices"] and plain["edges"] == best["edges"]


def runs(house, level):
    try:
        topogrid.extract(house, 0.2, simd=level)
        return True
    except topogrid.StatusError:
        return False


def test_the_environment_is_read_when_simd_is_none(house, monkeypatch):
    monkeypatch.delenv("TOPOGRID_SIMD", raising=False)
    monkeypatch.delenv("TOPOGRID_VEDM_BASELINE", raising=False)
    best = topogrid.extract(house, 0.2).simd
    monkeypatch.setenv("TOPOGRID_SIMD", "plain")
    assert topogrid.extract(house, 0.2).simd == "plain"
    assert topogrid.extract(house, 0.2, simd="auto").simd == best  # the argument wins
    monkeypatch.setenv("TOPOGRID_SIMD", "nonsense")
    assert refusal(lambda: topogrid.extract(house, 0.2)).field == "simd"
    monkeypatch.delenv("TOPOGRID_SIMD")
    monkeypatch.setenv("TOPOGRID_VEDM_BASELINE", "1")
    with pytest.warns(DeprecationWarning, match="TOPOGRID_VEDM_BASELINE"):
        g = topogrid.extract(house, 0.2)
    assert g.simd == ("sse2" if runs(house, "sse2") else best)


def test_the_version_is_the_projects():
    found = re.search(r"project\(\s*topogrid\s+VERSION\s+([0-9.]+)", (ROOT / "CMakeLists.txt").read_text())
    assert topogrid.__version__ == found.group(1)
    out = subprocess.run([str(cli_path()), "--version"], capture_output=True, text=True, check=True).stdout
    assert out.strip() == f"topogrid {topogrid.__version__}"
