"""Recording benchmarks: what a rerun recording costs on top of a run, and that its cost per executor step
and per chat turn does not grow with the program.

Three parts, each checked so that a fast wrong answer is never reported:

* **Runs**: the simulator benchmark's runs (`benchmarks.sim.run_all`: get-coffee in the `coffee` world and
  the 60 s camera-sensing turn in the `office` world), each bare and recording, side by side: x real time
  both ways and what the recording adds.  Targets: recording at least 50x real time, bare at least 80x.
* **Chains**: straight lines of `V(i, do Wait(0) then i+1)` ending in `V(n-1, end)` (1,000, 10,000 and
  100,000 vertices), run by the executor on a `SimRobot` in the `office` world with the recorder
  attached, under a step budget larger than the chain.  A `Wait(0)` ends at once, so no physics runs and
  the recorder's own work per step (the graph's marks, a log line) is what is measured.  The run must
  end at the chain's end having entered every vertex.  Recorder ms per step is the time in its executor
  listener, over all steps and over the last tenth alone (a cost that grew with progress would show
  there); the file's size is after `close`.
* **Teaching**: `TeachingView.show` for 10, 1,000 and 10,000 chat turns, the task growing by one `Say`
  vertex a turn (the programs are built before timing).  ms per turn over all turns and over the last
  tenth; the file's size after `close`.
"""

from __future__ import annotations

import tempfile
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from interpreter.ast import Call, Do, End, Program, Vertex
from interpreter.executor import Budget, Event, Executor, VertexEntered
from interpreter.syntax import parse
from sim.recording import Recorder, TeachingView
from sim.robot import SimRobot
from sim.world import load_world

from . import sim
from .report import Table

TARGET_RECORDING = 50.0
"""x real time a recorded run should reach."""
TARGET_BARE = 80.0
"""x real time a bare run should keep."""
CHAIN_SIZES = (1_000, 10_000, 100_000)
TURNS = (10, 1_000, 10_000)
_clock = time.perf_counter


# -- runs ----------------------------------------------------------------------------
@dataclass
class RunPair:
    name: str
    bare: sim.RunResult
    recorded: sim.RunResult

    @property
    def overhead(self) -> float:
        """Wall time the recording adds, as a share of the bare run's."""
        return self.recorded.wall_s / self.bare.wall_s - 1.0


def run_pairs(drive_s: float, repeat: int, log: Callable[[str], None]) -> list[RunPair]:
    results = sim.run_all(drive_s, repeat, log)
    pairs = []
    for bare in (r for r in results if not r.case.record):
        recorded = next(r for r in results if r.case.record and r.case.name == bare.case.name)
        pairs.append(RunPair(bare.case.name, bare, recorded))
    return pairs


def runs_table(pairs: list[RunPair]) -> Table:
    t = Table(f"Recording a run: bare and recording side by side (targets: recording >= {TARGET_RECORDING:g}x, "
              f"bare >= {TARGET_BARE:g}x real time)",
              ["run", "sim s", "bare wall s", "bare x", "recording wall s", "recording x", "recording adds",
               "recorder s", "renders (robot + recorder)", "rrd MB", "targets met"],
              right=set(range(1, 10)))
    for p in pairs:
        b, r = p.bare, p.recorded
        met = r.real_time >= TARGET_RECORDING and b.real_time >= TARGET_BARE
        t.add(p.name, f"{b.sim_s:.2f}", f"{b.wall_s:.3f}", f"{b.real_time:.1f}x", f"{r.wall_s:.3f}",
              f"{r.real_time:.1f}x", f"{p.overhead:+.0%}", f"{r.recorder_s:.3f}",
              f"{r.sensing_renders} + {r.recorder_renders}", f"{(r.rrd_bytes or 0) / 1e6:.2f}",
              "yes" if met else "NO")
    t.note = ("The runs of the simulator benchmark (`--only sim`), best wall time of the repeats each: wall s is "
              "the whole run_program call; recording adds is recording wall / bare wall - 1; recorder s is the "
              "time in the recorder's listeners (its camera renders and rerun logging). The targets are issue 16's, "
              "set for get-coffee and the office turn; the building turn is here so that the robot's own renders "
              "are still measured (the office turn's crate is known hidden by a wall without one).")
    return t


