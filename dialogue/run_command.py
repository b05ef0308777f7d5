"""`igl run`: a program on the simulated TurtleBot, with a live log, a report and a recording."""

from __future__ import annotations

import argparse
import contextlib
import json
import math
import os
import shutil
import sys
from collections.abc import Callable
from pathlib import Path

from .interrupts import signals

EXAMPLE = ("igl run corpus/programs/getcoffee.ig --world coffee\n"
           "  igl run patrol.ig --tell 12:stop --json --rrd patrol.rrd")


def register(command: Callable[[str, str], argparse.ArgumentParser]) -> None:
    p = command("run", "Run a program on the simulated TurtleBot (headless, faster than real time).")
    p.add_argument("file", metavar="FILE", help="program file ('-' for stdin)")
    p.add_argument("--world", default="office", help="a built-in world (office, coffee) or a world file")
    p.add_argument("--rrd", type=Path, metavar="PATH", help="where to write the rerun recording (default: a folder "
                   "of its own under $IGL_HOME/runs, with the photos)")
    p.add_argument("--spawn", action="store_true", help="open the rerun viewer on the recording")
    p.add_argument("--realtime", action="store_true", help="pace the simulation to the wall clock")
    p.add_argument("--gui", action="store_true", help="open pybullet's window (needs a display)")
    p.add_argument("--json", action="store_true", help="print the report as one JSON object on stdout")
    p.add_argument("--max-time", type=seconds, default=1800.0, metavar="S",
                   help="simulated-time budget (1800 s: an errand round the building takes minutes)")
    p.add_argument("--max-steps", type=count, default=10_000, metavar="N",
                   help="budget: stop after N machine steps (10000); 0 checks the program and runs none of it")
    p.add_argument("--tell", action="append", default=[], metavar="T:WORDS",
                   help="say WORDS to the robot at simulated time T s (for Told conditions); repeatable")
    p.add_argument("--answers", default="", metavar="yes,no,...",
                   help="answers to Asked questions (yes/no) and to what a person had no answer for (a choice), "
                        "in order; after them, ask at the keyboard if there is one")
    p.add_argument("--speak", action=argparse.BooleanOptionalAction, default=None,
                   help="speak Say lines with espeak-ng (default: when it is installed and this is a terminal)")
    p.add_argument("--quiet", action="store_true", help="no live log, only the report")
    p.set_defaults(run=run)


def seconds(text: str) -> float:
    """A time in seconds: a finite, non-negative number ("nan", "inf" and 1e400 would remove the budget)."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number of seconds") from None
    if not math.isfinite(value) or value < 0:
        raise argparse.ArgumentTypeError(f"{text!r} is not a finite, non-negative number of seconds")
    return value


def count(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"{text!r} is negative")
    return value


def _tells(items: list[str]) -> list[tuple[float, str]]:
    out = []
    for item in items:
        at, sep, words = item.partition(":")
        try:
            if not sep or not words.strip():
                raise ValueError
            out.append((seconds(at), words.strip()))
        except (ValueError, argparse.ArgumentTypeError):
            print(f"igl run: --tell {item!r}: write it as SECONDS:WORDS with finite SECONDS, e.g. --tell 12:stop",
                  file=sys.stderr)
            raise SystemExit(2) from None
    return out


def _ask(question: str) -> str | None:
    """What the person at the keyboard typed, or None when they ended the input (Ctrl-D)."""
    from interpreter.syntax import visible

    try:
        return input(visible(question)).strip()
    except EOFError:
        return None


def run(args: argparse.Namespace) -> int:
    from interpreter.ast import Call
    from interpreter.describe import event_line
    from interpreter.executor import Budget, Event
    from interpreter.files import overwrite_problem, stdin_is_terminal
    from interpreter.syntax import parse_source, read_text
    from sim.run import RunOptions, default_run_dir, run_program
    from sim.world import load_world, world_path

    from .chat_command import home

    if args.rrd is not None and args.rrd.is_dir():
        print(f"igl run: --rrd {args.rrd} is a folder; give a file name, e.g. --rrd {args.rrd / 'run.rrd'}",
              file=sys.stderr)
        return 2
    if args.rrd is not None:
        refused = overwrite_problem(args.rrd, [("program file", args.file), ("world file", world_path(args.world))])
        if refused is not None:
            print(f"igl run: --rrd {args.rrd}: {refused}", file=sys.stderr)
            return 2
    world = load_world(args.world)
    name = "<stdin>" if args.file == "-" else args.file
    parsed = parse_source(read_text(args.file), name)
    answers = [a.strip() for a in args.answers.split(",") if a.strip()]
    log = sys.stderr if args.json else sys.stdout

    def oracle(condition: Call, vertex: int) -> bool | str | None:
        """The teacher: an Asked question (yes or no), or what a person had no answer for (one of its choices)."""
        choices = condition.args[2] if condition.name == "Ask" and len(condition.args) == 3 else None
        if answers:
            said = answers.pop(0)
            return said if isinstance(choices, tuple) else said.lower() in ("y", "yes", "1", "true")
        if not stdin_is_terminal() or args.file == "-":
            return None  # nobody to ask (piped, or closed): the run waits until a budget ends it
        if isinstance(choices, tuple):
            who = str(condition.args[0]) or "whoever is here"
            with signals.waiting():  # Ctrl-C while the robot waits for the answer: the run stops
                reply = _ask(f"step {vertex}: {who} was asked \"{condition.args[1]}\" and I don't know the "
                             f"answer ({' / '.join(choices)}): ")
            return next((c for c in choices if reply is not None and c.lower() == reply.lower()), None)
        question = str(condition.args[0]) if condition.args else condition.name
        with signals.waiting():
            reply = _ask(f"step {vertex} asks: {question} [y/n] ")
        return None if reply is None else reply.lower().startswith("y")

    def live(event: Event) -> None:
        line = event_line(event)
        if line is not None and not args.quiet:
            print(line, file=log, flush=True)

    from sim.run import world_check

    for d in world_check(parsed.program, world, parsed.source_map):
        if d.severity == "warning":  # the run goes ahead; the person hears first what will not work
            print(d.render(parsed.text, parsed.filename), file=sys.stderr)
    gui = args.gui
    if gui and not os.environ.get("DISPLAY"):
        print("igl run: no display here, so no pybullet window; running headless", file=sys.stderr)
        gui = False
    speak = args.speak if args.speak is not None else bool(shutil.which("espeak-ng")) and sys.stdout.isatty()
    run_dir = default_run_dir(Path(name).stem if args.file != "-" else "stdin", home() / "runs")
    options = RunOptions(budget=Budget(max_steps=args.max_steps, max_sim_time=args.max_time), run_dir=run_dir,
                         rrd=args.rrd, spawn=args.spawn, realtime=args.realtime, gui=gui, speak=speak,
                         tells=_tells(args.tell))
    try:
        # Ctrl-C stops the robot; once the run has ended a press waits for the report and the recording's
        # footer, and the exit code says it (130); see `interrupts`
        report = run_program(parsed.program, world, options, listeners=[live], oracle=oracle,
                             source_map=parsed.source_map, text=parsed.text, filename=parsed.filename,
                             on_robot=lambda robot, executor: signals.start_run(executor))
    except BaseException:
        with contextlib.suppress(OSError):
            run_dir.rmdir()  # nothing ran, so the folder it claimed stays empty: take it back
        raise
    finally:
        signals.end_run()
    if args.json:
        print(json.dumps(report.to_dict(), indent=2), flush=True)
    else:
        print(report.text(), flush=True)
    return 0 if report.status == "terminated" else 3
