"""Simulator benchmarks (issue 3): real-time factor of whole runs, the cost of sensing, planning.

Three parts, each checked so that a fast wrong answer is never reported:

* **Runs** (`run_program`): the get-coffee program in the `coffee` world (it must end at vertex 8
  having asked for coffee) and two turns in place, `do Move(0, 0, 20, 0.3, 0.3) until Visible(X)`,
  stopped by `Budget(max_sim_time=...)` (60 s; 20 s with `--quick`).  In the `office` world X is the
  crate, within the camera's range but behind the wall `office_north`: `Visible` is sensed on every
  tick and never holds, and since one wall hides the crate whole it is answered without a render.
  In the `building` world X is the lobby's first-aid kit, hidden by the reception desk (a body, not
  a wall): while it is in the field of view the camera renders `camera_hz` (10) times a simulated
  second, so this turn measures the sensing renders.  Each run goes once without a recording
  (`RunOptions(record=False)`) and once recording to a
  rerun file in a temporary directory.  Wall time is the whole `run_program` call (checking,
  building the scene, the recorder's set-up and close); "loop" is the executor's run alone.
  Renders are counted, and render and recorder time measured, by wrapping `sim.robot.render`,
  `sim.recording.render` and the run's listeners for the duration of a run.
* **Sensing** at the office world's start pose: a camera render at the camera's size (96x72), half that, and at
  photo size 320x240, counting a landmark's pixels (`pixels_of`), a whole `Visible` sense on a
  cached frame, the Obstacle ray fan (`obstacle_within`) and a physics tick (`SimRobot.tick`)
  standing still and turning; the median of many calls.
* **Planning** in the office world: building the occupancy grid (`grid_for` with its cache
  cleared), the parts of the grid the first plan computes (connected regions, the padded bytes
  A* walks on), a cold first `plan_to`, and warm `plan_to` from the start to far landmarks.
"""

from __future__ import annotations

import math
import statistics
import tempfile
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from functools import partial
from pathlib import Path
from types import ModuleType
from typing import Any

import sim.recording
import sim.robot
from interpreter.ast import Call
from interpreter.executor import Budget, Executor
from interpreter.syntax import parse
from sim import planner
from sim.robot import SimRobot
from sim.run import RunOptions, RunReport, run_program
from sim.scene import Scene
from sim.sensing import Frame, obstacle_within, pixels_of, render
from sim.world import Vec2, World, load_world

from .report import Table

TARGET_REAL_TIME = 20.0
"""Simulated seconds per wall second that a run should reach."""
BUDGET_MS = 1000.0 / TARGET_REAL_TIME
"""Wall milliseconds one simulated second may cost at the target."""

COFFEE = Path(__file__).resolve().parent.parent / "corpus" / "programs" / "getcoffee.ig"
TURN = 'P(V(1, do Move(0, 0, 20, 0.3, 0.3) until Visible("crate") then 2),\nV(2, end)\n::nil)'
TURN_RENDERING = TURN.replace("crate", "first-aid kit 4")
"""20 rad at 0.3 rad/s takes 67 s, longer than the budget: the run always ends on the time budget."""
HIDDEN = "crate"
PLAN_TARGETS = ("blue cone", "water bottle", "barista", "door", "charging dock")


# -- runs ----------------------------------------------------------------------------
@dataclass(frozen=True)
class RunCase:
    name: str
    world: str
    text: str
    budget: Budget
    record: bool
    check: Callable[[RunReport], str | None]  # the report -> what is wrong with it, or None


@dataclass
class RunResult:
    case: RunCase
    status: str
    sim_s: float
    wall_s: float  # the whole run_program call
    loop_s: float  # the executor's run (RunReport.wall_time_s)
    cpu_s: float  # process CPU time over the call, every thread (rerun encodes on threads of its own)
    ticks: int
    sensing_renders: int
    recorder_renders: int
    render_s: float  # in both kinds of render
    recorder_s: float  # in the recorder's listeners, its renders included
    rrd_bytes: int | None

    @property
    def real_time(self) -> float:
        return self.sim_s / self.wall_s

    @property
    def loop_real_time(self) -> float:
        return self.sim_s / self.loop_s if self.loop_s > 0 else math.inf

    @property
    def ticks_per_s(self) -> float:
        return self.ticks / self.loop_s if self.loop_s > 0 else math.inf


@dataclass
class _Probe:
    renders: dict[str, int] = field(default_factory=lambda: {"sensing": 0, "recorder": 0})
    render_s: float = 0.0
    recorder_s: float = 0.0

    def counted(self, kind: str) -> Callable[..., Frame]:
        def wrapped(scene: Scene, width: int | None = None, height: int | None = None, time: float = 0.0) -> Frame:
            t0 = _clock()
            try:
                return render(scene, width, height, time)
            finally:
                self.render_s += _clock() - t0
                self.renders[kind] += 1
        return wrapped

    def timed(self, listener: Callable[[Any], None]) -> Callable[[Any], None]:
        def wrapped(arg: Any) -> None:
            t0 = _clock()
            try:
                listener(arg)
            finally:
                self.recorder_s += _clock() - t0
        return wrapped


