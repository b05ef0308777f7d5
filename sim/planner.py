"""Where "go to X" ends, and a way there: an occupancy grid of a world and A* over it.

`Navigate("kitchen")` has to find its way around walls and through doorways, and stop somewhere
sensible: in front of a body, on a marker, inside a room.  The world is rasterised once into a grid
(`grid_for`, cached per world) in which every cell the robot's *centre* cannot occupy is blocked:
walls and bodies inflated by the robot's radius plus a margin.  Planning then treats the robot as a
point.  Markers and places are flat, so they are free.

    plan(world, start_xy, goal_xy)   -> waypoints, or None when the goal cannot be reached
    goal_for(world, name)            -> where "go to <name>" should end
    plan_to(world, start_xy, name)   -> both, with a PlanError naming the landmark on failure
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Sequence
from functools import cache, cached_property, lru_cache
from pathlib import Path

import numpy as np
import pyastar2d
import yaml
from numpy.typing import NDArray

from sim.world import Body, Doorway, Marker, Place, Vec2, WallPiece, World

RESOLUTION = 0.05
"""Metres per grid cell: fine enough that a 0.9 m door keeps several free cells after inflation."""
MARGIN = 0.08
"""Clearance beyond the robot's radius that no path may give up: the follower's cross-track error and a
corner it takes a little wide stay inside it (the robot is 0.35 m across, a door 0.9-1.2 m)."""
COMFORT = 0.30
"""Clearance beyond the inflation that a path prefers: cells closer to a wall than this cost more to cross,
so a path goes through the middle of a doorway and keeps off walls where the room allows."""
PENALTY = 4.0
"""What crossing a cell right at the inflation's edge costs, on top of its length (1 = a cell's length)."""
MAX_CELLS = 4_000_000
"""The most cells a grid may have (about 20 MB of arrays).  A larger floor is planned on a coarser grid,
down to `COARSEST`; past that it is refused with a clear error, never a memory error."""
COARSEST = 0.1
"""The coarsest grid a plan may use: cells of 10 cm still leave a 0.9 m doorway passable."""
STANDOFF = 0.35
"""How far from a body's surface "go to the crate" ends: the robot's centre, 0.17 m of air before its shell."""
SNAP = 0.5
"""How far a start or goal inside an inflated obstacle may be moved to the nearest free cell."""

_ROBOT = Path(__file__).with_name("robots") / "turtlebot2.yaml"


class PlanError(Exception):
    """No way to the goal, or no such goal; the message says which landmark and why."""


@cache
def robot_radius() -> float:
    """The base radius from the robot file, where every dimension of the simulated robot lives."""
    data = yaml.safe_load(_ROBOT.read_text(encoding="utf-8"))
    return float(data["base"]["radius"])


# -- geometry ----------------------------------------------------------------------
FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]


def _box_distance(x: FloatArray, y: FloatArray, centre: Vec2, half: Vec2, heading: float) -> FloatArray:
    """Distance from points to a rectangle (0 inside) of half-extents `half`, turned by `heading`."""
    c, s = math.cos(heading), math.sin(heading)
    dx, dy = x - centre[0], y - centre[1]
    u = np.abs(dx * c + dy * s) - half[0]
    v = np.abs(-dx * s + dy * c) - half[1]
    result: FloatArray = np.hypot(np.maximum(u, 0.0), np.maximum(v, 0.0))
    return result


def _circle_distance(x: FloatArray, y: FloatArray, centre: Vec2, radius: float) -> FloatArray:
    result: FloatArray = np.maximum(np.hypot(x - centre[0], y - centre[1]) - radius, 0.0)
    return result


Shape = tuple[Callable[[FloatArray, FloatArray], FloatArray], tuple[float, float, float, float]]
"""A distance function over points and the shape's bounding box (x0, y0, x1, y1)."""


def _wall_shape(piece: WallPiece) -> Shape:
    """A built wall piece, exactly as the scene builds it (`World.wall_pieces`)."""
    centre, half, heading = piece.centre, piece.half_extents, piece.heading
    r = math.hypot(*half)
    return (lambda x, y: _box_distance(x, y, centre, half, heading),
            (centre[0] - r, centre[1] - r, centre[0] + r, centre[1] + r))


