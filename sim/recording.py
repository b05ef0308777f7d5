"""A run as a rerun recording (.rrd) that a person can open and replay.

The recorder follows a run from outside, like the chat's live log: it is an
executor listener (`on_event`) and a robot tick listener (`on_tick`), so
neither the executor nor the robot knows it exists.  Everything is logged on
one timeline, `simulated_time` (simulated seconds), and the recording carries a
blueprint that lays the views out for a person:

* a map (``map/...``): the world's floor plan as drawn by `sim.map` (an image), and on it, in its
  pixels, the robot (a disc and an arrow), its trail, the Navigate plan, where photos were taken;
* the 3D world (``world/...``), one tab behind the map: floor, walls, landmarks, the robot, its trail;
* the instruction graph (``graph``): one node per vertex, labelled the way the chat describes it
  ("3: Move 5 m"), marked as the run goes (▶ now, ✓ visited, taken branches lit, ✗ failed and why);
* the robot's camera (``world/robot/camera``): colour image and a segmentation overlay, and the
  latest photo (``photos``) with what is in it;
* a text log (``log``): one line per vertex, condition, word said, photo;
* plots (``plots/...``): speed, and distance to the landmark the current vertex names.

Entity layout (names in angle brackets are escaped entity-path parts):

    map/plan                      Image: the floor plan, static
    map/robot                     Points2D + Arrows2D per pose: where the robot is and faces (sizes static)
    map/trail                     LineStrips2D: one segment per pose
    map/path                      LineStrips2D: the current Navigate's planned path
    map/photos, map/photos/labels Points2D: where each photo was taken, labelled clear of the plan's labels
    photos, photos/caption        Image of the latest photo at the time it was taken, and what is in it
    world                         view coordinates (z up), static
    world/floor                   Boxes3D, static
    world/walls                   Boxes3D, one box per built wall piece, static
    world/doorways                Points3D with names, static
    world/landmarks/<name>        Boxes3D / Cylinders3D / Ellipsoids3D with the name, static
    world/robot                   Transform3D per pose: the robot's pose
    world/robot/body              Cylinders3D (shell and deck), static
    world/robot/heading           Arrows3D, static
    world/robot/camera            Transform3D + Pinhole, static
    world/robot/camera/image      Image, `camera_hz` per simulated second (`own_camera_hz` while it senses nothing)
    world/robot/camera/segmentation  SegmentationImage (+ AnnotationContext), likewise
    world/trajectory              LineStrips3D: one two-point segment per pose
    graph                         GraphNodes (static ids and positions; labels, colours and radii
                                  per change of the run's state) + GraphEdges
    graph/visited/<k>             only for a graph of more than `FULL_GRAPH_NODES` nodes (then `graph`'s labels,
    graph/visiting                colours and radii are static): the run's marks as small GraphNodes drawn over
                                  the graph at the same positions; block k holds the visited vertices and taken
                                  branches among nodes k*MARK_BLOCK .. (k+1)*MARK_BLOCK-1, `visiting` the active
                                  vertex (and the failed one), so a step logs a bounded number of nodes
    log                           TextLog
    plots/speed/linear, plots/speed/angular      Scalars per pose
    plots/distance/<landmark>                    Scalars per pose while a vertex names it

What changes as the run goes (poses, plots, camera images, the log, the graph's marks) is held back and
sent as columns (`send_columns`) every `_SEND_ROWS` rows, at the close, and, with a viewer attached, at
least every `_SEND_SECONDS` of wall time: rerun's cost per `log` call is most of what recording a run
costs, and each row keeps its own time, so what a viewer shows is the same.
"""

from __future__ import annotations

import contextlib
import errno
import math
import os
import re
import tempfile
import threading
import time
import warnings
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

# rerun's own log lines (a full disk: "ERROR re_log_encoding … Failed to write") are not for a person: what
# went wrong is said once, by us (`RecordingStream.problem`).  Set before rerun starts; RUST_LOG=… still wins.
os.environ.setdefault("RUST_LOG", "off")
import rerun as rr
import rerun.blueprint as rrb

from interpreter.ast import Do, DoUntil, End, GoTo, If, Program, calls
from interpreter.behaviour import Status
from interpreter.describe import action_label, condition_label, content_label
from interpreter.executor import (
    ActionFinished,
    ActionStarted,
    ConditionChanged,
    Event,
    Kept,
    RunFinished,
    VertexEntered,
    Waiting,
)
from interpreter.files import WriteError, make_folder
from interpreter.syntax import visible

from .geometry import distance_to
from .graph_layout import (
    ACTIVE,
    ACTIVE_RADIUS,
    DONE,
    FAILED,
    RGB,
    TAKEN_RADIUS,
    VERTEX_RADIUS,
    GraphLayout,
    marked,
    wrap,
)
from .map import map_picture
from .robot import Photo, SimRobot
from .sensing import render
from .world import Body, Doorway, Marker, Place, World

TIMELINE = "simulated_time"
"""The recording's timeline, in simulated seconds.  Its name is also the log's time column's header, and the
viewer sizes that column to its header: a name this long keeps a time like +1000.950s whole."""

FULL_GRAPH_NODES = 250
"""Up to this many graph nodes the recorder re-logs every node's label, colour and radius at each change of the
run's state (one entity: the simplest recording, and the clearest view); a larger graph is logged once and the
run's marks go to small overlay entities, so a step costs the same at 300 vertices and at 100,000."""
FRAME_WAIT = 0.4
"""How long past its due time, as a share of the camera period, the recorder waits for a frame the robot renders
for its own sensing (at 10 Hz while it looks for something) before it renders one of its own (2.6 ms in software)."""
MARK_BLOCK = 32
"""Nodes per overlay block of visited marks: a step re-logs at most two blocks and the active vertex."""
_SEND_ROWS = 256  # rows held back before they are sent as columns (about 20 simulated seconds of a drive)
_SEND_SECONDS = 0.2  # with a viewer attached, held rows are sent at least this often (wall time)

_TRAIL: RGB = (255, 120, 0)
# Segmentation overlay: bright, distinct, unlike the objects' own colours (which would vanish on them).
_OVERLAY: tuple[RGB, ...] = ((255, 0, 255), (0, 255, 255), (255, 255, 0), (255, 64, 64), (64, 255, 64),
                             (64, 128, 255), (255, 160, 0), (160, 64, 255), (0, 255, 160), (255, 128, 200))


def _rgb(colour: tuple[float, float, float]) -> RGB:
    r, g, b = (max(0, min(255, round(c * 255))) for c in colour)
    return (r, g, b)


def target_landmark(world: World, content: Do | DoUntil | If | GoTo | End) -> str | None:
    """The landmark the vertex is about: the first string argument of its calls that names one.

    `Stop(0.1, "landmark[1]")`, `Navigate("kitchen")` and `Visible("crate")`
    all name the place the robot is heading for or looking at, which is what
    a person wants to see the distance to.
    """
    for call in calls(content):
        for arg in call.args:
            if isinstance(arg, str) and world.find(arg) is not None:
                return arg
    return None


