"""The planner on real worlds: paths go through doorways, keep clear of walls, and fail clearly."""

from __future__ import annotations

import itertools
import math
import time
from pathlib import Path

import pytest
import yaml

from sim.planner import (
    STANDOFF,
    PlanError,
    goal_for,
    grid_for,
    path_length,
    plan,
    plan_to,
    robot_radius,
)
from sim.world import Body, Doorway, Marker, Place, World, load_world, load_world_file

Vec2 = tuple[float, float]


def _office() -> World:
    return load_world("office")


def _start(world: World) -> Vec2:
    return (world.start.x, world.start.y)


def _samples(path: list[Vec2], step: float = 0.01) -> list[Vec2]:
    """Points every `step` metres along the path's straight legs: what the robot drives over."""
    out: list[Vec2] = []
    for a, b in itertools.pairwise(path):
        n = max(1, math.ceil(math.dist(a, b) / step))
        out += [(a[0] + (b[0] - a[0]) * i / n, a[1] + (b[1] - a[1]) * i / n) for i in range(n)]
    return [*out, path[-1]]


def _segment_distance(p: Vec2, a: Vec2, b: Vec2) -> float:
    ax, ay = b[0] - a[0], b[1] - a[1]
    t = max(0.0, min(1.0, ((p[0] - a[0]) * ax + (p[1] - a[1]) * ay) / (ax * ax + ay * ay)))
    return math.dist(p, (a[0] + ax * t, a[1] + ay * t))


def test_robot_radius_comes_from_the_robot_file() -> None:
    assert robot_radius() == pytest.approx(0.176)
    assert grid_for(_office()).inflation > robot_radius()


def test_the_grid_is_built_once_per_world() -> None:
    assert grid_for(_office()) is grid_for(load_world("office"))
    grid = grid_for(_office())
    assert grid.resolution == pytest.approx(0.05)
    assert grid.blocked.shape == (200, 320)
    # Inflation only adds: every occupied cell is blocked; markers and places are free floor.
    assert not (grid.occupied & ~grid.blocked).any()
    dock = _office().find("charging dock")
    assert isinstance(dock, Marker) and grid.is_free((dock.pose.x, dock.pose.y))
    crate = _office().find("crate")
    assert isinstance(crate, Body)
    assert grid.occupied[grid.cell((crate.pose.x, crate.pose.y))]


def test_a_path_to_the_kitchen_goes_through_the_kitchen_door() -> None:
    office = _office()
    path = plan_to(office, _start(office), "kitchen")
    door = office.find("kitchen door")
    kitchen = office.find("kitchen")
    assert isinstance(door, Doorway) and isinstance(kitchen, Place)
    assert path[0] == _start(office)
    end = path[-1]
    assert kitchen.min[0] < end[0] < kitchen.max[0] and kitchen.min[1] < end[1] < kitchen.max[1]
    centre = office.doorway_centre(door)
    through = [p for p in _samples(path) if abs(p[1] - centre[1]) < 0.02]
    assert through, "the path never reaches the kitchen's wall line"
    assert all(math.dist(p, centre) < door.width / 2 for p in through)
    # Simplified: a handful of waypoints, not a cell per 5 cm; and not absurdly long.
    assert 3 <= len(path) <= 10
    straight = math.dist(path[0], path[-1])
    assert straight < path_length(path) < 2 * straight


def test_paths_never_cross_an_inflated_cell_or_come_near_a_wall() -> None:
    office = _office()
    grid = grid_for(office)
    segments = office.wall_segments()
    for name in ("kitchen", "barista", "lab", "blue cone", "door", "office", "water bottle", "charging dock",
                 "shovel", "hard hats", "office door", "lab door"):
        path = plan_to(office, _start(office), name)
        for p in _samples(path):
            assert grid.is_free(p), (name, p)
            clearance = min(_segment_distance(p, a, b) - wall.thickness / 2 for wall, a, b in segments)
            assert clearance > robot_radius(), (name, p, clearance)


def test_no_path_into_the_walled_off_storeroom() -> None:
    office = _office()
    with pytest.raises(PlanError, match=r"storeroom.*walled off"):
        plan_to(office, _start(office), "storeroom")
    store = office.find("storeroom")
    assert isinstance(store, Place)
    assert plan(office, _start(office), store.centre) is None
    # ...and the other way round: from inside, there is no way out either.
    assert plan(office, store.centre, _start(office)) is None


