"""Running the corpus: every dialogue and program case, in parallel, with a readable diff for each failure.

A dialogue runs through the same `converse` as `igl chat`, in-process, with
a fresh task library of its own, so cases never see each other's saved tasks;
the simulator runs headless.  Cases are independent and deterministic, so
running them across processes gives the same results as running them in turn.
"""

from __future__ import annotations

import contextlib
import io
import math
import re
import signal
import tempfile
import threading
import time
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import ProcessPoolExecutor
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from .corpus import (
    CORPUS,
    CaseError,
    DialogueCase,
    ExpectedRun,
    compare_program_case,
    dialogue_files,
    load_dialogue,
    load_program_case,
    program_cases,
)


@dataclass
class CaseResult:
    name: str
    kind: str  # "dialogue" or "program"
    path: str
    tags: list[str]
    passed: bool
    differences: list[str] = field(default_factory=list)
    seconds: float = 0.0
    actual: dict[str, Any] = field(default_factory=dict)  # what --update writes back


def all_cases(root: Path = CORPUS) -> list[Path]:
    return dialogue_files(root / "dialogues") + program_cases(root / "programs")


def _lines_of(texts: Iterable[str]) -> Any:
    yield from texts


def compare_run(expected: ExpectedRun, report: dict[str, Any], world: Any) -> list[str]:
    """Differences between a run's report and what the case expects of it."""
    out: list[str] = []
    if report.get("status") != expected.status:
        out.append(f"run status: expected {expected.status}, got {report.get('status')} ({report.get('summary')})")
    if expected.vertex is not None and report.get("vertex") != expected.vertex:
        out.append(f"run vertex: expected {expected.vertex}, got {report.get('vertex')}")
    if expected.said is not None and report.get("said") != expected.said:
        out.append(f"run said: expected {expected.said}, got {report.get('said')}")
    if expected.kept is not None and report.get("kept") != expected.kept:
        out.append(f"run kept: expected {expected.kept}, got {report.get('kept')}")
    if expected.asked is not None and report.get("asked") != expected.asked:
        out.append(f"run asked: expected {expected.asked}, got {report.get('asked')}")
    if expected.photos is not None and len(report.get("photos", [])) != expected.photos:
        out.append(f"run photos: expected {expected.photos}, got {len(report.get('photos', []))}")
    if expected.near is not None:
        pose = report.get("pose", {})
        x, y = float(pose.get("x", math.nan)), float(pose.get("y", math.nan))
        if expected.near.landmark is not None:
            from sim.geometry import distance_to

            item = world.find(expected.near.landmark)
            distance = distance_to(world, item, x, y) if item is not None else math.inf
            where = expected.near.landmark
        else:
            assert expected.near.point is not None
            distance = math.dist((x, y), expected.near.point)
            where = str(expected.near.point)
        if not distance <= expected.near.within:
            out.append(f"run ended at ({x:.2f}, {y:.2f}), {distance:.2f} m from {where}; "
                       f"expected within {expected.near.within} m")
    return out


def run_dialogue(path: Path) -> CaseResult:
    from rich.console import Console

    from sim.world import load_world

    from .chat_command import converse

    started = time.monotonic()
    case = load_dialogue(path)
    world = load_world(case.world)
    with tempfile.TemporaryDirectory(prefix="igl-case-") as home:
        console = Console(file=io.StringIO(), width=200)
        talk = converse(world, Path(home) / "tasks", _lines_of(case.turns), console, show=False)
        session = talk.session
        program = session.final_program_text()
        tasks = sorted(session.saved_tasks())
    replies = [t["reply"] for t in talk.transcript]
    out = _compare_dialogue(case, replies, program, tasks, talk.runs, world)
    actual = {"replies": replies, "program": program, "tasks": tasks,
              "run": {k: v for k, v in talk.runs[-1].items() if k in ("status", "vertex", "said", "photos", "pose")}
              if talk.runs else None}
    return CaseResult(case.name, "dialogue", str(path), case.tags, not out, out, time.monotonic() - started, actual)


