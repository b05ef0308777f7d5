"""What an errand's words mean in a world: every room of a kind in the order to visit them, who works where.

"Check every meeting room" is expanded when the task is built, not looped over at run time
(docs/SEMANTICS.md, "Every room of a kind"): the world is known then, so the program holds one visit
per room, nearest first, and the checker, the read-back and the recording see each one.  Rooms the
robot cannot get into are left out, each with the reason, for the builder to say.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from .planner import goal_for, grid_for, why_unreachable
from .world import Person, Place, Vec2, World


@dataclass(frozen=True)
class Visits:
    """The landmarks of a kind in the order to visit them, and those left out with why."""

    order: list[str]
    left_out: dict[str, str]


COARSE = 5
"""Grid cells per side of a cell of the distance field that orders visits (25 cm on the usual grid)."""


def distances_from(world: World, xy: Vec2) -> NDArray[np.float64]:
    """Walking distance (m) from `xy` to every cell of a coarse copy of the planner's grid.

    A breadth-first wavefront over cells of `COARSE` x `COARSE` (free where any fine cell is: a
    doorway stays open), with numpy doing a whole front at a time: tens of milliseconds for the
    building, where a plan to each of fourteen offices would take a second.  Good for ordering
    visits; the robot still drives the planner's path.
    """
    grid = grid_for(world)
    k = COARSE
    rows, cols = -(-grid.rows // k), -(-grid.cols // k)
    fine = np.zeros((rows * k, cols * k), dtype=bool)
    fine[:grid.rows, :grid.cols] = ~grid.blocked
    free = np.asarray(fine.reshape(rows, k, cols, k).any(axis=(1, 3)), dtype=bool)
    dist = np.full((rows, cols), np.inf)
    r, c = grid.cell(grid.nearest_free(xy) or xy)
    front = np.zeros_like(free)
    front[r // k, c // k] = True
    step, d = grid.resolution * k, 0.0
    while front.any():
        dist[front] = d
        grown = front.copy()
        grown[1:, :] |= front[:-1, :]
        grown[:-1, :] |= front[1:, :]
        grown[:, 1:] |= front[:, :-1]
        grown[:, :-1] |= front[:, 1:]
        front = grown & free & np.isinf(dist)
        d += step
    return dist


def every(world: World, kind: str, from_xy: Vec2 | None = None) -> Visits:
    """Every room or thing of `kind`, nearest first: from where the robot is, each next one the nearest
    (walking, not as the crow flies) to the one before."""
    here = from_xy or (world.start.x, world.start.y)
    todo: list[str] = []
    left_out: dict[str, str] = {}
    for item in world.of_kind(kind):
        why = why_unreachable(world, item.name)
        if why:
            left_out[item.name] = why
        else:
            todo.append(item.name)
    grid = grid_for(world)
    goals = {name: goal_for(world, name) for name in todo}
    order: list[str] = []
    while todo:
        field = distances_from(world, here)
        costs = []
        for name in todo:
            r, c = grid.cell(goals[name])
            costs.append((float(field[r // COARSE, c // COARSE]), todo.index(name), name))
        _, _, best = min(costs)
        order.append(best)
        todo.remove(best)
        here = goals[best]
    return Visits(order, left_out)


def people_in(world: World, room: str) -> list[Person]:
    """Who works in a room (present today or not), in the file's order."""
    place = world.find(room)
    if not isinstance(place, Place):
        return []
    return [p for p in world.people if p.room == place.name]