def _body_shape(body: Body) -> Shape:
    """A body's footprint on the floor: a turned rectangle for a box, a disc for a cylinder or sphere."""
    centre = (body.pose.x, body.pose.y)
    if body.shape == "box":
        half = (body.size[0] / 2, body.size[1] / 2)
        heading = body.pose.heading
        r = math.hypot(*half)
        return (lambda x, y: _box_distance(x, y, centre, half, heading),
                (centre[0] - r, centre[1] - r, centre[0] + r, centre[1] + r))
    radius = max(body.size[0], body.size[1]) / 2
    return (lambda x, y: _circle_distance(x, y, centre, radius),
            (centre[0] - radius, centre[1] - radius, centre[0] + radius, centre[1] + radius))


# -- the grid ----------------------------------------------------------------------
class Grid:
    """A world rasterised for a point robot: `blocked[row, col]` where the robot's centre cannot be.

    Cell (row, col) covers x in [x0 + col*res, x0 + (col+1)*res) and likewise y by row, where
    (x0, y0) is the floor's minimum corner.  `occupied` is the same without inflation (what is
    physically there), kept for drawing and for tests.
    """

    def __init__(self, world: World, resolution: float = RESOLUTION, inflation: float | None = None) -> None:
        self.world = world
        x0, y0 = world.floor.min
        x1, y1 = world.floor.max
        resolution = grid_resolution(world, resolution)
        self.resolution = resolution
        self.inflation = robot_radius() + MARGIN if inflation is None else inflation
        self.comfort = self.inflation + COMFORT
        self.origin: Vec2 = world.floor.min
        self.cols = math.ceil((x1 - x0) / resolution - 1e-9)
        self.rows = math.ceil((y1 - y0) / resolution - 1e-9)
        self.xs: FloatArray = x0 + (np.arange(self.cols, dtype=np.float64) + 0.5) * resolution
        self.ys: FloatArray = y0 + (np.arange(self.rows, dtype=np.float64) + 0.5) * resolution
        self.occupied: BoolArray = np.zeros((self.rows, self.cols), dtype=bool)
        # Distance from each cell's centre to the nearest obstacle's surface, known up to `comfort` (beyond
        # it nothing depends on the exact value).  The floor's edge counts: no wall may stand there.
        cap = self.comfort + resolution
        edge_x = np.minimum(self.xs - x0, x1 - self.xs)
        edge_y = np.minimum(self.ys - y0, y1 - self.ys)
        self.clearance: NDArray[np.float32] = np.minimum(
            np.minimum(edge_y[:, None], edge_x[None, :]), cap).astype(np.float32)
        for distance, box in self.shapes():
            self._stamp(distance, box)
        self.blocked: BoolArray = self.clearance <= self.inflation

    def shapes(self) -> list[Shape]:
        """Every obstacle: the built pieces of the walls (doorways cut out) and the bodies."""
        out = [_wall_shape(piece) for piece in self.world.wall_pieces()]
        out += [_body_shape(lm) for lm in self.world.landmarks if isinstance(lm, Body)]
        return out

    def _window(self, box: tuple[float, float, float, float], pad: float) -> tuple[slice, slice]:
        """The rows and columns whose cells may lie within `pad` of a bounding box."""
        x0, y0 = self.origin
        res = self.resolution
        c0 = max(0, math.floor((box[0] - pad - x0) / res))
        c1 = min(self.cols, math.ceil((box[2] + pad - x0) / res) + 1)
        r0 = max(0, math.floor((box[1] - pad - y0) / res))
        r1 = min(self.rows, math.ceil((box[3] + pad - y0) / res) + 1)
        return slice(r0, max(r0, r1)), slice(c0, max(c0, c1))

    def _stamp(self, distance: Callable[[FloatArray, FloatArray], FloatArray],
               box: tuple[float, float, float, float]) -> None:
        rows, cols = self._window(box, self.comfort + self.resolution)
        x, y = np.meshgrid(self.xs[cols], self.ys[rows])
        d = distance(x, y)
        self.occupied[rows, cols] |= d <= 0.0
        np.minimum(self.clearance[rows, cols], d.astype(np.float32), out=self.clearance[rows, cols])

    @cached_property
    def weights(self) -> NDArray[np.float32]:
        """What entering each cell costs: 1 where the robot has room, rising to 1 + `PENALTY` at the edge of
        the inflation (so the middle of a doorway wins), infinite where it cannot be."""
        tight = np.clip((self.comfort - self.clearance) / (self.comfort - self.inflation), 0.0, 1.0)
        weights: NDArray[np.float32] = (1.0 + PENALTY * tight**2).astype(np.float32)
        weights[self.blocked] = np.inf
        return weights

    def distance_to(self, body: Body) -> tuple[FloatArray, BoolArray, tuple[slice, slice]]:
        """Distances from cell centres near `body` to its surface, over a window of the grid.

        Also which of those cells face the body squarely: for a box, those in front of one of its
        sides rather than off a corner, where a person would stand to use it.
        """
        distance, box = _body_shape(body)
        rows, cols = self._window(box, STANDOFF + 4 * self.resolution)
        x, y = np.meshgrid(self.xs[cols], self.ys[rows])
        facing = np.ones(x.shape, dtype=bool)
        if body.shape == "box":
            c, s = math.cos(body.pose.heading), math.sin(body.pose.heading)
            dx, dy = x - body.pose.x, y - body.pose.y
            facing = (np.abs(dx * c + dy * s) <= body.size[0] / 2) | (np.abs(-dx * s + dy * c) <= body.size[1] / 2)
        return distance(x, y), facing, (rows, cols)

    # -- coordinates -----------------------------------------------------------------
    def cell(self, xy: Vec2) -> tuple[int, int]:
        """The (row, col) holding a point; PlanError off the floor."""
        col = math.floor((xy[0] - self.origin[0]) / self.resolution)
        row = math.floor((xy[1] - self.origin[1]) / self.resolution)
        if not (0 <= row < self.rows and 0 <= col < self.cols):
            raise PlanError(f"({xy[0]:g}, {xy[1]:g}) is off the floor of world {self.world.name!r}")
        return row, col

    def centre(self, cell: tuple[int, int]) -> Vec2:
        return (float(self.xs[cell[1]]), float(self.ys[cell[0]]))

    def is_free(self, xy: Vec2) -> bool:
        try:
            row, col = self.cell(xy)
        except PlanError:
            return False
        return not bool(self.blocked[row, col])

    @cached_property
    def components(self) -> NDArray[np.int32]:
        """Free cells labelled by connected region (0 for blocked): reachability without a search.

        4-connected, which is what A* without corner cutting can traverse.  Labelled run by run with a
        union-find, so Python loops over a few runs per row rather than over every cell.
        """
        free = ~self.blocked
        labels = np.zeros(free.shape, dtype=np.int32)
        parent: list[int] = [0]

        def find(i: int) -> int:
            while parent[i] != i:
                parent[i] = parent[parent[i]]
                i = parent[i]
            return i

        for r in range(self.rows):
            edges = np.diff(np.concatenate(([0], free[r].astype(np.int8), [0])))
            for s, e in zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1), strict=True):
                label = len(parent)
                parent.append(label)
                labels[r, s:e] = label
                if r:
                    for other in np.unique(labels[r - 1, s:e]):
                        if other:
                            a, b = find(int(other)), find(label)
                            parent[max(a, b)] = min(a, b)
        roots = np.array([find(i) for i in range(len(parent))], dtype=np.int32)
        result: NDArray[np.int32] = roots[labels]
        return result

    def region(self, xy: Vec2) -> int:
        """The connected free region of a point (0 when it is blocked)."""
        return int(self.components[self.cell(xy)])

    def nearest_free(self, xy: Vec2, within: float = SNAP, region: int | None = None,
                     mask: BoolArray | None = None) -> Vec2 | None:
        """The free cell centre nearest a point, at most `within` away, optionally in one region or mask."""
        row, col = self.cell(xy)
        if not self.blocked[row, col] and (region is None or self.components[row, col] == region) \
                and (mask is None or mask[row, col]):
            return xy
        reach = math.ceil(within / self.resolution) + 1
        rows = slice(max(0, row - reach), min(self.rows, row + reach + 1))
        cols = slice(max(0, col - reach), min(self.cols, col + reach + 1))
        ok = ~self.blocked[rows, cols]
        if region is not None:
            ok &= self.components[rows, cols] == region
        if mask is not None:
            ok &= mask[rows, cols]
        x, y = np.meshgrid(self.xs[cols], self.ys[rows])
        d = np.where(ok, np.hypot(x - xy[0], y - xy[1]), np.inf)
        best = np.unravel_index(int(np.argmin(d)), d.shape)
        if not math.isfinite(float(d[best])) or float(d[best]) > within:
            return None
        return (float(x[best]), float(y[best]))

    def line_is_free(self, a: Vec2, b: Vec2) -> bool:
        """Whether the segment a-b crosses only free cells: every cell it passes through, exactly."""
        return self.line_clearance(a, b) > self.inflation

    def line_clearance(self, a: Vec2, b: Vec2) -> float:
        """The least clearance of the cells the segment a-b passes through (0 off the floor).

        The segment is cut where it crosses grid lines; the midpoint of each piece lies in one cell,
        and together they are every cell the segment enters (touching a corner alone is not entering).
        """
        res = self.resolution
        ax, ay = (a[0] - self.origin[0]) / res, (a[1] - self.origin[1]) / res
        bx, by = (b[0] - self.origin[0]) / res, (b[1] - self.origin[1]) / res
        ts = [np.array([0.0, 1.0])]
        for p, q in ((ax, bx), (ay, by)):
            if abs(q - p) > 1e-12:
                lines = np.arange(math.ceil(min(p, q)), math.floor(max(p, q)) + 1, dtype=np.float64)
                ts.append((lines - p) / (q - p))
        t = np.unique(np.clip(np.concatenate(ts), 0.0, 1.0))
        mid = (t[:-1] + t[1:]) / 2 if len(t) > 1 else t
        cols = np.floor(ax + (bx - ax) * mid).astype(np.int64)
        rows = np.floor(ay + (by - ay) * mid).astype(np.int64)
        if (cols < 0).any() or (rows < 0).any() or (cols >= self.cols).any() or (rows >= self.rows).any():
            return 0.0
        return float(self.clearance[rows, cols].min())


