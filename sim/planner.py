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

import heapq
import itertools
import math
from collections.abc import Callable, Sequence
from functools import cache, cached_property, lru_cache
from pathlib import Path

import numpy as np
import yaml
from numpy.typing import NDArray

from sim.world import Body, Doorway, Marker, Place, Vec2, World

RESOLUTION = 0.05
"""Metres per grid cell: a tenth of a doorway's free width after inflation, fine enough for a 0.9 m door."""
MARGIN = 0.05
"""Clearance beyond the robot's radius, so a path does not graze walls the controller may overshoot."""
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


def _wall_shape(start: Vec2, end: Vec2, thickness: float) -> Shape:
    """A built wall piece: a box along the segment, as thick as the wall, ending flat at a doorway."""
    centre = ((start[0] + end[0]) / 2, (start[1] + end[1]) / 2)
    half = (math.dist(start, end) / 2, thickness / 2)
    heading = math.atan2(end[1] - start[1], end[0] - start[0])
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
        self.resolution = resolution
        self.inflation = robot_radius() + MARGIN if inflation is None else inflation
        self.origin: Vec2 = world.floor.min
        x0, y0 = world.floor.min
        x1, y1 = world.floor.max
        self.cols = math.ceil((x1 - x0) / resolution - 1e-9)
        self.rows = math.ceil((y1 - y0) / resolution - 1e-9)
        self.xs: FloatArray = x0 + (np.arange(self.cols, dtype=np.float64) + 0.5) * resolution
        self.ys: FloatArray = y0 + (np.arange(self.rows, dtype=np.float64) + 0.5) * resolution
        self.occupied: BoolArray = np.zeros((self.rows, self.cols), dtype=bool)
        self.blocked: BoolArray = np.zeros((self.rows, self.cols), dtype=bool)
        for distance, box in self.shapes():
            self._stamp(distance, box)
        # The floor ends: the centre keeps the robot's radius from its edge even where no wall stands.
        edge = self.inflation
        self.blocked[:, (self.xs < x0 + edge) | (self.xs > x1 - edge)] = True
        self.blocked[(self.ys < y0 + edge) | (self.ys > y1 - edge), :] = True

    def shapes(self) -> list[Shape]:
        """Every obstacle: the built pieces of the walls (doorways cut out) and the bodies."""
        out = [_wall_shape(a, b, wall.thickness) for wall, a, b in self.world.wall_segments()]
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
        rows, cols = self._window(box, self.inflation + self.resolution)
        x, y = np.meshgrid(self.xs[cols], self.ys[rows])
        d = distance(x, y)
        self.occupied[rows, cols] |= d <= 0.0
        self.blocked[rows, cols] |= d <= self.inflation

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

    @cached_property
    def padded_free(self) -> bytes:
        """Free cells as bytes, row by row, with a blocked border one cell wide: what A* walks on."""
        padded = np.zeros((self.rows + 2, self.cols + 2), dtype=np.uint8)
        padded[1:-1, 1:-1] = ~self.blocked
        return padded.tobytes()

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
        """Whether the segment a-b crosses only free cells: every cell it passes through, exactly.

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
            return False
        return not bool(self.blocked[rows, cols].any())


@lru_cache(maxsize=8)
def grid_for(world: World) -> Grid:
    """The world's grid, built once: building costs tens of milliseconds, planning is then cheap."""
    return Grid(world)


# -- search ------------------------------------------------------------------------
_SQRT2 = math.sqrt(2.0)


def _astar(grid: Grid, start: tuple[int, int], goal: tuple[int, int]) -> list[tuple[int, int]] | None:
    """Cells from start to goal, 8-connected without cutting corners; None when there is no way.

    Works on the flat, padded grid (a blocked border, so no bounds checks) with bytes and lists
    rather than numpy scalars: the inner loop is the whole cost of planning.
    """
    width = grid.cols + 2
    free = grid.padded_free
    s = (start[0] + 1) * width + start[1] + 1
    g_idx = (goal[0] + 1) * width + goal[1] + 1
    # Octile distance to the goal for every cell, nudged up by 0.1% so that among equal-cost cells
    # the search prefers the one nearer the goal (far fewer expansions in open rooms).
    rr, cc = np.divmod(np.arange(len(free)), width)
    dr, dc = np.abs(rr - (goal[0] + 1)), np.abs(cc - (goal[1] + 1))
    h: list[float] = ((dr + dc + (_SQRT2 - 2) * np.minimum(dr, dc)) * 1.001).tolist()

    orthogonal = (1, -1, width, -width)
    diagonal = ((width + 1, width, 1), (width - 1, width, -1), (-width + 1, -width, 1), (-width - 1, -width, -1))
    g: dict[int, float] = {s: 0.0}
    came: dict[int, int] = {}
    closed = bytearray(len(free))
    heap: list[tuple[float, int]] = [(h[s], s)]
    push, pop = heapq.heappush, heapq.heappop
    while heap:
        _, cur = pop(heap)
        if closed[cur]:
            continue
        if cur == g_idx:
            cells = [cur]
            while cur in came:
                cur = came[cur]
                cells.append(cur)
            cells.reverse()
            return [(i // width - 1, i % width - 1) for i in cells]
        closed[cur] = 1
        base = g[cur]
        for off in orthogonal:
            nb = cur + off
            if free[nb] and not closed[nb]:
                cost = base + 1.0
                if cost < g.get(nb, math.inf):
                    g[nb] = cost
                    came[nb] = cur
                    push(heap, (cost + h[nb], nb))
        for off, a, b in diagonal:
            nb = cur + off
            if free[nb] and free[cur + a] and free[cur + b] and not closed[nb]:
                cost = base + _SQRT2
                if cost < g.get(nb, math.inf):
                    g[nb] = cost
                    came[nb] = cur
                    push(heap, (cost + h[nb], nb))
    return None


def _shortcut(grid: Grid, points: Sequence[Vec2]) -> list[Vec2]:
    """Keep only the turns: drop every point the previous kept one can see past (string pulling)."""
    if len(points) <= 2:
        return list(points)
    out = [points[0]]
    anchor = 0
    for j in range(2, len(points)):
        if not grid.line_is_free(points[anchor], points[j]):
            anchor = j - 1
            out.append(points[anchor])
    out.append(points[-1])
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
