"""topogrid: occupancy grids in, topological graphs (in metres) out.

The C++ host pipeline of the ``topogrid`` command (port/host) behind a numpy API:

    >>> import topogrid
    >>> m = topogrid.load_map("tests/data/maps/aws_small_house.yaml")
    >>> g = topogrid.extract(m, robot_radius=0.2)          # metres: the map has a resolution
    >>> nxg = g.to_networkx()                              # weight = length in metres

A run from Python is the command line's run: the same readers, the same options and defaults
(the arguments fill, by value, the settings struct the command line's parser fills), the same
pipeline, and ``Graph.to_json()`` is the command line's JSON writer. docs/python.md has the worked example and the conventions
(pixel coordinates, row 0 at the top, the "no vector" value, how arrays are read).
"""

from __future__ import annotations

import os
import warnings
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Literal, Optional, Sequence, Tuple, Union

import numpy as np

from . import _core

if TYPE_CHECKING:  # networkx is imported only by Graph.to_networkx()
    import networkx

__all__ = [
    "NO_VECTOR",
    "Edges",
    "Graph",
    "Map",
    "StatusError",
    "Vertices",
    "extract",
    "load_map",
    "vedm",
]
__version__: str = _core.version()  # project(VERSION) of the top CMakeLists.txt

#: The value of both components of a vedm() vector where no vector was computed (not reached).
NO_VECTOR: int = int(_core.NO_VECTOR)

Workspace = Literal["int16", "int8"]
Unknown = Literal["free", "occupied"]
Keep = Literal["nearest", "largest", "all"]
Leaves = Literal["robot", "paper"]
Simd = Literal["auto", "plain", "portable", "sse2", "avx2"]


class StatusError(ValueError):
    """A bad argument or a run the core refused; ``status`` is the core's status name.

    The names are the core's (``bad_size``, ``origin_outside``, ``origin_occupied``,
    ``bad_robot_radius``, ``bad_range``, ``zone_too_large``, ``bad_argument``, ...); ``field``
    the argument it is about (or None); the message is the command line's one-line error with
    the argument named by its keyword.
    """

    def __init__(self, status: str, message: str, field: Optional[str] = None) -> None:
        super().__init__(f"{status}: {message}")
        self.status = status
        #: The argument refused (extract()'s keyword, e.g. "robot_radius"), None when the
        #: problem is the map or the run as a whole.
        self.field = field


class Map:
    """An occupancy map read by the host port's readers (the command line's semantics).

    ``cells`` is the (height, width) int8 grid in the nav_msgs/OccupancyGrid convention
    (-1 unknown, 0 free .. 100 occupied), row 0 at the TOP of the image; a read-only view of
    the map's own memory (``cells.copy()`` to edit). ``resolution`` is metres per pixel (None
    for a plain image), ``origin`` the map_server origin (x, y, yaw): the world position of the
    lower-left corner of the lower-left pixel.
    """

    def __init__(self, core: Any, path: str) -> None:
        self._core = core
        self.path = path

    @property
    def cells(self) -> np.ndarray:
        return self._core.cells

    @property
    def width(self) -> int:
        return int(self._core.width)

    @property
    def height(self) -> int:
        return int(self._core.height)

    @property
    def shape(self) -> Tuple[int, int]:
        return (self.height, self.width)

    @property
    def resolution(self) -> Optional[float]:
        return self._core.resolution

    @property
    def origin(self) -> Tuple[float, float, float]:
        return (self._core.origin_x, self._core.origin_y, self._core.origin_yaw)

    @property
    def image_path(self) -> str:
        return self._core.image_path

    @property
    def mode(self) -> str:
        """map_server's mode: ``trinary``, ``scale`` or ``raw``."""
        return self._core.mode

    @property
    def negate(self) -> bool:
        return bool(self._core.negate)

    @property
    def occupied_thresh(self) -> float:
        return self._core.occupied_thresh

    @property
    def free_thresh(self) -> float:
        return self._core.free_thresh

    def pixel_to_world(self, col: Any, row: Any) -> Tuple[np.ndarray, np.ndarray]:
        """World (x, y) in metres of pixel positions (integers = pixel centres); vectorised."""
        return _pixel_to_world(self.resolution, self.origin, self.height, col, row)

    def __repr__(self) -> str:
        res = "no resolution" if self.resolution is None else f"{self.resolution} m/px"
        return f"<topogrid.Map {self.path!r} {self.width}x{self.height}, {res}>"


