"""Parse + check benchmarks: one worker process per (shape, size, parser), run one at a time."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from collections.abc import Callable, Iterable, Sequence
from dataclasses import asdict
from pathlib import Path

from .worker import Job, Measurement

ROOT = Path(__file__).resolve().parent.parent
BIG = 100_000  # the lark reference reader is run at this size and above on the chain shape only
TARGET_SIZE = 100_000
TARGET_SECONDS = 10.0


def repeats_for(size: int) -> int:
    """Best of 5 for small programs, where one run is short and noisy; one run from 20,000 vertices up."""
    return max(1, min(5, 20_000 // size))


def run_job(job: Job) -> Measurement:
    """Run `job` in a fresh interpreter and read back its measurement."""
    proc = subprocess.run([sys.executable, "-m", "benchmarks.worker", json.dumps(asdict(job))],
                          cwd=ROOT, capture_output=True, text=True, check=False)
    if proc.returncode != 0:
        raise RuntimeError(f"the worker for {job} failed ({proc.returncode}):\n{proc.stderr.strip()}")
    return Measurement.from_json(proc.stdout.strip().splitlines()[-1])


class Runner:
    """Runs jobs, each at most once, reporting progress to `log`."""

    def __init__(self, log: Callable[[str], None], gc: bool = True) -> None:
        self.log = log
        self.gc = gc
        self.done: dict[Job, Measurement] = {}

    def job(self, shape: str, size: int, parser: str = "fast") -> Job:
        return Job(shape=shape, size=size, parser=parser, repeat=repeats_for(size), gc=self.gc)

    def run(self, job: Job) -> Measurement:
        if job not in self.done:
            self.log(f"{job.parser:>4} parse + check  {job.shape:<6} {job.size:>9,} vertices ...")
            m = self.done[job] = run_job(job)
            self.log(f"     {m.parse_s:.3f} s + {m.check_s:.3f} s, peak {m.rss_peak_kib / 1024:.0f} MiB")
        return self.done[job]

    def grid(self, shapes: Iterable[str], sizes: Sequence[int], parser: str = "fast") -> list[Measurement]:
        return [self.run(self.job(shape, size, parser)) for shape in shapes for size in sizes]

    def lark(self, shapes: Iterable[str], sizes: Sequence[int]) -> list[tuple[Measurement, Measurement]]:
        """(lark, fast) pairs; sizes from `BIG` up only for the chain shape (lark spends ~0.4 ms a vertex)."""
        pairs = []
        for shape in shapes:
            for size in sizes:
                if size >= BIG and shape != "chain":
                    continue
                lark = self.run(self.job(shape, size, "lark"))
                pairs.append((lark, self.run(self.job(shape, size, "fast"))))
        return pairs


def exponent(points: Sequence[tuple[float, float]]) -> float | None:
    """The least-squares slope k of log y against log x: y grows like x**k (1 is linear)."""
    pts = [(math.log(x), math.log(y)) for x, y in points if x > 0 and y > 0]
    if len(pts) < 2:
        return None
    mx = sum(x for x, _ in pts) / len(pts)
    my = sum(y for _, y in pts) / len(pts)
    sxx = sum((x - mx) ** 2 for x, _ in pts)
    if sxx == 0:
        return None
    return sum((x - mx) * (y - my) for x, y in pts) / sxx


FIT_FROM = 10_000  # below this, fixed costs and timer noise hide the growth


def time_exponent(ms: Sequence[Measurement]) -> float | None:
    return exponent([(m.job.size, m.total_s) for m in ms if m.job.size >= FIT_FROM])


def memory_exponent(ms: Sequence[Measurement]) -> float | None:
    return exponent([(m.job.size, m.rss_growth_kib) for m in ms if m.job.size >= FIT_FROM])