def _compare_dialogue(case: DialogueCase, replies: list[str], program: str | None, tasks: list[str],
                      runs: list[dict[str, Any]], world: Any) -> list[str]:
    out: list[str] = []
    for r in case.replies:
        got = replies[r.turn - 1] if r.turn - 1 < len(replies) else None
        if got is None or re.search(r.match, got) is None:
            out.append(f"reply to turn {r.turn} ({case.turns[r.turn - 1]!r}):\n  - expected /{r.match}/\n"
                       f"  + actual   {got!r}")
    if program != case.program:
        def show(text: str | None) -> str:
            return (text or "None").rstrip("\n").replace("\n", "\n              ")

        out.append(f"program differs:\n  - expected {show(case.program)}\n  + actual   {show(program)}")
    if case.tasks is not None and sorted(case.tasks) != tasks:
        out.append(f"saved tasks: expected {sorted(case.tasks)}, got {tasks}")
    if case.run is not None:
        if not runs:
            out.append("run: expected a run, but none happened (no 'go' turn, or the task was not complete)")
        else:
            out += compare_run(case.run, runs[-1], world)
    return out


def run_program_case(path: Path) -> CaseResult:
    from interpreter.syntax import parse
    from sim.run import RunOptions, run_program
    from sim.world import load_world

    started = time.monotonic()
    case = load_program_case(path)
    out = compare_program_case(path)
    actual: dict[str, Any] = {}
    if case.run is not None and not out:
        world = load_world(case.run.world)
        answers = list(case.run.answers)
        from interpreter.executor import Budget

        options = RunOptions(record=False, tells=list(case.run.tells),
                             budget=Budget(max_steps=10_000, max_sim_time=case.run.max_time))
        report = run_program(parse((path.parent / case.program).read_text(encoding="utf-8")), world, options,
                             oracle=lambda c, v: answers.pop(0) if answers else None).to_dict()
        actual["run"] = {k: report[k] for k in ("status", "vertex", "said", "photos", "pose", "kept", "asked")}
        out += compare_run(case.run, report, world)
    return CaseResult(path.stem, "program", str(path), case.tags, not out, out, time.monotonic() - started, actual)


CASE_SECONDS = 600.0
"""The most real time one case may take (the slowest takes about a minute on a busy machine): past it the
case is stopped and fails, so one case that never ends cannot hold up the whole corpus."""


class _CaseTimeout(BaseException):
    """Raised into a case at its bound; not an `Exception`, so that nothing in the case swallows it."""


def _bounded(seconds: float) -> contextlib.AbstractContextManager[None]:
    """Stop the code inside after `seconds` of real time (a timer signal: only the main thread gets it)."""
    return time_limit(seconds, _CaseTimeout)


@contextlib.contextmanager
def time_limit(seconds: float, error: Callable[[], BaseException]) -> Iterator[None]:
    """Raise `error()` into the code inside once `seconds` of real time have passed (main thread only)."""
    if threading.current_thread() is not threading.main_thread() or not hasattr(signal, "setitimer"):
        yield
        return

    def expire(signum: int, frame: object) -> None:
        raise error()

    previous = signal.signal(signal.SIGALRM, expire)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def run_case(path: str) -> CaseResult:
    """One case by its file; a broken case file is a failure that says why, not a crash, and a case that
    runs past `CASE_SECONDS` is stopped and fails."""
    p = Path(path)
    kind = "program" if p.parent.name == "programs" else "dialogue"  # dialogues/, dialogue_classes/, held out
    try:
        with _bounded(CASE_SECONDS):
            return run_dialogue(p) if kind == "dialogue" else run_program_case(p)
    except _CaseTimeout:
        return CaseResult(p.stem, kind, path, ["timeout"], False,
                          [f"took longer than {CASE_SECONDS:g} s of real time (the per-case bound), so it was "
                           "stopped"])
    except CaseError as err:
        return CaseResult(p.stem, "case file", path, ["broken"], False, [str(err)])
    except Exception as err:  # the system under test failed: report it as the case's failure
        return CaseResult(p.stem, kind, path, ["error"], False,
                          [f"raised {type(err).__name__}: {err}"])


