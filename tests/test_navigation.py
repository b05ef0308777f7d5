"""The robot gets there: one geometry for scene and planner, paths with room to spare, every pair of
landmarks driven, a robot that backs off and plans again, and places it cannot reach known in advance.

The all-pairs drives are the slow tests of this file (tens of seconds each); the navigation benchmark
(`python -m benchmarks --only navigation`) drives every pair of every world, the building included.
"""

from __future__ import annotations

import itertools
import math
import random
from pathlib import Path

import pytest
import yaml

from interpreter.behaviour import Status
from interpreter.syntax import parse
from sim.behaviours import Navigate
from sim.planner import (
    MARGIN,
    MAX_CELLS,
    PlanError,
    goal_for,
    grid_for,
    plan,
    plan_to,
    robot_radius,
    unreachable,
    why_unreachable,
)
from sim.robot import SimRobot
from sim.run import world_check
from sim.tours import drive, pair_tour, random_start, reachable_landmarks, summary
from sim.world import Place, World, load_world, load_world_file, world_names

WORLDS = world_names()


def _pieces_in_scene(world: World) -> list[tuple[tuple[float, ...], tuple[float, ...]]]:
    robot = SimRobot(world)
    try:
        client = robot.scene.client
        boxes = []
        for body in sorted(robot.scene.wall_ids):
            lo, hi = client.getAABB(body)
            boxes.append((tuple(round(v, 3) for v in lo[:2]), tuple(round(v, 3) for v in hi[:2])))
        return sorted(boxes)
    finally:
        robot.close()


@pytest.mark.parametrize("name", WORLDS)
def test_the_scene_builds_exactly_the_wall_pieces_the_planner_plans_around(name: str) -> None:
    world = load_world(name)
    expected = []
    for piece in world.wall_pieces():
        (cx, cy), (hl, ht), yaw = piece.centre, piece.half_extents, piece.heading
        ex = abs(hl * math.cos(yaw)) + abs(ht * math.sin(yaw))
        ey = abs(hl * math.sin(yaw)) + abs(ht * math.cos(yaw))
        expected.append(((round(cx - ex, 3), round(cy - ey, 3)), (round(cx + ex, 3), round(cy + ey, 3))))
    scene = _pieces_in_scene(world)
    assert len(scene) == len(expected)
    # pybullet pads every AABB by a small collision margin; nothing else may differ
    for (lo, hi), (elo, ehi) in zip(scene, sorted(expected), strict=True):
        assert all(abs(a - b) <= 0.03 for a, b in zip(lo + hi, elo + ehi, strict=True)), (lo, hi, elo, ehi)


@pytest.mark.parametrize("name", WORLDS)
def test_a_doorway_is_as_wide_in_the_scene_as_in_the_file(name: str) -> None:
    """Wall pieces end flat at a doorway: no 5 cm lip into the gap that the planner does not know of."""
    world = load_world(name)
    robot = SimRobot(world)
    try:
        client = robot.scene.client
        for door in world.doorways:
            wall = next(w for w in world.walls if w.name == door.wall)
            ux, uy = ((wall.end[0] - wall.start[0]) / wall.length, (wall.end[1] - wall.start[1]) / wall.length)
            cx, cy = world.doorway_centre(door)
            half = door.width / 2 - 0.005
            hit = client.rayTest([cx - ux * half, cy - uy * half, 0.5], [cx + ux * half, cy + uy * half, 0.5])[0]
            assert hit[0] == -1 or hit[0] not in robot.scene.wall_ids, (door.name, hit)
    finally:
        robot.close()


@pytest.mark.parametrize("name", WORLDS)
def test_every_path_keeps_the_robots_radius_and_a_margin_from_every_obstacle(name: str) -> None:
    world = load_world(name)
    grid = grid_for(world)
    start = (world.start.x, world.start.y)
    for target in reachable_landmarks(world):
        path = plan_to(world, start, target)
        for a, b in itertools.pairwise(path[1:]):  # the start may sit inside the inflation
            assert grid.line_clearance(a, b) >= robot_radius() + MARGIN - 1e-6, (target, a, b)


SMALL = [name for name in WORLDS if len(load_world(name).landmark_names()) <= 40]


def _pairs_planned(world: World, sources: list[str], targets: list[str]) -> None:
    for a in sources:
        here = goal_for(world, a)
        for b in targets:
            if a != b:
                path = plan_to(world, here, b)
                assert path[-1] == goal_for(world, b, from_xy=here), (a, b)


