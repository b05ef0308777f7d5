"""The rerun recording of a run, read back from the .rrd file as a viewer would see it."""

from __future__ import annotations

import itertools
import math
import warnings
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import rerun as rr
from paths import ROOT
from rerun.chunk import RrdReader

from interpreter.describe import vertex_label
from interpreter.executor import Budget, Executor, RunResult
from interpreter.syntax import parse
from sim.graph_layout import box as label_box
from sim.graph_layout import wrap
from sim.recording import FRAME_WAIT, TIMELINE, Recorder
from sim.robot import SimRobot
from sim.turtlebot import turtlebot2
from sim.world import WORLDS, World, load_world

ROOM = World.model_validate({
    "name": "room", "floor": {"max": [10, 6]},
    "walls": [{"name": "north", "start": [0, 6], "end": [10, 6]}],
    "doorways": [{"name": "north door", "wall": "north", "at": 5}],
    "landmarks": [
        {"kind": "marker", "name": "landmark[1]", "colour": "red", "pose": {"x": 2.5, "y": 3}},
        {"kind": "body", "name": "crate", "colour": "brown", "size": [0.5, 0.5, 0.5], "pose": {"x": 5, "y": 3}},
        {"kind": "place", "name": "kitchen", "colour": "green", "min": [7, 0], "max": [10, 2]},
    ],
    "start": {"x": 1, "y": 3},
})

SHORT = ('P(V(1, do Move(2, 0, 0, 0.5, 0.5) until Stop(0.1, "landmark[1]") then 2), '
         'V(2, if Visible("crate") then 3 else 4)::V(3, do Say("hello") then 4)::V(4, end)::nil)')
CIRCLES = 'P(V(1, do Move(1.5, 0, 1.5708, 0.4, 0.8) then 1), nil)'  # drives until a budget stops it


# -- reading a recording back ----------------------------------------------------
@dataclass
class Entity:
    """One entity's data: static columns, and temporal rows in time order."""

    static: dict[str, Any] = field(default_factory=dict)
    rows: list[tuple[float, dict[str, Any]]] = field(default_factory=list)  # (sim_time s, column -> value)

    def column(self, name: str) -> list[Any]:
        return [cols[name] for _, cols in self.rows if cols.get(name) is not None]

    def values(self, name: str) -> list[Any]:
        """The single instance each row holds (a text line, a scalar)."""
        return [v[0] for v in self.column(name)]

    def times(self, name: str) -> list[float]:
        return [t for t, cols in self.rows if cols.get(name) is not None]


def read(path: Path, store: str = "recording", timeline: str = TIMELINE) -> dict[str, Entity]:
    """Every entity's data; temporal rows on `timeline` (sim_time in seconds; a sequence as it is)."""
    scale = 1e9 if timeline == TIMELINE else 1.0
    reader = RrdReader(path)
    entry = reader.recordings()[0] if store == "recording" else reader.blueprints()[0]
    out: dict[str, Entity] = {}
    pending: dict[str, list[tuple[int, bytes, dict[str, Any]]]] = {}
    for chunk in reader.stream(store=entry):
        batch = chunk.to_record_batch()
        index = {"rerun.controls.RowId", *chunk.timeline_names}
        names = [n for n in batch.schema.names if n not in index]
        entity = out.setdefault(chunk.entity_path, Entity())
        if chunk.is_static or timeline not in chunk.timeline_names:  # (the blueprint has wall-clock time)
            for n in names:
                entity.static[n] = batch.column(n).to_pylist()[-1]
            continue
        times = batch.column(timeline).cast("int64").to_pylist()
        row_ids = batch.column("rerun.controls.RowId").to_pylist()
        columns = {n: batch.column(n).to_pylist() for n in names}
        for i, t in enumerate(times):
            pending.setdefault(chunk.entity_path, []).append((t, row_ids[i], {n: columns[n][i] for n in names}))
    for path_, rows in pending.items():
        rows.sort(key=lambda r: (r[0], r[1]))  # row ids grow with logging order
        out[path_].rows = [(t / scale, cols) for t, _, cols in rows]
    return out


def part(name: str) -> str:
    return rr.escape_entity_path_part(name)


@dataclass
class Run:
    path: Path
    robot: SimRobot
    recorder: Recorder
    result: RunResult
    pose: tuple[float, float, float]  # robot.pose() at the end, before the physics is closed
    data: dict[str, Entity]


def record(path: Path, text: str, world: World = ROOM, *, seconds: float = 60.0, camera_hz: float = 4.0,
           own_camera_hz: float | None = None) -> Run:
    """A recorded run; the recorder renders its own frames at `camera_hz` too unless told otherwise."""
    program = parse(text)
    robot = SimRobot(world)
    recorder = Recorder(path, world, program, camera_hz=camera_hz,
                        own_camera_hz=camera_hz if own_camera_hz is None else own_camera_hz)
    recorder.attach(robot)
    result = Executor(program, robot, listeners=[recorder.on_event], budget=Budget(max_sim_time=seconds)).run()
    recorder.close()
    pose = robot.pose()
    robot.close()
    return Run(path, robot, recorder, result, pose, read(path))


@pytest.fixture(scope="module")
def short(tmp_path_factory: pytest.TempPathFactory) -> Run:
    return record(tmp_path_factory.mktemp("rec") / "short.rrd", SHORT)


def rgba(packed: int) -> tuple[int, int, int, int]:
    return ((packed >> 24) & 255, (packed >> 16) & 255, (packed >> 8) & 255, packed & 255)


# -- the static scene ----------------------------------------------------------------
def test_the_entities_a_person_looks_at_are_there(short: Run) -> None:
    assert short.result.status == "terminated"
    expected = {
        "/world", "/world/floor", "/world/walls", "/world/doorways",
        f"/world/landmarks/{part('landmark[1]')}", "/world/landmarks/crate", "/world/landmarks/kitchen",
        "/world/robot", "/world/robot/body", "/world/robot/heading", "/world/robot/camera",
        "/world/robot/camera/image", "/world/robot/camera/segmentation", "/world/trajectory",
        "/graph", "/log", "/map/plan", "/map/robot", "/map/trail",
        "/plots/speed/linear", "/plots/speed/angular", f"/plots/distance/{part('landmark[1]')}",
    }
    assert expected <= set(short.data)


