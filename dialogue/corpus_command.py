"""`igl corpus`: run the regression corpus (dialogues and programs), report by tag, diff every failure."""

from __future__ import annotations

import argparse
import json
import os
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

EXAMPLE = ("igl corpus                       # everything, on all cores\n"
           "  igl corpus --tag hole_else -k shovel --jobs 1\n"
           "  igl corpus corpus/dialogues/teach_crate_photo.yaml --update   # rewrite it from what happens")


def register(command: Callable[[str, str], argparse.ArgumentParser]) -> None:
    p = command("corpus", "Run the regression corpus: teaching dialogues and programs, checked against their data.")
    p.add_argument("paths", nargs="*", metavar="PATH", help="case files or folders (default: corpus/)")
    p.add_argument("-k", dest="keyword", metavar="EXPR", help="only cases whose name or file contains EXPR")
    p.add_argument("--tag", action="append", default=[], help="only cases with this tag (repeatable)")
    p.add_argument("--jobs", type=int, default=os.cpu_count() or 1, metavar="N", help="processes (default: cores)")
    p.add_argument("--json", type=Path, metavar="FILE", help="write the results as JSON")
    p.add_argument("--junit", type=Path, metavar="FILE", help="write the results as JUnit XML")
    p.add_argument("--update", action="store_true",
                   help="rewrite failing cases' expectations from what happens (review with git diff)")
    p.set_defaults(run=run)


def _output_problem(args: argparse.Namespace, cases: list[Path]) -> str | None:
    """Why `--json`/`--junit` cannot be written where they say (a folder, a case file), or None."""
    from interpreter.files import overwrite_problem

    inputs = [(what, path) for case in cases for what, path in
              (("case file", case), ("program file", case.with_suffix(".ig")))]
    for option, out in (("--json", args.json), ("--junit", args.junit)):
        if out is None:
            continue
        if out.is_dir():
            return f"{option} {out} is a folder; give a file name, e.g. {option} {out / 'results'}"
        refused = overwrite_problem(out, inputs)
        if refused is not None:
            return f"{option} {out}: {refused}"
    return None


def _select(args: argparse.Namespace) -> list[Path]:
    from .corpus import CORPUS, load_dialogue, load_program_case
    from .corpus_runner import all_cases

    paths: list[Path] = []
    for given in args.paths or [str(CORPUS)]:
        p = Path(given)
        if p.is_dir():
            paths += all_cases(p) if (p / "dialogues").exists() or (p / "programs").exists() else \
                sorted(p.glob("*.yaml"))
        elif p.exists():
            paths.append(p)
        else:
            raise SystemExit(f"igl corpus: there is no case file or folder {given!r}")
    if args.keyword:
        paths = [p for p in paths if args.keyword.lower() in p.stem.lower()]
    if args.tag:
        def tags(p: Path) -> list[str]:
            try:
                return (load_dialogue(p) if p.parent.name == "dialogues" else load_program_case(p)).tags
            except Exception:
                return []

        paths = [p for p in paths if set(args.tag) & set(tags(p))]
    return paths


def _update_all(failures: list[Any], console: Any) -> list[str]:
    """Rewrite every failing case it can; a case that cannot be rewritten is named, and the rest go on."""
    from .corpus_runner import update

    changed: list[str] = []
    for r in failures:
        try:
            if update(r):
                changed.append(r.path)
        except Exception as err:  # a broken case file (bad YAML, a missing program): said, never the end of the run
            console.print(f"could not update {r.path}: {type(err).__name__}: {err}", markup=False)
    return changed


def run(args: argparse.Namespace) -> int:
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn
    from rich.table import Table

    from interpreter.files import writing

    from .corpus_runner import CaseResult, run_cases, to_json, to_junit

    console = Console(highlight=False)
    paths = _select(args)
    if not paths:
        console.print("No cases match.")
        return 1
    refused = _output_problem(args, paths)
    if refused is not None:  # said before the cases run (minutes), not after
        print(f"igl corpus: {refused}", file=sys.stderr)
        return 2
    with Progress(TextColumn("corpus"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                  TextColumn("{task.fields[last]}"), console=console, transient=True) as bar:
        task = bar.add_task("cases", total=len(paths), last="")

        def tick(r: CaseResult) -> None:
            bar.update(task, advance=1, last=("ok " if r.passed else "FAIL ") + r.name)

        results = run_cases(paths, jobs=max(1, args.jobs), progress=tick)
    by_tag: dict[str, list[CaseResult]] = {}
    for r in results:
        for tag in r.tags or ["untagged"]:
            by_tag.setdefault(tag, []).append(r)
    table = Table(title=f"igl corpus: {len(results)} cases", header_style="bold")
    for column in ("tag", "cases", "passed", "failed"):
        table.add_column(column, justify="left" if column == "tag" else "right")
    for tag in sorted(by_tag):
        rs = by_tag[tag]
        failed = sum(not r.passed for r in rs)
        table.add_row(tag, str(len(rs)), str(len(rs) - failed), f"[red]{failed}[/]" if failed else "0")
    console.print(table)
    failures = [r for r in results if not r.passed]
    for r in failures:
        console.print(f"\n[bold red]FAIL[/] {r.kind} {r.name!r} ({r.path})")
        for d in r.differences:
            console.print(d, markup=False)
    if args.update:
        changed = _update_all(failures, console)
        console.print(f"\nUpdated {len(changed)} case file(s) from what happened; review them with git diff.")
    passed = len(results) - len(failures)
    seconds = sum(r.seconds for r in results)
    console.print(f"\n{passed} passed, {len(failures)} failed ({seconds:.1f} s of case time, {args.jobs} job(s))")
    if args.json:
        with writing(args.json):
            args.json.write_text(json.dumps(to_json(results), indent=2, ensure_ascii=False), encoding="utf-8")
    if args.junit:
        with writing(args.junit):
            args.junit.write_text(to_junit(results), encoding="utf-8")
    return 1 if failures else 0
