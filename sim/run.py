"""Running one program in one world, end to end: check, execute, record, report.

This is what `igl run` and the chat's "run it" share.  The report is the
person's answer to "what happened?": how it ended, where, how long it took in
simulated and wall time, how far it drove, what it said, what it photographed.
"""

from __future__ import annotations

import math
import re
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from datetime import datetime
from pathlib import Path
from typing import Any

from interpreter.ast import Program
from interpreter.diagnostics import Diagnostic, IGLError
from interpreter.executor import Budget, Executor, Listener, Oracle, RunResult
from interpreter.files import make_folder, problem, writing
from interpreter.signature import turtlebot
from interpreter.statics import check
from interpreter.syntax import SourceMap, visible

from .checks import landmark_diagnostics
from .robot import SimRobot
from .world import World


@dataclass
class RunOptions:
    budget: Budget = field(default_factory=lambda: Budget(max_steps=10_000, max_sim_time=1800.0))
    run_dir: Path | None = None  # photos and, unless `rrd` says otherwise, the recording
    rrd: Path | None = None
    record: bool = True
    spawn: bool = False
    realtime: bool = False
    gui: bool = False
    speak: bool = False
    tells: list[tuple[float, str]] = field(default_factory=list)  # (simulated time, words) for Told


@dataclass
class RunReport:
    status: str
    vertex: int
    summary: str
    reason: str
    steps: int
    sim_time_s: float
    wall_time_s: float
    distance_m: float
    said: list[str]
    photos: list[str]
    pose: dict[str, float]
    world: str
    recording: str | None
    heard: list[str]

    photo_landmarks: list[str] = field(default_factory=list)  # what each photo shows: "barista (20% of the frame)"
    asked: list[str] = field(default_factory=list)  # each question and its answer: "Priya: Can you …? → yes"
    kept: dict[str, str] = field(default_factory=dict)  # what the run remembered, in the order it was kept
    recording_problem: str | None = None  # "cannot write …: No space left on device": the recording is incomplete

    def to_dict(self) -> dict[str, Any]:
        return dict(self.__dict__)

    def text(self) -> str:
        lines = [
            f"Run in {self.world}: {self.summary}",
            f"  simulated time {self.sim_time_s:.2f} s, wall time {self.wall_time_s:.2f} s "
            f"({self.sim_time_s / max(self.wall_time_s, 1e-9):.0f}x real time), {self.steps} machine steps",
            f"  drove {self.distance_m:.2f} m, ended at x={self.pose['x']:.2f} y={self.pose['y']:.2f} "
            f"heading {math.degrees(self.pose['heading']):.0f}°",
            f"  said: {', '.join(repr(s) for s in self.said) if self.said else 'nothing'}",
            f"  photos: {len(self.photos)}" + "".join(
                f"\n    photo {i}: {caption} ({path})" for i, (path, caption) in
                enumerate(zip(self.photos, self.photo_landmarks or [""] * len(self.photos), strict=True), 1)),
        ]
        if self.asked:
            lines.append("  asked:" + "".join(f"\n    {line}" for line in self.asked))
        if self.kept:
            lines.append("  kept:" + "".join(f"\n    {key} = {value}" for key, value in self.kept.items()))
        if self.recording:
            lines.append(f"  recording: {self.recording}  (open it with: rerun {self.recording})")
        if self.recording_problem:
            lines.append(f"  the recording is incomplete: {self.recording_problem}")
        return visible("\n".join(lines))  # a world file's names reach the terminal shown, never obeyed


def world_check(program: Program, world: World, source_map: SourceMap | None = None) -> list[Diagnostic]:
    """The language's statics plus the world's: errors block a run, warnings do not."""
    signature = turtlebot()
    result = check(program, signature, source_map)
    return result.diagnostics + landmark_diagnostics(program, signature, world, source_map)