# -- chains ----------------------------------------------------------------------------
def chain_program(n: int) -> Program:
    lines = [f"V({i}, do Wait(0) then {i + 1})" for i in range(n - 1)] + [f"V({n - 1}, end)"]
    return parse("P(" + lines[0] + ",\n" + "\n::".join(lines[1:]) + "\n::nil)")


@dataclass
class ChainResult:
    vertices: int
    steps: int
    bare_s: float  # the executor's run without a recorder
    recorded_s: float  # the executor's run with the recorder listening (its set-up and close not included)
    close_s: float  # Recorder.close: the last rows sent and the file flushed
    listener_s: float  # in the recorder's executor listener
    last_tenth_ms: float  # recorder ms per step over the last tenth of the steps
    rrd_bytes: int

    @property
    def ms_per_step(self) -> float:
        return self.listener_s / self.steps * 1e3


def _run_chain(program: Program, recorder: Recorder | None) -> tuple[float, float, float, int, list[float]]:
    robot = SimRobot(load_world("office"))
    entered = 0
    in_listener: list[float] = []

    def count(event: Event) -> None:
        nonlocal entered
        if isinstance(event, VertexEntered):
            entered += 1

    listeners: list[Callable[[Event], None]] = [count]
    if recorder is not None:
        recorder.attach(robot)
        on_event = recorder.on_event

        def timed(event: Event) -> None:  # the recorder's time, summed per step (from one vertex to the next)
            t0 = _clock()
            on_event(event)
            if isinstance(event, VertexEntered) or not in_listener:
                in_listener.append(0.0)
            in_listener[-1] += _clock() - t0

        listeners.insert(0, timed)
    n = len(program)
    try:
        t0 = _clock()
        result = Executor(program, robot, listeners=listeners, check=False,
                          budget=Budget(max_steps=n + 10, max_sim_time=1e9)).run()
        loop = _clock() - t0
        t1 = _clock()
        if recorder is not None:
            recorder.close()
        closing = _clock() - t1
    finally:
        robot.close()
    last = program.vertices[-1].id
    if result.status != "terminated" or result.vertex != last or result.steps != n - 1 or entered != n:
        raise RuntimeError(f"the {n}-vertex chain ended {result.status} at vertex {result.vertex} after "
                           f"{result.steps} steps, {entered} vertices entered")
    return loop, closing, sum(in_listener), result.steps, in_listener


