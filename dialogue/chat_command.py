"""`igl chat`: teach the robot a task by talking to it, then run it in the simulator.

Every turn is written to the session's journal before the reply is shown, so
killing the process loses nothing: `--resume` replays the journal's turns
(without running the simulator again) to the same task, history and undo
stack.  `--script FILE` reads one teacher turn a line (blank lines and `#`
comments skipped), which is how tests and corpora talk to it.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import re
import sys
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .interrupts import signals
from .journal import VERSION, Journal, JournalBusy, header_of, world_id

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
    p.add_argument("--world", help="the world (office, coffee, or a world file; default office); a resumed "
                   "session keeps the world it was taught in")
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
    from .task_files import read_library

    tasks, problems = read_library(home() / "tasks")
    if tasks:
        print("Saved tasks: " + ", ".join(sorted(t.name for t in tasks)))
    for problem in problems:
        print(f"(task library: {problem})")
    if not journals:
        print("No sessions yet. Start one with: igl chat")
        return 0
    for path in journals:
        entries, problems = read_journal(path)
        users = [e["user"] for e in entries if "user" in e]
        first = users[0] if users else ""
        note = f"  ({len(problems)} unreadable line(s) skipped)" if problems else ""
        print(f"{path.stem}  {len(users):3} turns  {first[:60]!r}{note}")
    return 0


def _lines(args: argparse.Namespace) -> Iterator[str]:
    if not args.script and not sys.stdin.isatty():
        args.script = "-"  # piped in: read the turns from stdin rather than fail to open a prompt
    if args.script:
        stream = sys.stdin if args.script == "-" else open(args.script, encoding="utf-8", errors="replace")  # noqa: SIM115
        with stream:
            try:
                for line in stream:
                    line = line.rstrip("\n")
                    if line.strip() and not line.lstrip().startswith("#"):
                        yield line
            except KeyboardInterrupt:  # Ctrl-C while waiting for the next line: the session ends, as at EOF
                return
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


@dataclass
class Conversation:
    """A session with its world, and what it said and ran: what `igl chat` and the corpus runner share."""

    session: Any
    transcript: list[dict[str, str]] = field(default_factory=list)
    runs: list[dict[str, Any]] = field(default_factory=list)


def converse(world: Any, library: Path, lines: Iterator[str], console: Any, *, spawn: bool = False,
             journal_path: Path | None = None, view: Any = None, show: bool = True,
             conversation: Conversation | None = None, journal: Journal | None = None) -> Conversation:
    """The teacher's turns through a session; each journalled before its reply when there is a journal.

    `journal` is one the caller opened (and locked); `journal_path` is opened here.  Either way it is
    closed when the turns end.  A signal noted while a run wound down (see `interrupts`) takes effect
    once the reply is shown: Ctrl-C ends the session as at the prompt, SIGTERM stops it in order.
    """
    from .session import Session

    interjections: list[tuple[float, str]] = []  # "@12 stop, turn right instead": for the next run

    def runner(program_text: str, on_stop: Any) -> dict[str, Any]:
        def changed(vertex: int, words: str) -> Any:
            result = on_stop(vertex, words)
            if result is not None:  # the task changed during the run: journalled, so a resume changes it too
                _journal(journal, {"change": {"vertex": vertex, "words": words}})
            return result

        report = _run_program(program_text, world, spawn, console, lines, list(interjections), changed)
        interjections.clear()
        talk.runs.append(report)
        return report

    talk = conversation or Conversation(Session(world, library, runner))
    talk.session.runner = runner
    consumed: list[str] = []  # lines a run took as answers to its questions: turns of their own
    source = lines

    def answers() -> Iterator[str]:
        for line in source:
            consumed.append(line)
            yield line

    lines = answers()
    if journal is None and journal_path is not None:
        journal = Journal.open(journal_path)
    try:
        for said in lines:
            del consumed[:-1]  # this turn itself; what a run reads after it are answers
            timed = re.match(r"^@(\d+(?:\.\d+)?)\s+(.+)$", said.strip())
            if timed:  # words for the next run, at a simulated time
                interjections.append((float(timed.group(1)), timed.group(2)))
                talk.transcript.append({"user": said, "reply": f"(I'll hear that {timed.group(1)} s into the run.)"})
                continue
            _journal(journal, {"user": said})  # before the reply: a kill loses nothing
            ran_before = len(talk.runs)
            try:
                reply = talk.session.turn(said)
                text = reply.text
                if reply.saved is not None:  # the save reached the library: a resume may take it as made
                    _journal(journal, {"saved": str(reply.saved)})
            except Exception as err:  # an internal error is logged and the session goes on
                _journal(journal, {"error": f"{type(err).__name__}: {err}"})
                text = "Sorry, something went wrong on my side; I have noted it. Please go on."
            _journal(journal, {"reply": text})
            talk.transcript.append({"user": said, "reply": text})
            talk.transcript += [{"user": a, "reply": "(the answer to my question during the run)"}
                                for a in consumed[1:]]
            if show:
                _show(console, text)
            if view is not None:
                now = talk.session.translation()
                view.show(now.partial if now is not None else None, said, text)
                if len(talk.runs) > ran_before:  # this turn ran the task: its outcome, on the graph
                    last = talk.runs[-1]
                    view.show_run(str(last.get("status")), last.get("vertex"), str(last.get("summary", "")))
            if signals.settle() is not None:  # Ctrl-C as the run wound down: the session ends, as at the prompt
                break
    finally:
        if journal is not None:
            journal.close()
    return talk


def _journal(journal: Journal | None, entry: dict[str, Any]) -> None:
    """One line of the journal (see `journal`): what a resume acts on is on disk before the reply."""
    if journal is not None:
        journal.write(entry)


def run(args: argparse.Namespace) -> int:
    from rich.console import Console
    from rich.markup import escape

    from sim.recording import TeachingView

    console = Console(stderr=args.json, highlight=False)
    folder = _journal_dir()
    folder.mkdir(parents=True, exist_ok=True)
    lines = _lines(args)
    if args.resume:
        journal_path = _journal_to_resume(args.resume, folder)
        journal = _take(journal_path)
    else:
        journal_path = folder / f"{time.strftime('%Y%m%d-%H%M%S')}-{os.getpid()}.jsonl"
        journal = None
    try:
        if journal is not None:
            header = header_of(read_journal(journal_path)[0])
            world = _world_of(header, args.world, journal_path.stem)
            talk = Conversation(_session(world))
            view = TeachingView(_fresh_recording(journal_path), spawn=args.spawn)
            _resume(journal_path, talk.session, talk.transcript, console, view, header)
        else:
            world = _load_world(args.world or "office")
            talk = Conversation(_session(world))
            journal = Journal.open(journal_path, {"version": VERSION, "world": world_id(args.world or "office")})
            console.print(f"[bold]Teach me a task in the {escape(world.name)} world.[/] Say what to do; say "
                          "\"that's all\" when the task is done, \"go\" to try it, \"what's the plan\" to hear it "
                          "back.")
            view = TeachingView(journal_path.with_suffix(".rrd"), spawn=args.spawn)
        try:
            converse(world, home() / "tasks", lines, console, spawn=args.spawn, journal=journal, view=view,
                     show=not args.json or args.script is None, conversation=talk)
        finally:
            with signals.deferred():  # the recording gets its footer, whatever signal comes now
                view.close()
    finally:
        if journal is not None:
            journal.close()
    stem = escape(journal_path.stem)
    console.print(f"(session saved: {stem}; continue it with igl chat --resume {stem})")
    if args.json:
        print(json.dumps({"transcript": talk.transcript, "program": talk.session.final_program_text(),
                          "tasks": talk.session.saved_tasks(), "runs": talk.runs}, indent=2, ensure_ascii=False))
    return 0


def _session(world: Any) -> Any:
    from .session import Session

    return Session(world, home() / "tasks")


def _load_world(name: str) -> Any:
    from sim.world import load_world

    return load_world(name)


def _take(path: Path) -> Journal:
    """The session's journal, for this process alone: a second chat on one session is refused, never merged."""
    try:
        return Journal.open(path)
    except JournalBusy:
        raise SystemExit(f"igl chat: session {path.stem} is open in another igl chat right now; finish that one "
                         "first (one session is written by one chat at a time), or start a new session") from None