@pytest.mark.parametrize("name", SMALL)
def test_every_ordered_pair_of_reachable_landmarks_has_a_plan(name: str) -> None:
    """From where "go to A" ends, there is a way to every other B: the planner's half of all pairs."""
    world = load_world(name)
    names = reachable_landmarks(world)
    assert names
    _pairs_planned(world, names, names)


@pytest.mark.slow
def test_in_the_building_every_landmark_to_and_from_home_and_every_pair_of_rooms_has_a_plan() -> None:
    """The building has over a hundred landmarks (ten thousand pairs, the navigation benchmark's): here
    every one from home and back, and every ordered pair of rooms."""
    world = load_world("building")
    names = reachable_landmarks(world)
    rooms = [n for n in names if isinstance(world.find(n), Place)]
    assert len(rooms) >= 25
    _pairs_planned(world, ["home"], names)
    _pairs_planned(world, names, ["home"])
    _pairs_planned(world, rooms, rooms)


def test_a_pair_tour_has_every_ordered_pair_once() -> None:
    names = ["a", "b", "c", "d", "e"]
    tour = pair_tour(names)
    pairs = list(itertools.pairwise(tour))
    assert len(pairs) == len(set(pairs)) == len(names) * (len(names) - 1)
    assert all(a != b for a, b in pairs)


def _all_pairs(name: str, part: int, parts: int) -> None:
    world = load_world(name)
    tour = pair_tour(reachable_landmarks(world))
    cut = [round(i * (len(tour) - 1) / parts) for i in range(parts + 1)]
    legs = drive(world, tour[cut[part]:cut[part + 1] + 1])
    assert all(leg.ok for leg in legs), summary(legs)


@pytest.mark.slow
@pytest.mark.parametrize("part", [0, 1, 2])
def test_the_robot_drives_every_ordered_pair_of_office_landmarks(part: int) -> None:
    """Every ordered pair of the 17 reachable places and things, each leg from where the last one ended
    (a third of the pairs per test, so the suite's two workers share them)."""
    _all_pairs("office", part, 3)


def test_the_robot_drives_every_ordered_pair_of_coffee_landmarks() -> None:
    _all_pairs("coffee", 0, 1)


@pytest.mark.slow
@pytest.mark.parametrize("name", WORLDS)
def test_a_tour_of_every_landmark_in_a_random_order(name: str) -> None:
    world = load_world(name)
    names = reachable_landmarks(world)
    random.Random(f"tour {name}").shuffle(names)
    legs = drive(world, names)
    assert all(leg.ok for leg in legs), summary(legs)


@pytest.mark.slow
@pytest.mark.parametrize("name", WORLDS)
def test_from_random_start_poses(name: str) -> None:
    world = load_world(name)
    rng = random.Random(f"starts {name}")
    names = reachable_landmarks(world)
    for _ in range(3):
        start = random_start(world, rng)
        legs = drive(world, rng.sample(names, 3), start)
        assert all(leg.ok for leg in legs), f"from ({start.x:.2f}, {start.y:.2f}, {start.heading:.2f}):\n" + \
            summary(legs)


def test_office_tours_that_failed_at_doors_before_now_arrive() -> None:
    """The issue's case: Navigate("lab") then Navigate("office") failed every time, against office_north."""
    legs = drive(load_world("office"), ["lab", "office", "lab", "water bottle", "lab", "charging dock"])
    assert all(leg.ok for leg in legs), summary(legs)


def _obstacle(robot: SimRobot, x: float, y: float) -> int:
    client = robot.scene.client
    shape = client.createCollisionShape(client.GEOM_BOX, halfExtents=[0.3, 0.3, 0.5])
    body = int(client.createMultiBody(0, shape, -1, basePosition=[x, y, 0.5]))
    robot.scene.names[body] = "a trolley someone left"
    return body


def _run(behaviour: Navigate, robot: SimRobot, seconds: float, each_tick: object = None) -> Status:
    behaviour.initialise()
    status = Status.RUNNING
    while status is Status.RUNNING and robot.time < seconds:
        status = behaviour.update()
        if status is Status.RUNNING:
            robot.tick()
            if callable(each_tick):
                each_tick()
    behaviour.terminate(status)
    return status


def test_blocked_by_something_that_goes_away_it_backs_off_plans_again_and_arrives() -> None:
    world = load_world("office")
    robot = SimRobot(world)
    try:
        trolley = _obstacle(robot, 4.0, 5.25)  # on the straight line east, unknown to the planner
        go = Navigate(robot, "lab door")
        backed = []

        def clear_once_backed_off() -> None:
            if go.backing is not None and not backed:
                backed.append(robot.time)
                robot.scene.client.removeBody(trolley)

        assert _run(go, robot, 120.0, clear_once_backed_off) is Status.SUCCESS, go.feedback
        assert backed and go.retries == 1
        x, y, _ = robot.pose()
        assert math.dist((x, y), world.doorway_centre(world.doorways[1])) < 0.1
    finally:
        robot.close()