def test_walls_and_landmarks_are_coloured_labelled_bodies(short: Run) -> None:
    walls = short.data["/world/walls"].static
    assert len(walls["Boxes3D:centers"]) == len(ROOM.wall_segments()) == 2  # the door splits the wall
    crate = short.data["/world/landmarks/crate"].static
    assert crate["Boxes3D:labels"] == ["crate"] and crate["Boxes3D:show_labels"] == [True]
    assert rgba(crate["Boxes3D:colors"][0])[:3] == (140, 89, 51)  # "brown"
    assert crate["Boxes3D:half_sizes"] == [[0.25, 0.25, 0.25]]
    marker = short.data[f"/world/landmarks/{part('landmark[1]')}"].static
    assert marker["Cylinders3D:labels"] == ["landmark[1]"]
    assert short.data["/world/doorways"].static["Points3D:labels"] == ["north door"]


# -- the instruction graph ---------------------------------------------------------------
def test_the_graph_has_a_labelled_node_per_vertex_and_kind_nodes_on_branching_edges(short: Run) -> None:
    graph = short.data["/graph"].static
    program = parse(SHORT)
    ids, labels = graph["GraphNodes:node_ids"], short.data["/graph"].column("GraphNodes:labels")[0]
    vertex_nodes = dict(zip(ids[: len(program)], labels[: len(program)], strict=True))
    assert vertex_nodes == {str(v.id): wrap(vertex_label(v)) for v in program.vertices}
    assert vertex_nodes["1"] == "1: Move 2 m until within 0.1 m of\nlandmark[1]"  # wrapped, whole, never cut
    kinds = dict(zip(ids[len(program):], labels[len(program):], strict=True))
    assert kinds == {"until:1->1": "until", "then:2->3": "then", "else:2->4": "else"}
    edges = {(e["first"], e["second"]) for e in graph["GraphEdges:edges"]}
    assert edges == {("1", "until:1->1"), ("until:1->1", "1"), ("1", "2"), ("2", "then:2->3"),
                     ("then:2->3", "3"), ("2", "else:2->4"), ("else:2->4", "4"), ("3", "4")}
    assert graph["GraphEdges:graph_type"] == [2]  # directed
    assert len(graph["GraphNodes:positions"]) == len(ids)  # laid out here, so playback never reshuffles it
    assert len({tuple(p) for p in graph["GraphNodes:positions"]}) == len(ids)


def test_the_active_vertex_is_highlighted_as_time_passes(short: Run) -> None:
    graph = short.data["/graph"]
    ids = graph.static["GraphNodes:node_ids"]
    active = []
    for radii, colours in zip(graph.column("GraphNodes:radii"), graph.column("GraphNodes:colors"), strict=True):
        big = [ids[i] for i, r in enumerate(radii) if r == max(radii)] if len(set(radii[:4])) > 1 else []
        active.append((big[0] if big else None, rgba(colours[ids.index(big[0])])[:3] if big else None))
    assert [a for a, _ in active] == [None, "1", "2", "3", "4"]
    assert active[-1][1] == (40, 200, 80)  # the end, reached: green
    times = graph.times("GraphNodes:colors")
    assert times[2] == pytest.approx(2.75, abs=0.06)  # vertex 2 once the marker is reached
    assert times == sorted(times) and times[-1] == pytest.approx(short.result.sim_time)


# -- the robot in time ---------------------------------------------------------------------
def test_the_last_logged_pose_is_the_robots_pose(short: Run) -> None:
    robot = short.data["/world/robot"]
    translations = robot.column("Transform3D:translation")
    logged = math.floor(short.result.sim_time * 10 + 1e-6) + 1  # at 10 Hz from t = 0 ...
    assert len(translations) in (1 + logged, 2 + logged)  # ... after the start, and the end if off the grid
    x, y, yaw = short.pose
    last = translations[-1][0]
    assert math.hypot(last[0] - x, last[1] - y) < 0.01
    angle = robot.column("Transform3D:rotation_axis_angle")[-1][0]
    assert angle["axis"] == [0.0, 0.0, 1.0] and angle["angle"] == pytest.approx(yaw, abs=1e-3)


def test_the_trajectory_is_logged_a_segment_per_tick_not_whole_each_time(short: Run) -> None:
    trail = short.data["/world/trajectory"]
    strips = trail.column("LineStrips3D:strips")
    ticks = math.ceil(short.result.sim_time * 10 - 1e-6)  # segments at the 10 Hz pose rate
    assert len(strips) == ticks
    assert all(len(s) == 1 and len(s[0]) == 2 for s in strips)
    assert sum(len(p) for s in strips for p in s) == 2 * ticks  # linear in the run, not quadratic
    for (a,), (b,) in itertools.pairwise(strips):
        assert a[1] == b[0]  # segments join into one trail
    start, end = strips[0][0][0], strips[-1][0][1]
    assert start[:2] == pytest.approx([ROOM.start.x, ROOM.start.y], abs=1e-3)
    assert end[:2] == pytest.approx(list(short.pose[:2]), abs=1e-3)
    assert trail.static["LineStrips3D:radii"] == [pytest.approx(0.02)]


def test_the_blueprint_lays_out_the_views_and_keeps_the_trail(short: Run) -> None:
    blueprint = read(short.path, store="blueprint")
    views = {e.static.get("ViewBlueprint:class_identifier", [None])[0]: e.static.get("ViewBlueprint:display_name")
             for e in blueprint.values() if "ViewBlueprint:class_identifier" in e.static}
    assert {"3D", "Graph", "2D", "TimeSeries", "TextLog"} <= set(views)
    assert views["Graph"] == ["Instruction graph"]
    names = {n for e in blueprint.values() for n in (e.static.get("ViewBlueprint:display_name") or [])}
    assert {"Map", "World (3D)", "Instruction graph", "Camera", "Latest photo", "Log"} <= names
    assert any(p.endswith("/overrides/world/trajectory/visualizers") for p in blueprint)
    assert any(p.endswith("/overrides/map/trail/visualizers") for p in blueprint)
    assert any(e.static.get("TimePanelBlueprint:timeline") == [TIMELINE] for e in blueprint.values())


# -- log and plots ------------------------------------------------------------------------
def test_the_text_log_has_actions_conditions_and_speech(short: Run) -> None:
    lines = short.data["/log"].values("TextLog:text")
    assert lines[0] == "→ 1: Move 2 m until within 0.1 m of landmark[1]"
    assert "robot says: “hello”" in lines and "2: see crate? yes" in lines
    assert lines[-1].startswith("run terminated at step 4")
    assert len(lines) == len(set(lines))  # each once: no "start" beside the vertex line, no "stopped" for an until


