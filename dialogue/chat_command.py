"""`igl chat`: teach the robot a task by talking to it, then run it in the simulator.

Every turn is written to the session's journal before the reply is shown, so
killing the process loses nothing: `--resume` replays the journal's turns
(without running the simulator again) to the same task, history and undo
stack.  `--script FILE` reads one teacher turn a line (blank lines and `#`
comments skipped), which is how tests and corpora talk to it.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

EXAMPLE = ("igl chat                      # the office world\n"
           "  igl chat --script lesson.txt --json\n"
           "  igl chat --resume             # the last session, as it was")


def home() -> Path:
    """Where sessions and saved tasks live: $IGL_HOME, or the platform's data folder."""
    if os.environ.get("IGL_HOME"):
        return Path(os.environ["IGL_HOME"])
    from platformdirs import user_data_dir

    return Path(user_data_dir("igl-robot"))


def register(command: Callable[[str, str], argparse.ArgumentParser]) -> None:
    p = command("chat", "Teach the robot a task in conversation; it asks for what is missing, then runs it.")
    p.add_argument("--world", default="office", help="the world (office, coffee, or a world file)")
    p.add_argument("--script", metavar="FILE", help="read the teacher's turns from FILE, one a line ('-' for stdin)")
    p.add_argument("--json", action="store_true", help="at the end, print one JSON object: transcript, program, "
                   "tasks, runs")
    p.add_argument("--resume", nargs="?", const="last", metavar="ID", help="continue the last (or the named) session")
    p.add_argument("--spawn", action="store_true", help="open the rerun viewer for runs")
    p.set_defaults(run=run)

    s = command("sessions", "List the teaching sessions you can resume.")
    s.set_defaults(run=list_sessions)


EXAMPLES_SESSIONS = "igl sessions"


def _journal_dir() -> Path:
    return home() / "sessions"


def list_sessions(args: argparse.Namespace) -> int:
    folder = _journal_dir()
    journals = sorted(folder.glob("*.jsonl"), key=lambda p: p.stat().st_mtime) if folder.exists() else []
    if not journals:
        print("No sessions yet. Start one with: igl chat")
        return 0
    for path in journals:
        turns = [json.loads(line) for line in path.read_text(encoding="utf-8").splitlines() if line.strip()]
        users = [t["user"] for t in turns if "user" in t]
        first = users[0] if users else ""
        print(f"{path.stem}  {len(users):3} turns  {first[:60]!r}")
    return 0


def _lines(args: argparse.Namespace) -> Iterator[str]:
    if not args.script and not sys.stdin.isatty():
        args.script = "-"  # piped in: read the turns from stdin rather than fail to open a prompt
    if args.script:
        stream = sys.stdin if args.script == "-" else open(args.script, encoding="utf-8", errors="replace")  # noqa: SIM115
        with stream:
            for line in stream:
                line = line.rstrip("\n")
                if line.strip() and not line.lstrip().startswith("#"):
                    yield line
        return
    from prompt_toolkit import PromptSession
    from prompt_toolkit.history import FileHistory

    home().mkdir(parents=True, exist_ok=True)
    prompt: PromptSession[str] = PromptSession(history=FileHistory(str(home() / "history")))
    while True:
        try:
            yield prompt.prompt("you> ")
        except (EOFError, KeyboardInterrupt):
            return


