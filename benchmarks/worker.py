"""One parse + check measurement, run in a fresh process so that its peak memory is its own.

    python -m benchmarks.worker '{"shape": "chain", "size": 100000, "parser": "fast", ...}'

prints one JSON `Measurement` line.  The parent (`parse_check.py`) starts one
worker per cell of the table, one after another, so runs neither share a heap
nor compete for the two cores.

Memory is the worker's peak resident set size, `getrusage(RUSAGE_SELF).ru_maxrss`
(KiB on Linux), read twice: just before the first parse (interpreter, imports
and the program text) and at the end (the peak of the whole run).  The
difference is what parsing and checking cost on top of the text.

Parsing and checking run under a recursion limit of `recursion_limit` (100 by
default, a tenth of Python's default), to show that neither recurses on the
size of the program: the earlier interpreter's `connected` hit the default
limit of 1000 on a chain of 800 vertices.
"""

from __future__ import annotations

import gc
import json
import resource
import sys
import time
from dataclasses import asdict, dataclass

from interpreter.signature import turtlebot
from interpreter.statics import check
from interpreter.syntax import Parsed, parse_source, parse_with_lark

from .programs import generate

PARSERS = {"fast": parse_source, "lark": parse_with_lark}


@dataclass(frozen=True)
class Job:
    shape: str
    size: int
    parser: str = "fast"  # "fast": parse_source (fast path, lark fallback); "lark": parse_with_lark
    repeat: int = 1  # timings are the best of this many runs
    recursion_limit: int = 100
    gc: bool = True  # False runs with the cyclic garbage collector disabled


@dataclass(frozen=True)
class Measurement:
    job: Job
    chars: int  # length of the program text
    generate_s: float
    parse_s: float  # best of job.repeat
    check_s: float  # best of job.repeat
    rss_before_kib: int  # peak RSS before the first parse
    rss_peak_kib: int  # peak RSS of the whole run

    @property
    def total_s(self) -> float:
        return self.parse_s + self.check_s

    @property
    def us_per_vertex(self) -> float:
        return self.total_s / self.job.size * 1e6

    @property
    def rss_growth_kib(self) -> int:
        return self.rss_peak_kib - self.rss_before_kib

    @property
    def bytes_per_vertex(self) -> float:
        return self.rss_growth_kib * 1024 / self.job.size

    def to_json(self) -> str:
        return json.dumps(asdict(self))

    @classmethod
    def from_json(cls, line: str) -> Measurement:
        data = json.loads(line)
        return cls(**{**data, "job": Job(**data["job"])})


def _max_rss_kib() -> int:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss


def _warm_up() -> None:
    """Build lark's parser and load the signature before anything is timed (one-off costs)."""
    text = generate("branch", 9)
    for parse in PARSERS.values():
        parsed = parse(text)
        check(parsed.program, turtlebot(), parsed.source_map)


def _parse_and_check(job: Job, text: str) -> tuple[float, float]:
    parse = PARSERS[job.parser]
    signature = turtlebot()
    limit = sys.getrecursionlimit()
    sys.setrecursionlimit(job.recursion_limit)
    try:
        t0 = time.perf_counter()
        parsed: Parsed = parse(text)
        t1 = time.perf_counter()
        result = check(parsed.program, signature, parsed.source_map)
        t2 = time.perf_counter()
    finally:
        sys.setrecursionlimit(limit)
    if len(parsed.program) != job.size or result.diagnostics:
        raise SystemExit(f"{job}: expected a clean program of {job.size} vertices, "
                         f"got {len(parsed.program)} and {len(result.diagnostics)} diagnostics")
    return t1 - t0, t2 - t1


def measure(job: Job) -> Measurement:
    _warm_up()
    t0 = time.perf_counter()
    text = generate(job.shape, job.size)
    generate_s = time.perf_counter() - t0
    gc.collect()
    rss_before = _max_rss_kib()
    if not job.gc:
        gc.disable()
    parse_s = check_s = float("inf")
    for _ in range(job.repeat):
        p, c = _parse_and_check(job, text)
        parse_s, check_s = min(parse_s, p), min(check_s, c)
        gc.collect()  # each repeat starts from the same heap
    return Measurement(job, len(text), generate_s, parse_s, check_s, rss_before, _max_rss_kib())


def main(argv: list[str]) -> int:
    if len(argv) != 1:
        print(__doc__, file=sys.stderr)
        return 2
    job = Job(**json.loads(argv[0]))
    print(measure(job).to_json())
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