def _pixel_to_world(resolution: Optional[float], origin: Sequence[float], height: int, col: Any, row: Any):
    if resolution is None:
        raise ValueError("bad_argument: a grid without a resolution has no world frame")
    col = np.asarray(col, dtype=np.float64)
    row = np.asarray(row, dtype=np.float64)
    # map.h's occupancy_map::pixel_to_world, operation for operation.
    return origin[0] + (col + 0.5) * resolution, origin[1] + (height - row - 0.5) * resolution


def load_map(path: Union[str, os.PathLike]) -> Map:
    """Reads a ROS map_server YAML (+ its PGM/PNG) or a plain PGM/PNG image, as ``topogrid`` does.

    Raises FileNotFoundError when the file (or the YAML's image) does not exist, OSError for
    any other unreadable or malformed file; the message is the command line's.
    """
    path = os.fspath(path)
    core, error = _core.load_map(path)
    if core is None:
        if error.endswith("no such file"):
            raise FileNotFoundError(2, error, path)
        raise OSError(error)
    return Map(core, path)


@dataclass(frozen=True)
class Vertices:
    """The graph's vertices, one entry per vertex in each array (index = vertex id).

    x, y: pixel position (float, pixel centres at integers, row 0 at the top; the skeleton's
    half-pixel offset is ``Graph.pixel_offset``); wx, wy: world position in metres (None
    without a resolution); clearance_px / clearance_m: distance to the nearest obstacle;
    degree: number of edge ends at the vertex.
    """

    id: np.ndarray
    x: np.ndarray
    y: np.ndarray
    wx: Optional[np.ndarray]
    wy: Optional[np.ndarray]
    clearance_px: np.ndarray
    clearance_m: Optional[np.ndarray]
    degree: np.ndarray

    def __len__(self) -> int:
        return len(self.id)

    @property
    def xy(self) -> np.ndarray:
        """(N, 2) pixel positions (x, y)."""
        return np.column_stack([self.x, self.y])


@dataclass(frozen=True)
class Edges:
    """The graph's edges (index = edge id) and their polylines.

    a, b: vertex ids; length_px / length_m; min_clearance_px / min_clearance_m (the narrowest
    point of the passage). The polylines are stored flat: ``pixel_coords`` (P, 2) int32 (x, y)
    and ``world_coords`` (P, 2) metres, edge i being rows ``pixel_start[i]:pixel_start[i+1]``,
    in order from a to b; ``pixels(i)`` and ``world(i)`` slice them (views, no copy).
    """

    id: np.ndarray
    a: np.ndarray
    b: np.ndarray
    length_px: np.ndarray
    length_m: Optional[np.ndarray]
    min_clearance_px: np.ndarray
    min_clearance_m: Optional[np.ndarray]
    pixel_start: np.ndarray
    pixel_coords: np.ndarray
    world_coords: Optional[np.ndarray]

    def __len__(self) -> int:
        return len(self.id)

    def pixels(self, i: int) -> np.ndarray:
        """(k, 2) int32 pixel polyline (x, y) of edge i, from a to b."""
        return self.pixel_coords[self.pixel_start[i] : self.pixel_start[i + 1]]

    def world(self, i: int) -> np.ndarray:
        """(k, 2) world polyline (x, y) of edge i in metres."""
        if self.world_coords is None:
            raise ValueError("bad_argument: a grid without a resolution has no world frame")
        return self.world_coords[self.pixel_start[i] : self.pixel_start[i + 1]]