def grid_resolution(world: World, finest: float = RESOLUTION) -> float:
    """The finest grid of at most `MAX_CELLS` cells for the world's floor; PlanError past `COARSEST`."""
    (x0, y0), (x1, y1) = world.floor.min, world.floor.max
    width, height = x1 - x0, y1 - y0
    resolution = finest
    if width * height / resolution**2 > MAX_CELLS:
        resolution = math.ceil(math.sqrt(width * height / MAX_CELLS) * 1000) / 1000
    if resolution > COARSEST + 1e-12:
        side = math.sqrt(MAX_CELLS) * COARSEST
        raise PlanError(f"the floor of world {world.name!r} is {width:g} x {height:g} m: too large to plan a way "
                        f"across (up to about {side:g} x {side:g} m)")
    return resolution


@lru_cache(maxsize=8)
def grid_for(world: World) -> Grid:
    """The world's grid, built once: building costs tens of milliseconds, planning is then cheap."""
    return Grid(world)


# -- search ----------------------------------------------------------------------
def _astar(grid: Grid, start: tuple[int, int], goal: tuple[int, int]) -> list[tuple[int, int]] | None:
    """Cells from start to goal over the grid's weights, 8-connected; None when there is no way.

    pyastar2d's A* (C++, a hundred times faster than one in Python: a plan across the building world
    takes tens of milliseconds, not seconds).  It lets a diagonal step pass between two blocked cells;
    blocked cells are inflated by the robot's radius and `MARGIN`, so the centre still clears by more
    than the radius there, and `_shortcut` keeps only legs whose clearance the line check has measured.
    """
    cells = pyastar2d.astar_path(grid.weights, start, goal, allow_diagonal=True)
    if cells is None:
        return None
    return [(int(r), int(c)) for r, c in cells]


