"""The GIL is released while the pipeline runs: two threads' pipelines overlap in time.

Each run records when its C++ pipeline started and ended (steady clock, inside the released
section). Were the GIL held, two pipelines could never overlap; released, two threads that
start together do. Scheduling on a loaded machine may delay one thread, so a few tries are
allowed; no timing ratio is asserted.
"""

import threading

import numpy as np

import topogrid
from conftest import MAPS


def overlapping_runs(grid_or_map, radius):
    barrier = threading.Barrier(2)
    graphs = [None, None]

    def work(k):
        barrier.wait()
        graphs[k] = topogrid.extract(grid_or_map, radius)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    (s0, e0), (s1, e1) = graphs[0]._interval_ns, graphs[1]._interval_ns
    assert s0 < e0 and s1 < e1
    return graphs, s0 < e1 and s1 < e0


def test_two_threads_run_the_pipeline_at_once():
    m = topogrid.load_map(MAPS / "willow_garage.yaml")
    for _ in range(5):
        graphs, overlap = overlapping_runs(m, 0.2)
        assert graphs[0].to_json() == graphs[1].to_json()
        if overlap:
            return
    raise AssertionError("the two pipelines never overlapped in 5 tries: is the GIL held?")


def test_threads_on_different_arrays_get_their_own_graphs():
    m = topogrid.load_map(MAPS / "aws_small_house.yaml")
    a, b = m.cells.copy(), np.ascontiguousarray(m.cells[::-1])
    out = {}

    def work(name, grid):
        out[name] = topogrid.extract(grid, 4).to_json()

    threads = [threading.Thread(target=work, args=("a", a)), threading.Thread(target=work, args=("b", b))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert out["a"] == topogrid.extract(a, 4).to_json()
    assert out["b"] == topogrid.extract(b, 4).to_json()