def default_run_dir(name: str, root: Path) -> Path:
    """A new folder of its own for one run under `root` (the tools give `$IGL_HOME/runs`, never the
    working folder, which may be read-only or someone's checkout), made now: two runs in the same
    second (two `igl run` at once, several "go" in one scripted chat) never share a recording or a photo.

    The folder is claimed with an exclusive `mkdir`, so processes racing for the same name each get
    another (`…-2`, `…-3`); the path is absolute, so what the log says can be opened from anywhere.
    A folder that cannot be made is a `WriteError` naming it.
    """
    base = make_folder(root.absolute())
    stamp = datetime.now().strftime("%Y%m%d-%H%M%S")
    safe = re.sub(r"[^\w.-]+", "_", name).strip("._") or "run"
    for n in range(1, 10_000):
        folder = base / (f"{stamp}-{safe}" if n == 1 else f"{stamp}-{safe}-{n}")
        with writing(folder):
            try:
                folder.mkdir()
            except FileExistsError:  # another run's, this second: the next name
                continue
        return folder
    raise OSError(f"cannot make a run folder under {base}: 10,000 runs this second")


def run_program(program: Program, world: World, options: RunOptions | None = None, *,
                listeners: list[Listener] | None = None, oracle: Oracle | None = None,
                source_map: SourceMap | None = None, text: str | None = None, filename: str = "<input>",
                on_robot: Callable[[SimRobot, Executor], None] | None = None) -> RunReport:
    """Check `program` against the TurtleBot and `world`, run it, and report.

    Raises `IGLError` (with every error) before anything moves if the program
    is not fit to run.  `on_robot` lets a caller (the chat) hold the robot and
    the executor while the run goes on, e.g. to `tell` it words or stop it.
    """
    options = options or RunOptions()
    errors = [d for d in world_check(program, world, source_map) if d.severity == "error"]
    if errors:
        raise IGLError(errors, text, filename)
    run_dir = options.run_dir
    robot = SimRobot(world, photo_dir=run_dir / "photos" if run_dir else None, speak=options.speak,
                     gui=options.gui, realtime=options.realtime)
    for at, words in options.tells:
        robot.tell_at(at, words)
    recorder = None
    all_listeners = list(listeners or [])
    rrd = options.rrd or (run_dir / "run.rrd" if run_dir else None)
    if options.record and rrd is not None:
        from .recording import Recorder

        make_folder(rrd.parent)
        recorder = Recorder(rrd, world, program, spawn=options.spawn, name=f"igl run in {world.name}")
        recorder.attach(robot)
        all_listeners.insert(0, recorder.on_event)
    wall0 = time.monotonic()
    try:
        executor = Executor(program, robot, oracle=oracle, budget=options.budget, listeners=all_listeners,
                            check=False)
        if on_robot is not None:
            on_robot(robot, executor)
        result: RunResult = executor.run()
    finally:
        recording = str(recorder.close()) if recorder is not None else None
        robot.close()
    x, y, yaw = robot.trajectory[-1][1:]
    return RunReport(
        status=result.status, vertex=result.vertex, summary=result.summary(), reason=result.reason,
        steps=result.steps, sim_time_s=round(result.sim_time, 3), wall_time_s=round(time.monotonic() - wall0, 3),
        distance_m=round(robot.distance, 3), said=[s for _, s in robot.said],
        photos=[str(p.path) if p.path else f"photo at {p.time:.2f} s" for p in robot.photos],
        photo_landmarks=[p.caption() for p in robot.photos],
        pose={"x": round(x, 3), "y": round(y, 3), "heading": round(yaw, 4)},
        world=world.name, recording=recording, heard=[w for _, w in robot.heard],
        recording_problem=problem(recorder.problem) if recorder is not None and recorder.problem else None,
        asked=[_asked(who, question, answer, result.memory) for _, who, question, answer in robot.conversations],
        kept=dict(result.memory),
    )


def _asked(who: str, question: str, answer: str | None, memory: dict[str, str]) -> str:
    """ "Priya: Can you make it? → yes"; an answer the teacher gave says so."""
    heard = answer if answer is not None else "no answer I know of: asked you"
    return f"{who or 'whoever is here'}: {question} → {heard}"
