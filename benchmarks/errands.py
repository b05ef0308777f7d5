"""Errands (issue 17): the corpus's errand programs run end to end in the building world.

Every `corpus/programs/errand_*.yaml` case: checked against the TurtleBot and the building world, run on
the simulated TurtleBot with the world's simulated people answering (and the teacher's scripted answers
where a person has none), and its final report compared with the case: what was said (every word), what
was kept, who was asked what and answered what, how it ended.  A case passes only when all of it holds.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path

from dialogue.corpus_runner import CaseResult, run_case

from .report import Table

PROGRAMS = Path(__file__).resolve().parent.parent / "corpus" / "programs"


@dataclass
class Errand:
    result: CaseResult


def cases() -> list[Path]:
    return sorted(PROGRAMS.glob("errand_*.yaml"))


def _one(path: str) -> Errand:
    return Errand(run_case(path))


def run_all(log: Callable[[str], None], jobs: int = 2) -> tuple[list[Errand], float]:
    paths = cases()
    log(f"errands: {len(paths)} cases in the building world, {jobs} processes")
    t0 = time.perf_counter()
    with ProcessPoolExecutor(max_workers=jobs) as pool:
        done = list(pool.map(_one, [str(p) for p in paths]))
    return done, time.perf_counter() - t0


def table(done: list[Errand], wall_s: float) -> Table:
    passed = [e for e in done if e.result.passed]
    t = Table("Errands run end to end in the building world", ["errands", "passed", "share", "wall s (2 processes)",
                                                               "slowest case s", "failed"], right={0, 1, 2, 3, 4})
    slowest = max((e.result.seconds for e in done), default=0.0)
    failed = ", ".join(e.result.name for e in done if not e.result.passed)[:300]
    t.add(str(len(done)), str(len(passed)), f"{len(passed) / max(1, len(done)):.0%}", f"{wall_s:.1f}",
          f"{slowest:.1f}", failed or "none")
    t.note = ("A case passes when the run ends as expected and its report's words said, answers kept and questions "
              "asked are exactly the case's (worked out from the world file's people and things).")
    return t
