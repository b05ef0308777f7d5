"""Tours of a world: Navigate to its landmarks one after another, leg by leg, and say which legs failed.

What the tests and the navigation benchmark drive.  A leg is one `Navigate` behaviour ticked on a
`SimRobot` until it ends (no executor: a failed leg is noted and the robot is put where that leg should
have ended, so the tour goes on and every pair is tried).  `pair_tour` orders the landmarks so that
every ordered pair follows each other exactly once (an Euler circuit of the complete directed graph):
all pairs in one drive, each leg starting where a real previous leg ended.
"""

from __future__ import annotations

import math
import random
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from interpreter.behaviour import Status

from .behaviours import Navigate
from .planner import PlanError, goal_for, grid_for, plan_to
from .robot import SimRobot
from .world import Pose, World

LEG_TIMEOUT = 240.0
"""Simulated seconds a leg may take before it counts as failed (the longest leg in the building world
is about 60 m: two minutes at the Navigate speed, with turns)."""


@dataclass(frozen=True)
class Leg:
    start: str  # the landmark it set off from ("start" for the world's start pose)
    goal: str
    ok: bool
    why: str
    sim_time: float


def reachable_landmarks(world: World, from_xy: tuple[float, float] | None = None) -> list[str]:
    """Every landmark and doorway that a plan from the start (or `from_xy`) reaches, in the file's order."""
    here = from_xy or (world.start.x, world.start.y)
    out = []
    for name in world.landmark_names():
        try:
            plan_to(world, here, name)
        except PlanError:
            continue
        out.append(name)
    return out


def pair_tour(names: Sequence[str]) -> list[str]:
    """The names in an order in which every ordered pair (a, b), a != b, appears consecutively once.

    Hierholzer's algorithm on the complete directed graph: every vertex has as many edges in as out,
    so an Euler circuit exists.  It starts and ends at `names[0]`.
    """
    if len(names) < 2:
        return list(names)
    unused = {a: [b for b in reversed(names) if b != a] for a in names}
    stack, circuit = [names[0]], []
    while stack:
        here = stack[-1]
        if unused[here]:
            stack.append(unused[here].pop())
        else:
            circuit.append(stack.pop())
    circuit.reverse()
    return circuit


def random_start(world: World, rng: random.Random) -> Pose:
    """A random pose on free floor connected to the world's start: where a robot might be standing."""
    grid = grid_for(world)
    region = grid.region((world.start.x, world.start.y))
    rows, cols = (grid.components == region).nonzero()
    k = rng.randrange(len(rows))
    x, y = grid.centre((int(rows[k]), int(cols[k])))
    return Pose(x=x, y=y, heading=rng.uniform(-math.pi, math.pi))


def drive(world: World, goals: Iterable[str], start: Pose | None = None, *, first: str = "start") -> list[Leg]:
    """Navigate to each goal in turn from `start` (default the world's); one `Leg` per goal."""
    if start is not None:
        world = world.model_copy(update={"start": start})
    robot = SimRobot(world)
    legs: list[Leg] = []
    try:
        here = first
        for goal in goals:
            leg = _leg(robot, here, goal)
            legs.append(leg)
            if not leg.ok:
                _put(robot, world, goal, here)
            here = goal
    finally:
        robot.close()
    return legs


def _leg(robot: SimRobot, start: str, goal: str) -> Leg:
    behaviour = Navigate(robot, goal)
    t0 = robot.time
    behaviour.initialise()
    status = Status.RUNNING
    while status is Status.RUNNING and robot.time - t0 < LEG_TIMEOUT:
        status = behaviour.update()
        if status is Status.RUNNING:
            robot.tick()
    behaviour.terminate(status)
    robot.halt()
    why = behaviour.feedback if status is Status.FAILURE else ("" if status is Status.SUCCESS else "timed out")
    return Leg(start, goal, status is Status.SUCCESS, why, round(robot.time - t0, 3))


def _put(robot: SimRobot, world: World, goal: str, came_from: str) -> None:
    """After a failed leg, stand the robot where the leg should have ended, so the next leg is fair."""
    x, y, yaw = robot.pose()
    try:
        gx, gy = goal_for(world, goal, from_xy=(x, y))
    except PlanError:
        return
    client, body = robot.scene.client, robot.scene.robot.id
    (_, _, z), _ = client.getBasePositionAndOrientation(body)
    client.resetBasePositionAndOrientation(body, [gx, gy, z], client.getQuaternionFromEuler([0, 0, yaw]))
    client.resetBaseVelocity(body, [0, 0, 0], [0, 0, 0])


def summary(legs: Sequence[Leg]) -> str:
    failed = [leg for leg in legs if not leg.ok]
    lines = [f"{len(legs) - len(failed)} of {len(legs)} legs arrived"]
    lines += [f"  {leg.start} -> {leg.goal}: {leg.why}" for leg in failed[:20]]
    return "\n".join(lines)