def test_speed_and_distance_to_the_named_landmark_are_plotted(short: Run) -> None:
    speed = short.data["/plots/speed/linear"].column("Scalars:scalars")
    assert abs(len(speed) - short.result.sim_time * 10) <= 2 and max(s[0] for s in speed) > 0.3
    distance = [d[0] for d in short.data[f"/plots/distance/{part('landmark[1]')}"].column("Scalars:scalars")]
    assert distance[0] == pytest.approx(1.5 - 0.15, abs=0.01)  # from the start to the marker's rim
    assert distance[-1] <= 0.1  # Stop(0.1, "landmark[1]") held there
    assert all(b <= a + 1e-3 for a, b in itertools.pairwise(distance))  # driving straight at it
    crate = short.data["/plots/distance/crate"].column("Scalars:scalars")
    assert 1 <= len(crate) <= 2  # vertex 2 looked at the crate (and its last value as it left); vertex 3 names none
    assert short.data["/plots/speed/linear"].static["SeriesLines:names"] == ["forward speed (m/s)"]


# -- the camera -----------------------------------------------------------------------------
def test_camera_frames_come_at_the_asked_rate_with_their_segmentation(short: Run, tmp_path: Path) -> None:
    images = short.data["/world/robot/camera/image"]
    times = images.times("Image:buffer")
    assert len(times) == math.floor(short.result.sim_time * 4) + 1  # one frame a period, the last one too
    assert times[0] == 0.0  # the start at once: the view is never blank
    for i, t in enumerate(times):  # the robot's own frame from half a period early, or the recorder's a little late
        assert i * 0.25 - 0.125 - 1e-6 <= t <= i * 0.25 + FRAME_WAIT * 0.25 + 0.05 + 1e-6
    assert times == sorted(set(times))
    fmt = images.column("Image:format")[0][0]
    cam = turtlebot2().camera
    assert (fmt["width"], fmt["height"]) == (cam.width, cam.height)
    seg = short.data["/world/robot/camera/segmentation"]
    assert seg.times("SegmentationImage:buffer") == times
    classes = {c["class_id"]: c["class_description"]["info"]["label"]
               for c in seg.static["AnnotationContext:context"][0]}  # one class per body the camera can see
    assert {"nothing", "the floor", "the robot", "crate", "landmark[1]"} <= set(classes.values())
    crate = next(k for k, v in classes.items() if v == "crate")
    masks = [np.frombuffer(bytes(buf), dtype=np.uint16) for buf in seg.values("SegmentationImage:buffer")]
    assert all(m.size == cam.width * cam.height for m in masks)
    assert any(np.count_nonzero(m == crate) >= cam.visible_min_pixels for m in masks)  # it saw the crate

    slow = record(tmp_path / "slow.rrd", SHORT, camera_hz=1.0)
    assert len(slow.data["/world/robot/camera/image"].times("Image:buffer")) == 4  # 0, 1, 2, 3 s
    none = record(tmp_path / "none.rrd", SHORT, camera_hz=0.0)
    assert "/world/robot/camera/image" not in none.data


def test_recording_does_not_change_what_the_robot_does(short: Run) -> None:
    program = parse(SHORT)
    robot = SimRobot(ROOM)
    Executor(program, robot).run()
    robot.close()
    assert robot.trajectory == short.robot.trajectory


# -- the recorder as a component -----------------------------------------------------------
def test_two_recordings_in_one_process_do_not_mix(tmp_path: Path) -> None:
    other = World.model_validate({"name": "other", "floor": {"max": [4, 4]}, "start": {"x": 1, "y": 1},
                                  "landmarks": [{"kind": "marker", "name": "spot", "pose": {"x": 3, "y": 1}}]})
    r1, r2 = SimRobot(ROOM), SimRobot(other)
    p1, p2 = parse(SHORT), parse('P(V(1, do Wait(1) then 2), V(2, end)::nil)')
    a = Recorder(tmp_path / "a.rrd", ROOM, p1)
    b = Recorder(tmp_path / "b.rrd", other, p2)
    a.attach(r1)
    b.attach(r2)
    Executor(p1, r1, listeners=[a.on_event]).run()
    Executor(p2, r2, listeners=[b.on_event]).run()
    a.log_text("first")
    b.log_text("second")
    a.close(), b.close()
    da, db = read(tmp_path / "a.rrd"), read(tmp_path / "b.rrd")
    assert "/world/landmarks/crate" in da and "/world/landmarks/crate" not in db
    assert "/world/landmarks/spot" in db
    assert da["/log"].values("TextLog:text")[-1] == "first" and "second" not in da["/log"].values("TextLog:text")
    assert db["/log"].values("TextLog:text")[-1] == "second" and "first" not in db["/log"].values("TextLog:text")
    assert len(db["/graph"].static["GraphNodes:node_ids"]) == 2
    assert RrdReader(tmp_path / "a.rrd").recordings()[0].recording_id != \
        RrdReader(tmp_path / "b.rrd").recordings()[0].recording_id


def test_chat_lines_land_at_the_current_simulated_time(tmp_path: Path) -> None:
    robot = SimRobot(ROOM)
    program = parse('P(V(1, do Wait(1) then 2), V(2, end)::nil)')
    with Recorder(tmp_path / "chat.rrd", ROOM, program) as recorder:
        recorder.attach(robot)
        recorder.log_text("person: wait a second")
        Executor(program, robot, listeners=[recorder.on_event]).run()
        recorder.log_text("robot: done", level="WARN")
    recorder.on_tick(robot)  # after close: ignored, no error
    recorder.log_text("late")
    log = read(tmp_path / "chat.rrd")["/log"]
    lines = log.values("TextLog:text")
    assert lines[0] == "person: wait a second" and lines[-1] == "robot: done"
    assert [log.times("TextLog:text")[0], log.times("TextLog:text")[-1]] == pytest.approx([0.0, robot.time])
    assert [log.values("TextLog:level")[0], log.values("TextLog:level")[-1]] == ["INFO", "WARN"]
    assert recorder.close() == tmp_path / "chat.rrd"  # closing twice is fine
    assert recorder.on_tick not in robot.tick_listeners


def test_a_viewer_that_cannot_start_leaves_the_file_recording(tmp_path: Path,
                                                                monkeypatch: pytest.MonkeyPatch) -> None:
    def no_viewer(self: rr.RecordingStream, **kwargs: object) -> None:
        raise RuntimeError("no display")

    monkeypatch.setattr(rr.RecordingStream, "spawn", no_viewer)
    robot = SimRobot(ROOM)
    program = parse('P(V(1, do Say("hi") then 2), V(2, end)::nil)')
    with pytest.warns(RuntimeWarning, match="could not spawn the rerun viewer"):
        recorder = Recorder(tmp_path / "spawned.rrd", ROOM, program, spawn=True)
    recorder.attach(robot)
    Executor(program, robot, listeners=[recorder.on_event]).run()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        path = recorder.close()
    assert "robot says: “hi”" in read(path)["/log"].values("TextLog:text")