class Graph:
    """The result of extract(): the graph, the skeleton and the run's counts.

    ``vertices`` and ``edges`` hold numpy arrays; ``status`` is ``"ok"`` or ``"truncated"``
    (a pool was full: the graph is valid but incomplete); ``counts`` the run's counts (the
    core's reached pixels, seeds, skeleton pixels, and the graph module's graph_result: what
    steps 6-10 found, pruned, dropped and merged, the final vertices/edges/pixels and the
    peak pool use ``*_used``; docs/python.md lists them), ``params`` the pixel parameters and
    graph rules the run used (robot_radius_px, range_px, egvg_px, wavefront, unknown, leaves,
    merge, workspace), ``times_us`` the per-step times. ``to_json()`` is the command line's
    JSON (rounded as the README's "Outputs" says; the arrays keep full precision).
    """

    #: The skeleton passes half a pixel right of and below the listed pixels (README).
    pixel_offset: float = 0.5

    def __init__(self, run: Any, resolution: Optional[float], width: int, height: int, source: Any) -> None:
        self._run = run
        self.resolution = resolution
        self.width = width
        self.height = height
        self.source = source  # the Map or array extract() read
        v = run.vertices()
        e = run.edges()
        res = resolution
        self.vertices = Vertices(
            id=np.arange(len(v["x"]), dtype=np.int64),
            x=v["x"],
            y=v["y"],
            wx=v.get("wx"),
            wy=v.get("wy"),
            clearance_px=v["clearance_px"],
            clearance_m=None if res is None else v["clearance_px"] * res,
            degree=v["degree"],
        )
        self.edges = Edges(
            id=np.arange(len(e["a"]), dtype=np.int64),
            a=e["a"],
            b=e["b"],
            length_px=e["length_px"],
            length_m=None if res is None else e["length_px"] * res,
            min_clearance_px=e["min_clearance_px"],
            min_clearance_m=None if res is None else e["min_clearance_px"] * res,
            pixel_start=e["pixel_start"],
            pixel_coords=e["pixels"],
            world_coords=e.get("world"),
        )
        self.origin_px: Tuple[int, int] = tuple(run.origin_px)
        self._map_origin: Tuple[float, float, float] = tuple(run.map_origin)
        self.origin_default: bool = bool(run.origin_default)
        #: The settings chosen by input kind, not by the caller ("origin", "range", "unknown"),
        #: as the JSON's "defaults" (README, "Defaults by input kind").
        self.defaults: Tuple[str, ...] = tuple(run.defaults)
        self.truncated: bool = bool(run.truncated)
        #: The variant level the core ran at ("avx2", "sse2", "portable", "plain", ...; the
        #: JSON's "simd"), and what each of steps 3, 4 and 5 ran (``simd_ran``).
        self.simd: str = run.simd
        self.simd_ran: Tuple[str, str, str] = tuple(run.simd_ran)
        self.status: str = "truncated" if self.truncated else "ok"
        self.counts: dict = run.counts()
        self.params: dict = run.params()
        self.times_us: dict = run.times()

    def __repr__(self) -> str:
        return (
            f"<topogrid.Graph {len(self.vertices)} vertices, {len(self.edges)} edges, "
            f"status {self.status}, origin {self.origin_px}>"
        )

    def to_json(self) -> str:
        """The command line's graph JSON for this run (``topogrid MAP --json``), byte for byte."""
        return self._run.json()

    def to_geojson(self, cost: bool = False) -> str:
        """The route graph for the Nav2 Route Server: the command line's ``--geojson`` file, byte for byte.

        Every graph edge becomes straight segments through intermediate nodes on its pixel chain,
        each keeping the robot's clearance in the distance map, written both ways (docs/ros.md).
        cost=True adds each edge's length in metres as its "cost" (``--geojson-cost``). Needs a
        resolution (a Map from a YAML, or an array with ``resolution=``) and at least one edge:
        StatusError(bad_argument) otherwise.
        """
        error, text = self._run.geojson(bool(cost))
        if error:
            raise StatusError("bad_argument", error)
        return text

    def vedm(self) -> np.ndarray:
        """The (height, width, 2) int16 vector field (dx, dy) from each pixel to its nearest seed.

        NO_VECTOR in both components where no vector was computed (the pixel was not reached);
        seeds hold (0, 0). The same values as ``topogrid --dump-vedm``.
        """
        return self._run.vedm()

    def _flag_mask(self, bit: int) -> np.ndarray:
        return (self._run.flags() & bit) != 0

    @property
    def skeleton(self) -> np.ndarray:
        """(height, width) bool: the skeleton pixels of step 5 (before steps 6-10 prune them)."""
        return self._flag_mask(_core.FLAG_EDGE)

    @property
    def reached(self) -> np.ndarray:
        """(height, width) bool: the free pixels the wavefront reached (step 3)."""
        return self._flag_mask(_core.FLAG_REACHED)

    @property
    def seeds(self) -> np.ndarray:
        """(height, width) bool: the occupied pixels that seed the distance map."""
        return self._flag_mask(_core.FLAG_SEED)

    @property
    def _grid_address(self) -> int:
        """The address of the first cell the pipeline read (tests check zero-copy with it)."""
        return int(self._run.grid_address)

    @property
    def _interval_ns(self) -> Tuple[int, int]:
        """When the C++ pipeline started and ended (steady clock, ns; tests check the GIL with it)."""
        return tuple(self._run.interval_ns)

    @property
    def _cpu_ns(self) -> int:
        """The calling thread's CPU time in the C++ pipeline, ns (bench/python reads it)."""
        return int(self._run.cpu_ns)

    def to_networkx(self) -> "networkx.Graph":
        """The graph as networkx: a Graph, or a MultiGraph (keys = edge ids) when two edges join
        the same two vertices.

        The attributes are those of the command line's ``--nodelink`` file (README, "Outputs"),
        at full precision (the file rounds them; docs/python.md), plus the JSON's names.
        Nodes (vertex ids): x, y, clearance_px, degree, pos (and wx, wy, clearance_m with a
        resolution); pos is (wx, wy) in metres with a resolution, else (x, y) in pixels.
        Edges: id, weight (length_m with a resolution, else length_px), length_px,
        min_clearance_px (and the _m twins), pixel_count, polyline_px ((k, 2) int32, also
        named pixels as in the JSON) and, with a resolution, polyline_m ((k, 2) metres) and
        its columns wx, wy (the JSON's). The polylines are views of ``edges``' arrays.
        The graph: width, height, resolution, map_origin_x/_y/_yaw, wavefront_origin_x_px/_y_px
        (and _wx/_wy), origin_px (the JSON's name for the wavefront origin), robot_radius_px
        (and _m), weight_unit ("m" or "px"), pixel_offset, status.
        """
        import networkx as nx

        v, e = self.vertices, self.edges
        pairs = [(min(a, b), max(a, b)) for a, b in zip(e.a.tolist(), e.b.tolist())]
        multi = len(set(pairs)) != len(pairs)
        g = nx.MultiGraph() if multi else nx.Graph()
        world = self.resolution is not None
        res = self.resolution
        ox, oy = self.origin_px
        g.graph.update(width=self.width, height=self.height, resolution=res)
        if world:
            mx, my, myaw = self._map_origin
            g.graph.update(map_origin_x=mx, map_origin_y=my, map_origin_yaw=myaw)
        g.graph.update(wavefront_origin_x_px=ox, wavefront_origin_y_px=oy, origin_px=self.origin_px)
        if world:
            wox, woy = _pixel_to_world(res, self._map_origin, self.height, ox, oy)
            g.graph.update(wavefront_origin_wx=float(wox), wavefront_origin_wy=float(woy))
        g.graph["robot_radius_px"] = self.params["robot_radius_px"]
        if world:
            g.graph["robot_radius_m"] = self.params["robot_radius_px"] * res
        g.graph.update(weight_unit="m" if world else "px", pixel_offset=self.pixel_offset, status=self.status)

        for i in range(len(v)):
            attrs = dict(x=float(v.x[i]), y=float(v.y[i]), clearance_px=float(v.clearance_px[i]), degree=int(v.degree[i]))
            if world:
                attrs.update(wx=float(v.wx[i]), wy=float(v.wy[i]), clearance_m=float(v.clearance_m[i]))
                attrs["pos"] = (attrs["wx"], attrs["wy"])
            else:
                attrs["pos"] = (attrs["x"], attrs["y"])
            g.add_node(i, **attrs)
        for i in range(len(e)):
            line_px = e.pixels(i)
            attrs = dict(
                id=i,
                length_px=float(e.length_px[i]),
                min_clearance_px=float(e.min_clearance_px[i]),
                pixel_count=len(line_px),
                polyline_px=line_px,
                pixels=line_px,
            )
            if world:
                line_m = e.world(i)
                attrs.update(
                    length_m=float(e.length_m[i]),
                    min_clearance_m=float(e.min_clearance_m[i]),
                    polyline_m=line_m,
                    wx=line_m[:, 0],
                    wy=line_m[:, 1],
                )
            attrs["weight"] = attrs["length_m"] if world else attrs["length_px"]
            if multi:
                g.add_edge(int(e.a[i]), int(e.b[i]), key=i, **attrs)
            else:
                g.add_edge(int(e.a[i]), int(e.b[i]), **attrs)
        return g


