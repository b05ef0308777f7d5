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
from typing import Any, TextIO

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
    for place in (home(), folder):
        if place.exists() and not place.is_dir():  # not "no sessions yet": they may be elsewhere, or lost
            print(f"igl sessions: cannot read {place}: it is a file, not a folder", file=sys.stderr)
            return 1
    journals = _journals(folder)
    from interpreter.syntax import visible

    from .library import check_task
    from .task_files import by_name, read_library

    tasks, problems = read_library(home() / "tasks")
    chosen, clashes = by_name(home() / "tasks", tasks)
    checked = {t.name: check_task(t) for t in chosen.values()}  # the statics, as using a task checks it
    usable = sorted(name for name, program in checked.items() if not isinstance(program, str))
    broken = [f"{program}; not used" for program in checked.values() if isinstance(program, str)]
    if usable:
        print("Saved tasks: " + ", ".join(usable))
    for problem in [*problems, *clashes, *broken]:
        print(f"(task library: {visible(problem)})")
    if not journals:
        print("No sessions yet. Start one with: igl chat")
        return 0
    for path in journals:
        entries, problems = read_journal(path)
        users = [e["user"] for e in entries if "user" in e]
        first = users[0] if users else ""
        unread = [p for p in problems if not p.startswith("line ")]
        note = f"  (not read: {visible(unread[0])})" if unread else \
            f"  ({len(problems)} unreadable line(s) skipped)" if problems else ""
        print(f"{path.stem}  {len(users):3} turns  {first[:60]!r}{note}")
    return 0


def _journals(folder: Path) -> list[Path]:
    """The folder's journals, oldest first; a dangling link or a pipe among them is listed (and then said
    to be unreadable), never a crash: its time is the link's own."""
    def modified(path: Path) -> float:
        try:
            return path.stat().st_mtime
        except OSError:
            try:
                return path.lstat().st_mtime
            except OSError:
                return 0.0

    return sorted(folder.glob("*.jsonl"), key=modified) if folder.is_dir() else []


def _lines(args: argparse.Namespace) -> Iterator[str]:
    """The teacher's turns.  The script (or standard input) is opened now, not at the first turn, so a
    missing file or a closed stdin is said before the session starts; bytes that are not UTF-8 become
    U+FFFD, as in a script file."""
    from interpreter.files import stdin_is_terminal, stdin_text

    if not args.script and not stdin_is_terminal():
        args.script = "-"  # piped in (or closed): read the turns from stdin rather than fail to open a prompt
    if args.script:
        stream = stdin_text() if args.script == "-" else open(args.script, encoding="utf-8", errors="replace")  # noqa: SIM115
        return _script_lines(stream)
    return _prompt_lines()


def _script_lines(stream: TextIO) -> Iterator[str]:
    with stream:
        try:
            for line in stream:
                line = line.rstrip("\n")
                if line.strip() and not line.lstrip().startswith("#"):
                    yield line
        except KeyboardInterrupt:  # Ctrl-C while waiting for the next line: the session ends, as at EOF
            return


