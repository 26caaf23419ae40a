"""Step 10's rules from Python: leaves= (the dead-end rule) and merge= (degree-2 chains), as the
command line's --leaves and --merge / --no-merge (docs/graph.md, "Dead ends" and "Merging")."""

import collections
import json

import pytest

import topogrid
from conftest import MAPS, ROBOT_RADIUS_M


@pytest.fixture(scope="module")
def house():
    return topogrid.load_map(MAPS / "aws_small_house.yaml")


@pytest.fixture(scope="module")
def runs(house):
    return {
        (leaves, merge): topogrid.extract(house, ROBOT_RADIUS_M, leaves=leaves, merge=merge)
        for leaves in ("robot", "paper")
        for merge in (False, True)
    }


def degrees(g):
    return collections.Counter(g.vertices.degree.tolist())


def test_the_defaults_are_the_command_lines(house, runs, cli):
    default = topogrid.extract(house, ROBOT_RADIUS_M)
    assert default.params["leaves"] == "robot" and default.params["merge"] is True
    assert default.to_json() == runs["robot", True].to_json()
    assert default.to_json() == cli.json_text(str(MAPS / "aws_small_house.yaml"), "--robot-radius", str(ROBOT_RADIUS_M))
    # leaves="paper" alone does not merge: the paper's graph.
    paper = topogrid.extract(house, ROBOT_RADIUS_M, leaves="paper")
    assert paper.params["leaves"] == "paper" and paper.params["merge"] is False
    assert paper.to_json() == runs["paper", False].to_json()
    params = json.loads(paper.to_json())["params"]
    assert params["leaves"] == "paper" and params["merge"] is False


def test_the_robot_rule_drops_dead_ends_only(runs):
    robot, paper = runs["robot", False], runs["paper", False]
    assert paper.counts["pruned_leaves"] == 0 and paper.counts["dropped_fragments"] == 0
    assert robot.counts["pruned_leaves"] > 0
    assert degrees(robot)[1] < degrees(paper)[1]
    assert len(robot.vertices) < len(paper.vertices) and len(robot.edges) < len(paper.edges)
    # Only dead ends go, so the cycles stay (docs/graph.md).
    assert robot.counts["cycles"] == paper.counts["cycles"] > 0
    # The pools are sized by the run before step 10 dropped anything; in robot mode that run also
    # holds the passages joined before step 6 (docs/graph.md), which the paper's never has.
    assert paper.counts["joined_passages"] == 0
    if robot.counts["joined_passages"] == 0:
        assert robot.counts["vertices_used"] == paper.counts["vertices_used"]
    assert paper.counts["vertices_used"] >= len(paper.vertices)
    for g in runs.values():
        assert g.counts["vertices_used"] >= g.counts["vertices"] == len(g.vertices)
        assert g.counts["edges_used"] >= g.counts["edges"] == len(g.edges)
        assert g.counts["pixels_used"] >= g.counts["pixels"] == len(g.edges.pixel_coords)


@pytest.mark.parametrize("leaves", ["robot", "paper"])
def test_merging_removes_degree_2_vertices_and_nothing_else(runs, leaves):
    kept, merged = runs[leaves, False], runs[leaves, True]
    n = merged.counts["merged_vertices"]
    assert kept.counts["merged_vertices"] == 0 and n > 0
    assert len(kept.vertices) - len(merged.vertices) == n == len(kept.edges) - len(merged.edges)
    assert degrees(kept)[2] - degrees(merged)[2] == n
    # The places (vertices of any other degree) are the same, and so are the cycles.
    def places(g):
        v = g.vertices
        return sorted((x, y, d) for x, y, d in zip(v.x.tolist(), v.y.tolist(), v.degree.tolist()) if d != 2)

    assert places(kept) == places(merged)
    assert kept.counts["cycles"] == merged.counts["cycles"]