def _world_of(header: dict[str, Any], given: str | None, session: str) -> Any:
    """The world a resumed session was taught in (its journal says); another --world is refused, not mixed."""
    journalled = header.get("world")
    if not isinstance(journalled, str) or not journalled:
        return _load_world(given or "office")  # a journal from before headers: the world as given
    if given is not None and world_id(given) != journalled:
        raise SystemExit(f"igl chat: session {session} was taught in the {journalled!r} world, and resuming it in "
                         f"{given!r} would change what its turns mean; resume it without --world, or start a new "
                         f"session with --world {given}")
    return _load_world(journalled)


def _listens_for(content: Any, words: str) -> bool:
    """Whether the vertex's condition is Told(w) for a word w that was said."""
    from interpreter.ast import calls

    said = words.lower().split()
    return content is not None and any(c.name == "Told" and c.args and str(c.args[0]).lower() in said
                                       for c in calls(content))


def _show(console: Any, text: str) -> None:
    """A reply for a person: programs with colours, plans as a table, the rest as it is."""
    from rich.table import Table
    from rich.text import Text

    from interpreter.syntax import visible

    if text.startswith("P(V("):
        styled = Text(text)
        styled.highlight_regex(r"\b(P|V|nil|do|until|then|if|else|goto|end)\b", "bold magenta")
        styled.highlight_regex(r"\b[A-Z][A-Za-z]*(?=\()", "bold cyan")
        styled.highlight_regex(r'"(?:[^"\\]|\\.)*"', "green")
        styled.highlight_regex(r"(?<![\w.])-?\d+(?:\.\d+)?(?:e[+-]?\d+)?", "yellow")
        console.print(Text("robot> ", style="cyan") + styled)
        return
    lines = text.splitlines()
    if len(lines) > 1 and all(re.match(r"^\d+\. ", line) for line in lines):
        table = Table(title="The plan", show_header=True, header_style="bold")
        table.add_column("step", justify="right")
        table.add_column("what I do")
        for line in lines:
            number, _, rest = line.partition(". ")
            table.add_row(Text(number), Text(visible(rest)))
        console.print(table)
        return
    console.print(Text("robot> ", style="cyan") + Text(visible(text)))