def chain_costs(sizes: tuple[int, ...], log: Callable[[str], None]) -> list[ChainResult]:
    out = []
    with tempfile.TemporaryDirectory(prefix="igl-bench-rec-") as tmp:
        for n in sizes:
            log(f"recording  a {n:,}-vertex chain ...")
            program = chain_program(n)
            bare, _, _, _, _ = _run_chain(program, None)
            path = Path(tmp) / f"chain-{n}.rrd"
            recorder = Recorder(path, load_world("office"), program)
            loop, closing, listener, steps, each = _run_chain(program, recorder)
            tenth = each[-max(1, len(each) // 10):]
            out.append(ChainResult(n, steps, bare, loop, closing, listener, sum(tenth) / len(tenth) * 1e3,
                                   path.stat().st_size))
            log(f"     {out[-1].ms_per_step:.3f} ms a step, {out[-1].rrd_bytes / 1e6:.1f} MB")
            path.unlink()
    return out


def chains_table(results: list[ChainResult]) -> Table:
    t = Table("Recording a straight-line chain of Wait(0) vertices: cost per executor step",
              ["vertices", "steps", "bare run s", "recorded run s", "close s", "recorder ms / step",
               "last tenth ms / step", "rrd MB", "bytes / step"], right=set(range(0, 9)))
    for r in results:
        t.add(f"{r.vertices:,}", f"{r.steps:,}", f"{r.bare_s:.2f}", f"{r.recorded_s:.2f}", f"{r.close_s:.2f}",
              f"{r.ms_per_step:.3f}", f"{r.last_tenth_ms:.3f}", f"{r.rrd_bytes / 1e6:.1f}",
              f"{r.rrd_bytes / r.steps:,.0f}")
    t.note = ("`V(i, do Wait(0) then i+1)` ... `V(n-1, end)` in the office world under Budget(max_steps=n+10): "
              "every vertex is entered and the run ends at the last. A Wait(0) ends at once, so no simulated time "
              "passes and the recorder's work per step is all there is. Recorder ms / step is the time in its "
              "executor listener per step (its events: vertex entered, action started and finished); last "
              "tenth is the same over the last tenth of the steps. Bare and recorded run s are the "
              "executor's run without and with the recorder; close s is Recorder.close.")
    return t


# -- teaching ---------------------------------------------------------------------------
@dataclass
class TeachingResult:
    turns: int
    vertices: int  # the task's size at the last turn
    total_s: float
    last_tenth_ms: float
    close_s: float
    rrd_bytes: int

    @property
    def ms_per_turn(self) -> float:
        return self.total_s / self.turns * 1e3


def _growing_task(turns: int) -> Iterator[Program]:
    """The task after each turn: one more Say a turn, before the end.  Each is built when asked for (the
    caller does not time it) and not kept: 10,000 tasks of up to 10,000 vertices held at once would be 50
    million references for the garbage collector to walk, a cost that is the benchmark's, not the view's."""
    body: list[Vertex] = []
    for i in range(1, turns + 1):
        say = Do(action=Call(name="Say", args=(f"step {i}",)), then=i + 1)
        body.append(Vertex(id=i, content=say))
        yield Program.model_construct(vertices=(*body, Vertex(id=i + 1, content=End())))


def teaching_costs(sizes: tuple[int, ...], log: Callable[[str], None]) -> list[TeachingResult]:
    out = []
    with tempfile.TemporaryDirectory(prefix="igl-bench-teach-") as tmp:
        for turns in sizes:
            log(f"recording  {turns:,} chat turns ...")
            path = Path(tmp) / f"teach-{turns}.rrd"
            view = TeachingView(path)
            times = []
            size = 0
            for i, program in enumerate(_growing_task(turns), 1):
                size = len(program)
                t0 = _clock()
                view.show(program, f"say step {i}", f"Added step {i}: say “step {i}”. What should I do next?")
                times.append(_clock() - t0)
            t1 = _clock()
            view.close()
            closing = _clock() - t1
            if view.turns != turns:
                raise RuntimeError(f"{view.turns} turns shown, not {turns}")
            tenth = times[-max(1, len(times) // 10):]
            out.append(TeachingResult(turns, size, sum(times), sum(tenth) / len(tenth) * 1e3,
                                      closing, path.stat().st_size))
            log(f"     {out[-1].ms_per_turn:.3f} ms a turn, {out[-1].rrd_bytes / 1e6:.1f} MB")
            path.unlink()
    return out


def teaching_table(results: list[TeachingResult]) -> Table:
    t = Table("The chat's teaching recording (`TeachingView.show`), one new step a turn",
              ["turns", "task vertices", "total s", "ms / turn", "last tenth ms / turn", "close s", "rrd MB"],
              right=set(range(0, 7)))
    for r in results:
        t.add(f"{r.turns:,}", f"{r.vertices:,}", f"{r.total_s:.2f}", f"{r.ms_per_turn:.3f}",
              f"{r.last_tenth_ms:.3f}", f"{r.close_s:.2f}", f"{r.rrd_bytes / 1e6:.1f}")
    t.note = ("Turn i shows a task of i Says and an end (built before timing), with the teacher's words and the "
              "robot's reply. ms / turn is the mean of show() over all turns; last tenth over the last tenth of "
              "them, where the task is largest. A task of more than sim.recording.TEACHING_FULL_VERTICES vertices "
              "is drawn every ceil(vertices / TEACHING_FULL_VERTICES) turns, so drawing costs a turn about the same "
              "at any size; what little still grows with the task is Python's garbage collector walking a larger "
              "heap (it goes with the garbage collector off).")
    return t


def raw(pairs: list[RunPair], chains: list[ChainResult], teaching: list[TeachingResult]) -> dict[str, Any]:
    return {
        "runs": [{"run": p.name, "bare_wall_s": p.bare.wall_s, "bare_x": p.bare.real_time,
                  "recording_wall_s": p.recorded.wall_s, "recording_x": p.recorded.real_time,
                  "recorder_s": p.recorded.recorder_s, "rrd_bytes": p.recorded.rrd_bytes} for p in pairs],
        "chains": [{**r.__dict__, "ms_per_step": r.ms_per_step} for r in chains],
        "teaching": [{**r.__dict__, "ms_per_turn": r.ms_per_turn} for r in teaching],
    }