def _prompt_lines() -> Iterator[str]:
    from prompt_toolkit import PromptSession
    from prompt_toolkit.history import FileHistory, History, InMemoryHistory

    history: History
    try:
        home().mkdir(parents=True, exist_ok=True)
        (home() / "history").open("a").close()
        history = FileHistory(str(home() / "history"))
    except OSError:  # a read-only home: the prompt still works, it only forgets what was typed
        history = InMemoryHistory()
    prompt: PromptSession[str] = PromptSession(history=history)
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
             conversation: Conversation | None = None, runs: Path | None = None,
             journal: Journal | None = None) -> Conversation:
    """The teacher's turns through a session; each journalled before its reply when there is a journal.

    `journal` is one the caller opened (and locked); `journal_path` is opened here.  Either way it is
    closed when the turns end.  A signal noted while a run wound down (see `interrupts`) takes effect
    once the reply is shown: Ctrl-C ends the session as at the prompt, SIGTERM stops it in order.

    Runs go to folders of their own under `runs` (by default `runs` beside the `library`: in the chat,
    `$IGL_HOME/runs`, so a read-only working folder does not stop "go").
    """
    from interpreter.files import problem, writing

    from .session import Session

    runs_root = runs if runs is not None else library.parent / "runs"

    interjections: list[tuple[float, str]] = []  # "@12 stop, turn right instead": for the next run

    def runner(program_text: str, on_stop: Any) -> dict[str, Any]:
        def changed(vertex: int, words: str) -> Any:
            result = on_stop(vertex, words)
            if result is not None:  # the task changed during the run: journalled, so a resume changes it too
                _journal(journal, {"change": {"vertex": vertex, "words": words, "ids": "steps"}})
            return result

        report = _run_program(program_text, world, spawn, console, lines, list(interjections), changed, runs_root,
                              place=getattr(talk.session, "place_of", None))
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
        with writing(journal_path):
            journal = Journal.open(journal_path)
    try:
        for said in lines:
            del consumed[:-1]  # this turn itself; what a run reads after it are answers
            cut = ""
            if len(said) > MAX_JOURNALLED_TURN:  # a huge paste: kept, journalled and replayed only in part
                cut = f"(That line was {len(said):,} characters; I kept only the first {MAX_JOURNALLED_TURN:,}.) "
                said = said[:MAX_JOURNALLED_TURN]
            if LEAVE.fullmatch(said.strip().lower()):  # "bye": the session ends here, kept for --resume
                text = "Bye! Everything so far is kept." if journal is not None else "Bye!"
                _journal(journal, {"user": said})  # every turn is in the journal; a resume skips this one
                _journal(journal, {"reply": text})
                talk.transcript.append({"user": said, "reply": text})
                if show:
                    _show(console, text)
                break
            timed = re.match(r"^@(\d+(?:\.\d+)?)\s+(.+)$", said.strip())
            if timed:  # words for the next run, at a simulated time
                interjections.append((float(timed.group(1)), timed.group(2)))
                talk.transcript.append({"user": said, "reply": f"(I'll hear that {timed.group(1)} s into the run.)"})
                continue
            parting = LEAVE_AFTER.search(said)  # "right, I'm done for today, bye": the words, then the goodbye
            _journal(journal, {"user": said})  # before the reply: a kill loses nothing
            ran_before = len(talk.runs)
            try:
                reply = talk.session.turn(said[:parting.start()] if parting else said)
                text = reply.text
                if reply.saved is not None:  # the save reached the library: a resume may take it as made
                    _journal(journal, {"saved": str(reply.saved)})
            except OSError as err:  # a file the turn needed (a save, a run's folder): which, and why
                _journal(journal, {"error": f"{type(err).__name__}: {err}"})
                text = f"Sorry, I {problem(err)}. Please go on."
            except Exception as err:  # an internal error is logged and the session goes on
                _journal(journal, {"error": f"{type(err).__name__}: {err}"})
                text = "Sorry, something went wrong on my side; I have noted it. Please go on."
            text = cut + text
            if parting:
                text += " Bye! Everything so far is kept." if journal is not None else " Bye!"
            _journal(journal, {"reply": text})
            talk.transcript.append({"user": said, "reply": text})
            talk.transcript += [{"user": a, "reply": "(the answer to my question during the run)"}
                                for a in consumed[1:]]
            if show:
                _show(console, text)
            if view is not None and view.problem is None:
                view.show(lambda: _partial(talk.session), said, text, size=talk.session.task.size + 1)
                if len(talk.runs) > ran_before:  # this turn ran the task: its outcome, on the graph
                    last = talk.runs[-1]
                    view.show_run(str(last.get("status")), last.get("vertex"), str(last.get("summary", "")))
                if view.problem is not None:  # said once; the session goes on without its recording
                    _note(console, f"{problem(view.problem)}; going on without a recording of the teaching")
            if signals.settle() is not None:  # Ctrl-C as the run wound down: the session ends, as at the prompt
                break
            if parting:
                break
    finally:
        if journal is not None:
            journal.close()
    return talk


def _partial(session: Any) -> Any:
    """The task as taught so far (what the teaching recording draws), or None."""
    now = session.translation()
    return now.partial if now is not None else None


def _note(console: Any, text: str) -> None:
    """A line about the session itself, not the robot's reply (a recording that cannot be written), on
    stderr, where diagnostics go; `console` is the session's, for its width and colours."""
    from rich.console import Console
    from rich.markup import escape

    from interpreter.syntax import visible

    Console(stderr=True, highlight=False, width=getattr(console, "width", None)).print(
        f"[yellow]({escape(visible(text))})[/]")