_clock = time.perf_counter


@contextmanager
def _replaced(module: ModuleType, name: str, value: object) -> Iterator[None]:
    original = getattr(module, name)
    setattr(module, name, value)
    try:
        yield
    finally:
        setattr(module, name, original)


def _coffee_ok(report: RunReport) -> str | None:
    if report.status != "terminated" or report.vertex != 8 or report.said != ["Can I get a coffee please?"]:
        return f"ended {report.status} at vertex {report.vertex} having said {report.said}"
    return None


def _turn_ok(seconds: float) -> Callable[[RunReport], str | None]:
    def ok(report: RunReport) -> str | None:
        if report.status != "budget" or abs(report.sim_time_s - seconds) > 1e-6:
            return f"ended {report.status} after {report.sim_time_s} s ({report.reason}), not on the time budget"
        return None
    return ok


def run_cases(drive_s: float) -> list[RunCase]:
    coffee = COFFEE.read_text(encoding="utf-8")
    turn_budget = Budget(max_steps=10_000, max_sim_time=drive_s)
    turn = f"turn {drive_s:g} s, office"
    return [
        RunCase("get-coffee", "coffee", coffee, RunOptions().budget, False, _coffee_ok),
        RunCase("get-coffee", "coffee", coffee, RunOptions().budget, True, _coffee_ok),
        RunCase(turn, "office", TURN, turn_budget, False, _turn_ok(drive_s)),
        RunCase(turn, "office", TURN, turn_budget, True, _turn_ok(drive_s)),
        RunCase(f"turn {drive_s:g} s, building", "building", TURN_RENDERING, turn_budget, False, _turn_ok(drive_s)),
        RunCase(f"turn {drive_s:g} s, building", "building", TURN_RENDERING, turn_budget, True, _turn_ok(drive_s)),
    ]


def run_once(case: RunCase, world: World, scratch: Path) -> RunResult:
    program = parse(case.text)
    probe = _Probe()
    held: list[SimRobot] = []

    def hold(robot: SimRobot, executor: Executor) -> None:
        held.append(robot)
        executor.listeners[:] = [probe.timed(listener) for listener in executor.listeners]
        robot.tick_listeners[:] = [probe.timed(listener) for listener in robot.tick_listeners]

    rrd = scratch / f"run-{len(list(scratch.iterdir()))}.rrd"
    options = RunOptions(budget=case.budget, record=case.record, rrd=rrd if case.record else None)
    with _replaced(sim.robot, "render", probe.counted("sensing")), \
            _replaced(sim.recording, "render", probe.counted("recorder")):
        cpu0, t0 = time.process_time(), _clock()
        report = run_program(program, world, options, on_robot=hold)
        wall, cpu = _clock() - t0, time.process_time() - cpu0
    wrong = case.check(report)
    if wrong:
        raise RuntimeError(f"{case.name}: {wrong}")
    return RunResult(case, report.status, report.sim_time_s, wall, report.wall_time_s, cpu, held[0].ticks,
                     probe.renders["sensing"], probe.renders["recorder"], probe.render_s, probe.recorder_s,
                     rrd.stat().st_size if case.record else None)


def _warm_up() -> None:
    """Load pybullet's and rerun's libraries and the worlds before anything is timed."""
    for name in ("coffee", "office", "building"):
        robot = SimRobot(load_world(name))
        robot.tick()
        robot.frame()
        robot.close()


def run_all(drive_s: float, repeat: int, log: Callable[[str], None]) -> list[RunResult]:
    _warm_up()
    results = []
    with tempfile.TemporaryDirectory(prefix="igl-bench-") as tmp:
        scratch = Path(tmp)
        for case in run_cases(drive_s):
            world = load_world(case.world)
            log(f"sim      {case.name}{', recorded' if case.record else ''} ...")
            runs = [run_once(case, world, scratch) for _ in range(repeat)]
            best = min(runs, key=lambda r: r.wall_s)
            log(f"     {best.sim_s:.1f} s simulated in {best.wall_s:.2f} s ({best.real_time:.1f}x real time)")
            results.append(best)
    return results


# -- sensing -------------------------------------------------------------------------
@dataclass(frozen=True)
class Cost:
    name: str
    calls: int
    median_ms: float
    min_ms: float
    per_sim_s: float | None  # calls a simulated second in a run that senses it, None when not periodic

    @property
    def ms_per_sim_s(self) -> float | None:
        return None if self.per_sim_s is None else self.median_ms * self.per_sim_s


