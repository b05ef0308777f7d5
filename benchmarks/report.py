"""The benchmark tables, shown as rich tables on a terminal or as Markdown for docs/benchmarks.md."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from itertools import groupby

from rich import box
from rich.console import Console
from rich.table import Table as RichTable

from . import anchor
from .machine import TARGET_STEPS_PER_S, Result
from .parse_check import TARGET_SECONDS, TARGET_SIZE, memory_exponent, time_exponent
from .worker import Measurement


@dataclass
class Table:
    title: str
    columns: list[str]
    right: set[int] = field(default_factory=set)  # indexes of right-aligned (number) columns
    rows: list[list[str]] = field(default_factory=list)
    note: str = ""

    def add(self, *cells: str) -> None:
        self.rows.append(list(cells))


def show(console: Console, table: Table, markdown: bool) -> None:
    if markdown:
        console.print(f"### {table.title}\n", markup=False, highlight=False)
        console.print("| " + " | ".join(table.columns) + " |", markup=False, highlight=False)
        console.print("|" + "|".join("---:" if i in table.right else "---" for i in range(len(table.columns))) + "|",
                      markup=False, highlight=False)
        for row in table.rows:
            console.print("| " + " | ".join(row) + " |", markup=False, highlight=False)
        if table.note:
            console.print(f"\n{table.note}", markup=False, highlight=False)
        console.print()
        return
    rich = RichTable(title=table.title, box=box.SIMPLE_HEAVY, title_justify="left", caption=table.note or None,
                     caption_justify="left")
    for i, name in enumerate(table.columns):
        rich.add_column(name, justify="right" if i in table.right else "left")
    for row in table.rows:
        rich.add_row(*row)
    console.print(rich)


def seconds(s: float) -> str:
    return f"{s:.3f}"


def mib(kib: int) -> str:
    return f"{kib / 1024:,.1f}"


def _exponent(k: float | None) -> str:
    return "-" if k is None else f"{k:.2f}"


def environment(rows: Sequence[tuple[str, str]], command: str) -> Table:
    t = Table("Environment", ["", "value"])
    for key, value in rows:
        t.add(key, value)
    t.add("command", f"`{command}`")
    return t


def parse_check(ms: Sequence[Measurement]) -> Table:
    t = Table("Parse + check, fast path (`parse_source` then `statics.check` with the TurtleBot signature)",
              ["shape", "vertices", "text MB", "parse s", "check s", "total s", "µs / vertex",
               "peak RSS MiB", "RSS growth MiB", "bytes / vertex"], right=set(range(1, 10)))
    for m in ms:
        t.add(m.job.shape, f"{m.job.size:,}", f"{m.chars / 1e6:.1f}", seconds(m.parse_s), seconds(m.check_s),
              seconds(m.total_s), f"{m.us_per_vertex:.1f}", mib(m.rss_peak_kib), mib(m.rss_growth_kib),
              f"{m.bytes_per_vertex:,.0f}" if m.rss_growth_kib >= 1024 else "-")
    t.note = ("Times are the best of max(1, min(5, 20,000 / vertices)) runs: 5 at 1,000 vertices, 2 at 10,000, "
              "1 from 20,001 up. "
              "Peak RSS is the worker process's getrusage(RUSAGE_SELF).ru_maxrss; RSS growth is that minus "
              "the same reading just before the first parse (interpreter, imports and program text). "
              "Below 1 MiB of growth the reading cannot resolve a per-vertex cost (shown as -). "
              "Every run is under sys.setrecursionlimit(100).")
    return t


def growth(ms: Sequence[Measurement]) -> Table:
    t = Table(f"Growth (fitted from 10,000 vertices up) and the {TARGET_SIZE:,}-vertex target",
              ["shape", "time ~ n^k", "memory ~ n^k", f"total s at {TARGET_SIZE:,}", f"under {TARGET_SECONDS:g} s"],
              right={1, 2, 3})
    for shape, group in groupby(ms, key=lambda m: m.job.shape):
        runs = list(group)
        at = [m for m in runs if m.job.size == TARGET_SIZE]
        total = seconds(at[0].total_s) if at else "-"
        met = ("yes" if at[0].total_s < TARGET_SECONDS else "NO") if at else "-"
        t.add(shape, _exponent(time_exponent(runs)), _exponent(memory_exponent(runs)), total, met)
    t.note = "k is the least-squares slope of log(time) or log(RSS growth) against log(vertices); 1.00 is linear."
    return t


def lark(pairs: Sequence[tuple[Measurement, Measurement]]) -> Table:
    t = Table("Reference lark reader (`parse_with_lark`) against the fast path, parse only",
              ["shape", "vertices", "lark parse s", "lark µs / vertex", "fast parse s", "fast path gain",
               "lark peak RSS MiB"], right=set(range(1, 7)))
    for slow, fast in pairs:
        t.add(slow.job.shape, f"{slow.job.size:,}", seconds(slow.parse_s), f"{slow.parse_s / slow.job.size * 1e6:.1f}",
              seconds(fast.parse_s), f"{slow.parse_s / fast.parse_s:.1f}x", mib(slow.rss_peak_kib))
    t.note = "lark's grammar is built before timing starts (a one-off cost of building the LALR tables)."
    return t


def earlier(ms: dict[tuple[str, int], Measurement]) -> Table:
    t = Table("Against the earlier interpreter (Python 2 + PLY)",
              ["vertices", "earlier: parse (QUOTED from the issue)", "earlier: connected (QUOTED from the issue)",
               "ours: parse, goto chain s", "ours: parse, Move-until chain s", "ours: check, goto chain s"],
              right={0, 3, 4, 5})
    for q in anchor.QUOTED:
        g, c = ms.get(("goto", q.size)), ms.get(("chain", q.size))
        t.add(f"{q.size:,}", q.parse, q.check, seconds(g.parse_s) if g else "-", seconds(c.parse_s) if c else "-",
              seconds(g.check_s) if g else "-")
    t.note = ("The earlier interpreter's numbers are quoted from the issue, not measured by us: its `connected` is "
              "recursive and crashed at 800 vertices, and its parse is quadratic (3x the vertices took 7x the time). "
              "It needs Python 2, "
              "which this machine does not have, and the issue does not say what its vertices contained or what "
              "machine it ran on. Ours are measured here, under a recursion limit of 100.")
    return t


def machine(results: Sequence[Result]) -> Table:
    t = Table(f"Abstract machine (`dynamics.Machine`), target {TARGET_STEPS_PER_S:,} steps/s",
              ["case", "what", "steps", "seconds", "steps / s", "target met"], right={2, 3, 4})
    for r in results:
        t.add(r.case.name, r.case.description, f"{r.steps:,}", seconds(r.seconds), f"{r.steps_per_s:,.0f}",
              "yes" if r.steps_per_s >= TARGET_STEPS_PER_S else "NO")
    t.note = "Best of the repeats; program parsing, Machine() and input building are not timed."
    return t
