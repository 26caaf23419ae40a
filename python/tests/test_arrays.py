"""How arrays are read: int8 C-contiguous in place, the rest converted (or refused)."""

import json

import numpy as np
import pytest

import topogrid
from conftest import MAPS, graph_lists


@pytest.fixture(scope="module")
def house():
    return topogrid.load_map(MAPS / "aws_small_house.yaml")


def test_map_cells_are_a_read_only_view_of_the_maps_memory(house):
    cells = house.cells
    assert cells.dtype == np.int8 and cells.shape == (house.height, house.width)
    assert not cells.flags.writeable and not cells.flags.owndata
    assert house.cells.ctypes.data == cells.ctypes.data  # the same memory every time
    with pytest.raises(ValueError):
        cells[0, 0] = 0


def test_a_map_is_read_in_place(house):
    g = topogrid.extract(house, 0.2)
    assert g._grid_address == house.cells.ctypes.data


def test_a_contiguous_int8_array_is_read_in_place(house):
    grid = house.cells.copy()
    g = topogrid.extract(grid, 4, copy=False, resolution=house.resolution, map_origin=house.origin, px=True)
    assert g._grid_address == grid.ctypes.data
    assert graph_lists(g.to_json()) == graph_lists(topogrid.extract(house, 4, px=True).to_json())


def test_a_non_contiguous_int8_array_is_copied_or_refused(house):
    fortran = np.asfortranarray(house.cells)
    g = topogrid.extract(fortran, 4)
    assert g._grid_address != fortran.ctypes.data
    assert graph_lists(g.to_json()) == graph_lists(topogrid.extract(house.cells.copy(), 4).to_json())
    with pytest.raises(ValueError, match="copy=False"):
        topogrid.extract(fortran, 4, copy=False)
    crop = house.cells[100:400, 50:450]  # rows are strided: not contiguous
    g = topogrid.extract(crop, 4, origin=(200, 150))
    assert graph_lists(g.to_json()) == graph_lists(topogrid.extract(crop.copy(), 4, origin=(200, 150)).to_json())
    with pytest.raises(ValueError, match="copy=False"):
        topogrid.extract(crop, 4, copy=False)


def test_a_bool_mask_is_free_space(house):
    free = house.cells == 0  # True = free, as skeletonize's foreground
    g = topogrid.extract(free, 4)
    as_occupancy = np.where(free, 0, 100).astype(np.int8)
    assert graph_lists(g.to_json()) == graph_lists(topogrid.extract(as_occupancy, 4).to_json())
    with pytest.raises(ValueError, match="copy=False"):
        topogrid.extract(free, 4, copy=False)


def test_a_grey_image_follows_the_plain_pgm_thresholds(tmp_path, cli):
    # A uint8 array is read as the command line reads a plain PGM: occ = 1 - v/255, occupied
    # above 0.65, free below 0.196, unknown between (ROS's 205); and a plain image's defaults
    # (README, "Defaults by input kind"): unknown cells free, range min(w, h).
    row = np.array([[0, 89, 90, 205, 206, 255]], dtype=np.uint8)
    assert topogrid._core.grey_to_occupancy(row)[0].tolist() == [100, 100, -1, -1, 0, 0]
    grey = np.full((60, 60), 255, np.uint8)
    grey[0, :] = grey[-1, :] = 0
    grey[:, 0] = grey[:, -1] = 89  # still a wall
    grey[25:35, 25:35] = 90  # an unknown pillar
    grey[50, 10:20] = 205  # an unknown wall piece
    grey[5:55, 45] = 206  # free
    pgm = tmp_path / "room.pgm"
    pgm.write_bytes(b"P5\n60 60\n255\n" + grey.tobytes())  # written here, not by topogrid
    assert np.array_equal(topogrid.load_map(pgm).cells, topogrid._core.grey_to_occupancy(grey))

    def without_file(text):
        doc = json.loads(text)
        del doc["map"]["file"]
        return doc

    cycles = {}
    for unknown in (None, "occupied"):
        flags = ["--unknown", unknown] if unknown else []
        g = topogrid.extract(grey, 2, origin=(10, 10), unknown=unknown)
        doc = without_file(g.to_json())
        assert doc == without_file(cli.json_text(str(pgm), "--robot-radius", "2", "--origin", "10,10", *flags))
        assert doc["params"]["unknown"] == (unknown or "free") and doc["params"]["range_px"] == 60
        assert ("unknown" in doc["defaults"]) == (unknown is None) and "range" in doc["defaults"]
        assert list(g.defaults) == doc["defaults"]
        cycles[unknown] = g.counts["cycles"]
    # Free, the unknown cells leave one room; occupied, the pillar and the wall piece are obstacles.
    assert cycles == {None: 0, "occupied": 2}


def test_other_integer_arrays_are_converted_when_they_hold_occupancy_values(house):
    wide = house.cells.astype(np.int64)
    g = topogrid.extract(wide, 4)
    assert graph_lists(g.to_json()) == graph_lists(topogrid.extract(house.cells.copy(), 4).to_json())
    wide[3, 3] = 101
    with pytest.raises(topogrid.StatusError) as e:
        topogrid.extract(wide, 4)
    assert e.value.status == "bad_argument"
    with pytest.raises(ValueError, match="copy=False"):
        topogrid.extract(house.cells.astype(np.int16), 4, copy=False)


def test_floats_and_other_shapes_are_refused(house):
    with pytest.raises(TypeError):
        topogrid.extract(house.cells.astype(np.float32), 4)
    for bad in (np.zeros((3, 3, 2), np.int8), np.zeros(9, np.int8), np.zeros((0, 5), np.int8)):
        with pytest.raises(topogrid.StatusError) as e:
            topogrid.extract(bad, 1)
        assert e.value.status == "bad_size"


def test_int8_and_int16_workspaces_give_the_same_graph_where_int8_fits(house):
    # A 121 x 121 zone box around a free pixel: within int8's 128 x 128.
    kwargs = dict(origin=(250, 240), range=60, px=True)
    g16 = topogrid.extract(house, 3, **kwargs)
    g8 = topogrid.extract(house, 3, workspace="int8", **kwargs)
    assert g8.params["workspace"] == "int8" and g16.params["workspace"] == "int16"
    assert len(g16.edges) > 3
    assert g8.to_json() == g16.to_json()
    assert np.array_equal(g8.vedm(), g16.vedm())
    with pytest.raises(topogrid.StatusError) as e:
        topogrid.extract(house, 3, workspace="int8", origin=(250, 240), range=64, px=True)
    assert e.value.status == "zone_too_large"


def test_the_graph_arrays_have_their_documented_types(house):
    g = topogrid.extract(house, 0.2)
    v, e = g.vertices, g.edges
    assert v.x.dtype == np.float64 and v.degree.dtype == np.uint32 and v.id.tolist() == list(range(len(v)))
    assert e.pixel_coords.dtype == np.int32 and e.pixel_coords.shape == (e.pixel_start[-1], 2)
    assert e.world_coords.shape == e.pixel_coords.shape
    assert np.all(np.diff(e.pixel_start) > 0)
    assert v.xy.shape == (len(v), 2)
    assert g.counts["vertices"] == len(v) and g.counts["edges"] == len(e)
    assert g.status == "ok" and not g.truncated
    assert g.skeleton.sum() == g.counts["edge_pixels"] and g.reached.sum() == g.counts["reached"]