def _occupancy_cells(grid: Any, copy: Optional[bool]) -> Tuple[np.ndarray, bool]:
    """The int8 C-contiguous (H, W) grid the pipeline reads, and whether it is a copy."""
    a = np.asarray(grid)
    if a.ndim != 2:
        raise StatusError("bad_size", f"a grid is a 2-D array, got {a.ndim} dimensions")
    if a.shape[0] == 0 or a.shape[1] == 0:
        raise StatusError("bad_size", f"empty grid {a.shape[1]}x{a.shape[0]}")
    if a.dtype == np.int8 and a.flags.c_contiguous:
        return a, False
    if copy is False:
        raise ValueError(
            f"copy=False: a {a.dtype} array{'' if a.flags.c_contiguous else ' (not C-contiguous)'} "
            "cannot be read in place; only C-contiguous int8 arrays can"
        )
    if a.dtype == np.int8:
        return np.ascontiguousarray(a), True
    if a.dtype == np.bool_:
        # scikit-image's convention: True is the shape to skeletonize, here the free space.
        return np.where(a, np.int8(0), np.int8(100)), True
    if a.dtype == np.uint8:
        return _core.grey_to_occupancy(np.ascontiguousarray(a)), True
    if np.issubdtype(a.dtype, np.integer):
        lo, hi = int(a.min()), int(a.max())
        if lo < -1 or hi > 100:
            raise StatusError(
                "bad_argument", f"{a.dtype} grid holds {lo}..{hi}; OccupancyGrid values are -1 or 0..100"
            )
        return a.astype(np.int8, order="C"), True
    raise TypeError(
        f"a {a.dtype} grid: pass int8 OccupancyGrid values (-1, 0..100), a bool free-space mask or a uint8 grey image"
    )