SESSION_ID = re.compile(r"^[A-Za-z0-9_-]{1,80}$")


def read_journal(path: Path) -> tuple[list[dict[str, Any]], list[str]]:
    """The journal's entries that can be read, and a note for each line that cannot.

    A journal is appended to by a process that may be killed at any byte, and it is a file a
    person may edit: a torn last line, binary garbage, a NUL line or `{"user": 5}` is skipped
    and named, and the rest of the session is kept.
    """
    try:
        data = path.read_bytes()
    except OSError as err:
        return [], [f"cannot read {path}: {err.strerror or err}"]
    entries: list[dict[str, Any]] = []
    problems: list[str] = []
    for number, raw in enumerate(data.split(b"\n"), 1):
        if not raw.strip():
            continue
        try:
            entry = json.loads(raw.decode("utf-8"))
        except (UnicodeDecodeError, ValueError):
            problems.append(f"line {number}: not a journal entry")
            continue
        if not isinstance(entry, dict) or not _well_formed(entry):
            problems.append(f"line {number}: not a journal entry")
            continue
        entries.append(entry)
    return entries, problems


def _well_formed(entry: dict[str, Any]) -> bool:
    if "user" in entry:
        return isinstance(entry["user"], str)
    if "change" in entry:
        change = entry["change"]
        return isinstance(change, dict) and isinstance(change.get("vertex"), int) and \
            isinstance(change.get("words"), str)
    return True  # replies and errors: read, not replayed


def _journal_to_resume(which: str, folder: Path) -> Path:
    """The journal `--resume` names: the newest, or one by its id (an id, never a path)."""
    if which == "last":
        journals = sorted(folder.glob("*.jsonl"), key=lambda p: p.stat().st_mtime)
        if not journals:
            raise SystemExit("igl chat: there is no session to resume yet")
        return journals[-1]
    if not SESSION_ID.match(which):
        raise SystemExit(f"igl chat: {which!r} is not a session id (ids are letters, digits, - and _; "
                         "see: igl sessions)")
    path = folder / f"{which}.jsonl"
    if not path.is_file():
        raise SystemExit(f"igl chat: there is no session {which!r} (see: igl sessions)")
    return path


def _fresh_recording(journal: Path) -> Path:
    """A resumed session's teaching recording: a new file, so the one the earlier run wrote stays whole."""
    for n in range(2, 10_000):
        path = journal.with_name(f"{journal.stem}.{n}.rrd")
        if not path.exists():
            return path
    return journal.with_name(f"{journal.stem}.{time.time_ns()}.rrd")