def test_the_coffee_world_records_every_landmark(tmp_path: Path) -> None:
    if not (WORLDS / "coffee.yaml").exists():
        pytest.skip("no built-in coffee world")
    world = load_world("coffee")
    run = record(tmp_path / "coffee.rrd", 'P(V(1, do Wait(0.5) then 2), V(2, end)::nil)', world)
    for lm in world.landmarks:
        assert f"/world/landmarks/{part(lm.name)}" in run.data
    assert len(run.data["/world/walls"].static["Boxes3D:centers"]) == len(world.wall_segments())


@pytest.mark.slow
def test_a_minute_of_driving_makes_a_modest_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    run = record(tmp_path / "minute.rrd", CIRCLES, seconds=60.0)
    assert run.result.status == "budget" and run.robot.ticks == 1200
    size = run.path.stat().st_size
    with capsys.disabled():
        print(f"\n60 s of driving: {size / 1e6:.2f} MB, {summary(run.data)}")
    assert size < 20e6
    assert len(run.data["/world/robot/camera/image"].rows) == 241  # 4 Hz for 60 s, and the start
    assert len(run.data["/world/trajectory"].column("LineStrips3D:strips")) == 600  # 10 Hz for 60 s


def summary(data: dict[str, Entity]) -> str:
    """What a person would find in the recording: entities and how many timed rows each has."""
    def rows() -> Iterator[str]:
        for path, entity in sorted(data.items()):
            if entity.rows:
                yield f"{path}: {len(entity.rows)}"
    return ", ".join(rows())


# -- what a person sees (issue 12) ---------------------------------------------------------------
def test_the_map_is_the_floor_plan_with_the_robot_and_its_trail_on_it(short: Run) -> None:
    from sim.map import map_picture

    picture = map_picture(ROOM)
    plan = short.data["/map/plan"].static
    assert plan["Image:format"][0]["width"] == picture.rgb.shape[1]  # the drawn plan, as an image
    robot = short.data["/map/robot"]
    last = robot.column("Points2D:positions")[-1][0]
    assert last == pytest.approx(list(picture.to_px(*short.pose[:2])), abs=0.5)  # where the robot is, in its pixels
    heading = robot.column("Arrows2D:vectors")[-1][0]
    assert math.atan2(-heading[1], heading[0]) == pytest.approx(short.pose[2], abs=1e-3)  # pointing its way
    strips = short.data["/map/trail"].column("LineStrips2D:strips")
    assert strips and strips[0][0][0] == pytest.approx(list(picture.to_px(ROOM.start.x, ROOM.start.y)), abs=0.5)


def test_visited_vertices_and_taken_branches_are_marked_as_the_run_goes(short: Run) -> None:
    labels = short.data["/graph"].column("GraphNodes:labels")
    ids = short.data["/graph"].static["GraphNodes:node_ids"]
    final = dict(zip(ids, labels[-1], strict=True))
    assert final["1"].startswith("✓ 1:") and final["2"].startswith("✓ 2:") and final["3"].startswith("✓ 3:")
    assert final["4"].startswith("▶ 4:")  # where the run is (its end)
    radii = dict(zip(ids, short.data["/graph"].column("GraphNodes:radii")[-1], strict=True))
    assert radii["then:2->3"] > radii["else:2->4"]  # the crate was seen: the then branch taken, and marked


def test_a_failed_vertex_is_red_and_says_why(tmp_path: Path) -> None:
    run = record(tmp_path / "fail.rrd", 'P(V(1, do Navigate("nowhere at all") then 2), V(2, end)::nil)')
    assert run.result.status == "action_failed"
    graph = run.data["/graph"]
    ids = graph.static["GraphNodes:node_ids"]
    label = dict(zip(ids, graph.column("GraphNodes:labels")[-1], strict=True))["1"]
    assert label.startswith("✗ 1: Go to nowhere at all:") and "failed" in label
    colour = dict(zip(ids, graph.column("GraphNodes:colors")[-1], strict=True))["1"]
    assert rgba(colour)[:3] == (230, 40, 40)


def test_photos_are_images_with_what_is_in_them_and_where_on_the_map(tmp_path: Path) -> None:
    run = record(tmp_path / "photo.rrd", 'P(V(1, do LookAt("crate") then 2), V(2, do Photo() then 3)::V(3, end)::nil)')
    photo = run.data["/photos"]
    [(when, _)] = [(t, cols) for t, cols in photo.rows if cols.get("Image:buffer") is not None]
    assert when == pytest.approx(run.robot.photos[0].time)
    caption = run.data["/photos/caption"].column("Points2D:labels")[-1][0]
    assert caption.startswith("photo 1: crate (")
    assert run.data["/map/photos"].column("Points2D:positions")[-1]
    assert run.data["/map/photos/labels"].column("Points2D:labels")[-1] == ["photo 1"]
    assert any(line.startswith("photo 1: crate") for line in run.data["/log"].values("TextLog:text"))


def test_map_labels_for_photos_keep_clear_of_the_plans_labels() -> None:
    from sim.map import map_picture

    office = load_world("office")
    picture = map_picture(office)
    placed: list[tuple[float, float, float, float]] = []
    taken = list(picture.taken_px)
    for x, y in [(2.75, 8.25), (2.8, 8.3), (5.0, 5.25), (6.0, 4.2)]:  # beside the barista, twice; the red cone
        picture.label_spot(x, y, "photo 9", placed)
    for box in placed:
        assert all(box[2] <= b[0] or box[0] >= b[2] or box[3] <= b[1] or box[1] >= b[3] for b in taken + [
            p for p in placed if p is not box])


def test_repetitions_of_a_drive_blend_without_stopping(tmp_path: Path) -> None:
    office = load_world("office")
    program = parse('P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 2), V(2, end)::nil)')
    robot = SimRobot(office)
    speeds: list[tuple[float, float, float]] = []
    robot.tick_listeners.append(lambda r: speeds.append((r.time, r.applied[0], r.pose()[0])))
    result = Executor(program, robot, budget=Budget(max_sim_time=60)).run()
    robot.close()
    assert result.status == "terminated"
    cruising = [i for i, (_, v, _) in enumerate(speeds) if v >= 0.49]
    first, last = cruising[0], cruising[-1]
    assert speeds[last][2] - speeds[first][2] > 5.0  # more than 5 m, several repetitions of the 1 m leg
    assert min(v for _, v, _ in speeds[first:last + 1]) > 0.25  # above half the set speed the whole way