def test_blocked_for_good_it_fails_saying_where_and_against_what() -> None:
    world = load_world("office")
    robot = SimRobot(world)
    try:
        _obstacle(robot, 4.0, 5.25)
        go = Navigate(robot, "lab door")
        assert _run(go, robot, 120.0) is Status.FAILURE
        assert go.retries == Navigate.RETRIES
        assert "blocked at (" in go.feedback and "against a trolley someone left" in go.feedback
        assert f"backed off and planned again {Navigate.RETRIES} times" in go.feedback
    finally:
        robot.close()


# -- what cannot be reached, known before a run ---------------------------------------------
def test_the_world_says_which_places_cannot_be_reached_and_why() -> None:
    office = load_world("office")
    assert unreachable(office) == {"storeroom": "the storeroom is locked, and I can't open doors"}
    assert why_unreachable(office, "the store room") == "the storeroom is locked, and I can't open doors"
    assert why_unreachable(office, "kitchen") is None
    assert why_unreachable(office, "no such place") is None


def test_a_place_walled_off_with_no_reason_given_is_said_to_be_walled_off(tmp_path: Path) -> None:
    data = {"name": "pocket", "floor": {"max": [6, 4]},
            "walls": [{"name": "divider", "start": [3, 0], "end": [3, 4]}],
            "landmarks": [{"kind": "place", "name": "east", "min": [3, 0], "max": [6, 4]},
                          {"kind": "body", "name": "safe", "size": [0.5, 0.5, 1.0], "pose": {"x": 5, "y": 2}}],
            "start": {"x": 1, "y": 2}}
    path = tmp_path / "pocket.yaml"
    path.write_text(yaml.safe_dump(data))
    world = load_world_file(path)
    assert why_unreachable(world, "east") == "there is no way there: it is walled off"
    data["landmarks"][0]["unreachable"] = "the east half is sealed off"
    path.write_text(yaml.safe_dump(data))
    world = load_world_file(path)
    assert why_unreachable(world, "safe") == "it is in the east, and the east half is sealed off"


def test_the_checker_warns_before_a_run_that_goes_where_it_cannot() -> None:
    program = parse('P(V(1, do Navigate("storeroom") then 2), V(2, end)::nil)')
    found = [d for d in world_check(program, load_world("office")) if d.code == "world.unreachable"]
    assert [d.severity for d in found] == ["warning"]
    assert "the storeroom is locked" in found[0].message
    fine = parse('P(V(1, do Navigate("kitchen") then 2), V(2, end)::nil)')
    assert not [d for d in world_check(fine, load_world("office")) if d.code == "world.unreachable"]


# -- the grid is bounded ----------------------------------------------------------------------
def _floor(tmp_path: Path, side: float) -> World:
    data = {"name": "vast", "floor": {"max": [side, side]}, "start": {"x": 1, "y": 1},
            "landmarks": [{"kind": "marker", "name": "far", "pose": {"x": side - 1, "y": side - 1}}]}
    path = tmp_path / f"vast-{side:g}.yaml"
    path.write_text(yaml.safe_dump(data))
    return load_world_file(path)


def test_a_large_floor_is_planned_on_a_coarser_grid_within_the_cell_budget(tmp_path: Path) -> None:
    world = _floor(tmp_path, 150.0)
    grid = grid_for(world)
    assert grid.rows * grid.cols <= MAX_CELLS
    assert 0.05 < grid.resolution <= 0.1
    route = plan(world, (1.0, 1.0), (149.0, 149.0))
    assert route is not None and route[-1] == (149.0, 149.0)


@pytest.mark.parametrize("side", [5000.0, 1e7])
def test_a_floor_too_large_to_plan_on_is_refused_clearly(tmp_path: Path, side: float) -> None:
    world = _floor(tmp_path, side)
    with pytest.raises(PlanError, match=r"the floor of world 'vast' is .* too large to plan a way across"):
        plan_to(world, (1.0, 1.0), "far")
    robot = SimRobot(world)
    try:
        go = Navigate(robot, "far")
        assert _run(go, robot, 5.0) is Status.FAILURE and "too large to plan" in go.feedback
    finally:
        robot.close()