def _resume(path: Path, session: Any, transcript: list[dict[str, str]], console: Any, view: Any = None,
            header: dict[str, Any] | None = None) -> None:
    """Replay the journal's turns to the same task, history and undo stack (without the simulator).

    A save is replayed as made only if the journal shows it reached the library ("saved" after the
    turn); otherwise the task stays in the session, as it did when the save failed.
    """
    from rich.markup import escape

    entries, problems = read_journal(path)
    header = header_of(entries) if header is None else header
    if isinstance(header.get("world"), str):
        console.print(escape(f"(in the {getattr(session.world, 'name', header['world'])} world, as it was taught)"))
    saves_journalled = isinstance(header.get("version"), int) and header["version"] >= 2
    runner, session.runner = session.runner, None  # replaying does not run the simulator again
    session.replaying = True  # nor write the task library: what was saved then is not written over now
    failed = 0
    try:
        for number, entry in enumerate(entries):
            if "user" in entry:
                session.journal_saved = not saves_journalled or _saved_after(entries, number)
                try:
                    reply = session.turn(entry["user"]).text
                except Exception:  # a turn that failed then fails again: skipped, the rest replayed
                    failed += 1
                    continue
                transcript.append({"user": entry["user"], "reply": reply})
                if view is not None:
                    now = session.translation()
                    view.show(now.partial if now is not None else None, entry["user"], reply)
            elif "change" in entry:  # a step changed during a run ("stop, turn right instead")
                with contextlib.suppress(Exception):
                    session.replace_running_step(entry["change"]["vertex"], entry["change"]["words"])
    finally:
        session.runner = runner
        session.replaying = False
        session.journal_saved = True
    skipped = f" Skipped {len(problems)} unreadable journal line(s): {'; '.join(problems[:3])}." if problems else ""
    lost = f" {failed} turn(s) failed again and were skipped." if failed else ""
    console.print(escape(f"Resumed {path.stem}: {len(transcript)} turns.{skipped}{lost} " + session.where_we_are()))


def _saved_after(entries: list[dict[str, Any]], turn: int) -> bool:
    """Whether the journal shows the turn at `turn` wrote the library (a "saved" line before the next turn)."""
    for entry in entries[turn + 1:]:
        if "user" in entry:
            return False
        if "saved" in entry:
            return True
    return False