@pytest.mark.parametrize("room", ["kitchen", "lab", "office", "hallway"])
def test_navigate_to_a_room_ends_facing_into_it(room: str) -> None:
    office = load_world("office")
    robot = SimRobot(office)
    result = Executor(parse(f'P(V(1, do Navigate("{room}") then 2), V(2, end)::nil)'), robot,
                      budget=Budget(max_sim_time=120)).run()
    x, y, yaw = robot.pose()
    robot.close()
    assert result.status == "terminated"
    place = office.find(room)
    ahead = (x + math.cos(yaw), y + math.sin(yaw))
    assert place.min[0] <= ahead[0] <= place.max[0] and place.min[1] <= ahead[1] <= place.max[1]  # type: ignore[union-attr]


def test_photos_taken_at_one_spot_share_one_label(tmp_path: Path) -> None:
    run = record(tmp_path / "three.rrd", 'P(V(1, do Photo() then 2), V(2, do Photo() then 3)::V(3, do Photo() then 4)'
                                         '::V(4, end)::nil)')
    assert run.data["/map/photos/labels"].column("Points2D:labels")[-1] == ["photos 1-3"]
    assert len(run.data["/map/photos"].column("Points2D:positions")[-1]) == 3  # each photo still has its point


def test_a_long_task_is_one_column_of_layers_and_only_a_huge_one_wraps_into_columns() -> None:
    from sim.graph_layout import LAYERED_NODES
    from sim.recording import GraphLayout

    steps = "".join(f"::V({i}, do Wait(1) then {i + 1})" for i in range(2, 25))
    layout = GraphLayout(parse(f"P(V(1, do Wait(1) then 2), V(25, end){steps}::nil)"))
    xs = [x for x, _ in layout.positions[:25]]
    ys = [layout.positions[layout.index[i]][1] for i in (*range(1, 25), 25)]
    assert layout.layered and max(xs) - min(xs) < 1.0  # one straight column, in order, not wrapped
    assert ys == sorted(ys) and len(set(ys)) == 25
    huge = GraphLayout(parse(wait_chain(LAYERED_NODES + 1)))  # past the Sugiyama drawing: linear layers
    hx = [x for x, _ in huge.positions]
    assert not huge.layered and max(hx) - min(hx) > 2 * 300  # wrapped into columns


# -- large programs: the recorder's work per step and the chat's per turn stay bounded ------------------------
def wait_chain(n: int, last: str = "end") -> str:
    """V(1, do Wait(0) then 2) ... V(n-1, ...), V(n, <last>): n vertices; a Wait(0) ends at once."""
    vertices = [f"V({i}, do Wait(0) then {i + 1})" for i in range(1, n)] + [f"V({n}, {last})"]
    return "P(" + vertices[0] + ", " + "::".join(vertices[1:]) + "::nil)"


def graph_rows(run: Run) -> list[tuple[str, dict[str, Any]]]:
    """Every timed GraphNodes row logged under /graph, in logging order (a Wait(0) chain runs at one time)."""
    rows = [(path, t, cols) for path, entity in run.data.items() if path == "/graph" or path.startswith("/graph/")
            for t, cols in entity.rows]
    return [(path, cols) for path, _, cols in rows]


def marks(run: Run) -> tuple[dict[str, str], dict[str, tuple[str, tuple[int, ...], float]]]:
    """A large graph's marks at the end: visited node id -> its label (from the overlay blocks), and the
    `visiting` overlay's node id -> (label, colour, radius)."""
    visited: dict[str, str] = {}
    for path, entity in run.data.items():
        if path.startswith("/graph/visited/") and entity.rows:
            last = entity.rows[-1][1]
            visited.update(zip(last["GraphNodes:node_ids"], last["GraphNodes:labels"], strict=True))
    now = run.data["/graph/visiting"].rows[-1][1]
    return visited, {i: (label, rgba(c)[:3], r) for i, label, c, r in zip(
        now["GraphNodes:node_ids"], now["GraphNodes:labels"], now["GraphNodes:colors"], now["GraphNodes:radii"],
        strict=True)}


def test_a_large_graph_logs_a_bounded_number_of_nodes_per_step(tmp_path: Path) -> None:
    from sim.recording import FULL_GRAPH_NODES, MARK_BLOCK

    per_step = {}
    for n in (300, 3000):
        assert n > FULL_GRAPH_NODES  # both past the whole-graph re-log
        run = record(tmp_path / f"chain-{n}.rrd", wait_chain(n), camera_hz=0.0)
        assert run.result.status == "terminated" and run.result.vertex == n and run.result.steps == n - 1
        graph = run.data["/graph"]
        assert len(graph.static["GraphNodes:node_ids"]) == n  # the graph itself, once, static
        assert graph.static["GraphNodes:labels"][:2] == ["1: Wait 0 s", "2: Wait 0 s"]  # no marks in it
        assert graph.rows == []  # and nothing of it on the timeline: the marks are overlays
        rows = graph_rows(run)
        sizes = [len(cols["GraphNodes:node_ids"]) for _, cols in rows if cols.get("GraphNodes:node_ids")]
        assert max(sizes) <= MARK_BLOCK  # no row holds more than a block, whatever the graph's size
        per_step[n] = sum(sizes) / run.result.steps
        assert per_step[n] <= MARK_BLOCK + 2
    # the same per step at 300 and at 3,000 vertices (a whole re-log would be 10 times as many)
    assert per_step[3000] <= per_step[300] * 1.1