def _cost(name: str, calls: int, per_sim_s: float | None, f: Callable[[], object]) -> Cost:
    times = []
    for _ in range(calls):
        t0 = _clock()
        f()
        times.append(_clock() - t0)
    return Cost(name, calls, statistics.median(times) * 1e3, min(times) * 1e3, per_sim_s)


def sensing_costs(repeat: int, log: Callable[[str], None]) -> list[Cost]:
    """At the office world's start pose, looking down the hallway at the red cone."""
    log("sim      sensing costs ...")
    robot = SimRobot(load_world("office"))
    try:
        scene = robot.scene
        cam = robot.dims.camera
        camera_hz, control_hz = 1.0 / robot.camera_period, 1.0 / robot.dt
        frame = render(scene)
        cone = scene.landmark_ids["red cone"]
        if pixels_of(frame, cone) < cam.visible_min_pixels:
            raise RuntimeError("the red cone is not in view at the office world's start")
        visible = Call(name="Visible", args=("red cone",))
        robot.frame()  # cached until the next camera period: the sense below counts pixels only
        costs = [
            _cost(f"camera render {cam.width}x{cam.height} (`render`)", repeat, camera_hz, lambda: render(scene)),
            _cost(f"small render {cam.width // 2}x{cam.height // 2} (for scale)", repeat, None,
                  lambda: render(scene, cam.width // 2, cam.height // 2)),
            _cost(f"photo-size render {cam.photo_width}x{cam.photo_height}", max(5, repeat // 4), None,
                  lambda: render(scene, cam.photo_width, cam.photo_height)),
            _cost("segmentation pixel count (`pixels_of`)", repeat * 10, control_hz, lambda: pixels_of(frame, cone)),
            _cost('`Visible("red cone")` sense, frame cached', repeat * 10, control_hz,
                  lambda: robot.sense(visible)),
            _cost("Obstacle ray fan, 14 rays (`obstacle_within`)", repeat * 10, control_hz,
                  lambda: obstacle_within(scene, 0.5)),
        ]
        if robot.sense(visible) is not True:
            raise RuntimeError("Visible(red cone) is false at the office world's start")
        robot.command = (0.0, 0.0)
        costs.append(_cost("physics tick, zero command (`SimRobot.tick`)", repeat * 5, control_hz, robot.tick))
        robot.command = (0.0, 0.3)
        for _ in range(20):  # up to speed first
            robot.tick()
        costs.append(_cost("physics tick, turning at 0.3 rad/s", repeat * 5, control_hz, robot.tick))
    finally:
        robot.close()
    return costs


# -- planning ------------------------------------------------------------------------
@dataclass(frozen=True)
class PlanCost:
    name: str
    calls: int
    median_ms: float
    min_ms: float
    detail: str = ""
    path_m: float | None = None
    straight_m: float | None = None
    waypoints: int | None = None


def planning_costs(repeat: int, log: Callable[[str], None]) -> list[PlanCost]:
    log("sim      planning ...")
    world = load_world("office")
    start = (world.start.x, world.start.y)
    calls = max(3, repeat // 10)

    def build() -> planner.Grid:
        planner.grid_for.cache_clear()
        return planner.grid_for(world)

    grid = build()
    cells = f"{grid.rows}x{grid.cols} cells of {grid.resolution:g} m, {int(grid.blocked.sum()):,} blocked"
    out = [PlanCost("grid build (`grid_for`, fresh)", *_times(calls, build), detail=cells)]

    def lazy() -> None:
        fresh = planner.Grid(world)
        t0 = _clock()
        _ = fresh.components, fresh.weights
        lazy_times.append(_clock() - t0)

    lazy_times: list[float] = []
    for _ in range(calls):
        lazy()
    out.append(PlanCost("regions + A* bytes (1st plan)", calls, statistics.median(lazy_times) * 1e3,
                        min(lazy_times) * 1e3, detail="components, weights"))

    def cold() -> list[Vec2]:
        planner.grid_for.cache_clear()
        return planner.plan_to(world, start, PLAN_TARGETS[0])

    out.append(PlanCost(f'cold first plan_to "{PLAN_TARGETS[0]}"', *_times(calls, cold),
                        detail="grid, regions and plan"))
    planner.grid_for(world)
    for name in PLAN_TARGETS:
        path = planner.plan_to(world, start, name)
        item = world.find(name)
        if item is None or len(path) < 2:
            raise RuntimeError(f"no plan to {name!r}")
        out.append(PlanCost(f'plan_to "{name}"', *_times(calls * 3, partial(planner.plan_to, world, start, name)),
                            path_m=planner.path_length(path), straight_m=math.dist(start, path[-1]),
                            waypoints=len(path)))
    planner.grid_for.cache_clear()
    return out


def _times(calls: int, f: Callable[[], object]) -> tuple[int, float, float]:
    times = []
    for _ in range(calls):
        t0 = _clock()
        f()
        times.append(_clock() - t0)
    return calls, statistics.median(times) * 1e3, min(times) * 1e3


# -- tables --------------------------------------------------------------------------
def _f(x: float | None, spec: str) -> str:
    return "-" if x is None else format(x, spec)


def runs_table(results: list[RunResult]) -> Table:
    t = Table(f"Simulated runs (`run_program`), target {TARGET_REAL_TIME:g}x real time",
              ["run", "recording", "sim s", "wall s", "loop s", "x real time", "target met", "ticks / s",
               "renders", "render s", "recorder s", "rrd MB"], right={2, 3, 4, 5, 7, 8, 9, 10, 11})
    for r in results:
        t.add(r.case.name, "on" if r.case.record else "off", f"{r.sim_s:.2f}", f"{r.wall_s:.2f}",
              f"{r.loop_s:.2f}", f"{r.real_time:.1f}x", "yes" if r.real_time >= TARGET_REAL_TIME else "NO",
              f"{r.ticks_per_s:,.0f}", f"{r.sensing_renders} + {r.recorder_renders}", f"{r.render_s:.2f}",
              f"{r.recorder_s:.2f}" if r.case.record else "-",
              _f(None if r.rrd_bytes is None else r.rrd_bytes / 1e6, ".2f"))
    t.note = ("get-coffee is corpus/programs/getcoffee.ig in the coffee world, RunOptions(record=False) or "
              "recording a rerun .rrd to a temporary directory. turn is "
              f"`do Move(0, 0, 20, 0.3, 0.3) until Visible(\"{HIDDEN}\")` in the office world under "
              "Budget(max_sim_time=...): the crate is in range but behind a wall, so Visible is sensed every tick, "
              "never holds, and the run ends on the time budget; one wall hides the crate whole, so Visible answers "
              "without rendering. The building turn looks for the lobby's first-aid kit, hidden by the reception "
              "desk (a body, not a wall): the robot renders while the kit is in its field of view. "
              "Best (least wall time) of the repeats. Wall s is the whole run_program call (checking, building "
              "the pybullet scene, the recorder's set-up and close), loop s the executor's run alone; x real "
              "time is sim s / wall s, and the target is judged on it. A tick is one 20 Hz control period of "
              "6 physics steps at 120 Hz; ticks / s is per loop second. Renders are the robot's own (at most 10 "
              "a simulated second, when a Visible needs one) + the recorder's (2 a second; a frame the robot "
              "needs at that tick is the recorder's, shared); render s covers both, "
              "recorder s is the time in the recorder's listeners (its renders and rerun logging).")
    return t


def sensing_table(costs: list[Cost]) -> Table:
    t = Table(f"Cost of sensing and of a tick (office world, start pose), against the {BUDGET_MS:g} ms "
              f"a simulated second may cost at {TARGET_REAL_TIME:g}x",
              ["what", "calls", "median ms", "min ms", "per sim s", "ms per sim s", "share of budget"],
              right={1, 2, 3, 4, 5, 6})
    for c in costs:
        each = c.ms_per_sim_s
        t.add(c.name, f"{c.calls:,}", f"{c.median_ms:.3f}", f"{c.min_ms:.3f}", _f(c.per_sim_s, ".0f"),
              _f(each, ".2f"), "-" if each is None else f"{each / BUDGET_MS:.0%}")
    t.note = ("Median of the calls. Per sim s is how often a run pays the cost: renders at the camera's 10 Hz "
              "(while a Visible is sensed), pixel counts, ray fans and ticks at the 20 Hz control rate; a photo "
              "(Photo action) renders once at the photo size of the robot's data file. The Visible sense counts "
              "the pixels of a frame already rendered this camera period.")
    return t


def planning_table(costs: list[PlanCost]) -> Table:
    t = Table("Navigate planning in the office world (`sim.planner`), from the start (1.5, 5.25)",
              ["what", "calls", "median ms", "min ms", "path m", "straight m", "waypoints", "detail"],
              right={1, 2, 3, 4, 5, 6})
    for c in costs:
        t.add(c.name, f"{c.calls:,}", f"{c.median_ms:.1f}", f"{c.min_ms:.1f}", _f(c.path_m, ".2f"),
              _f(c.straight_m, ".2f"), _f(c.waypoints, "d"), c.detail)
    t.note = ("plan_to is goal_for (where the robot should stop) plus A* on the grid and string pulling, with the "
              "grid already built; straight m is the straight line from the start to the plan's end.")
    return t
