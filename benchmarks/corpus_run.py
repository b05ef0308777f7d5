"""The regression corpus (issue 6): `igl corpus` wall time with 1 and 2 jobs, and that both agree."""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from .report import Table

IGL = str(Path(sys.executable).with_name("igl"))


@dataclass
class CorpusRun:
    jobs: int
    cases: int
    passed: int
    wall_s: float
    outcomes: list[tuple[str, bool]]


def run_all(jobs: list[int], log: Callable[[str], None]) -> list[CorpusRun]:
    out = []
    for n in jobs:
        with tempfile.TemporaryDirectory() as tmp:
            report = Path(tmp) / "corpus.json"
            log(f"corpus: igl corpus --jobs {n}")
            started = time.monotonic()
            subprocess.run([IGL, "corpus", "--jobs", str(n), "--json", str(report)], capture_output=True,
                           check=False, timeout=1800)
            wall = time.monotonic() - started
            data = json.loads(report.read_text())
        outcomes = [(c["path"], c["passed"]) for c in data["cases"]]
        out.append(CorpusRun(n, len(outcomes), data["passed"], wall, outcomes))
    return out


def corpus_table(runs: list[CorpusRun]) -> Table:
    same = len({tuple(r.outcomes) for r in runs}) == 1
    rows = [[str(r.jobs), f"{r.cases:,}", f"{r.passed:,}", f"{r.wall_s:.1f}", "yes" if r.wall_s < 180 else "NO"]
            for r in runs]
    return Table(f"`igl corpus` (every dialogue and program case), target under 3 minutes; "
                 f"same results on every job count: {'yes' if same else 'NO'}",
                 ["jobs", "cases", "passed", "wall s", "under 3 min"], right={0, 1, 2, 3}, rows=rows,
                 note="Wall time of the whole `igl corpus --jobs N --json FILE` process, model loading included.")