def test_a_large_graphs_marks_say_where_the_run_is_has_been_and_failed(tmp_path: Path) -> None:
    n = 400
    text = wait_chain(n, 'do Navigate("nowhere at all") then 401').replace(
        "V(1, do Wait(0) then 2)", 'V(1, if Stop(100, "crate") then 2 else 401)').replace(
        "::nil)", "::V(401, end)::nil)")
    run = record(tmp_path / "large-fail.rrd", text, camera_hz=0.0)
    assert run.result.status == "action_failed" and run.result.vertex == n
    ids = run.data["/graph"].static["GraphNodes:node_ids"]
    assert "then:1->2" in ids and "else:1->401" in ids
    # where the run was, step by step: the active vertex, one at a time, in order
    now = [cols["GraphNodes:labels"] for _, cols in run.data["/graph/visiting"].rows]
    assert [labels[0].split(":")[0] for labels in now[:n]] == [f"▶ {i}" for i in range(1, n + 1)]
    visited, where = marks(run)
    # every vertex it went through is ticked, the branch it took is marked, the one it did not is not
    assert {i for i, label in visited.items() if label.startswith("✓ ")} == {str(i) for i in range(1, n + 1)}
    assert visited["then:1->2"] == "then" and "else:1->401" not in visited and "401" not in visited
    then_radius = run.data[next(p for p, e in run.data.items() if p.startswith("/graph/visited/") and e.rows and
                                "then:1->2" in e.rows[-1][1]["GraphNodes:node_ids"])].rows[-1][1]
    assert dict(zip(then_radius["GraphNodes:node_ids"], then_radius["GraphNodes:radii"], strict=True))[
        "then:1->2"] > 3.0  # a taken branch is drawn larger than its resting size
    # and where it failed, in red, with the reason, drawn over the tick
    [(vertex, (label, colour, radius))] = where.items()
    assert vertex == str(n) and label.startswith(f"✗ {n}: Go to nowhere at all:") and "failed" in label
    assert colour == (230, 40, 40) and radius > 9.0
    # overlays sit exactly on the nodes they mark
    positions = dict(zip(ids, run.data["/graph"].static["GraphNodes:positions"], strict=True))
    last = run.data["/graph/visiting"].rows[-1][1]
    assert last["GraphNodes:positions"] == [positions[str(n)]]


def test_a_small_graph_is_still_logged_whole_at_each_step(short: Run) -> None:
    assert not any(p.startswith("/graph/") for p in short.data)  # no overlays: the tests above describe it


LOOK = 'P(V(1, do Move(0, 0, 20, 0.3, 0.3) until Visible("crate") then 2), V(2, end)::nil)'
"""A turn on the spot looking for a crate behind a screen (`SCREENED`): the crate is in the field of view at
the start and again near the end of 20 s, never seen, so the robot renders its camera then.  (A crate behind
a wall would not do: `Visible` knows a wall hides it without rendering.)"""
SCREENED = World.model_validate({
    "name": "screened", "floor": {"max": [10, 6]},
    "landmarks": [
        {"kind": "body", "name": "screen", "colour": "grey", "size": [0.2, 2.0, 1.5], "pose": {"x": 3, "y": 3}},
        {"kind": "body", "name": "crate", "colour": "brown", "size": [0.5, 0.5, 0.5], "pose": {"x": 5, "y": 3}},
    ],
    "start": {"x": 1, "y": 3},
})


def test_recording_shares_camera_frames_without_changing_what_the_robot_senses(monkeypatch: pytest.MonkeyPatch,
                                                                              tmp_path: Path) -> None:
    from interpreter.executor import Listener
    from sim.sensing import render

    office = SCREENED
    program = parse(LOOK)
    renders: list[float] = []

    def counted(*args: Any, **kwargs: Any) -> Any:
        renders.append(kwargs.get("time", 0.0))
        return render(*args, **kwargs)

    monkeypatch.setattr("sim.robot.render", counted)  # the robot's own renders
    runs = []
    for recorded in (False, True):
        renders.clear()
        robot = SimRobot(office)
        listeners: list[Listener] = []
        if recorded:
            recorder = Recorder(tmp_path / "turn.rrd", office, program)
            recorder.attach(robot)
            listeners.append(recorder.on_event)
        Executor(program, robot, listeners=listeners, budget=Budget(max_sim_time=20.0)).run()
        if recorded:
            recorder.close()
        robot.close()
        runs.append((robot.trajectory, list(renders)))
    (bare, bare_renders), (rec, rec_renders) = runs
    assert rec == bare  # the same run, tick for tick
    assert len(rec_renders) < len(bare_renders)  # some of the robot's frames were the recorder's


# -- the chat's teaching recording -----------------------------------------------------------------------------
def say_task(n: int) -> str:
    return wait_chain(n).replace("do Wait(0)", 'do Say("hi")')


def test_the_teaching_view_draws_a_short_task_every_turn_and_a_long_one_every_few(tmp_path: Path) -> None:
    from sim.recording import TEACHING_FULL_VERTICES, TeachingView

    view = TeachingView(tmp_path / "teach.rrd")
    small = [parse(say_task(n)) for n in range(2, 6)]
    for i, program in enumerate(small, 1):
        view.show(program, f"turn {i}", "ok")
    big_n = 3 * TEACHING_FULL_VERTICES - 10  # up to 3 * TEACHING_FULL_VERTICES vertices: drawn every 3 turns
    big = [parse(say_task(big_n + k)) for k in range(7)]
    for i, program in enumerate(big, len(small) + 1):
        view.show(program, f"turn {i}", "ok")
    view.show_run("terminated", big_n + 6)  # a run: its outcome on the graph drawn now
    view.close()
    data = read(tmp_path / "teach.rrd", timeline="turn")
    drawn = {int(t): len(cols["GraphNodes:node_ids"]) for t, cols in data["/task"].rows
             if cols.get("GraphNodes:node_ids")}
    assert {t: drawn[t] for t in range(1, 5)} == {1: 2, 2: 3, 3: 4, 4: 5}  # a short task: every turn
    assert sorted(t for t in drawn if t > 4) == [7, 10, 11]  # a long one: every third turn, and at the run
    assert drawn[7] == big_n + 2 and drawn[10] == big_n + 5 and drawn[11] == big_n + 6
    texts = {int(t): cols["TextDocument:text"][0] for t, cols in data["/turn"].rows}
    assert "as it was at turn" not in texts[7] and "as it was at turn" not in texts[10]
    assert f"The graph shows the task as it was at turn 7: a task of {big_n + 3:,} steps is drawn every 3 turns" \
        in texts[8]
    assert "as it was at turn 4:" in texts[5] and "as it was at turn 7:" in texts[9]
    assert texts[11].startswith("**You:** turn 11")  # the last turn's text, once the run redrew the graph
    assert "as it was at turn" not in texts[11]
    chat = data["/chat"].values("TextLog:text")
    assert len(chat) == 2 * view.turns and chat[-2:] == ["teacher: turn 11", "robot: ok"]  # every turn's words


