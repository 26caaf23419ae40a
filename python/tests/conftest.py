"""Shared fixtures: the bundled maps and the command line the package is compared with.

TOPOGRID_CLI names the `topogrid` binary (tests/run-tests.sh sets it to the python preset's
build); without it, build/python/bin/topogrid, then build/host/bin/topogrid are tried.
"""

import json
import os
import pathlib
import subprocess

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


def graph_lists(text: str) -> dict:
    """The "vertices" and "edges" lists of a graph JSON, re-serialised for exact comparison."""
    doc = json.loads(text)
    return {key: json.dumps(doc[key]) for key in ("vertices", "edges")}