def _shortcut(grid: Grid, points: Sequence[Vec2]) -> list[Vec2]:
    """Keep only the turns: from each kept point, the farthest point ahead that a straight leg reaches
    (string pulling).

    A straight leg may replace a stretch of the searched path only if it keeps as much room as that
    stretch had (up to `comfort`): the search went through the middle of a doorway, and so does the leg.
    The farthest reachable point is found by galloping then bisecting, a few line checks a leg rather
    than one per cell; every leg kept has been checked.
    """
    if len(points) <= 2:
        return list(points)
    rows, cols = zip(*(grid.cell(p) for p in points), strict=True)
    room = np.minimum(grid.clearance[list(rows), list(cols)], grid.comfort)

    def fits(i: int, j: int) -> bool:
        return grid.line_clearance(points[i], points[j]) >= float(room[i:j + 1].min()) - 1e-6

    out = [points[0]]
    anchor, last = 0, len(points) - 1
    while anchor < last:
        good, step = anchor + 1, 2
        bad = None
        while good < last:
            probe = min(anchor + step, last)
            if fits(anchor, probe):
                good = probe
                step *= 2
            else:
                bad = probe
                break
        if bad is not None:
            while bad - good > 1:
                mid = (good + bad) // 2
                if fits(anchor, mid):
                    good = mid
                else:
                    bad = mid
        anchor = good
        out.append(points[anchor])
    return out