def test_the_recorder_logs_the_robots_own_frames_while_it_looks_and_renders_only_the_rest(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    import sim.recording
    import sim.robot
    from sim.sensing import Frame

    rendered: dict[str, list[float]] = {"robot": [], "recorder": []}
    for module, who in ((sim.robot, "robot"), (sim.recording, "recorder")):
        def counted(*args: object, _real: object = module.render, _who: str = who, **kw: object) -> Frame:
            frame: Frame = _real(*args, **kw)  # type: ignore[operator]
            rendered[_who].append(frame.time)
            return frame
        monkeypatch.setattr(module, "render", counted)
    # turning on the spot while looking for a crate it never sees: the robot renders only while the crate's
    # bearing is in its field of view, so the recorder's view comes from both
    run = record(tmp_path / "look.rrd", LOOK, SCREENED, seconds=20.0)
    times = run.data["/world/robot/camera/image"].times("Image:buffer")
    robot, recorder = set(rendered["robot"]), set(rendered["recorder"])
    assert len(times) == math.floor(run.result.sim_time * 4) + 1
    assert set(times) <= robot | recorder  # every frame shown was taken when it says
    assert not robot & recorder  # never the same picture twice
    reused = set(times) & robot
    assert reused and len(recorder) == len(times) - len(reused) < len(times)

    # the recorder's defaults: the robot's frames at 2 a second while it looks, its own at one a second
    rendered["robot"].clear(), rendered["recorder"].clear()
    run = record(tmp_path / "paced.rrd", LOOK, SCREENED, seconds=20.0, camera_hz=2.0, own_camera_hz=1.0)
    times = run.data["/world/robot/camera/image"].times("Image:buffer")
    robot, recorder = set(rendered["robot"]), set(rendered["recorder"])
    assert set(times) <= robot | recorder and not robot & recorder
    assert len(times) < math.floor(run.result.sim_time * 2) + 1  # fewer than 2 a second...
    before = dict(itertools.pairwise(times))
    own = sorted(recorder)
    assert own and all(t - prev >= 1.0 - 1e-6 for prev, t in ((p, q) for p, q in before.items() if q in recorder))
    assert max(b - a for a, b in itertools.pairwise(times)) <= 1.0 + 0.05 + 1e-6  # ...never a gap
    assert any(b - a <= 0.5 + 1e-6 for a, b in itertools.pairwise(sorted(set(times) & robot)))  # 2 a second looking


def test_a_chat_turn_builds_the_whole_task_only_when_the_teaching_graph_is_drawn(tmp_path: Path,
                                                                               monkeypatch: pytest.MonkeyPatch) -> None:
    # issue 19 item 17: 10,000 turns grew quadratically, each turn building the whole task twice (for the
    # errand reader, in a world with nobody to ask it of, and for the teaching view, which draws a long task
    # only every few turns).  Counted, not timed: a turn at 600 steps builds it no more often than a draw.
    import io

    from rich.console import Console

    from dialogue.chat_command import converse
    from dialogue.task import Task
    from sim.recording import TeachingView

    built = [0]
    program = Task.program

    def counting(self: Task) -> Any:
        built[0] += 1
        return program(self)

    teach = ["go forward two meters", "turn left", "take a picture", "say hello there"]
    turns = 600 + 40
    counts: list[int] = []

    def lines() -> Iterator[str]:
        for i in range(turns):
            if i == 600:
                monkeypatch.setattr(Task, "program", counting)
            counts.append(built[0])
            yield teach[i % len(teach)]

    view = TeachingView(tmp_path / "teach.rrd", spawn=False)
    converse(load_world("office"), tmp_path / "tasks", lines(), Console(file=io.StringIO()), view=view, show=False)
    view.close()
    every = math.ceil(600 / 200)  # TEACHING_FULL_VERTICES: a task of 600 steps is drawn every 3 turns
    assert 0 < built[0] <= 40 // every + 1, built[0]  # before: two builds a turn, 80


# -- the graph's layout: a 13-step task with an if and a while, as the chat's teaching view and a run draw it -----
ROUND = ROOT / "docs" / "screenshots" / "inputs" / "morning_round.ig"  # what `make screenshots` runs and shows


def drawn(path: Path, entity: str = "/task", timeline: str = "turn") -> tuple[dict[str, tuple[float, float]],
                                                                               dict[str, str], list[tuple[str, str]]]:
    """The last graph logged to `entity`, read back: node id -> position, node id -> label, the edges."""
    data = read(path, timeline=timeline)[entity]
    cols = {**data.static, **next(cols for _, cols in reversed(data.rows) if cols.get("GraphNodes:node_ids"))}
    ids = cols["GraphNodes:node_ids"]
    positions = {i: (p[0], p[1]) for i, p in zip(ids, cols["GraphNodes:positions"], strict=True)}
    labels = dict(zip(ids, cols["GraphNodes:labels"], strict=True))
    return positions, labels, [(e["first"], e["second"]) for e in cols["GraphEdges:edges"]]


def cross(p: tuple[float, float], q: tuple[float, float], r: tuple[float, float], s: tuple[float, float]) -> bool:
    """Whether the segments p-q and r-s cross (properly: not merely touching at an end)."""
    def side(a: tuple[float, float], b: tuple[float, float], c: tuple[float, float]) -> float:
        return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    return side(r, s, p) * side(r, s, q) < 0 and side(p, q, r) * side(p, q, s) < 0


def rect(at: tuple[float, float], label: str) -> tuple[float, float, float, float]:
    (x, y), (w, h) = at, label_box(label)
    return x - w / 2, y - h / 2, x + w / 2, y + h / 2


@pytest.fixture(scope="module")
def round_task(tmp_path_factory: pytest.TempPathFactory) -> Path:
    from sim.recording import TeachingView

    path = tmp_path_factory.mktemp("layout") / "round.rrd"
    view = TeachingView(path)
    view.show(parse(ROUND.read_text(encoding="utf-8")), "the morning round", "ok")
    view.close()
    return path


def test_a_13_step_task_with_an_if_and_a_while_is_drawn_in_layers_without_crossings(round_task: Path) -> None:
    program = parse(ROUND.read_text(encoding="utf-8"))
    assert len(program.vertices) == 13
    positions, labels, pairs = drawn(round_task)
    crossings = [(a, b) for a, b in itertools.combinations(pairs, 2) if not {*a} & {*b}
                 and cross(positions[a[0]], positions[a[1]], positions[b[0]], positions[b[1]])]
    assert crossings == []
    assert len(set(positions.values())) == len(positions)  # every node a place of its own
    boxes = {i: rect(positions[i], labels[i]) for i in positions if labels[i]}
    for (i, a), (j, b) in itertools.combinations(boxes.items(), 2):  # no label box over another
        assert a[2] <= b[0] or b[2] <= a[0] or a[3] <= b[1] or b[3] <= a[1], (i, j)
    # branches side by side: the if's two ways, and the while's body beside its way out
    assert positions["4"][1] == positions["6"][1] and positions["4"][0] != positions["6"][0]
    assert positions["9"][1] == positions["10"][1] and positions["9"][0] != positions["10"][0]
    # down the page in the order of the task, each step below the one it follows
    for a, b in (("1", "2"), ("2", "3"), ("5", "7"), ("6", "7"), ("7", "8"), ("10", "11"), ("12", "13")):
        assert positions[a][1] < positions[b][1]
    # labels whole, wrapped at spaces, numbered by the program's vertex ids
    for v in program.vertices:
        assert labels[str(v.id)].replace("\n", " ") == vertex_label(v) and "…" not in labels[str(v.id)]


def test_a_while_loops_way_back_is_a_node_and_a_path_of_its_own(round_task: Path) -> None:
    positions, labels, pairs = drawn(round_task)
    back = "back:9->8"
    assert labels[back] == "back to 8"
    assert ("9", back) in pairs and (back, "8") in pairs and ("9", "8") not in pairs  # not drawn over the way in
    # beside the forward edge 8 -> else -> 9, not on it: its own place in the layer between
    (bx, by), (ex, ey) = positions[back], positions["else:8->9"]
    assert by == ey and abs(bx - ex) >= (label_box("back to 8")[0] + label_box("else")[0]) / 2
    colours = read(round_task, timeline="turn")["/task"]
    last = next(cols for _, cols in reversed(colours.rows) if cols.get("GraphNodes:node_ids"))
    by_id = dict(zip(last["GraphNodes:node_ids"], last["GraphNodes:colors"], strict=True))
    assert len({rgba(by_id[back]), rgba(by_id["else:8->9"]), rgba(by_id["then:8->10"])}) == 3  # a colour of its own


def test_a_goto_back_to_an_earlier_step_bends_round_the_boxes_between() -> None:
    from sim.recording import GraphLayout

    text = ('P(V(1, do Say("start") then 2), V(2, do Move(1, 0, 0, 0.5, 0.5) then 3)'
            '::V(3, if Visible("crate") then 4 else 6)::V(4, do Say("crate") then 5)::V(5, do Photo() then 7)'
            '::V(6, do Move(0, 0, 1.5708, 0.5, 0.5) until Visible("crate") then 7)::V(7, do Wait(1) then 8)'
            '::V(8, if Obstacle(0.5) then 9 else 2)::V(9, end)::nil)')
    g = GraphLayout(parse(text))
    assert g.back == {(8, 2)} and g.labels[g.edge_label[(8, 2, "else")]] == "else, back to 2"
    at = dict(zip(g.node_ids, g.positions, strict=True))
    label = dict(zip(g.node_ids, g.labels, strict=True))
    segments = list(g.edges)
    assert any(a.startswith("via:") for a, _ in segments)  # it bends: a straight line would cross boxes
    for a, b in segments:  # no segment passes over a box not its own
        for node, (x0, y0, x1, y1) in ((n, rect(at[n], label[n])) for n in g.node_ids if label[n]):
            if node in (a, b):
                continue
            samples = [(at[a][0] + (at[b][0] - at[a][0]) * t / 50, at[a][1] + (at[b][1] - at[a][1]) * t / 50)
                       for t in range(51)]
            assert not any(x0 < x < x1 and y0 < y < y1 for x, y in samples), (a, b, node)
    assert not [(p, q) for p, q in itertools.combinations(segments, 2) if not {*p} & {*q}
                and cross(at[p[0]], at[p[1]], at[q[0]], at[q[1]])]


def test_a_run_marks_the_loops_way_back_when_it_takes_it(tmp_path: Path) -> None:
    text = ('P(V(1, do Wait(0) then 2), V(2, if Stop(0.1, "crate") then 4 else 3)'
            '::V(3, do Move(0.5, 0, 0, 0.5, 0.5) then 2)::V(4, end)::nil)')
    run = record(tmp_path / "loop.rrd", text, seconds=4.0, camera_hz=0.0)
    graph = run.data["/graph"]
    ids = graph.static["GraphNodes:node_ids"]
    assert "back:3->2" in ids
    radii = dict(zip(ids, graph.column("GraphNodes:radii")[-1], strict=True))
    assert radii["back:3->2"] > radii["then:2->4"]  # taken, and marked; the way out was not


def test_an_empty_task_says_so_and_after_a_save_says_what_happened(tmp_path: Path) -> None:
    from sim.recording import EMPTY_TASK, TeachingView

    view = TeachingView(tmp_path / "teach.rrd")
    view.show(parse(say_task(3)), "say hi twice", "Added steps 1-2")
    view.show(None, "save it as greeting", "Saved 'greeting' (2 steps, tasks/greeting.ig) and started a new task.")
    view.show(None, "hm", "What should I do first?")
    view.close()
    rows = read(tmp_path / "teach.rrd", timeline="turn")["/task"].rows
    said = {int(t): cols["GraphNodes:labels"] for t, cols in rows if cols.get("GraphNodes:labels")}
    assert said[0] == [EMPTY_TASK]  # before the first turn: not a blank view
    assert said[2] == [f"Saved 'greeting' (2 steps).\nA new task. {EMPTY_TASK}"]  # what the save did
    assert 3 not in said  # still no steps: the graph shown stays what it said


# -- a writer that died: closing is bounded, and the reason is kept -------------------------------------------
class _StuckStream:
    """A rerun stream after its file writer died: a flush times out, a disconnect never returns."""

    def __init__(self) -> None:
        import threading

        self.never = threading.Event()

    def flush(self, timeout_sec: float) -> None:
        import time

        time.sleep(timeout_sec)
        raise RuntimeError("flush timed out")

    def disconnect(self) -> None:
        self.never.wait()


def test_a_recording_whose_writer_died_closes_within_its_bounds_and_says_so(tmp_path: Path) -> None:
    import time

    from sim.recording import RecordingStream

    rec = RecordingStream("test", tmp_path / "run.rrd")
    rec.stream = _StuckStream()  # type: ignore[assignment]
    t0 = time.monotonic()
    rec.flush(timeout_sec=1.5)  # the folder is healthy, so it is waited out, a second at a time
    assert 1.4 <= time.monotonic() - t0 < 3.0 and rec.problem is not None
    t0 = time.monotonic()
    rec.disconnect(timeout_sec=5.0)  # with a problem known, only a short wait
    assert time.monotonic() - t0 < 3.0
    fresh = RecordingStream("test", tmp_path / "other.rrd")
    fresh.stream = _StuckStream()  # type: ignore[assignment]
    t0 = time.monotonic()
    fresh.disconnect(timeout_sec=1.0)
    assert time.monotonic() - t0 < 2.0 and fresh.problem is not None and "could not be closed" in str(fresh.problem)
