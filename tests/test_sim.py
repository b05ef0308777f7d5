"""The simulated TurtleBot: motions closed-loop on the pose, sensing, faults, determinism."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from paths import COFFEE

from interpreter.ast import Call
from interpreter.diagnostics import IGLError
from interpreter.executor import Budget
from interpreter.syntax import parse
from sim.robot import SimRobot
from sim.run import RunOptions, RunReport, run_program
from sim.world import World, load_world

ROOM = World.model_validate({
    "name": "room", "floor": {"max": [10, 6]},
    "walls": [{"name": "east", "start": [9, 0], "end": [9, 6]},
              {"name": "screen", "start": [5, 0.5], "end": [5, 2.5], "height": 1.5}],
    "landmarks": [
        {"kind": "marker", "name": "landmark[1]", "colour": "red", "pose": {"x": 3, "y": 3}},
        {"kind": "body", "name": "crate", "colour": "brown", "size": [0.5, 0.5, 0.5], "pose": {"x": 6, "y": 4.5}},
        {"kind": "body", "name": "shovel", "colour": "orange", "size": [0.3, 0.3, 0.8], "pose": {"x": 6.5, "y": 1.5}},
        {"kind": "place", "name": "corner", "min": [7, 4], "max": [9, 6]},
    ],
    "start": {"x": 1, "y": 3},
})


def go(text: str, world: World = ROOM, **options: object) -> RunReport:
    opts = RunOptions(record=False, **options)  # type: ignore[arg-type]
    return run_program(parse(text), world, opts)


def program(*vertices: str) -> str:
    body = [f"V({i}, {v})" for i, v in enumerate(vertices, start=1)]
    return "P(" + body[0] + ", " + "::".join([*body[1:], "nil"]) + ")"


def test_get_coffee_runs_verbatim_in_the_coffee_world() -> None:
    report = run_program(parse(COFFEE), load_world("coffee"), RunOptions(record=False))
    assert report.status == "terminated" and report.vertex == 8
    assert report.said == ["Can I get a coffee please?"]


def test_the_same_program_gives_the_same_trajectory() -> None:
    first = run_program(parse(COFFEE), load_world("coffee"), RunOptions(record=False))
    again = run_program(parse(COFFEE), load_world("coffee"), RunOptions(record=False))
    assert first.pose == again.pose and first.sim_time_s == again.sim_time_s


@pytest.mark.parametrize(("move", "x", "y", "heading"), [
    ("Move(2, 0, 0, 0.5, 0.5)", 3.0, 3.0, 0.0),
    ("Move(-0.5, 0, 0, 0.3, 0.5)", 0.5, 3.0, 0.0),  # backs up, does not turn around
    ("Move(0, 1, 0, 0.5, 1.0)", 1.0, 4.0, 0.0),  # sideways: turn, drive, turn back
    ("Move(0, 0, 1.5708, 0.5, 1.0)", 1.0, 3.0, math.pi / 2),
    ("Move(1, 1, -0.7854, 0.5, 1.0)", 2.0, 4.0, -math.pi / 4),
])
def test_move_reaches_the_point_and_the_heading(move: str, x: float, y: float, heading: float) -> None:
    report = go(program(f"do {move} then 2", "end"))
    assert report.status == "terminated"
    assert report.pose["x"] == pytest.approx(x, abs=0.05) and report.pose["y"] == pytest.approx(y, abs=0.05)
    assert math.remainder(report.pose["heading"] - heading, 2 * math.pi) == pytest.approx(0, abs=0.03)


def test_moves_one_after_another_keep_the_heading_the_first_began_on() -> None:
    """Twelve half-metre moves in a row end on the line they started on: each keeps the heading the move before
    meant to end on, so the small heading error a move leaves (under its tolerance) does not add up."""
    moves = [f"do Move(0.5, 0, 0, 0.5, 0.5) then {i + 2}" for i in range(12)]
    report = go(program(*moves, "end"))
    assert report.status == "terminated"
    assert report.pose["x"] == pytest.approx(7.0, abs=0.08)
    assert report.pose["y"] == pytest.approx(3.0, abs=0.05)
    assert math.remainder(report.pose["heading"], 2 * math.pi) == pytest.approx(0, abs=0.02)


def test_move_counts_whole_turns() -> None:
    robot = SimRobot(ROOM)
    from interpreter.executor import Executor

    Executor(parse(program("do Move(0, 0, -12.5, 0.5, 2.0) then 2", "end")), robot).run()
    assert robot.turned == pytest.approx(-12.5, abs=0.03)
    robot.close()


def test_move_respects_the_speed_cap() -> None:
    robot = SimRobot(ROOM)
    from interpreter.executor import Executor

    speeds: list[float] = []
    robot.tick_listeners.append(lambda r: speeds.append(r.scene.robot.velocity()[0]))
    Executor(parse(program("do Move(3, 0, 0, 0.3, 0.5) then 2", "end")), robot).run()
    assert max(speeds) == pytest.approx(0.3, abs=0.02)
    # acceleration limited: no jump from 0 to 0.3 m/s in one 50 ms tick
    assert speeds[0] < 0.1
    robot.close()


def test_face_turns_to_a_compass_heading() -> None:
    report = go(program("do Face(-1.5708) then 2", "end"))
    assert report.pose["heading"] == pytest.approx(-math.pi / 2, abs=0.03)


def test_until_stop_holds_over_a_floor_marker() -> None:
    report = go(program('do Move(5, 0, 0, 0.5, 0.5) until Stop(0.1, "landmark[1]") then 2', "end"))
    assert report.status == "terminated"
    assert 2.75 <= report.pose["x"] <= 2.9  # marker (0.3 m across) centred at x = 3: edge at 2.85


def test_until_obstacle_stops_in_front_of_a_wall() -> None:
    report = go(program('do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 2', "end"))
    assert report.status == "terminated"
    edge = report.pose["x"] + 0.176  # the robot's front
    assert 8.95 - edge == pytest.approx(0.5, abs=0.05)  # the wall's face is at 8.95


def test_visible_from_the_camera_and_hidden_by_a_wall() -> None:
    robot = SimRobot(ROOM)
    try:
        # From the start, facing east: the crate is in view; the shovel is behind the screen wall.
        assert robot.sense(Call(name="Visible", args=("crate",))) is True
        assert robot.sense(Call(name="Visible", args=("shovel",))) is False
        assert robot.frame().segmentation.shape == (72, 96)
    finally:
        robot.close()
    # Facing away from the crate it is not visible either.
    report = go(program("do Face(3.1416) then 2", 'if Visible("crate") then 3 else 4',
                        'do Say("crate") then 4', "end"))
    assert report.said == []


def test_a_place_is_visible_from_inside() -> None:
    report = go(program('do Navigate("corner") then 2', 'if Visible("corner") then 3 else 4',
                        'do Say("in the corner") then 4', "end"))
    assert report.status == "terminated" and report.said == ["in the corner"]
    assert 7 <= report.pose["x"] <= 9 and 4 <= report.pose["y"] <= 6


def test_navigate_goes_around_a_wall_and_faces_the_landmark() -> None:
    report = go(program('do Navigate("shovel") then 2', "end"))
    assert report.status == "terminated"
    x, y = report.pose["x"], report.pose["y"]
    assert math.hypot(x - 6.5, y - 1.5) < 0.8  # in front of it
    bearing = math.atan2(1.5 - y, 6.5 - x)
    assert math.remainder(report.pose["heading"] - bearing, 2 * math.pi) == pytest.approx(0, abs=0.1)


def test_a_blocked_robot_fails_with_where_and_against_what() -> None:
    report = go(program("do Move(20, 0, 0, 0.5, 0.5) then 2", "end"))
    assert report.status == "action_failed" and report.vertex == 1
    assert "blocked at (8.7" in report.reason and "against the wall 'east'" in report.reason


def test_a_never_true_until_ends_at_the_budget_naming_the_vertex() -> None:
    report = go(program("do Move(0, 0, 0.5, 0.5, 0.5) until Stop(0.1, \"corner\") then 2", "end"),
                budget=Budget(max_sim_time=20))
    assert report.status == "budget" and report.vertex == 1 and "time budget" in report.reason
    assert report.summary.startswith("stopped by a budget at step 1")


def test_told_stops_a_task_when_the_person_says_so() -> None:
    report = go(program('do Move(0, 0, 0.5, 0.5, 0.5) until Told("stop") then 2', 'do Say("ok") then 3', "end"),
                tells=[(3.0, "please stop now")])
    assert report.status == "terminated" and report.said == ["ok"]
    assert 3.0 <= report.sim_time_s <= 3.2 + 1.0


def test_asked_goes_to_the_oracle() -> None:
    questions: list[str] = []

    def oracle(condition: Call, vertex: int) -> bool:
        questions.append(str(condition.args[0]))
        return False

    report = run_program(parse(program('if Asked("is the door open?") then 2 else 3', 'do Say("open") then 4',
                                       'do Say("closed") then 4', "end")), ROOM, RunOptions(record=False),
                         oracle=oracle)
    assert questions == ["is the door open?"] and report.said == ["closed"]


def test_photos_are_saved_with_the_run(tmp_path: Path) -> None:
    report = go(program("do Photo() then 2", "end"), run_dir=tmp_path)
    [photo] = report.photos
    data = Path(photo).read_bytes()
    assert data.startswith(b"\x89PNG") and len(data) > 1000


def test_unknown_landmarks_are_static_errors_with_a_did_you_mean() -> None:
    with pytest.raises(IGLError) as info:
        go(program('do Navigate("crat") then 2', "end"))
    [d] = info.value.diagnostics
    assert d.code == "world.unknown_landmark" and "did you mean 'crate'?" in d.message


OFFICE = load_world("office")


def test_office_until_obstacle_stops_in_front_of_the_hallway_end() -> None:
    report = go(program("do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 2", "end"), OFFICE)
    assert report.status == "terminated"
    front = report.pose["x"] + 0.176
    assert 10.45 - front == pytest.approx(0.5, abs=0.06)  # the hallway_end wall's face is at x = 10.45
    assert report.pose["y"] == pytest.approx(5.25, abs=0.1)  # eight 1 m legs, each aimed from its own start


def test_office_navigate_to_the_kitchen_goes_through_its_doorway() -> None:
    robot = SimRobot(OFFICE)
    from interpreter.executor import Executor

    try:
        result = Executor(parse(program('do Navigate("kitchen") then 2', "end")), robot).run()
        assert result.status == "terminated"
        kitchen = OFFICE.find("kitchen")
        door = OFFICE.find("kitchen door")
        assert kitchen is not None and door is not None
        from sim.geometry import distance_to

        x, y, _ = robot.pose()
        assert distance_to(OFFICE, kitchen, x, y) == 0.0  # arrived inside the kitchen
        dx, dy = OFFICE.doorway_centre(door)  # type: ignore[arg-type]
        crossing = [(px, py) for _, px, py, _ in robot.trajectory if abs(py - dy) < 0.05]
        assert crossing and all(abs(px - dx) < door.width / 2 - 0.1 for px, _ in crossing)  # type: ignore[union-attr]
    finally:
        robot.close()


def test_office_visible_in_view_and_hidden_by_a_wall() -> None:
    robot = SimRobot(OFFICE)
    try:
        assert robot.sense(Call(name="Visible", args=("red cone",))) is True
        assert robot.sense(Call(name="Visible", args=("crate",))) is False  # behind the office's north wall
    finally:
        robot.close()


def test_office_navigate_somewhere_walled_off_fails_clearly() -> None:
    report = go(program('do Navigate("storeroom") then 2', "end"), OFFICE)
    assert report.status == "action_failed"
    # the world says why: not a bare "no way", but what a person would be told
    assert "I can't get to 'storeroom': the storeroom is locked, and I can't open doors" in report.reason


def test_a_picture_of_the_barista_is_a_picture_of_the_barista(tmp_path: Path) -> None:
    """ "go to the kitchen and take a picture of the barista": LookAt then Photo, and the barista is in it."""
    from graphbuilder.translate import translate
    from sim.run import RunOptions, run_program
    from sim.world import load_world

    world = load_world("office")
    translation = translate("go to the kitchen and take a picture of the barista", world)
    assert translation.text == ('P(V(1, do Navigate("kitchen") then 2),\nV(2, do LookAt("barista") then 3)\n'
                                '::V(3, do Photo() then 4)\n::V(4, end)\n::nil)\n')
    assert translation.program is not None
    report = run_program(translation.program, world, RunOptions(run_dir=tmp_path / "run", record=False))
    assert report.status == "terminated"
    [photo] = report.photo_landmarks
    assert photo.startswith("barista (") and "% of the frame)" in photo  # the barista fills the most of it
    share = float(photo.split("barista (")[1].split("%")[0])
    assert share >= 5  # the barista fills a good part of the frame, not a corner of it


@pytest.mark.parametrize(("name", "hidden_at_least"), [("office", 20), ("building", 20), ("coffee", 0)])
def test_visible_hidden_behind_one_wall_is_what_the_render_says(name: str, hidden_at_least: int) -> None:
    """`Visible` answers "no" without rendering when one wall hides a landmark's whole box.  From random
    poses clear of the walls (where a robot can be), every landmark so judged hidden has no pixel in the
    full render, and `Visible` then agrees with the render's own count, for every landmark in view."""
    import random

    from sim.sensing import behind_one_wall, pixels_of, render
    from sim.world import Body, Marker

    world = load_world(name)
    robot = SimRobot(world)
    client, body = robot.scene.client, robot.scene.robot.id
    rng = random.Random(16)
    (x0, y0), (x1, y1) = world.floor.min, world.floor.max
    items = [lm for lm in world.landmarks if isinstance(lm, Body | Marker)]
    judged = 0
    try:
        poses = 0
        while poses < 120:
            x, y, yaw = rng.uniform(x0, x1), rng.uniform(y0, y1), rng.uniform(-math.pi, math.pi)
            client.resetBasePositionAndOrientation(body, [x, y, 0.0], client.getQuaternionFromEuler([0, 0, yaw]))
            client.performCollisionDetection()
            if robot.contacts():
                continue  # inside a wall or a landmark: no robot stands there
            poses += 1
            robot._frame = None  # a fresh render at this pose
            frame = render(robot.scene)
            for item in items:
                seen = pixels_of(frame, robot.scene.landmark_ids[item.name])
                if behind_one_wall(robot.scene, robot._corners(item)):
                    judged += 1
                    assert seen == 0, f"{item.name} called hidden from ({x:.2f}, {y:.2f}, {yaw:.2f}) with {seen} px"
                robot._frame = None
                assert robot.visible(item.name) == (seen >= robot.dims.camera.visible_min_pixels
                                                    and robot.world.find(item.name) is not None
                                                    and _within_range(robot, item)), item.name
    finally:
        robot.close()
    assert judged >= hidden_at_least  # the shortcut is taken where walls divide rooms (the coffee world's don't)


def _within_range(robot: SimRobot, item: object) -> bool:
    from sim.geometry import distance_to

    x, y, _ = robot.pose()
    return distance_to(robot.world, item, x, y) <= robot.dims.camera.visible_max_range  # type: ignore[arg-type]