def plan(world: World, start_xy: Vec2, goal_xy: Vec2) -> list[Vec2] | None:
    """Waypoints from start to goal, avoiding walls and bodies; None when the goal is cut off.

    The first waypoint is the start and the last the goal.  A start or goal slightly inside an
    inflated obstacle (a robot pressed against a wall) is first moved to the nearest free cell,
    at most `SNAP` m away; further than that is a PlanError, as is a point off the floor.
    Straight legs between waypoints cross only free cells.
    """
    grid = grid_for(world)
    start = grid.nearest_free(start_xy)
    if start is None:
        raise PlanError(f"the start ({start_xy[0]:.2f}, {start_xy[1]:.2f}) is inside or against an obstacle")
    region = grid.region(start)
    goal = grid.nearest_free(goal_xy, region=region)
    if goal is None:
        return None
    cells = _astar(grid, grid.cell(start), grid.cell(goal))
    if cells is None:  # pragma: no cover - regions say it is reachable
        return None
    points = [start, *(grid.centre(c) for c in cells[1:-1]), goal]
    path = _shortcut(grid, points)
    if start != start_xy:
        path.insert(0, start_xy)
    return path


def path_length(path: Sequence[Vec2]) -> float:
    return sum(math.dist(a, b) for a, b in itertools.pairwise(path))


# -- goals -------------------------------------------------------------------------
def _lookup(world: World, name: str) -> Body | Marker | Place | Doorway:
    item = world.find(name)
    if item is None:
        known = ", ".join(world.landmark_names())
        raise PlanError(f"there is no landmark called {name!r} in world {world.name!r}; known: {known}")
    return item


