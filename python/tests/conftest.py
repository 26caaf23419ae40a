"""Shared fixtures: the bundled maps and the command line the package is compared with.

TOPOGRID_CLI names the `topogrid` binary (tests/run-tests.sh sets it to the python preset's
build); without it, build/python/bin/topogrid, then build/host/bin/topogrid are tried.
"""

import json
import math
import os
import pathlib
import subprocess

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
MAPS = ROOT / "tests" / "data" / "maps"
YAML_MAPS = sorted(MAPS.glob("*.yaml"))
ROBOT_RADIUS_M = 0.2  # the README's demo robot


def cli_path() -> pathlib.Path:
    env = os.environ.get("TOPOGRID_CLI")
    candidates = [pathlib.Path(env)] if env else [ROOT / "build/python/bin/topogrid", ROOT / "build/host/bin/topogrid"]
    for c in candidates:
        if c.is_file():
            return c
    pytest.fail(f"no topogrid command line binary (tried {', '.join(map(str, candidates))}); set TOPOGRID_CLI")


class Cli:
    """Runs `topogrid` with its outputs in a temporary folder (never a device)."""

    def __init__(self, folder: pathlib.Path) -> None:
        self.binary = cli_path()
        self.folder = folder
        self.runs = 0

    def run(self, *args: str, outputs=("json",)) -> dict:
        self.runs += 1
        files = {kind: self.folder / f"run{self.runs}.{kind}" for kind in outputs}
        flags = {"json": "--json", "vedm": "--dump-vedm", "nodelink": "--nodelink"}
        cmd = [str(self.binary), *args]
        for kind, path in files.items():
            cmd += [flags[kind], str(path)]
        done = subprocess.run(cmd, capture_output=True, text=True)
        assert done.returncode == 0, f"{' '.join(cmd)}: {done.stderr}"
        return {kind: path.read_bytes() for kind, path in files.items()}

    def json_text(self, *args: str) -> str:
        return self.run(*args)["json"].decode()


@pytest.fixture
def cli(tmp_path):
    return Cli(tmp_path)


@pytest.fixture(scope="module")
def house():
    import topogrid

    return topogrid.load_map(MAPS / "aws_small_house.yaml")


def refusal(call):
    """The StatusError `call()` raises (a ValueError whose message starts with its status)."""
    import topogrid

    with pytest.raises(topogrid.StatusError) as e:
        call()
    assert isinstance(e.value, ValueError)
    assert str(e.value).startswith(e.value.status + ": ")
    return e.value


def graph_lists(text: str) -> dict:
    """The "vertices" and "edges" lists of a graph JSON, re-serialised for exact comparison."""
    doc = json.loads(text)
    return {key: json.dumps(doc[key]) for key in ("vertices", "edges")}


# The rounding of the graph outputs (README, "Outputs"; the JSON, node-link and GraphML print the
# same digits): pixel positions and lengths are multiples of 1/16 px and print exactly (4
# decimals), clearances (square roots) to 0.01 px, metres to the decimals that resolve 1/16 px.
# The package's arrays keep full precision; rounding them this way gives the files' numbers.
Q4_DECIMALS = 4
ROOT_DECIMALS = 2


def metre_decimals(resolution: float) -> int:
    """Decimals that resolve 1/16 px in metres: 3 at 0.05 m/px, 2 at 1 m/px."""
    return min(12, max(0, math.ceil(-math.log10(resolution / 16.0) - 1e-9)))


def output_decimals(name: str, resolution) -> "int | None":
    """The decimals an output prints attribute `name` with; None: printed exactly (integers, the
    map's own numbers, pixel polylines)."""
    metres = name.endswith("_m") or name in ("wx", "wy", "wavefront_origin_wx", "wavefront_origin_wy")
    if name == "weight":
        metres = resolution is not None
    if metres:
        return metre_decimals(resolution)
    if name in ("clearance_px", "min_clearance_px"):
        return ROOT_DECIMALS
    if name in ("x", "y", "length_px", "weight"):
        return Q4_DECIMALS
    if name == "robot_radius_px":
        return 1
    return None


def assert_rounds_to(ours, theirs, decimals, what=""):
    """`ours` (a number, an array or nested lists, full precision) printed with `decimals` reads
    back as the output's `theirs`; exactly equal when decimals is None."""
    if isinstance(ours, np.ndarray):
        ours = ours.tolist()
    if isinstance(ours, (list, tuple)):
        assert isinstance(theirs, (list, tuple)) and len(ours) == len(theirs), what
        for o, t in zip(ours, theirs):
            assert_rounds_to(o, t, decimals, what)
        return
    if decimals is None or isinstance(ours, (bool, int)) or isinstance(ours, str) or ours is None:
        assert ours == theirs, f"{what}: {ours!r} != {theirs!r}"
        return
    assert float(f"{ours:.{decimals}f}") == theirs, f"{what}: {ours!r} to {decimals} decimals != {theirs!r}"