def _write_failure(err: RuntimeError, path: Path) -> WriteError:
    """What rerun's error says went wrong writing `path`, as a `WriteError` ("No space left on device").

    rerun names the OS's reason when a call fails ("Failed to write: No space left on device (os error 28)");
    when its writer thread died in the background it says only that, so the folder is asked: a byte
    written beside the file shows a full disk or a read-only folder, the size limit a full quota.
    """
    said = re.search(r"(?:: )?([^:]+?) \(os error (\d+)\)", str(err))
    if said:
        return WriteError(int(said.group(2)), said.group(1).strip(), str(path))
    try:
        with tempfile.TemporaryFile(dir=path.parent) as probe:
            probe.write(b"\0")
            probe.flush()
            os.fsync(probe.fileno())
    except OSError as probed:
        return WriteError(probed.errno or errno.EIO, probed.strerror or str(probed), str(path))
    import resource

    limit = resource.getrlimit(resource.RLIMIT_FSIZE)[0]
    if limit != resource.RLIM_INFINITY and path.exists() and path.stat().st_size >= limit:
        return WriteError(errno.EFBIG, os.strerror(errno.EFBIG), str(path))
    return WriteError(errno.EIO, f"the recording stopped part way ({err})", str(path))


class RecordingStream:
    """rerun's recording stream, with a failed write kept rather than raised or printed.

    A full disk or a read-only folder must not end a run half way, nor fill a person's terminal with
    rerun's log: the first failure becomes `problem` (a `WriteError` naming the file and the reason),
    the calls after it do nothing, and whoever made the recording says once what happened to it.
    Only creating the file raises: then nothing has been recorded, and the caller decides what to do.
    """

    def __init__(self, application: str, path: Path) -> None:
        self.stream = rr.RecordingStream(application)
        self.path = path
        self.problem: WriteError | None = None

    def _call(self, method: Callable[..., Any], *args: Any, **kwargs: Any) -> None:
        if self.problem is not None:
            return
        try:
            method(*args, **kwargs)
        except RuntimeError as err:
            self.problem = _write_failure(err, self.path)

    def save(self) -> None:
        """Write to `path`; a `WriteError` when the file cannot be made (a read-only folder, a full disk)."""
        try:
            self.stream.save(self.path)
        except RuntimeError as err:
            raise _write_failure(err, self.path) from None

    def spawn(self) -> None:
        self.stream.spawn(connect=False)
        self.stream.set_sinks(rr.FileSink(str(self.path)), rr.GrpcSink())

    def set_log_time_enabled(self, enabled: bool) -> None:
        self.stream.set_log_time_enabled(enabled)

    def send_blueprint(self, blueprint: rrb.Blueprint, **kwargs: Any) -> None:
        self._call(self.stream.send_blueprint, blueprint, **kwargs)

    def send_recording_name(self, name: str) -> None:
        self._call(self.stream.send_recording_name, name)

    def set_time(self, timeline: str, **kwargs: Any) -> None:
        self._call(self.stream.set_time, timeline, **kwargs)

    def log(self, entity: str | list[str], *args: Any, **kwargs: Any) -> None:
        self._call(self.stream.log, entity, *args, **kwargs)

    def send_columns(self, entity: str, **kwargs: Any) -> None:
        self._call(self.stream.send_columns, entity, **kwargs)

    def flush(self, timeout_sec: float) -> None:
        """Wait for what was logged to reach the file, at most `timeout_sec`. It is waited for a second at a
        time: when rerun's writer has died (a full disk, the size limit), its flush would wait out the whole
        timeout, so after each second the folder is asked, and a failure it shows ends the wait at once."""
        if self.problem is not None:
            return
        end = time.monotonic() + timeout_sec
        while True:
            try:
                self.stream.flush(timeout_sec=max(0.05, min(1.0, end - time.monotonic())))
                return
            except RuntimeError as err:
                failure = _write_failure(err, self.path)
                if failure.errno != errno.EIO or time.monotonic() >= end:  # the folder says why, or time is up
                    self.problem = failure
                    return

    def disconnect(self, timeout_sec: float = 10.0) -> None:
        """Close the file. After its writer failed (a full disk), rerun's disconnect can block for good (seen
        about once in six chats at a 60 kB file limit), so it is waited for at most `timeout_sec`; a stream
        that does not close is a `problem`, and rerun's own exit hook, which would wait on it again, is
        dropped."""
        closed = threading.Event()

        def close() -> None:
            with contextlib.suppress(RuntimeError):  # a stream whose writer already failed: `problem` says so
                self.stream.disconnect()
            closed.set()

        threading.Thread(target=close, name="recording-close", daemon=True).start()
        if not closed.wait(timeout_sec if self.problem is None else min(timeout_sec, 2.0)):  # a dead writer
            self.problem = self.problem or WriteError(errno.EIO, "the recording could not be closed",
                                                      str(self.path))
            rr.unregister_shutdown()


class _Rows:
    """Rows of one entity held back, then sent together as columns (`send_columns`).

    A `log` call costs rerun's Python side a few hundred microseconds, more than a tick of physics; a
    hundred rows sent as columns cost about what two or three calls do.  Every row keeps its own time, so
    the recording holds the same data as if each had been logged when it happened.
    """

    def __init__(self, entity: str | list[str], columns: Callable[[list[Any]], list[Any]]) -> None:
        self.entity = entity if isinstance(entity, str) else "/".join(rr.escape_entity_path_part(p) for p in entity)
        self.columns = columns  # the held values -> the rows' component columns
        self.times: list[float] = []
        self.values: list[Any] = []

    def add(self, at: float, value: Any) -> None:
        self.times.append(at)
        self.values.append(value)

    def send(self, rec: RecordingStream) -> None:
        if not self.times:
            return
        rec.send_columns(self.entity, indexes=[rr.TimeColumn(TIMELINE, duration=self.times)],
                         columns=self.columns(self.values))
        self.times, self.values = [], []


def _poses(values: list[tuple[float, float, float]]) -> list[Any]:
    return list(rr.Transform3D.columns(
        translation=[(x, y, 0.0) for x, y, _ in values],
        rotation_axis_angle=[rr.RotationAxisAngle(axis=(0.0, 0.0, 1.0), radians=yaw) for _, _, yaw in values]))


def _strips(values: list[Any]) -> list[Any]:
    points = np.asarray(values, dtype=np.float32)
    return list((rr.LineStrips3D if points.shape[-1] == 3 else rr.LineStrips2D).columns(strips=points))


def _map_robot(values: list[tuple[float, float, float, float]]) -> list[Any]:
    data = np.asarray(values, dtype=np.float32)
    return [*rr.Points2D.columns(positions=data[:, :2]), *rr.Arrows2D.columns(origins=data[:, :2],
                                                                            vectors=data[:, 2:])]


def _scalars(values: list[float]) -> list[Any]:
    return list(rr.Scalars.columns(scalars=np.asarray(values, dtype=np.float64)))


def _images(values: list[np.ndarray]) -> list[Any]:
    h, w = values[0].shape[:2]
    fmt = rr.components.ImageFormat(width=w, height=h, color_model="RGB", channel_datatype="U8")
    return list(rr.Image.columns(buffer=np.stack(values).reshape(len(values), -1), format=[fmt] * len(values)))


def _segmentations(values: list[np.ndarray]) -> list[Any]:
    h, w = values[0].shape[:2]
    fmt = rr.components.ImageFormat(width=w, height=h, channel_datatype="U16")
    masks = np.ascontiguousarray(np.stack(values).astype(np.uint16)).reshape(len(values), -1).view(np.uint8)
    return list(rr.SegmentationImage.columns(buffer=masks, format=[fmt] * len(values)))


GraphRow = tuple[list[str] | None, list[tuple[float, float]] | None, list[str], list[RGB], list[float]]
"""One GraphNodes row: node ids and positions (None: the entity's static ones), labels, colours, radii."""