def goal_for(world: World, name: str, from_xy: Vec2 | None = None) -> Vec2:
    """Where "go to <name>" should end, for a robot now at `from_xy` (default: the world's start).

    A body: a free point `STANDOFF` m from its surface, on the side nearest the robot among the
    points it can reach (a crate against a wall is approached from the open side).  A marker: its
    centre, since the robot drives onto it.  A place: the free cell nearest the room's centre,
    inside the room.  A doorway: its centre, in the gap.
    """
    grid = grid_for(world)
    item = _lookup(world, name)
    here = from_xy if from_xy is not None else (world.start.x, world.start.y)
    snapped = grid.nearest_free(here)
    region = grid.region(snapped) if snapped is not None else None
    if isinstance(item, Doorway):
        return world.doorway_centre(item)
    if isinstance(item, Marker):
        centre = (item.pose.x, item.pose.y)
        return grid.nearest_free(centre, within=1.0, region=region) or centre
    if isinstance(item, Place):
        inside = np.zeros_like(grid.blocked)
        inside[np.ix_((grid.ys >= item.min[1]) & (grid.ys <= item.max[1]),
                      (grid.xs >= item.min[0]) & (grid.xs <= item.max[0]))] = True
        reach = max(item.max[0] - item.min[0], item.max[1] - item.min[1])
        for within_region in (region, None):  # unreachable: still a goal, so that plan_to says so
            spot = grid.nearest_free(item.centre, within=reach, region=within_region, mask=inside)
            if spot is not None:
                return spot
        raise PlanError(f"there is no free floor in {item.name!r}")
    distance, facing, (rows, cols) = grid.distance_to(item)
    free = ~grid.blocked[rows, cols]
    reachable = free & (grid.components[rows, cols] == region) if region else free
    ring = np.abs(distance - STANDOFF) <= 0.75 * grid.resolution
    # Best: on the ring, reachable, squarely in front of a side; then relax one wish at a time.
    for candidates in (reachable & ring & facing, reachable & ring, free & ring, reachable, free):
        if candidates.any():
            break
    else:
        raise PlanError(f"there is nowhere free to stand near {item.name!r}")
    x, y = np.meshgrid(grid.xs[cols], grid.ys[rows])
    # Among the ring of standing points, the one nearest the robot, then the nearest the body.
    score = np.where(candidates, np.hypot(x - here[0], y - here[1]) + 10.0 * np.abs(distance - STANDOFF), np.inf)
    best = np.unravel_index(int(np.argmin(score)), score.shape)
    return (float(x[best]), float(y[best]))


def plan_to(world: World, start_xy: Vec2, name: str) -> list[Vec2]:
    """Waypoints from `start_xy` to where "go to <name>" ends; PlanError naming it when there is no way."""
    goal = goal_for(world, name, from_xy=start_xy)
    path = plan(world, start_xy, goal)
    if path is None:
        item = _lookup(world, name)
        raise PlanError(f"there is no way from ({start_xy[0]:.2f}, {start_xy[1]:.2f}) to {item.name!r} "
                        f"at ({goal[0]:.2f}, {goal[1]:.2f}): it is walled off")
    return path


# -- what cannot be reached ------------------------------------------------------------
@lru_cache(maxsize=8)
def unreachable(world: World) -> dict[str, str]:
    """Every landmark the robot cannot get to from its start, with why, as the robot would say it.

    The world may say why (a place's `unreachable`: "the storeroom is locked"); a thing inside such a
    place says the same of its room; anything else cut off is "walled off".
    """
    grid = grid_for(world)
    snapped = grid.nearest_free((world.start.x, world.start.y))
    region = grid.region(snapped) if snapped is not None else -1
    out: dict[str, str] = {}
    for name in world.landmark_names():
        item = world.find(name)
        try:  # reachable when where "go to X" ends is in the start's free region: no search needed
            goal = goal_for(world, name)
            if grid.is_free(goal) and grid.region(goal) == region:
                continue
            reason = "walled off"
        except PlanError as err:
            reason = str(err)
        if isinstance(item, Place) and item.unreachable:
            out[name] = item.unreachable
            continue
        if isinstance(item, Body | Marker):
            room = world.room_of(item.pose.x, item.pose.y)
            if room is not None and room.unreachable:
                out[name] = f"it is in the {room.name}, and {room.unreachable}"
                continue
        out[name] = "there is no way there: it is walled off" if "walled off" in reason else reason
    return out


def why_unreachable(world: World, name: str) -> str | None:
    """Why "go to <name>" cannot be done in `world`, or None when it can (or there is no such landmark)."""
    item = world.find(name)
    if item is None:
        return None
    return unreachable(world).get(item.name)