def run_cases(paths: list[Path], jobs: int = 1,
              progress: Callable[[CaseResult], None] | None = None) -> list[CaseResult]:
    """Every case, on `jobs` processes; results in the order of `paths`, whatever order they finish in."""
    results: dict[str, CaseResult] = {}
    if jobs <= 1:
        for p in paths:
            r = run_case(str(p))
            results[str(p)] = r
            if progress:
                progress(r)
    else:
        with ProcessPoolExecutor(max_workers=jobs) as pool:
            for r in pool.map(run_case, [str(p) for p in paths], chunksize=4):
                results[r.path] = r
                if progress:
                    progress(r)
    return [results[str(p)] for p in paths]


def to_json(results: list[CaseResult]) -> dict[str, Any]:
    return {"passed": sum(r.passed for r in results), "failed": sum(not r.passed for r in results),
            "cases": [asdict(r) for r in results]}


def to_junit(results: list[CaseResult]) -> str:
    from xml.sax.saxutils import escape, quoteattr

    failures = sum(not r.passed for r in results)
    seconds = sum(r.seconds for r in results)
    out = ['<?xml version="1.0" encoding="UTF-8"?>',
           f'<testsuite name="igl corpus" tests="{len(results)}" failures="{failures}" time="{seconds:.3f}">']
    for r in results:
        head = f'  <testcase classname={quoteattr("corpus." + r.kind)} name={quoteattr(r.name)} time="{r.seconds:.3f}"'
        if r.passed:
            out.append(head + "/>")
        else:
            detail = escape("\n".join(r.differences))
            out.append(head + ">")
            out.append(f'    <failure message={quoteattr(r.differences[0][:200] if r.differences else "")}>'
                       f"{detail}</failure>")
            out.append("  </testcase>")
    out.append("</testsuite>")
    return "\n".join(out) + "\n"


def update(result: CaseResult) -> bool:
    """Rewrite a case's expectations from what actually happened (for review with git diff)."""
    import yaml

    path = Path(result.path)
    if result.kind == "program":
        return _update_program(path, result)
    if result.kind != "dialogue" or not result.actual:
        return False
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    data["program"] = result.actual["program"]
    if data.get("tasks") is not None or result.actual["tasks"]:
        data["tasks"] = result.actual["tasks"]
    replies = result.actual["replies"]
    data["replies"] = [{"turn": r["turn"], "match": r["match"]} if r["turn"] - 1 < len(replies)
                       and re.search(r["match"], replies[r["turn"] - 1]) else
                       {"turn": r["turn"], "match": re.escape(replies[r["turn"] - 1][:60])}
                       for r in data.get("replies", []) if r["turn"] - 1 < len(replies)]
    return _write_with_run(path, data, result)


def _update_program(path: Path, result: CaseResult) -> bool:
    """A program case's check result and run outcome, rewritten from what happens."""
    import yaml

    from interpreter.diagnostics import IGLError
    from interpreter.signature import turtlebot
    from interpreter.statics import check
    from interpreter.syntax import parse_source

    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    source = path.parent / data["program"]
    text = source.read_text(encoding="utf-8")
    try:
        parsed = parse_source(text, str(source))
        diagnostics = check(parsed.program, turtlebot(), parsed.source_map).diagnostics
    except IGLError as err:
        diagnostics = err.diagnostics

    def entry(d: Any) -> dict[str, Any]:
        out = {"code": d.code, "message": re.escape(d.message)}
        if d.position is not None:
            out.update(line=d.position.line, column=d.position.column)
        if d.vertex is not None:
            out["vertex"] = d.vertex
        return out

    data["check"] = {"errors": [entry(d) for d in diagnostics if d.severity == "error"],
                     "warnings": [entry(d) for d in diagnostics if d.severity == "warning"]}
    return _write_with_run(path, data, result)


def _write_with_run(path: Path, data: dict[str, Any], result: CaseResult) -> bool:
    """The case's data with its run outcome (where it expects one) as it happened, written back."""
    import yaml

    run = result.actual.get("run")
    if data.get("run") and run:
        data["run"].update({k: run[k] for k in ("status", "vertex", "said") if k in data["run"]})
        if "photos" in data["run"]:
            data["run"]["photos"] = len(run["photos"])
    path.write_text(yaml.safe_dump(data, sort_keys=False, allow_unicode=True, width=120), encoding="utf-8")
    return True