def _number(name: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"{name} must be a number, got {type(value).__name__}")
    return float(value)


def _optional_number(name: str, value: Any) -> Optional[float]:
    return None if value is None else _number(name, value)


def _pair(name: str, value: Optional[Sequence[float]]) -> Optional[Tuple[float, float]]:
    if value is None:
        return None
    if len(value) != 2:
        raise ValueError(f"bad_argument: {name} is a pair (x, y)")
    return (_number(name, value[0]), _number(name, value[1]))


def _kernel(name: str, value: Any) -> int:
    if value is None:
        return 0
    k = _number(name, value)
    if k != int(k):
        raise StatusError("bad_argument", f"{name}: kernel size must be 3 or 5, got {value!r}", name)
    return int(k)


def _text(name: str, value: Any) -> Optional[str]:
    if value is not None and not isinstance(value, str):
        raise TypeError(f"{name} must be a str, got {type(value).__name__}")
    return value


def extract(
    grid_or_map: Union[Map, np.ndarray],
    robot_radius: float,
    *,
    resolution: Optional[float] = None,
    map_origin: Sequence[float] = (0.0, 0.0, 0.0),
    origin: Optional[Tuple[int, int]] = None,
    origin_world: Optional[Tuple[float, float]] = None,
    range: Optional[float] = None,
    egvg: Optional[float] = None,
    unknown: Optional[Unknown] = None,
    keep: Optional[Keep] = None,
    all_occupied: bool = False,
    median: Optional[int] = None,
    smooth: Optional[int] = None,
    px: bool = False,
    leaves: Optional[Leaves] = None,
    merge: Optional[bool] = None,
    workspace: Workspace = "int16",
    simd: Optional[Simd] = None,
    copy: Optional[bool] = None,
) -> Graph:
    """Extracts the topological graph of a map or a numpy grid (steps 1-10 of the paper).

    grid_or_map: a Map from load_map() (its resolution and world origin apply, and every
        default is the command line's for that map), or a (height, width) array, row 0 at
        the top. Arrays: int8 holds OccupancyGrid values (-1 unknown, 0..100, occupied above
        50) and is read IN PLACE when C-contiguous (no copy; do not write to it meanwhile);
        a non-contiguous int8 array, a bool mask (True = free, as skeletonize's foreground),
        a uint8 grey image (read as a plain PGM: dark occupied, ROS's 205 unknown, light
        free) and other integer arrays holding -1..100 are converted to a new int8 array;
        floats are refused (TypeError). copy=False refuses every conversion (ValueError).
    robot_radius: D. Lengths (robot_radius, range, egvg) are in metres when there is a
        resolution (the Map's or ``resolution=``) and px is False, else in pixels.
    resolution, map_origin: metres per pixel and the map_server origin (x, y, yaw) of an
        array (a Map has its own).
    origin / origin_world: the wavefront origin in pixels (x, y) or in metres (default: the
        free pixel nearest the centre where the robot fits; ``Graph.origin_default``).
    range: r (default: the command line's for the map); egvg: L (default: plain GVG).
    unknown: "free" or "occupied" (default: the command line's for the map).
    keep: "nearest", "largest" or "all" skeleton components (step 6).
    all_occupied: step 3' (every occupied pixel is a seed) instead of the wavefront.
    median, smooth: step 1 filters, kernel 3 or 5.
    leaves: step 10's dead-end rule, "robot" (default: dead ends shorter than the robot's
        size are dropped, and so are fragments the robot drives straight past) or "paper"
        (every dead end the paper's steps leave); the command line's --leaves.
    merge: step 10's merging of degree-2 chains into one edge (--merge / --no-merge); None
        (default) merges with leaves="robot" and not with leaves="paper", so leaves="paper"
        alone gives the paper's graph.
    workspace: "int16" (default) or "int8", the core's workspace width for steps 3-5 (int8 as
        small MCUs run it: the reached zone must fit in 128 x 128 pixels).
    simd: the variant of the core's hot loops, "auto", "plain", "portable", "sse2" or "avx2"
        (the command line's --simd; every level gives the same graph). None (default): the
        TOPOGRID_SIMD environment variable, else "auto" (the best this CPU runs). A level this
        CPU or build lacks is refused (StatusError, bad_argument). ``Graph.simd`` says which ran.

    The GIL is released while the pipeline runs. Raises StatusError (a ValueError) naming
    the core's status for a bad argument or a refused run, TypeError for a wrong type.
    """
    if merge is not None and not isinstance(merge, bool):
        raise TypeError("merge must be True, False or None")

    if isinstance(grid_or_map, Map):
        if resolution is not None or tuple(map_origin) != (0.0, 0.0, 0.0):
            raise StatusError("bad_argument", "resolution= and map_origin= are for arrays; a Map has its own")
        core_map, cells, name = grid_or_map._core, None, grid_or_map.path
        height, width, res = grid_or_map.height, grid_or_map.width, grid_or_map.resolution
    else:
        cells, _ = _occupancy_cells(grid_or_map, copy)
        height, width = cells.shape
        if resolution is not None and not resolution > 0:
            raise StatusError("bad_argument", f"resolution={resolution!r}: metres per pixel must be positive")
        mo = tuple(float(c) for c in map_origin) + (0.0,) * (3 - len(map_origin))
        if len(mo) != 3:
            raise StatusError("bad_argument", "map_origin is (x, y) or (x, y, yaw)")
        core_map = _core.array_map(width, height, None if resolution is None else float(resolution), *mo)
        name, res = "<array>", (None if resolution is None else float(resolution))

    # The settings by value (port/host's settings.h), not as a command line: the binding fills
    # the same struct the command line's parser fills, and checks the choices against its tables.
    a = _core.RunArguments()
    a.robot_radius = _number("robot_radius", robot_radius)
    a.px = bool(px)
    a.origin = _pair("origin", origin)
    a.origin_world = _pair("origin_world", origin_world)
    a.range = _optional_number("range", range)
    a.egvg = _optional_number("egvg", egvg)
    a.all_occupied = bool(all_occupied)
    a.unknown = _text("unknown", unknown)
    a.keep = _text("keep", keep)
    a.leaves = _text("leaves", leaves)
    a.simd = _text("simd", simd)
    a.median = _kernel("median", median)
    a.smooth = _kernel("smooth", smooth)
    a.merge = merge
    a.workspace = _text("workspace", workspace)

    run, status, field, message = _core.run(core_map, cells, name, a)
    if run is None:
        raise StatusError(status, message, field)
    if message:  # a note about the environment (a deprecated variable)
        warnings.warn(message, DeprecationWarning, stacklevel=2)
    return Graph(run, res, width, height, grid_or_map)


def vedm(grid_or_map: Union[Map, np.ndarray], robot_radius: Optional[float] = None, **options: Any) -> np.ndarray:
    """The (height, width, 2) int16 vector field of step 4 (``topogrid --dump-vedm``).

    Takes extract()'s arguments. The robot radius only moves the default origin (the robot
    must fit there); without one it is one pixel. NO_VECTOR marks pixels without a vector.
    """
    if robot_radius is None:
        res = grid_or_map.resolution if isinstance(grid_or_map, Map) else options.get("resolution")
        robot_radius = 1.0 if (res is None or options.get("px")) else res
    return extract(grid_or_map, robot_radius, **options).vedm()