def _graph_nodes(values: list[GraphRow]) -> list[Any]:
    lengths = [len(labels) for _, _, labels, _, _ in values]
    ids = None if values[0][0] is None else [i for v in values for i in v[0] or ()]
    positions = None if values[0][1] is None else np.asarray([p for v in values for p in v[1] or ()],
                                                             dtype=np.float32).reshape(-1, 2)
    columns = rr.GraphNodes.columns(
        node_ids=ids, positions=positions, labels=[label for v in values for label in v[2]],
        colors=np.asarray([c for v in values for c in v[3]], dtype=np.uint8).reshape(-1, 3),
        radii=np.asarray([r for v in values for r in v[4]], dtype=np.float32))
    return list(columns.partition(lengths))


def _text_lines(values: list[tuple[str, str]]) -> list[Any]:
    return list(rr.TextLog.columns(text=[t for t, _ in values], level=[level for _, level in values]))


class Recorder:
    """Writes one run to a .rrd file (and, when asked, to a spawned viewer).

    It uses its own `rr.RecordingStream`, never rerun's global one, so two
    recordings in one process (tests, a chat that runs twice) stay apart.
    """

    def _logged_motion_at(self) -> float:
        return self._next_pose - 1.0 / self.pose_hz

    def __init__(self, path: Path, world: World, program: Program, *, camera_hz: float = 2.0,
                 own_camera_hz: float = 1.0, pose_hz: float = 10.0, spawn: bool = False, name: str = "igl run",
                 full_graph_nodes: int = FULL_GRAPH_NODES) -> None:
        # camera_hz: the camera view at 2 frames a simulated second follows the robot well enough to read
        # (a frame every 10 ticks) while it looks for something, from the frames the robot renders anyway.
        # own_camera_hz: while the robot's camera is idle each frame is a software render of the recorder's own
        # (as much as the physics of 20 ticks); one a simulated second shows where it looks, and keeps a
        # recorded run at 50x real time (issue 16).
        if camera_hz < 0 or own_camera_hz < 0:
            raise ValueError("camera_hz and own_camera_hz must be at least 0 (0 records no camera images)")
        self.path = Path(path).absolute()  # a report that names it stays true from any directory
        self.world = world
        self.program = program
        self.camera_hz = camera_hz
        self.own_camera_hz = min(own_camera_hz, camera_hz)
        self.graph = GraphLayout(program)
        self._lock = threading.Lock()
        self._closed = False
        self._robot: SimRobot | None = None
        self._now = 0.0
        self._vertex: int | None = None
        self._target: str | None = None
        self._target_item: Body | Marker | Place | Doorway | None = None  # what `_target` names
        self._last_point: tuple[float, float] | None = None
        self._next_frame = 0.0
        self._last_frame_at = -math.inf  # the time of the last camera frame logged
        self._next_pose = 0.0
        self.pose_hz = pose_hz
        self._said = self._heard = self._photos = 0
        self.counts: dict[str, int] = {"ticks": 0, "frames": 0, "segments": 0}
        self.map = map_picture(world)
        self._visited: set[int] = set()
        self._taken: set[tuple[int, int, str]] = set()
        self._contents = {v.id: v.content for v in reversed(program.vertices)}
        self._plan: object = None  # the Navigate whose path the map shows
        self._map_point: tuple[float, float] | None = None
        self._failure: tuple[int, str] | None = None  # where the run failed, and why
        self._photo_points: list[tuple[float, float]] = []
        self._photo_groups: dict[tuple[float, float], list[int]] = {}  # where photos were taken → their numbers
        # A small graph is re-logged whole at each change of the run's state; a large one gets overlays of marks:
        # the blocks whose marks changed since they were last logged, and the taken branches' label nodes.
        self._whole_graph = len(self.graph.node_ids) <= full_graph_nodes
        self._dirty: set[int] = set()
        self._taken_nodes: set[int] = set()
        # rows held back and sent as columns (see the module's docstring)
        self._live = spawn
        self._rows = {
            "pose": _Rows("world/robot", _poses), "trajectory": _Rows("world/trajectory", _strips),
            "map": _Rows("map/robot", _map_robot), "trail": _Rows("map/trail", _strips),
            "linear": _Rows("plots/speed/linear", _scalars), "angular": _Rows("plots/speed/angular", _scalars),
            "image": _Rows("world/robot/camera/image", _images),
            "segmentation": _Rows("world/robot/camera/segmentation", _segmentations),
            "log": _Rows("log", _text_lines), "graph": _Rows("graph", _graph_nodes),
            "visiting": _Rows("graph/visiting", _graph_nodes),
        }
        self._stamp = 0.0  # the time of what is being logged now (an event's, a tick's)
        self._distance_rows: dict[str, _Rows] = {}
        self._block_rows: dict[int, _Rows] = {}
        self._held = 0
        self._sent_at = time.monotonic()

        make_folder(self.path.parent)
        self.rec = RecordingStream("igl", self.path)
        # Only simulated time means anything in a run: wall-clock `log_time` would be a second,
        # misleading timeline in the viewer's time panel.
        self.rec.set_log_time_enabled(False)
        self.blueprint = self._blueprint()
        if spawn:
            self._spawn()
        else:
            self.rec.save()
        # Active, not only default: a viewer that already shows another run's layout switches to this one.
        self.rec.send_blueprint(self.blueprint, make_active=True, make_default=True)
        self.rec.send_recording_name(name)
        if self.rec.problem is not None:  # not even the layout could be written: nothing to record into
            raise self.rec.problem

    def _spawn(self) -> None:
        """Tee to a freshly spawned viewer and to the file; if no viewer can start, the file alone."""
        try:
            self.rec.spawn()
        except Exception as err:  # no viewer binary, no display, port in use: the recording still matters
            warnings.warn(f"could not spawn the rerun viewer ({err}); recording to {self.path} only",
                          RuntimeWarning, stacklevel=3)
            self.rec.save()

    # -- the layout -------------------------------------------------------------
    def _blueprint(self) -> rrb.Blueprint:
        (x0, y0), (x1, y1) = self.world.floor.min, self.world.floor.max
        span = max(x1 - x0, y1 - y0)
        # from high above the south side, looking steeply down: into the rooms, over the walls
        eye = rrb.EyeControls3D(position=((x0 + x1) / 2, y0 - 0.2 * span, 1.15 * span),
                                look_target=((x0 + x1) / 2, (y0 + y1) / 2, 0.0), eye_up=(0.0, 0.0, 1.0))
        trail = rrb.VisibleTimeRanges([rrb.VisibleTimeRange(TIMELINE, start=rrb.TimeRangeBoundary.infinite(),
                                                            end=rrb.TimeRangeBoundary.cursor_relative())])
        map_view = rrb.Spatial2DView(name="Map", origin="map", overrides={"/map/trail": trail})
        world_view = rrb.Spatial3DView(
            name="World (3D)", origin="world",
            # The camera images have a view of their own; in the 3D view only the frustum shows.
            contents=["+ $origin/**", "- /world/robot/camera/image", "- /world/robot/camera/segmentation"],
            eye_controls=eye,
            # Everything else is shown as it is at the time cursor; the trail as all it has been so far.
            overrides={"/world/trajectory": trail},
        )
        plots = rrb.Vertical(rrb.TimeSeriesView(name="Speed (m/s, rad/s)", origin="plots/speed"),
                             rrb.TimeSeriesView(name="Distance to the landmark (m)", origin="plots/distance"))
        # the map and the graph side by side, each as large as the window allows; below them what the robot
        # sees and has photographed, the log and the plots
        top = rrb.Horizontal(rrb.Tabs(map_view, world_view, active_tab=0),
                             rrb.GraphView(name="Instruction graph", origin="graph"), column_shares=[1, 1])
        # the log's columns: the time, the level and the line; not the entity path (every line is /log's)
        columns = rrb.archetypes.TextLogColumns(
            timeline_columns=[rrb.encodings.TimelineColumn(TIMELINE)],
            text_log_columns=[rrb.encodings.TextLogColumn("EntityPath", visible=False), "LogLevel", "Body"])
        bottom = rrb.Horizontal(rrb.TextLogView(name="Log", origin="log", columns=columns),
                                rrb.Spatial2DView(name="Camera", origin="world/robot/camera"),
                                rrb.Spatial2DView(name="Latest photo", origin="photos"), plots,
                                column_shares=[9, 3, 3, 3])
        return rrb.Blueprint(
            rrb.Vertical(top, bottom, row_shares=[7, 3]),  # the graph as tall as it can be: the camera views
            # below are as wide as they are tall anyway
            rrb.BlueprintPanel(state="collapsed"), rrb.SelectionPanel(state="collapsed"),
            rrb.TimePanel(state="collapsed", timeline=TIMELINE),
        )

    # -- the static scene ---------------------------------------------------------
    def attach(self, robot: SimRobot) -> None:
        """Log the world, the robot's shape, the graph; follow the robot from now on."""
        with self._lock:
            if self._closed:
                raise RuntimeError("the recording is closed")
            self._robot = robot
            self._log_world(robot)
            self._log_robot(robot)
            self._now = self._stamp = robot.time
            self.rec.set_time(TIMELINE, duration=robot.time)
            self._log_graph()
            self._log_highlight(self._vertex)
            x, y, _ = robot.pose()
            self._last_point = (x, y)
            self._log_pose(robot)
            self._next_frame = robot.time
            self._last_frame_at = -math.inf
            self._next_pose = robot.time + 1.0 / self.pose_hz  # attach logged the pose at this time
            self._log_camera(robot, now=True)
            self._send_rows()  # the start at once: a viewer shows the robot where it stands
            self._said, self._heard, self._photos = len(robot.said), len(robot.heard), len(robot.photos)
        robot.tick_listeners.append(self.on_tick)

    def _log_world(self, robot: SimRobot) -> None:
        w = self.world
        rec = self.rec
        rec.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
        (x0, y0), (x1, y1) = w.floor.min, w.floor.max
        rec.log("world/floor", rr.Boxes3D(centers=[((x0 + x1) / 2, (y0 + y1) / 2, -0.005)],
                                          half_sizes=[((x1 - x0) / 2, (y1 - y0) / 2, 0.005)],
                                          colors=[(209, 204, 194)], fill_mode=rr.components.FillMode.Solid,
                                          labels=[w.name], show_labels=False), static=True)
        pieces = w.wall_segments()
        if pieces:
            centres, halves, angles, names = [], [], [], []
            for wall, a, b in pieces:
                centres.append(((a[0] + b[0]) / 2, (a[1] + b[1]) / 2, wall.height / 2))
                halves.append((math.dist(a, b) / 2 + wall.thickness / 2, wall.thickness / 2, wall.height / 2))
                angles.append(rr.RotationAxisAngle(axis=(0.0, 0.0, 1.0),
                                                   radians=math.atan2(b[1] - a[1], b[0] - a[0])))
                names.append(f"wall {wall.name}")
            rec.log("world/walls", rr.Boxes3D(centers=centres, half_sizes=halves, rotation_axis_angles=angles,
                                              colors=[(237, 235, 224)], fill_mode=rr.components.FillMode.Solid,
                                              labels=names, show_labels=False), static=True)
        if w.doorways:
            rec.log("world/doorways", rr.Points3D([(*w.doorway_centre(d), 0.05) for d in w.doorways],
                                                  labels=[d.name for d in w.doorways], colors=[(90, 90, 90)],
                                                  radii=0.06, show_labels=True), static=True)
        for lm in w.landmarks:
            rec.log(["world", "landmarks", lm.name], _landmark(lm), static=True)
        # the map: the floor plan as drawn by `igl world show`, and on it (in its pixels) the robot's run
        rec.log("map/plan", rr.Image(self.map.rgb, draw_order=-10.0), static=True)
        rec.log("map/trail", rr.LineStrips2D.from_fields(colors=[_TRAIL], radii=[2.5], draw_order=5.0), static=True)

    def _log_robot(self, robot: SimRobot) -> None:
        b, d, cam = robot.dims.base, robot.dims.deck, robot.dims.camera
        rec = self.rec
        deck_len = d.height - (b.clearance + b.height)
        rec.log("world/robot/body", rr.Cylinders3D(
            lengths=[b.height, deck_len], radii=[b.radius, d.radius],
            centers=[(0.0, 0.0, b.clearance + b.height / 2), (0.0, 0.0, b.clearance + b.height + deck_len / 2)],
            colors=[(38, 38, 38), (191, 191, 199)], fill_mode=rr.components.FillMode.Solid,
            labels=["robot", ""], show_labels=False), static=True)
        rec.log("world/robot/heading", rr.Arrows3D(vectors=[(b.radius * 1.6, 0.0, 0.0)],
                                                   origins=[(0.0, 0.0, d.height + 0.02)],
                                                   colors=[ACTIVE], radii=0.015), static=True)
        # The pinhole uses the robot's own axes (x forward, y left, z up), so only the tilt turns it.
        focal = (cam.height / 2) / math.tan(math.radians(cam.fov) / 2)
        rec.log("world/robot/camera", rr.Transform3D(
            translation=(cam.mount_forward, 0.0, cam.mount_height),
            rotation_axis_angle=rr.RotationAxisAngle(axis=(0.0, 1.0, 0.0), degrees=-cam.tilt)), static=True)
        rec.log("world/robot/camera", rr.Pinhole(focal_length=focal, width=cam.width, height=cam.height,
                                                 camera_xyz=rr.ViewCoordinates.FLU, image_plane_distance=0.4),
                static=True)
        # Segmentation class = pybullet body id + 1 (0 is "nothing"); floor and background stay clear
        # so the mask tints only what the robot can see and name.
        scene = robot.scene
        classes: list[rr.AnnotationInfo] = [rr.AnnotationInfo(id=0, label="nothing", color=(0, 0, 0, 0))]
        landmarks = {lm.name: lm for lm in self.world.landmarks}
        for k, (body, label) in enumerate(sorted(scene.names.items())):
            if body in scene.landmark_ids.values() and label in landmarks:
                # a colour of its own, not the object's: the overlay must stand out against the picture
                colour: tuple[int, ...] = (*_OVERLAY[k % len(_OVERLAY)], 170)
            else:
                colour = (0, 0, 0, 0)  # walls and the floor stay clear: the mask shows what can be named
            classes.append(rr.AnnotationInfo(id=body + 1, label=label, color=colour))
        classes.append(rr.AnnotationInfo(id=scene.robot.id + 1, label="the robot", color=(0, 0, 0, 0)))
        rec.log("world/robot/camera/segmentation", rr.AnnotationContext(classes), static=True)
        rec.log("world/trajectory", rr.LineStrips3D.from_fields(colors=[_TRAIL], radii=[0.02]), static=True)
        # the robot on the map: its size and colours once; where it is and faces per pose
        rec.log("map/robot", rr.Points2D.from_fields(radii=[b.radius * self.map.pixels_per_metre],
                                                     colors=[(30, 30, 30)], draw_order=10.0),
                rr.Arrows2D.from_fields(colors=[ACTIVE], radii=[2.5], draw_order=11.0), static=True)
        rec.log("plots/speed/linear", rr.SeriesLines(names="forward speed (m/s)", colors=[(31, 119, 180)]),
                static=True)
        rec.log("plots/speed/angular", rr.SeriesLines(names="turn rate (rad/s)", colors=[(255, 127, 14)]),
                static=True)
        for lm in self.world.landmarks:
            rec.log(["plots", "distance", lm.name], rr.SeriesLines(names=lm.name, colors=[_rgb(lm.rgb)]),
                    static=True)
        for door in self.world.doorways:
            rec.log(["plots", "distance", door.name], rr.SeriesLines(names=door.name, colors=[(90, 90, 90)]),
                    static=True)

    def _log_graph(self) -> None:
        g = self.graph
        if not self._whole_graph:
            # Logged once, as it is before the run: the run's marks are overlays (`_log_marks`).
            self.rec.log("graph", rr.GraphNodes(g.node_ids, positions=g.positions, labels=g.labels,
                                                colors=g.base_colours, radii=g.base_radii, show_labels=True),
                         rr.GraphEdges(g.edge_pairs(), graph_type="directed"), static=True)
            # the overlays' labels shown, once (their nodes come and go on the timeline)
            self.rec.log("graph/visiting", rr.GraphNodes.from_fields(show_labels=True), static=True)
            return
        # Ids and positions never change: static.  Labels (a failed vertex says why), colours and radii
        # are logged on the timeline only (static values would hide every later change).
        self.rec.log("graph", rr.GraphNodes(g.node_ids, positions=g.positions, show_labels=True),
                     rr.GraphEdges(g.edge_pairs(), graph_type="directed"), static=True)

    # -- following the run -------------------------------------------------------
    def on_event(self, event: Event) -> None:
        """An executor listener: the graph highlight, the text log, the distance target."""
        with self._lock:
            if self._closed:
                return
            self._now = max(self._now, event.time)
            self._stamp = event.time
            self.rec.set_time(TIMELINE, duration=event.time)
            if isinstance(event, VertexEntered):
                previous = self._vertex
                branch = self._contents.get(previous) if previous is not None else None
                if isinstance(branch, If):  # the branch the run took, marked on its edge
                    kind = "then" if branch.then == event.vertex else "else"
                    self._take((previous, event.vertex, kind))  # type: ignore[arg-type]
                elif isinstance(branch, DoUntil) and previous == event.vertex:
                    self._take((previous, event.vertex, "until"))
                elif previous is not None and (previous, event.vertex, "then") in self.graph.edge_label:
                    self._take((previous, event.vertex, "then"))  # a loop's way back, marked on its edge
                if previous is not None:
                    self._visit(previous)
                self._vertex = event.vertex
                if self._robot is not None and self._target is not None:
                    self._log_distance(self._robot, event.time)  # the old target's last distance, before it moves on
                self._target = target_landmark(self.world, event.content)
                self._target_item = self.world.find(self._target) if self._target is not None else None
                if isinstance(event.content, End):
                    self._log_highlight(event.vertex, DONE)
                else:
                    self._log_highlight(event.vertex)
                self._text("log", f"→ {event.vertex}: {content_label(event.content)}", "INFO")
                if self._robot is not None:
                    self._log_distance(self._robot, event.time)
            elif isinstance(event, ActionStarted):
                pass  # the vertex line just said it: one line a step, not two
            elif isinstance(event, ActionFinished):
                self._log_finished(event)
            elif isinstance(event, ConditionChanged):
                value = {True: "yes", False: "no", None: "cannot tell yet"}[event.value]
                self._text("log", f"{event.vertex}: {condition_label(event.condition)}? {value}", "INFO")
            elif isinstance(event, Waiting):
                what = action_label(event.condition) if event.condition.name == "Ask" else \
                    condition_label(event.condition)
                self._text("log", f"{event.vertex}: waiting for an answer: {what}?", "WARN")
            elif isinstance(event, Kept):  # what the run found out, and under which name it keeps it
                self._text("log", f"{event.vertex}: kept {visible(event.key)} = {visible(event.value)}", "INFO")
            elif isinstance(event, RunFinished):
                result = event.result
                level = {"terminated": "INFO", "budget": "WARN", "interrupted": "WARN"}.get(result.status, "ERROR")
                self._text("log", f"run {result.summary()} after {result.sim_time:.2f} s "
                                  f"({result.steps} vertices entered)", level)
                if self._vertex is not None:
                    self._visit(self._vertex)
                if result.status != "terminated":
                    self._fail(result.vertex, result.reason or result.status)
            self._send_rows_if_due()

    def _log_finished(self, event: ActionFinished) -> None:
        what = action_label(event.action)
        note = f" ({event.feedback})" if event.feedback else ""
        if event.status is Status.SUCCESS:
            if event.feedback and event.action.name != "Photo":  # a plain "done" repeats the vertex line
                # (and a photo has a line of its own: what is in it and where it is saved)
                self._text("log", f"{event.vertex}: done {what}{note}", "INFO")
        elif event.status is Status.FAILURE:
            self._text("log", f"{event.vertex}: FAILED {what}{note}", "ERROR")
        elif "condition holds" not in event.feedback:
            self._text("log", f"{event.vertex}: stopped {what}{note}", "INFO")

    def _fail(self, vertex: int, reason: str) -> None:
        """The vertex where the run failed: red, with the reason in its label."""
        self._failure = (vertex, reason if len(reason) <= 120 else reason[:119] + "…")
        self._log_highlight(vertex, FAILED)

    def _visit(self, vertex: int) -> None:
        if vertex not in self._visited:
            self._visited.add(vertex)
            if vertex in self.graph.index:
                self._dirty.add(self.graph.index[vertex] // MARK_BLOCK)

    def _take(self, edge: tuple[int, int, str]) -> None:
        if edge not in self._taken:
            self._taken.add(edge)
            if edge in self.graph.edge_label:
                self._taken_nodes.add(self.graph.edge_label[edge])
                self._dirty.add(self.graph.edge_label[edge] // MARK_BLOCK)

    def on_tick(self, robot: SimRobot) -> None:
        """A robot tick listener: pose, trail, speeds, distance, speech; a camera frame now and then."""
        with self._lock:
            if self._closed:
                return
            self._now = self._stamp = robot.time
            self.counts["ticks"] += 1
            if robot.time + 1e-9 >= self._next_pose:
                # Pose, trail and plots at `pose_hz`, not every control tick, and held back to be sent as
                # columns: rerun's per-call cost would otherwise cost more than the physics.
                self._log_motion(robot)
                self._next_pose = (math.floor(robot.time * self.pose_hz + 1e-6) + 1) / self.pose_hz
            if len(robot.said) > self._said or len(robot.heard) > self._heard or len(robot.photos) > self._photos:
                for t, text in robot.said[self._said:]:
                    self._text("log", f"robot says: “{text}”", "INFO", t)
                for t, text in robot.heard[self._heard:]:
                    self._text("log", f"person says: “{text}”", "INFO", t)
                for number, photo in enumerate(robot.photos[self._photos:], self._photos + 1):
                    self._log_photo(number, photo, robot.photos[:number])
                self._said, self._heard, self._photos = len(robot.said), len(robot.heard), len(robot.photos)
            self._log_camera(robot)
            self._log_plan(robot)
            self._send_rows_if_due()

    def log_text(self, text: str, level: str = "INFO") -> None:
        """A line from outside the run (the chat: what the person said, what the robot answered)."""
        with self._lock:
            if self._closed:
                return
            self._text("log", text, level, self._now)

    def close(self) -> Path:
        """Flush and close the file (it gets its footer, so readers can index it); return its path."""
        with self._lock:
            if not self._closed:
                self._closed = True
                if self._robot is not None and self._robot.time > self._logged_motion_at():
                    self._log_motion(self._robot)  # where the run ended, whatever the pose rate
                if self._robot is not None and self._robot.scene.client.isConnected():
                    self._log_camera(self._robot, now=True)  # a frame due and waited for is not lost
                self._send_rows()
                if self._robot is not None and self.on_tick in self._robot.tick_listeners:
                    self._robot.tick_listeners.remove(self.on_tick)
                self.rec.flush(timeout_sec=30.0)  # a failure (a full disk, a viewer gone) is `problem`
                self.rec.disconnect()
        return self.path

    @property
    def problem(self) -> WriteError | None:
        """Why the recording is incomplete (the disk filled, the file went away), or None."""
        return self.rec.problem

    def __enter__(self) -> Recorder:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # -- pieces ------------------------------------------------------------------
    def _text(self, entity: str, text: str, level: str, at: float | None = None) -> None:
        """A line of the text log (`entity` is "log"), at `at` if given (a Say's own time), else now."""
        self._hold(self._rows[entity], (text, level), at)

    def _hold(self, rows: _Rows, value: Any, at: float | None = None) -> None:
        """A row held back, to be sent with others (`_send_rows`), at `at` or at the time being logged."""
        rows.add(self._stamp if at is None else at, value)
        self._held += 1

    def _send_rows(self) -> None:
        """Send every held row (see `_Rows`)."""
        for rows in (*self._rows.values(), *self._distance_rows.values(), *self._block_rows.values()):
            rows.send(self.rec)
        self._held = 0
        self._sent_at = time.monotonic()

    def _send_rows_if_due(self) -> None:
        if self._held >= _SEND_ROWS or (self._live and self._held and
                                        time.monotonic() - self._sent_at >= _SEND_SECONDS):
            self._send_rows()

    def _log_highlight(self, vertex: int | None, colour: RGB = ACTIVE) -> None:
        if not self._whole_graph:
            self._log_marks(vertex, colour)
            return
        g = self.graph
        colours, radii = g.highlight(vertex, colour, self._visited, self._taken)
        # the marks say it without colour too: ▶ where the run is, ✓ where it has been, ✗ and why it failed
        labels = list(g.labels)
        for n in self._visited:
            if n in g.index:
                labels[g.index[n]] = marked(labels[g.index[n]], "✓")
        if vertex is not None and vertex in g.index:
            labels[g.index[vertex]] = marked(g.labels[g.index[vertex]], "▶")
        if self._failure is not None and self._failure[0] in g.index:
            at = g.index[self._failure[0]]
            labels[at] = marked(g.labels[at], "✗", self._failure[1])
        self._hold(self._rows["graph"], (None, None, labels, colours, radii))

    def _log_marks(self, vertex: int | None, colour: RGB) -> None:
        """A large graph's marks, as overlays drawn over its nodes: the blocks whose visited vertices or taken
        branches changed, and where the run is (and where it failed).  At most two blocks change a step, so a
        step logs at most 2 * MARK_BLOCK + 2 nodes, whatever the graph's size."""
        g = self.graph
        for block in sorted(self._dirty):
            ids, positions, labels, colours, radii = [], [], [], [], []
            for i in range(block * MARK_BLOCK, min((block + 1) * MARK_BLOCK, len(g.node_ids))):
                if i < len(g.vertex_ids):
                    if g.vertex_ids[i] not in self._visited:
                        continue
                    labels.append(marked(g.labels[i], "✓"))
                    radii.append(g.base_radii[i])
                elif i in self._taken_nodes:
                    labels.append(g.labels[i])
                    radii.append(TAKEN_RADIUS)
                else:
                    continue
                ids.append(g.node_ids[i])
                positions.append(g.positions[i])
                colours.append(g.visited_colours[i])
            rows = self._block_rows.get(block)
            if rows is None:
                rows = self._block_rows[block] = _Rows(f"graph/visited/{block}", _graph_nodes)
                self.rec.log(rows.entity, rr.GraphNodes.from_fields(show_labels=True), static=True)
            self._hold(rows, (ids, positions, labels, colours, radii))
        self._dirty.clear()
        # drawn after the visited blocks (the view draws entities in path order): on top of them
        now: dict[int, tuple[str, RGB]] = {}
        if vertex is not None and vertex in g.index:
            now[g.index[vertex]] = (marked(g.labels[g.index[vertex]], "▶"), colour)
        if self._failure is not None and self._failure[0] in g.index:
            at = g.index[self._failure[0]]
            now[at] = (marked(g.labels[at], "✗", self._failure[1]), now.get(at, ("", FAILED))[1])
        if now:  # (nothing before the first vertex; a vertex ever after)
            self._hold(self._rows["visiting"], ([g.node_ids[i] for i in now], [g.positions[i] for i in now],
                                                [label for label, _ in now.values()], [c for _, c in now.values()],
                                                [ACTIVE_RADIUS] * len(now)))

    def _log_photo(self, number: int, photo: Photo, so_far: list[Photo]) -> None:
        """A photo as an image at the moment it was taken, with what is in it, and on the map where."""
        self.rec.set_time(TIMELINE, duration=photo.time)
        if photo.image is not None:
            self.rec.log("photos", rr.Image(photo.image))
        x, y = photo.pose[0], photo.pose[1]
        self._photo_points.append(self.map.to_px(x, y))
        # photos taken at one spot share one label ("photos 1-4"); the labels are placed afresh each time
        where = next((g for g in self._photo_groups if math.dist(g, (x, y)) < 0.3), (x, y))
        self._photo_groups.setdefault(where, []).append(number)
        placed: list[tuple[float, float, float, float]] = []
        spots = [(self.map.label_spot(gx, gy, _photo_names(numbers), placed), _photo_names(numbers))
                 for (gx, gy), numbers in self._photo_groups.items()]
        self.rec.log("map/photos", rr.Points2D(self._photo_points, radii=6.0, colors=[(230, 57, 70)],
                                               draw_order=8.0))
        # the labels at spots of their own, clear of the plan's labels and each other
        self.rec.log("map/photos/labels", rr.Points2D([p for p, _ in spots], radii=0.1, colors=[(230, 57, 70)],
                                                      labels=[t for _, t in spots], show_labels=True,
                                                      draw_order=9.0))
        if photo.image is not None:  # what is in it, written on it (a spatial view shows no text documents)
            self.rec.log("photos/caption", rr.Points2D([(photo.image.shape[1] / 2, 14.0)], radii=0.1,
                                                       colors=[(255, 255, 255)],
                                                       labels=[wrap(f"photo {number}: {photo.caption()}", 22)],
                                                       show_labels=True))
        self._text("log", f"photo {number}: {photo.caption()}", "INFO", photo.time)
        if photo.path:
            self._text("log", f"photo {number} saved: {photo.path}", "INFO", photo.time)
        self.rec.set_time(TIMELINE, duration=self._now)

    def _log_plan(self, robot: SimRobot) -> None:
        """A Navigate's planned path on the map, from when it is planned until the next one."""
        active = robot.active
        path = getattr(active, "path", None)
        if active is self._plan or not path:
            return
        self._plan = active
        self.rec.set_time(TIMELINE, duration=self._now)
        self.rec.log("map/path", rr.LineStrips2D([[self.map.to_px(x, y) for x, y in path]], colors=[(42, 157, 143)],
                                                 radii=1.5, draw_order=4.0))

    def _log_motion(self, robot: SimRobot) -> None:
        self._log_pose(robot)
        v, w = robot.applied
        self._rows["linear"].add(robot.time, v)
        self._rows["angular"].add(robot.time, w)
        self._log_distance(robot, robot.time)

    def _log_pose(self, robot: SimRobot) -> None:
        at = robot.time
        x, y, yaw = robot.pose()
        self._rows["pose"].add(at, (x, y, yaw))
        self._held += 1
        if self._last_point is not None and self._last_point != (x, y):
            # One new segment per pose, shown together by the view's time range: the file grows
            # with the run's length, not with its square.
            (px, py) = self._last_point
            self._rows["trajectory"].add(at, [(px, py, 0.01), (x, y, 0.01)])
            self.counts["segments"] += 1
        self._last_point = (x, y)
        px, py = self.map.to_px(x, y)
        radius = robot.dims.base.radius * self.map.pixels_per_metre
        self._rows["map"].add(at, (px, py, 2.2 * radius * math.cos(yaw), -2.2 * radius * math.sin(yaw)))
        if self._map_point is not None and self._map_point != (px, py):
            self._rows["trail"].add(at, [self._map_point, (px, py)])
        self._map_point = (px, py)

    def _log_distance(self, robot: SimRobot, at: float) -> None:
        item = self._target_item
        if item is None:
            return
        x, y, _ = robot.pose()
        rows = self._distance_rows.get(item.name)
        if rows is None:
            rows = self._distance_rows[item.name] = _Rows(["plots", "distance", item.name], _scalars)
        rows.add(at, distance_to(self.world, item, x, y))

    def _log_camera(self, robot: SimRobot, *, now: bool = False) -> None:
        """A camera frame at `camera_hz` from the robot's own when it senses anyway, else at `own_camera_hz`.

        A frame is due every period.  A frame the robot rendered for its own sensing since half a period
        before it was due is taken as it is, logged at the time it was taken (the view never claims a
        picture newer than it is).  Otherwise the recorder waits up to `FRAME_WAIT` of a period for the
        robot to render one, then renders its own (if the last frame logged is at least a period of
        `own_camera_hz` old), not through robot.frame(), which would cache a frame and change what the robot
        senses.  `now` (attaching) renders at once so the view is never blank.
        """
        if self.camera_hz <= 0 or robot.time + 1e-9 < self._next_frame:
            return
        period = 1.0 / self.camera_hz
        frame = robot.last_frame
        fresh = frame is not None and frame.time > self._last_frame_at \
            and frame.time >= self._next_frame - period / 2 - 1e-9
        if frame is None or not fresh:
            if not now and robot.time + 1e-9 < self._next_frame + FRAME_WAIT * period:
                return  # the robot may render one in the next ticks
            if not now and (self.own_camera_hz <= 0
                            or robot.time + 1e-9 < self._last_frame_at + 1.0 / self.own_camera_hz):
                return  # the robot's camera is idle: the frame due waits for the slower pace (or the robot's)
            frame = render(robot.scene, time=robot.time)
            robot.offer_frame(frame)  # if the robot senses this very tick, it takes this picture, not a new one
        self._last_frame_at = frame.time
        self._rows["image"].add(frame.time, frame.rgb)
        self._rows["segmentation"].add(frame.time, frame.segmentation + 1)
        self._held += 1
        self.counts["frames"] += 1
        self._next_frame = (math.floor(robot.time * self.camera_hz + 1e-6) + 1) / self.camera_hz


def _chat_columns() -> rrb.archetypes.TextLogColumns:
    """The chat log's columns: the turn and the line ("teacher: …", "robot: …"); its lines have no entity path
    to tell apart nor a level."""
    return rrb.archetypes.TextLogColumns(
        timeline_columns=[rrb.encodings.TimelineColumn("turn")],
        text_log_columns=[rrb.encodings.TextLogColumn("EntityPath", visible=False),
                          rrb.encodings.TextLogColumn("LogLevel", visible=False), "Body"])


def _photo_names(numbers: list[int]) -> str:
    """ "photo 3", "photos 1-4", "photos 1, 2, 5": the photos a map label stands for."""
    if len(numbers) == 1:
        return f"photo {numbers[0]}"
    if numbers == list(range(numbers[0], numbers[-1] + 1)):
        return f"photos {numbers[0]}-{numbers[-1]}"
    return "photos " + ", ".join(str(n) for n in numbers)


def _landmark(lm: Body | Marker | Place) -> rr.Boxes3D | rr.Cylinders3D | rr.Ellipsoids3D:
    """A landmark as a solid, coloured, labelled shape; a place as a wire box over its area."""
    colour = [_rgb(lm.rgb)]
    solid = rr.components.FillMode.Solid
    if isinstance(lm, Place):
        (x0, y0), (x1, y1) = lm.min, lm.max
        return rr.Boxes3D(centers=[((x0 + x1) / 2, (y0 + y1) / 2, 0.01)],
                          half_sizes=[((x1 - x0) / 2, (y1 - y0) / 2, 0.01)], colors=colour,
                          fill_mode=rr.components.FillMode.MajorWireframe, labels=[lm.name], show_labels=True)
    turn = [rr.RotationAxisAngle(axis=(0.0, 0.0, 1.0), radians=lm.pose.heading)]
    if isinstance(lm, Marker):
        sx, sy = lm.size
        height = 0.004
        if lm.shape == "cylinder":
            return rr.Cylinders3D(lengths=[height], radii=[sx / 2], centers=[(lm.pose.x, lm.pose.y, height / 2)],
                                  colors=colour, fill_mode=solid, labels=[lm.name], show_labels=True)
        return rr.Boxes3D(centers=[(lm.pose.x, lm.pose.y, height / 2)], half_sizes=[(sx / 2, sy / 2, height / 2)],
                          rotation_axis_angles=turn, colors=colour, fill_mode=solid, labels=[lm.name],
                          show_labels=True)
    sx, sy, sz = lm.size
    if lm.shape == "box":
        return rr.Boxes3D(centers=[(lm.pose.x, lm.pose.y, sz / 2)], half_sizes=[(sx / 2, sy / 2, sz / 2)],
                          rotation_axis_angles=turn, colors=colour, fill_mode=solid, labels=[lm.name],
                          show_labels=True)
    if lm.shape == "cylinder":
        return rr.Cylinders3D(lengths=[sz], radii=[sx / 2], centers=[(lm.pose.x, lm.pose.y, sz / 2)],
                              colors=colour, fill_mode=solid, labels=[lm.name], show_labels=True)
    return rr.Ellipsoids3D(half_sizes=[(sx / 2, sx / 2, sx / 2)], centers=[(lm.pose.x, lm.pose.y, sx / 2)],
                           colors=colour, fill_mode=solid, labels=[lm.name], show_labels=True)


__all__ = ["EMPTY_TASK", "FULL_GRAPH_NODES", "MARK_BLOCK", "TEACHING_FULL_VERTICES", "TEACHING_LAYERED_NODES",
           "TIMELINE", "GraphLayout", "Recorder", "TeachingView", "target_landmark"]


EMPTY_TASK = "No steps yet: say what to do first."
"""The teaching graph of a task with no steps (before the first turn; after a save it also says what happened)."""

TEACHING_FULL_VERTICES = 200
TEACHING_LAYERED_NODES = 60
"""The teaching view draws a task of up to this many graph nodes in layers (about 9 ms), a larger one breadth-first
(linear): it draws every turn up to `TEACHING_FULL_VERTICES`, so a turn's cost stays bounded at any task length."""
"""A taught task of up to this many vertices is drawn anew at every chat turn; a larger one every
ceil(vertices / TEACHING_FULL_VERTICES) turns (and whenever it runs), so drawing it costs a turn about the same,
amortised, at 10 steps and at 10,000."""


class TeachingView:
    """The graph as it is being taught, one state per chat turn, on a `turn` timeline.

    The chat calls `show` after every change; the viewer (spawned, or later on
    the file) steps through the turns and sees the task grow vertex by vertex.
    A long task is drawn every few turns only (`TEACHING_FULL_VERTICES`); the
    turns in between say which turn the graph shown is from.
    """

    def __init__(self, path: Path, *, spawn: bool = False, name: str = "igl chat") -> None:
        self.path = Path(path).absolute()
        make_folder(self.path.parent)
        self.rec = RecordingStream("igl-chat", self.path)
        self.rec.set_log_time_enabled(False)
        self.turns = 0
        if spawn:
            try:
                self.rec.spawn()
            except Exception as err:  # no viewer here: the file still shows the teaching afterwards
                warnings.warn(f"could not spawn the rerun viewer ({err}); writing {self.path} only",
                              RuntimeWarning, stacklevel=2)
                self.rec.save()
        else:
            self.rec.save()
        self.rec.send_blueprint(rrb.Blueprint(
            rrb.Horizontal(rrb.GraphView(origin="task", name="The task as taught"),
                           rrb.Vertical(rrb.TextDocumentView(origin="turn", name="This turn"),
                                        rrb.TextLogView(origin="chat", name="Chat", columns=_chat_columns()),
                                        row_shares=[2, 3]),
                           column_shares=[3, 2]),
            rrb.BlueprintPanel(state="collapsed"), rrb.SelectionPanel(state="collapsed"),
            rrb.TimePanel(state="collapsed", timeline="turn")), make_active=True, make_default=True)
        self.rec.send_recording_name(name)
        self.rec.set_time("turn", sequence=0)
        self._log_empty(EMPTY_TASK)  # before the first turn: the graph says there is nothing yet, not nothing at all
        if self.rec.problem is not None:
            raise self.rec.problem
        self._reply = ""
        self.program: Program | None = None
        self._build: Callable[[], Program | None] | None = None  # how to build this turn's task, if not built yet
        self.drawn_turn = 0  # the turn whose task the graph shows
        self._drawn: Program | None = None
        self._turn_text = ""

    def show(self, program: Program | Callable[[], Program | None] | None, said: str, reply: str, *,
             size: int | None = None) -> None:
        """One turn: what was said, and the task.  `program` may be a function that builds it, with `size` its
        number of vertices: a long task is drawn only every so many turns, and is then built only then, so
        a turn costs the same at 10 steps and at 10,000."""
        self.turns += 1
        self._reply = reply
        self.rec.set_time("turn", sequence=self.turns)
        self.rec.log("chat", rr.TextLog(f"teacher: {said}"))
        self.rec.log("chat", rr.TextLog(f"robot: {reply}"))
        self._build = program if callable(program) else None
        self.program = None if callable(program) else program
        if size is None:
            size = len(self.program.vertices) if self.program is not None else 0
        every = max(1, math.ceil(size / TEACHING_FULL_VERTICES))
        if self.drawn_turn == 0 or (program is not self._drawn and self.turns - self.drawn_turn >= every):
            self._draw(self._program())
        elif program is self._drawn:
            self.drawn_turn = self.turns  # nothing changed: what the graph shows is this turn's task
        # the turn in full, wrapped (a log row cuts a long reply at the width of its column)
        self._turn_text = f"**You:** {said}\n\n**Robot:** {reply}"
        note = "" if self.drawn_turn == self.turns else (
            f"\n\n*The graph shows the task as it was at turn {self.drawn_turn:,}: a task of {size:,} steps is "
            f"drawn every {every:,} turns.*")
        self.rec.log("turn", rr.TextDocument(self._turn_text + note, media_type="text/markdown"))

    def _program(self) -> Program | None:
        """This turn's task, built now if it was given as a function."""
        if self._build is not None:
            self.program, self._build = self._build(), None
        return self.program

    def show_run(self, status: str, vertex: int | None, reason: str = "") -> None:
        """A run's outcome on the graph: where it ended, green when it got to an end, red (and why) when not."""
        if self._program() is None:
            return
        stale = self.drawn_turn != self.turns
        self._draw(self.program, vertex, DONE if status == "terminated" else FAILED,
                   "" if status == "terminated" else reason or status)
        if stale:  # the turn's text said the graph was older; now it is this turn's
            self.rec.log("turn", rr.TextDocument(self._turn_text, media_type="text/markdown"))

    def _draw(self, program: Program | None, vertex: int | None = None, colour: RGB = ACTIVE,
              why: str = "") -> None:
        self._log_task(program, vertex, colour, why)
        self.drawn_turn, self._drawn = self.turns, program

    def _log_task(self, program: Program | None, vertex: int | None = None, colour: RGB = ACTIVE,
                  why: str = "") -> None:
        if program is None or not program.vertices:
            self._log_empty(self._empty_note())
            return
        g = GraphLayout(program, layered_nodes=TEACHING_LAYERED_NODES)
        colours, radii = g.highlight(vertex, colour)
        labels = list(g.labels)
        if vertex is not None and vertex in g.index:
            mark = "✓" if colour == DONE else "✗"
            labels[g.index[vertex]] = marked(labels[g.index[vertex]], mark, why if len(why) <= 120 else why[:119] + "…")
        self.rec.log("task", rr.GraphNodes(g.node_ids, labels=labels, positions=g.positions, colors=colours,
                                           radii=radii, show_labels=True),
                     rr.GraphEdges(g.edge_pairs(), graph_type="directed"))

    def _empty_note(self) -> str:
        """What the graph says when the task has no steps: at the start, or after a save, a start over, a scrap."""
        before = self._drawn
        if before is None or not before.vertices:
            return EMPTY_TASK
        saved = re.search(r"Saved '([^']+)'", self._reply)
        steps = len({v.id for v in before.vertices if not isinstance(v.content, End)})  # as the chat counts them
        what = f"Saved '{saved.group(1)}' ({steps} steps)." if saved else \
            f"The task before ({steps} steps) is put aside."
        return f"{wrap(what, 36)}\nA new task. {EMPTY_TASK}"

    def _log_empty(self, note: str) -> None:
        """The graph of a task with no steps: one box that says so (an empty view would say nothing)."""
        self.rec.log("task", rr.GraphNodes(["empty"], labels=[note], positions=[(0.0, 0.0)], colors=[(200, 200, 200)],
                                           radii=[VERTEX_RADIUS], show_labels=True),
                     rr.GraphEdges(np.empty((0, 2), dtype=str), graph_type="directed"))

    def close(self) -> Path:
        self.rec.flush(timeout_sec=10.0)  # a failure is `problem`
        self.rec.disconnect()
        return self.path

    @property
    def problem(self) -> WriteError | None:
        """Why the teaching recording stopped (the disk filled), or None: the chat goes on without it."""
        return self.rec.problem