def run(args: argparse.Namespace) -> int:
    from rich.console import Console

    from sim.world import load_world

    from .session import Session

    console = Console(stderr=args.json, highlight=False)
    world = load_world(args.world)
    folder = _journal_dir()
    folder.mkdir(parents=True, exist_ok=True)
    runs: list[dict[str, Any]] = []
    lines = _lines(args)

    def runner(program_text: str) -> dict[str, Any]:
        report = _run_program(program_text, world, args.spawn, console, lines)
        runs.append(report)
        return report

    session = Session(world, home() / "tasks", runner)
    transcript: list[dict[str, str]] = []
    journal_path = _resume(args.resume, folder, session, transcript, console) if args.resume else \
        folder / f"{time.strftime('%Y%m%d-%H%M%S')}-{os.getpid()}.jsonl"
    if not args.resume:
        console.print(f"[bold]Teach me a task in the {world.name} world.[/] Say what to do; say \"that's all\" "
                      "when the task is done, \"go\" to try it, \"what's the plan\" to hear it back.")
    with journal_path.open("a", encoding="utf-8") as journal:
        for said in lines:
            journal.write(json.dumps({"user": said}) + "\n")  # before the reply: a kill loses nothing
            journal.flush()
            os.fsync(journal.fileno())
            try:
                reply = session.turn(said)
                text = reply.text
            except Exception as err:  # an internal error is logged and the session goes on
                journal.write(json.dumps({"error": f"{type(err).__name__}: {err}"}) + "\n")
                text = "Sorry, something went wrong on my side; I have noted it. Please go on."
            journal.write(json.dumps({"reply": text}) + "\n")
            journal.flush()
            transcript.append({"user": said, "reply": text})
            if not args.json or args.script is None:
                console.print(f"[cyan]robot>[/] {text}")
    console.print(f"(session saved: {journal_path.stem}; continue it with igl chat --resume {journal_path.stem})")
    if args.json:
        result = translate_final(session)
        print(json.dumps({"transcript": transcript, "program": result, "tasks": session.saved_tasks(),
                          "runs": runs}, indent=2, ensure_ascii=False))
    return 0


def translate_final(session: Any) -> str | None:
    from graphbuilder.translate import translate
    from interpreter.printer import print_program

    if not session.state.segments:
        return None
    result = translate(session.text(), session.world, whole_task=True)
    return print_program(result.program) if result.program is not None else None


def _resume(which: str, folder: Path, session: Any, transcript: list[dict[str, str]], console: Any) -> Path:
    journals = sorted(folder.glob("*.jsonl"), key=lambda p: p.stat().st_mtime)
    if which == "last":
        if not journals:
            raise SystemExit("igl chat: there is no session to resume yet")
        path = journals[-1]
    else:
        path = folder / f"{which}.jsonl"
        if not path.exists():
            raise SystemExit(f"igl chat: there is no session {which!r} (see: igl sessions)")
    runner, session.runner = session.runner, None  # replaying does not run the simulator again
    for line in path.read_text(encoding="utf-8").splitlines():
        if not line.strip():
            continue
        entry = json.loads(line)
        if "user" in entry:
            reply = session.turn(entry["user"])
            transcript.append({"user": entry["user"], "reply": reply.text})
    session.runner = runner
    console.print(f"Resumed {path.stem}: {len(transcript)} turns. "
                  + (session._after_change("Where we were:").text if session.state.segments else ""))
    return path


def _run_program(program_text: str, world: Any, spawn: bool, console: Any, lines: Iterator[str]) -> dict[str, Any]:
    from interpreter.ast import Call
    from interpreter.describe import action_label, condition_label
    from interpreter.executor import ActionStarted, ConditionChanged, Event
    from interpreter.syntax import parse
    from sim.run import RunOptions, default_run_dir, run_program

    def progress(event: Event) -> None:
        if isinstance(event, ActionStarted):
            if event.action.name == "Say":
                console.print(f"  [green]step {event.vertex}:[/] I said: {event.action.args[0]}")
            else:
                console.print(f"  [green]step {event.vertex}:[/] {action_label(event.action).lower()}")
        elif isinstance(event, ConditionChanged) and event.value:
            console.print(f"  [green]step {event.vertex}:[/] {condition_label(event.condition)}: yes")

    def oracle(condition: Call, vertex: int) -> bool | None:
        question = str(condition.args[0]) if condition.args else condition.name
        console.print(f"[cyan]robot>[/] {question[0].upper() + question[1:]} (yes/no)")
        try:
            answer = next(lines)
        except StopIteration:
            return False
        return answer.strip().lower().startswith(("y", "sure", "ok", "it is", "correct"))

    run_dir = default_run_dir("chat")
    report = run_program(parse(program_text), world, RunOptions(run_dir=run_dir, spawn=spawn),
                         listeners=[progress], oracle=oracle)
    data = report.to_dict()
    data["text"] = report.text()
    return data