def _run_program(program_text: str, world: Any, spawn: bool, console: Any, lines: Iterator[str],
                 interjections: list[tuple[float, str]], on_stop: Any) -> dict[str, Any]:
    """Run the task on the simulated robot, saying what happens; the teacher may stop it and change a step.

    A stop comes from Ctrl-C (then the next line says what to do instead) or, in a script, from a line
    `@SECONDS words` said at that simulated time ("@12 stop, turn right instead").  Words said during
    the run also feed `Told` conditions.  After a replacement the run goes on from the new step, with
    the robot where it stopped.
    """
    from rich.markup import escape

    from interpreter.ast import Call
    from interpreter.describe import condition_label, content_label
    from interpreter.executor import ActionStarted, Budget, ConditionChanged, Event, Executor, VertexEntered
    from interpreter.syntax import parse, visible
    from sim.recording import Recorder
    from sim.robot import SimRobot
    from sim.run import default_run_dir

    def progress(event: Event) -> None:
        if isinstance(event, VertexEntered) and event.content.kind not in ("end", "goto", "if"):
            console.print(f"  [green]step {event.vertex}:[/] {escape(content_label(event.content).lower())}")
        elif isinstance(event, ActionStarted) and event.action.name == "Say":
            console.print(f"  [green]step {event.vertex}:[/] I said: {escape(visible(str(event.action.args[0])))}")
        elif isinstance(event, ConditionChanged) and event.value:
            console.print(f"  [green]step {event.vertex}:[/] {escape(condition_label(event.condition))}: yes")

    def oracle(condition: Call, vertex: int) -> bool | str | None:
        if condition.name == "Ask" and len(condition.args) == 3 and isinstance(condition.args[2], tuple):
            # a person had no answer the world knows: the teacher says what they said
            choices = condition.args[2]
            who = str(condition.args[0]) or "The person here"
            asked = escape(visible(str(condition.args[1])))
            console.print(f"[cyan]robot>[/] {escape(visible(who))} was asked \"{asked}\" and I don't know their "
                          f"answer. Which was it: {escape(' or '.join(choices))}?")
            with signals.waiting():  # Ctrl-C while the robot waits for the answer: the run stops
                said = next(lines, "").strip().lower()
            return next((c for c in choices if c.lower() in said), choices[-1])
        question = str(condition.args[0]) if condition.args else condition.name
        console.print(f"[cyan]robot>[/] {escape(visible(question[:1].upper() + question[1:]))} (yes/no)")
        with signals.waiting():
            answer = next(lines, "no")
        return answer.strip().lower().startswith(("y", "sure", "ok", "it is", "correct"))

    run_dir = default_run_dir("chat")
    robot = SimRobot(world, photo_dir=run_dir / "photos")
    stops: list[tuple[float, str]] = []
    for at, words in interjections:
        robot.tell_at(at, words)
        if words.strip().lower().startswith("stop"):
            stops.append((at, words))
    reports: list[str] = []
    recordings: list[str] = []
    program, start = parse(program_text), None
    wall0 = time.monotonic()
    result = None
    try:
        for part in range(1, 10):
            recorder = Recorder(run_dir / ("run.rrd" if part == 1 else f"run-{part}.rrd"), world, program,
                                spawn=spawn, name=f"igl chat run {part}")
            recorder.attach(robot)
            executor = Executor(program, robot, oracle=oracle, budget=Budget(max_sim_time=robot.time + 1800.0),
                                listeners=[recorder.on_event, progress])
            stop_words: list[str] = []
            current: list[Any] = [None]  # the vertex's content now: is it listening for "stop"?

            def follow(event: Event, current: list[Any] = current) -> None:
                if isinstance(event, VertexEntered):
                    current[0] = event.content

            executor.add_listener(follow)

            def hear(r: Any, executor: Executor = executor, stop_words: list[str] = stop_words,
                     current: list[Any] = current) -> None:
                while stops and stops[0][0] <= r.time + 1e-9:
                    words = stops.pop(0)[1]
                    if _listens_for(current[0], words):
                        continue  # "until I say stop": the word answers the task, it does not stop the run
                    stop_words.append(words)
                    executor.request_stop("the teacher said stop")

            robot.tick_listeners.append(hear)
            try:
                with signals.running(executor):  # one Ctrl-C stops a part; after it ends, presses wait for the reply
                    result = executor.run(start)
            finally:
                with signals.deferred():  # the recording gets its footer, whatever signal comes now
                    recordings.append(str(recorder.close()))
            robot.tick_listeners.remove(hear)
            reports.append(result.summary())
            if result.status != "interrupted":
                break
            if not stop_words:  # Ctrl-C: ask what to do instead
                console.print(f"[cyan]robot>[/] Stopped at step {result.vertex}. What should I do instead? "
                              "(or \"nothing\")")
                stop_words.append("stop " + next(lines, "nothing"))
            words = stop_words[-1]
            if words.lower().split()[-1:] == ["nothing"]:
                break
            changed = on_stop(result.vertex, words)
            if changed is None:
                console.print(f"[cyan]robot>[/] Stopped at step {result.vertex}.")
                break
            program_text, start = changed
            program = parse(program_text)
            now = re.sub(r"^\W*stop\W*|\s*\binstead\b\W*$", "", words, flags=re.IGNORECASE)
            console.print(f"[cyan]robot>[/] Stopped at step {result.vertex}; step {start} is now {escape(repr(now))}. "
                          "Going on from there.")
    finally:
        with signals.deferred():
            robot.close()
    assert result is not None
    x, y, yaw = robot.trajectory[-1][1:]
    said = [s for _, s in robot.said]
    text = (f"{'; then '.join(reports)}. Simulated {robot.time:.1f} s in {time.monotonic() - wall0:.1f} s, "
            f"drove {robot.distance:.2f} m, said: {', '.join(repr(s) for s in said) or 'nothing'}, "
            f"{len(robot.photos)} photo(s)"
            + "".join(f"; photo {i}: {p.caption()}" for i, p in enumerate(robot.photos, 1))
            + f". Recording: {recordings[0]}"
            + (f" (and {len(recordings) - 1} more after changes)" if len(recordings) > 1 else "")
            + f" — open it with: rerun {recordings[0]}")
    return {"status": result.status, "vertex": result.vertex, "summary": "; then ".join(reports),
            "sim_time_s": round(robot.time, 3), "said": said, "photos": [str(p.path) for p in robot.photos],
            "photo_landmarks": [p.landmarks for p in robot.photos],
            "pose": {"x": round(x, 3), "y": round(y, 3), "heading": round(yaw, 4)}, "recording": recordings[0],
            "recordings": recordings, "program": program_text, "text": text}