def _journal(journal: Journal | None, entry: dict[str, Any]) -> None:
    """One line of the journal (see `journal`): what a resume acts on is on disk before the reply."""
    from interpreter.files import writing

    if journal is None:
        return
    with writing(journal.path):  # a full disk says "cannot write" and names the journal
        journal.write(entry)


def _writable(journal: Path) -> str | None:
    """None when the session's journal can be written; else what stops it ("cannot write …: Read-only
    file system").  Asked before the first turn, so the person hears it at once, not after teaching."""
    from interpreter.files import make_folder, problem, writing

    try:
        make_folder(journal.parent)
        with writing(journal), journal.open("a", encoding="utf-8") as out:
            out.write("\n")  # a blank line, which a resume skips: a full disk says so now, not at the first turn
            out.flush()
            os.fsync(out.fileno())
    except OSError as err:
        return problem(err)
    return None


def _teaching_view(path: Path, spawn: bool) -> Any:
    """The teaching recording, or None (said once) when it cannot be written: the chat goes on without it."""
    from interpreter.files import WriteError, problem
    from sim.recording import TeachingView

    try:
        return TeachingView(path, spawn=spawn)
    except WriteError as err:
        _note(None, f"{problem(err)}; going on without a recording of the teaching")
        return None


def _close_view(view: Any, console: Any) -> None:
    from interpreter.files import problem

    if view is None:
        return
    failed_before = view.problem is not None
    view.close()
    if view.problem is not None and not failed_before:
        _note(console, f"{problem(view.problem)}; the recording of the teaching is incomplete")


def run(args: argparse.Namespace) -> int:
    from rich.console import Console
    from rich.markup import escape

    from interpreter.files import WriteError, make_folder, problem, writing
    from interpreter.syntax import visible

    console = Console(stderr=args.json, highlight=False)
    folder = _journal_dir()
    lines = _lines(args)  # first: a closed stdin or a missing script is said before the session starts
    journal: Journal | None = None
    if args.resume is not None:
        journal_path = _journal_to_resume(args.resume, folder)
        header = header_of(read_journal(journal_path)[0])
        world = _world_of(header, args.world, journal_path.stem)
        try:  # this chat's alone first (a second chat on the session is refused before it writes anything)
            with writing(journal_path):
                journal = _take(journal_path)
            journal_problem = _writable(journal_path)
        except OSError as err:
            journal_problem = problem(err)
        if journal_problem is not None and journal is not None:
            journal.close()
            journal = None
        talk = Conversation(_session(world))
        view = _teaching_view(_fresh_recording(journal_path), args.spawn)
        _resume(journal_path, talk.session, talk.transcript, console, view, header)
    else:
        world = _load_world(args.world or "office")
        talk = Conversation(_session(world))
        journal_path = folder / f"{time.strftime('%Y%m%d-%H%M%S')}-{os.getpid()}.jsonl"
        journal_problem = None
        try:  # the header is written and synced now: a read-only or full home is said before the first turn
            make_folder(folder)
            with writing(journal_path):
                journal = Journal.open(journal_path, {"version": VERSION, "world": world_id(args.world or "office")})
        except OSError as err:
            journal_problem = problem(err)
        console.print(f"[bold]Teach me a task in the {escape(visible(world.name))} world.[/] Say what to do; say "
                      "\"that's all\" when the task is done, \"go\" to try it, \"what's the plan\" to hear it back, "
                      "\"bye\" (or Ctrl-D) to leave.")
        view = _teaching_view(journal_path.with_suffix(".rrd"), args.spawn) if journal_problem is None else None
    if journal_problem is not None:
        _note(console, f"{journal_problem}; " + ("the turns from now on are not kept" if args.resume is not None else
                                      "this session is not kept, so there will be nothing to resume"))
    stem = escape(journal_path.stem)
    try:
        converse(world, home() / "tasks", lines, console, spawn=args.spawn, journal=journal, view=view,
                 show=not args.json or args.script is None, conversation=talk)
    except WriteError as err:  # the journal, mid-session (a full disk): what it holds is kept; it stops here
        if Path(err.filename or "") != journal_path:
            raise
        print(f"igl chat: {visible(problem(err))}; the session stops here. The turns before this one are kept: "
              f"continue with igl chat --resume {journal_path.stem}", file=sys.stderr)
        return 1
    finally:
        with signals.deferred():  # the recording gets its footer, whatever signal comes now
            _close_view(view, console)
        if journal is not None:
            journal.close()
    if journal_problem is None:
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