def test_a_walled_off_pocket_in_a_test_world(tmp_path: Path) -> None:
    data = {
        "name": "pocket", "floor": {"max": [6, 4]},
        "walls": [{"name": "divider", "start": [3, 0], "end": [3, 4]}],
        "landmarks": [{"kind": "body", "name": "safe", "size": [0.5, 0.5, 1.0], "pose": {"x": 5, "y": 2}},
                      {"kind": "marker", "name": "x", "pose": {"x": 4.5, "y": 1}}],
        "start": {"x": 1, "y": 2},
    }
    path = tmp_path / "pocket.yaml"
    path.write_text(yaml.safe_dump(data))
    world = load_world_file(path)
    with pytest.raises(PlanError, match="'safe'"):
        plan_to(world, (1, 2), "safe")
    with pytest.raises(PlanError, match="'x'"):
        plan_to(world, (1, 2), "x")
    # With a doorway cut, the same trip works.
    data["doorways"] = [{"name": "gap", "wall": "divider", "at": 2.0}]
    path.write_text(yaml.safe_dump(data))
    route = plan_to(load_world_file(path), (1, 2), "x")
    assert route[-1] == (4.5, 1.0)


def test_unknown_landmarks_and_points_off_the_floor() -> None:
    office = _office()
    with pytest.raises(PlanError, match="no landmark called 'sofa' in world 'office'; known: barista"):
        goal_for(office, "sofa")
    with pytest.raises(PlanError, match="off the floor"):
        plan(office, (-3.0, 5.0), (2.0, 5.0))


def test_goal_for_each_kind_of_landmark() -> None:
    office = _office()
    grid = grid_for(office)
    start = _start(office)
    # A body: a free point at the standoff from its surface, on the side the robot comes from.
    for name in ("barista", "crate", "red cone", "door", "hard hats", "coffee machine"):
        body = office.find(name)
        assert isinstance(body, Body)
        goal = goal_for(office, name)
        assert grid.is_free(goal), name
        assert grid.region(goal) == grid.region(start), name
        if body.shape == "box":
            hx, hy = body.size[0] / 2, body.size[1] / 2
            surface = math.hypot(max(abs(goal[0] - body.pose.x) - hx, 0), max(abs(goal[1] - body.pose.y) - hy, 0))
            # squarely in front of a side, not off a corner
            assert abs(goal[0] - body.pose.x) <= hx + 1e-9 or abs(goal[1] - body.pose.y) <= hy + 1e-9, name
        else:
            surface = math.dist(goal, (body.pose.x, body.pose.y)) - body.size[0] / 2
        assert surface == pytest.approx(STANDOFF, abs=0.05), name
    # The red cone in the hallway is approached from the hallway's west, where the robot is.
    cone = office.find("red cone")
    assert isinstance(cone, Body)
    assert goal_for(office, "red cone")[0] < cone.pose.x
    assert goal_for(office, "red cone", from_xy=(9.0, 5.25))[0] > cone.pose.x
    # A marker: its centre.  A place: free floor inside it, near its centre.  A doorway: its centre.
    assert goal_for(office, "the charging dock") == (14.5, 1.0)
    lab = office.find("lab")
    assert isinstance(lab, Place)
    spot = goal_for(office, "lab")
    assert lab.min[0] < spot[0] < lab.max[0] and lab.min[1] < spot[1] < lab.max[1] and grid.is_free(spot)
    assert math.dist(spot, lab.centre) < 0.5
    assert goal_for(office, "the lab doorway") == (8.0, 6.5)


def test_plans_start_a_little_inside_the_inflation() -> None:
    """A robot that stopped close to a wall can still leave: the start snaps to the nearest free cell."""
    office = _office()
    near_wall = (3.0, 6.5 - 0.05 - 0.2)  # 0.2 m from hallway_north's face: inside the inflated band
    assert not grid_for(office).is_free(near_wall)
    path = plan(office, near_wall, (9.0, 5.0))
    assert path is not None and path[0] == near_wall and grid_for(office).is_free(path[1])


def test_planning_across_the_office_is_fast() -> None:
    office = _office()
    grid_for(office)
    t = time.process_time()  # CPU time: what planning costs, however busy the machine is
    path = plan(office, (15.5, 0.5), (0.5, 9.5))  # far corner to far corner, through two doorways
    elapsed = time.process_time() - t
    assert path is not None and path_length(path) > 17
    assert elapsed < 1.0, f"{elapsed:.2f} s of CPU"