LEAVE = re.compile(r"\W*(?:ok(?:ay)?[, ]+|right[, ]+|thanks?[, ]+|thank you[, ]+)*(?:bye(?:[- ]bye)?|goodbye|good bye|"
                   r"quit|exit|see (?:you|ya)(?: later)?|cheerio|ta-?ra|i'm off)"
                   r"(?:[, ]+(?:for now|then|robot|thanks|thank you))*\W*")
"""A turn that ends the session ("bye", "quit", "ok thanks, see you"); the session is kept, as with Ctrl-D."""


LEAVE_AFTER = re.compile(r"[,.;!]\s*(?:(?:ok(?:ay)?|thanks?|thank you|cheers)[, ]+)*(?:bye(?:[- ]bye)?|goodbye|"
                         r"good bye|see (?:you|ya)(?: later| tomorrow| soon)?|cheerio|ta-?ra)(?:[, ]+(?:for now|then|"
                         r"robot))*\W*$", re.IGNORECASE)
"""A goodbye after other words: the words are the turn, then the session ends."""


SESSION_ID = re.compile(r"^[A-Za-z0-9_-]{1,80}$")


MAX_JOURNAL_BYTES = 1 << 30
"""The largest journal read: ten thousand turns with their replies are a few MB; anything near this is not one."""
MAX_JOURNAL_LINE = 16 << 20
"""The longest journal line read (a reply reading back a long task is a few hundred KB); a longer one, a
huge paste journalled whole by an older version, is skipped and named, never held in memory."""
MAX_JOURNALLED_TURN = 20_000
"""Characters of one turn kept (and journalled): ten times what the chat reads as one turn (`MAX_TURN`),
so nothing a person says is cut, while a 300 MB paste costs no more than this on every resume."""


def journal_problem(path: Path) -> str | None:
    """Why the journal cannot be read at all (a dangling link, a pipe, a device, too large), or None."""
    from interpreter.datafile import NotAFile, TooLarge, open_regular

    try:
        open_regular(path, MAX_JOURNAL_BYTES).close()
    except (NotAFile, TooLarge) as err:
        return str(err)
    except OSError as err:
        return f"cannot read {path}: {err.strerror or err}"
    return None


def read_journal(path: Path) -> tuple[list[dict[str, Any]], list[str]]:
    """The journal's entries that can be read, and a note for each line that cannot.

    A journal is appended to by a process that may be killed at any byte, and it is a file a
    person may edit: a torn last line, binary garbage, a NUL line or `{"user": 5}` is skipped
    and named, and the rest of the session is kept.  Only a regular file is read (a pipe named
    `*.jsonl` would block, a link to `/dev/zero` never end), a line at a time, each bounded.
    """
    from interpreter.datafile import NotAFile, TooLarge, bounded_lines, human_size, open_regular

    try:
        stream = open_regular(path, MAX_JOURNAL_BYTES)
    except (NotAFile, TooLarge) as err:
        return [], [str(err)]
    except OSError as err:
        return [], [f"cannot read {path}: {err.strerror or err}"]
    entries: list[dict[str, Any]] = []
    problems: list[str] = []
    with stream:
        for number, raw in enumerate(bounded_lines(stream, MAX_JOURNAL_LINE), 1):
            if raw is None:
                problems.append(f"line {number}: longer than {human_size(MAX_JOURNAL_LINE)}, skipped")
                continue
            if not raw.strip():
                continue
            try:
                entry = json.loads(raw.decode("utf-8"))
            except (UnicodeDecodeError, ValueError, RecursionError):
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
    from interpreter.syntax import visible

    if which == "last":
        journals = [p for p in _journals(folder) if journal_problem(p) is None]
        if not journals:
            raise SystemExit("igl chat: there is no session to resume yet")
        return journals[-1]  # the newest that can be read: a broken link or a pipe beside it is not a session
    if not SESSION_ID.match(which):
        raise SystemExit(f"igl chat: {which!r} is not a session id (ids are letters, digits, - and _; "
                         "see: igl sessions)")
    path = folder / f"{which}.jsonl"
    if not os.path.lexists(path):
        raise SystemExit(f"igl chat: there is no session {which!r} (see: igl sessions)")
    problem = journal_problem(path)
    if problem is not None:
        raise SystemExit(f"igl chat: cannot resume {which}: {visible(problem)}")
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
            if "user" in entry and LEAVE.fullmatch(str(entry["user"]).strip().lower()):
                continue  # the "bye" that ended that run: this run goes on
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
                change = entry["change"]
                with contextlib.suppress(Exception):
                    vertex = change["vertex"] if change.get("ids") == "steps" else \
                        session.from_depth_first(change["vertex"])  # written when ids were depth-first
                    session.replace_running_step(vertex, change["words"])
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
                 interjections: list[tuple[float, str]], on_stop: Any, runs: Path,
                 place: Callable[[int], str] | None = None) -> dict[str, Any]:
    """Run the task on the simulated robot, saying what happens; the teacher may stop it and change a step.

    The program's ids are the plan's step numbers (`Task.canonical`), so the progress lines and the
    report say "step N" with the id itself; `place` names where the run ended ("the end": the task's
    end, which the plan does not number).

    A stop comes from Ctrl-C (then the next line says what to do instead) or, in a script, from a line
    `@SECONDS words` said at that simulated time ("@12 stop, turn right instead").  Words said during
    the run also feed `Told` conditions.  After a replacement the run goes on from the new step, with
    the robot where it stopped.
    """
    from rich.markup import escape

    from interpreter.ast import Call
    from interpreter.describe import condition_label, content_label
    from interpreter.executor import ActionStarted, Budget, ConditionChanged, Event, Executor, VertexEntered
    from interpreter.files import WriteError, problem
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

    unrecorded = ""  # why a recording is missing or incomplete ("cannot write …: No space left on device")
    try:
        run_dir: Path | None = default_run_dir("chat", runs)
    except WriteError as err:  # a read-only or full $IGL_HOME: the robot still runs, unrecorded
        run_dir, unrecorded = None, problem(err)
    robot = SimRobot(world, photo_dir=run_dir / "photos" if run_dir is not None else None)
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
            recorder: Recorder | None = None
            try:
                if run_dir is not None:
                    recorder = Recorder(run_dir / ("run.rrd" if part == 1 else f"run-{part}.rrd"), world, program,
                                        spawn=spawn, name=f"igl chat run {part}")
            except WriteError as err:  # a full disk or a read-only folder: the robot still runs, unrecorded
                unrecorded = problem(err)
            if recorder is not None:
                recorder.attach(robot)
            executor = Executor(program, robot, oracle=oracle, budget=Budget(max_sim_time=robot.time + 1800.0),
                                listeners=[progress] if recorder is None else [recorder.on_event, progress])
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
                if recorder is not None:
                    with signals.deferred():  # the recording gets its footer, whatever signal comes now
                        recordings.append(str(recorder.close()))
            robot.tick_listeners.remove(hear)
            if recorder is not None and recorder.problem is not None:
                unrecorded = problem(recorder.problem)
            reports.append(result.summary(place))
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
            + (f". Recording: {recordings[0]}"
               + (f" (and {len(recordings) - 1} more after changes)" if len(recordings) > 1 else "")
               + f" — open it with: rerun {recordings[0]}" if recordings else "")
            + (f". {'The recording is incomplete' if recordings else 'Not recorded'}: {unrecorded}"
               if unrecorded else ""))
    return {"status": result.status, "vertex": result.vertex, "summary": "; then ".join(reports),
            "sim_time_s": round(robot.time, 3), "said": said, "photos": [str(p.path) for p in robot.photos],
            "photo_landmarks": [p.landmarks for p in robot.photos],
            "pose": {"x": round(x, 3), "y": round(y, 3), "heading": round(yaw, 4)},
            "recording": recordings[0] if recordings else None, "recordings": recordings,
            "recording_problem": unrecorded or None, "program": program_text, "text": text}
