"""Saved tasks: saving closes the task and starts a new one; a saved name is found inside any instruction.

A used task is inlined: its graph is copied into the task being taught, each of its `end`s going on
with the rest.  That keeps the language (and its proofs) unchanged and every saved `.ig` runnable
on its own; the price is that editing a saved task later does not change tasks that used it.
A replayed journal (`--resume`) reads the turns again but never writes the library; a save the
journal does not show reaching the library is replayed as not made, so the task stays.

A name never takes over words: it is used only where a task is expected ("do patrol", "then
patrol", "patrol again", or the name alone when it means nothing else), never inside an
ordinary instruction ("take a picture" with a task called "a").  Session words ("undo", "go",
"yes") cannot name a task, and a name that is an ordinary word is saved with a note saying so.
"""

from __future__ import annotations

import errno
import hashlib
import re
from collections.abc import Callable
from functools import cache
from pathlib import Path
from typing import Any

from interpreter.ast import End, Program
from interpreter.diagnostics import Diagnostic, IGLError
from interpreter.edit import Graph
from interpreter.outline import TooDeep, outline
from interpreter.signature import turtlebot
from interpreter.statics import check
from interpreter.syntax import parse, parse_source

from . import wording
from .task import Task, Taught, fragment_of, inline_fragment
from .task_files import (
    MAX_NAME,
    Changed,
    SavedTask,
    by_name,
    cannot_write,
    current_text,
    file_for,
    name_problem,
    read_library,
    saved_task_of,
    swap_task,
    tidy_name,
    write_task,
)
from .teaching import RUN, Pending, Reply, Teaching, _count_steps, _end, _has_verb, _read, _reads_as_steps
from .understand import (
    NUMBER_WORDS,
    clean_name,
    read_shape,
    strip,
)


def _content_words(text: str) -> str:
    """What is left of an instruction around a saved task's name, if it is more than connectives."""
    t = re.sub(r"\b(?:and|then|after that|afterwards|do|run|again|once more|please|the|routine|task|next|"
               r"finally|also|one more time|with|by|finish|start|begin|followed by|go through|perform|execute)\b",
               " ", text)
    t = re.sub(r"[,.;!?]", " ", t).strip()
    if not t or not _has_verb(t):
        return ""
    joins = r"(?:and|then|after that|afterwards|do|run|again|once more|please|the|next|finally|also|followed by|" \
            r"perform|execute|go through|[,.;!?])"
    words = re.sub(rf"^(?:\s*{joins}\b)+|(?:\b{joins}\s*)+$", "", text.strip()).strip(" ,.;")
    return words  # "go to the kitchen and then do …": the words of their own, without what joins them


def parse_or_none(text: str) -> Program | None:
    try:
        return parse(text)
    except Exception:  # a task file someone broke by hand is not a task: it is skipped, never trusted
        return None


_CHECKED: dict[tuple[str, str, int, int], tuple[Any, Program | str]] = {}


def check_task(task: SavedTask, world: Any = None) -> Program | str:
    """The saved task's program when it parses, passes the statics (with the robot's signature, and the
    world's landmarks, people and kinds when there is a world) and can be read back; else why not, as
    one line naming the file and the line (`tasks/dangling.ig:2: vertex 1 goes to vertex 7, …`).

    A task file is anyone's to edit, so it is checked each time it is used, like any program before a
    run: a broken one is named and left alone, never inlined into the task being taught.  The answer is
    kept for the same text and world, so a library checked every turn costs one check per change.
    """
    key = (str(task.path), hashlib.sha256(task.text.encode()).hexdigest(), task.first_line, id(world))
    held = _CHECKED.get(key)
    if held is not None and held[0] is world:
        return held[1]
    if len(_CHECKED) > 64:
        _CHECKED.clear()
    result = _checked(task, world)
    _CHECKED[key] = (world, result)
    return result


def _checked(task: SavedTask, world: Any) -> Program | str:
    try:
        parsed = parse_source("\n" * (task.first_line - 1) + task.text, str(task.path))
    except IGLError as err:
        return _first(err.diagnostics, task.path)
    errors = check(parsed.program, turtlebot(), parsed.source_map).errors
    from sim.world import World

    if isinstance(world, World) and not errors:
        from sim.checks import landmark_diagnostics

        errors = [d for d in landmark_diagnostics(parsed.program, turtlebot(), world, parsed.source_map)
                  if d.severity == "error"]
    if errors:
        return _first(errors, task.path)
    ends = [v.id for v in parsed.program.vertices if isinstance(v.content, End)]
    try:  # what "what is X" and using it do next: read its steps
        outline(Graph.of(parsed.program), ends[0] if len(ends) == 1 else None)
    except TooDeep as err:
        return f"{task.path}: {err}"
    return parsed.program


def _first(diagnostics: list[Diagnostic], path: Path) -> str:
    d = diagnostics[0]
    where = f"{path}:{d.position.line}" if d.position is not None else str(path)
    more = f" (and {len(diagnostics) - 1} more problem{'s' if len(diagnostics) > 2 else ''})" \
        if len(diagnostics) > 1 else ""
    return f"{where}: {d.message}{more}"


SESSION_WORDS = re.compile(
    r"(?:undo(?: that| it)?|redo|go|run|run it|do it|try it|start|execute|stop|halt|help|quit|exit|bye|goodbye|"
    r"yes|no|y|n|ok|okay|sure|yeah|yep|yup|nope|nah|cancel|never ?mind|nothing|done|finish|finished|that's all|"
    r"that's it|save|save it|forget|forget it|restart|start over|begin again|again|repeat|once more|show|"
    r"show me|what's the plan|plan|the plan|sessions|tasks|task|back|go back|continue|next|what|why|how)")
STRONG_CUE = r"(?:do|run|perform|execute|repeat|go through|then|followed by|after that|afterwards)(?: do| run)?"
WEAK_CUE = r"(?:and|also|now|next|finally|please)"
JOIN = r"(?:and|then|after that|afterwards|before|followed by)"
AGAIN = r"(?:again|once more|one more time|twice|thrice|(?:\d+|two|three|four|five|six|seven|eight|nine|ten) times)"
OWNER = r"(?:(?:both |each of )?(?:the|my|your|our) )?"


def session_word(name: str) -> bool:
    """A word the chat itself answers to ("undo", "go", "yes", "that's all"): it cannot name a task."""
    bare = strip(name)
    return not bare or bare in RUN or bool(SESSION_WORDS.fullmatch(bare))


@cache
def _stop_words() -> frozenset[str]:
    from spacy.lang.en.stop_words import STOP_WORDS

    return frozenset(STOP_WORDS)


TIMES = re.compile(r"^\s*(?P<n>twice|thrice|\d+|two|three|four|five|six|seven|eight|nine|ten)(?: times| x)?\b"
                   r"|^\s*x ?(?P<n2>\d+)\b")
MAX_TASK_TIMES = 20
"""At most this many copies of a saved task from one "do X N times" (a repeat past it is a typo, not a task)."""


def task_mention(bare: str, name: str, ordinary: bool) -> re.Match[str] | None:
    """Where the turn asks for the task `name`, as a whole phrase where a task is expected; group "use".

    Any name is used after "do", "run" or "then" ("then patrol"), before "again", said with "task"
    ("the patrol task"), or as the whole turn (but a session word such as "undo" stays the
    session's).  A made-up name is also used after "and" or between commas.  Inside any other words
    ("take a picture" for a task called "a") a name is never used, so it cannot take them over.
    """
    n = re.escape(name)
    after = rf"(?=$|[,;.!?]| {JOIN}\b| {AGAIN}\b)"
    edge = rf"(?:^|[,;.!?] *|\b{JOIN} |\b{WEAK_CUE} )"
    patterns = [rf"\b{STRONG_CUE} (?P<use>{OWNER}{n}){after}",
                rf"{edge}(?P<use>{OWNER}{n}) {AGAIN}\b",
                rf"(?:^|\W)(?P<use>{OWNER}(?:task|routine) {n}|{OWNER}{n} (?:task|routine))(?=$|\W)"]
    if not session_word(name):
        patterns.append(rf"^(?P<use>{OWNER}{n})$")
    if not ordinary:
        patterns.append(rf"{edge}(?P<use>{OWNER}{n}){after}")
    for pattern in patterns:
        m = re.search(pattern, bare)
        if m:
            return m
    return None


class Library(Teaching):
    """Saved tasks: saving closes the task and starts a new one; a saved name is used where a task is asked for."""

    def saved_tasks(self) -> dict[str, str]:
        return {t.name: t.text for t in self._saved_names().values()}

    # -- saved tasks --------------------------------------------------------------------------------
    def _saved_names(self) -> dict[str, SavedTask]:
        """Every readable task by its name (lower case), each name with one file (`by_name`); broken ones
        included, so that using one by name says what is wrong with it."""
        return self._library()[0]

    def _library(self) -> tuple[dict[str, SavedTask], list[str]]:
        tasks, _problems = read_library(self.library)
        return by_name(self.library, tasks)

    def _clash_note(self, name: str) -> str:
        """ " Note: tasks/b.ig also holds the task 'patrol'; I use tasks/patrol.ig." when two files claim it."""
        held = self._library()
        chosen = held[0].get(name.lower())
        clashes = [c for c in held[1] if chosen is not None and c.endswith(f"; I use {chosen.path}")]
        return "".join(f" Note: {c}." for c in clashes)

    def _file_of(self, name: str) -> Path:
        """The file a save of `name` writes: the one using it reads (the file holding the name, if any)."""
        held = self._saved_names().get(name.lower())
        return held.path if held is not None else file_for(self.library, name)

    def _broken_task_names(self) -> list[str]:
        """The saved tasks whose files do not check: named when listing, never used."""
        saved = self._saved_names()
        return sorted(key for key, task in saved.items() if isinstance(check_task(task, self.world), str))

    def _task_problem(self, name: str) -> str | None:
        """Why the saved task `name` cannot be used, or None (also None when there is no such task)."""
        saved = self._saved_names().get(name.lower())
        checked = check_task(saved, self.world) if saved is not None else None
        return checked if isinstance(checked, str) else None

    def _mentioned_task(self, bare: str, saved: dict[str, SavedTask]) -> str | None:
        names = [n for n in sorted(saved, key=len, reverse=True) if re.search(r"\w", n)]
        if names:  # "greet and snap": a turn of nothing but saved names uses them, ordinary words or not
            one = r"(?:the\s+)?(?:" + "|".join(re.escape(n) for n in names) + r")"
            joined = rf"(?:\s*(?:,\s*)?(?:and then|then|and|,)\s*{one})+"
            if re.fullmatch(rf"(?:(?:do|run|then|and then)\s+)?(?:both\s+)?{one}{joined}", bare):
                return min(names, key=lambda n: bare.find(n) if bare.find(n) >= 0 else len(bare))
        for name in sorted(saved, key=len, reverse=True):
            if re.search(r"\w", name) and task_mention(bare, name, self._ordinary(name) is not None):
                return name
        return None

    def _ordinary(self, name: str) -> str | None:
        """Why `name` already means something here (a session word, an ordinary word, an instruction, a
        place), or None for a made-up name; remembered, as it is asked on every turn for every task."""
        key = name.lower()
        if key not in self.ordinary_names:
            self.ordinary_names[key] = self._meaning_of(key)
        return self.ordinary_names[key]

    def _meaning_of(self, name: str) -> str | None:
        if session_word(name):
            return "a word I answer to myself"
        words = re.findall(r"[\w']+", name)
        if words and all(w in _stop_words() for w in words):
            return "an ordinary word" if len(words) == 1 else "ordinary words"
        reading = _read(name, self.world)
        if _reads_as_steps(reading) and not any(h.kind in ("unknown_verb", "unread") for h in reading.holes):
            return "something I understand on its own"
        place = self._landmark_in(name) if self.world is not None else None
        if place is not None and strip(name).removeprefix("the ") == place.lower():
            return "the name of something here"
        return None

    def _save(self, name: str) -> Reply:
        shape, _, _, said_name, _ = read_shape(name)
        if shape == "save" and said_name:  # the answer to "What should I call it?" was "call it patrol"
            name = said_name
        name = tidy_name(clean_name(name))
        if not name:  # "save it": the next words are its name
            self.pending = Pending("What should I call it?", [], on_text=self._save)
            return Reply("What should I call it?")
        problem = name_problem(name) or (f"{name!r} is a word I answer to myself (\"undo\", \"go\", \"yes\" …), "
                                         "so it cannot also name a task" if session_word(name) else None)
        if problem is not None:
            self.pending = Pending("What should I call it?", [], on_text=self._save)
            return Reply(f"I can't call it {name[:MAX_NAME]!r}: {problem}. What should I call it?")
        if self.task.empty:
            return Reply("There is nothing to save yet.")
        hole = self.task.first_hole()
        if hole is not None:
            return Reply(f"I can't save it yet: {hole.question}")
        program = self.task.program_text()
        path = self._file_of(name)
        if self.replaying and not self.journal_saved:
            return self._not_saved(name, "the save did not reach the library when this session first ran")
        mine = self.written.get(path)
        try:
            before, raced = self._write(path, name, program)
        except OSError as err:
            return self._not_saved(name, cannot_write(path, err))
        replaced = self._replaced(path, before, mine, raced)
        meaning = self._ordinary(name)
        note = f" Note: {name!r} is also {meaning}: said alone or after \"do\" or \"then\" it now means your task; " \
               "inside other words it keeps its own meaning." if meaning is not None else ""
        written = self.written.get(path)
        restore = None if self.replaying else self._restorer(path, name, written, before)
        self._push(f"saved {name!r} and started a new task", restore=restore)
        steps = _count_steps(self.task.size)
        self.task = Task()
        note += self._clash_note(name)
        return Reply(f"Saved {name!r} ({steps}, {path}) and started a new task.{replaced}{note} "
                     f"Use it by name, for example: \"then do {name}\". What should I do first?",
                     saved=None if self.replaying else path)

    def _write(self, path: Path, name: str, program: str) -> tuple[str | None, bool]:
        """Save over what the file holds now: what that was, and whether another session wrote it meanwhile.

        Compare-and-swap, tried again while other sessions win the race; replaying writes nothing.
        """
        raced = False
        for _ in range(20):
            before = current_text(path)
            if self.replaying:
                return before, raced
            try:
                self.written[path] = write_task(path, name, program, before)
                return before, raced
            except Changed:
                raced = True
        raise OSError(errno.EBUSY, "other sessions keep changing it", str(path))

    def _replaced(self, path: Path, before: str | None, mine: str | None, raced: bool) -> str:
        """What the reply says about the task the save replaced (nothing for a new name)."""
        if before is None:
            return ""
        old = saved_task_of(path, before)
        old_program = parse_or_none(old.text)
        old_steps = _count_steps(sum(not isinstance(v.content, End) for v in old_program.vertices)) \
            if old_program is not None else "a task I cannot read"
        if raced:
            return f" It replaces {old.name!r} ({old_steps}), which another session saved just now; say \"undo\" " \
                   "to bring that version back."
        if mine is not None and mine != before:
            return f" It replaces {old.name!r} ({old_steps}), which another session had changed since I " \
                   "saved it; say \"undo\" to bring that version back."
        return f" It replaces the task {old.name!r} you had ({old_steps}); say \"undo\" to bring it back."

    def _not_saved(self, name: str, why: str) -> Reply:
        """A save that did not happen: said, and the task kept, so nothing is lost."""
        return Reply(f"I couldn't save {name!r}: {why}. The task is still here, nothing is lost; say "
                     f"\"call it {name}\" again once that is fixed, or go on teaching.")

    def _restorer(self, path: Path, name: str, now: str | None, then: str | None) -> Callable[[], str]:
        """How an undo puts the file back from `now` (what this session left there) to `then`, and what it says.

        Only while the file still holds `now`: a task another session saved since is theirs, and an undo
        here must not delete it or put an older one over it.
        """
        def restore() -> str:
            try:
                swap_task(path, now, then)
            except Changed:
                return (f" I left the library's {name!r} as it is: another session has saved or changed it since, "
                        "and undoing here would lose that.")
            except OSError as err:
                return f" I could not put the library's {name!r} back: {cannot_write(path, err)}."
            if then is None:
                self.written.pop(path, None)
            else:
                self.written[path] = then  # the file holds it because of this session now
            return ""
        return restore

    def _forget(self, name: str) -> Reply:
        """ "forget patrol": the saved task's file goes, and "undo" brings it back (if nobody saved one since)."""
        saved = self._saved_names().get(name.lower())
        if saved is None:
            return self._remind(f"I don't have a task called {name!r}, so there is nothing to forget.")
        said = f"forgot the task {saved.name!r}"
        if self.replaying:
            self._push(said)
            return self._remind(f"Forgot the task {saved.name!r}.")
        try:
            text = current_text(saved.path)
            swap_task(saved.path, text, None)
        except Changed:
            return self._remind(f"I didn't forget {saved.name!r}: another session changed it just now. Say it again "
                                "if you still mean it.")
        except OSError as err:
            return self._remind(f"I couldn't forget {saved.name!r}: {cannot_write(saved.path, err)}.")
        self.written.pop(saved.path, None)
        self._push(said, restore=self._restorer(saved.path, saved.name, None, text))
        return self._remind(f"Forgot the task {saved.name!r} ({saved.path} is gone); say \"undo\" to bring it back.")

    def _load(self, name: str) -> Program | None:
        """The saved task's program, checked (`check_task`); None when there is none or it is broken."""
        saved = self._saved_names().get(name.lower())
        checked = check_task(saved, self.world) if saved is not None else None
        return checked if isinstance(checked, Program) else None

    def _use(self, name: str, text: str) -> Reply:
        if not name:
            names = sorted(self._saved_names())
            return Reply(f"Which task? I know: {', '.join(names)}." if names else
                         "You have not saved any tasks yet. Teach me one and say: call this task NAME.")
        problem = self._task_problem(name)
        if problem is not None:
            return Reply(f"I can't use the task {name!r}, so I left it out: {problem}. "
                         f"Fix the file, or teach it again and call it {name}. " + self._next_question(""))
        program = self._load(name)
        if program is None:
            return Reply(f"I can't read the task {name!r} from the library.")
        bare = strip(text)
        if not self.task.open_end_reachable() and not self.task.empty:
            return Reply("The task never goes past its last step, so I can't add after it.")
        pieces = self._task_pieces(bare, name, program)
        used = [piece[0] for piece in pieces if isinstance(piece, tuple)]
        before = self.task.copy()
        added: list[int] = []
        for piece in pieces:
            if isinstance(piece, tuple):
                used_name, used_program, times = piece
                for _ in range(times):  # "do the lap three times": the task's steps, one copy after another
                    ids = self.task.graph.splice_at_end(self.task.end, inline_fragment(used_program))
                    for _old, new in ids.items():
                        self.task.origin[new] = used_name
                        self.task.turn_of[new] = self.turns
                    added += list(ids.values())
            elif piece:
                part = piece
                translation = _read(part, self.world)
                built = fragment_of(translation)
                if built is not None and _reads_as_steps(translation) and \
                        not any(h.kind == "unknown_verb" for h in translation.holes):
                    ids = self.task.graph.splice_at_end(self.task.end, built[0])
                    self.task.adopt(translation, ids, self.turns, part)
                    added += [ids[v.id] for v in built[1].vertices if v.id in ids]
        self.task.last = Taught(name, added, added[0] if added else self.task.end)
        self.task.finished = False
        try:
            o = self._numbers()
        except TooDeep as err:  # each part reads back, but the task's end is deep inside an if already
            self.task = before
            return Reply(f"I can't add {name!r} there: with it, {err}. " + self._next_question(""))
        where, steps = self._steps_line(added, o)
        names = list(dict.fromkeys(used))
        tasks = " ".join(f"Using your task {n!r}." for n in names)
        said = f"{tasks} Added {where}: {_end(steps)}{self._clash_note(name)}"
        self._commit(said, before)
        return Reply(self._next_question(said))

    def _task_pieces(self, bare: str, name: str, program: Program) -> list[str | tuple[str, Program, int]]:
        """The turn cut at the saved tasks it names: words to read as steps, and (task, program, times) to inline.

        "do the kitchen check and then the lab check" uses both; "do corner twice" uses one twice."""
        ordinary = self._ordinary(name) is not None
        m = task_mention(bare, name, ordinary) or re.search(rf"(?P<use>{re.escape(name)})", bare)
        if not m:
            return [(name, program, 1)]
        head, tail = bare[:m.start("use")], bare[m.end("use"):]
        count = TIMES.match(tail)
        times = 1
        if count:
            word = count.group("n") or count.group("n2")
            times = int(word) if word.isdecimal() else NUMBER_WORDS.get(word, 1)
            tail = tail[count.end():]
        times = max(1, min(times, MAX_TASK_TIMES))
        return [*self._other_tasks(head, name), (name, program, times), *self._other_tasks(tail, name)]

    def _other_tasks(self, words: str, but: str) -> list[str | tuple[str, Program, int]]:
        for other in sorted(self._saved_names(), key=len, reverse=True):
            if other.lower() == but.lower() or not re.search(rf"\b{re.escape(other.lower())}\b", words):
                continue
            program = self._load(other)
            if program is not None and self._task_problem(other) is None:
                return self._task_pieces(words, other, program)
        return [_content_words(words)]

    def _query(self, name: str) -> Reply:
        problem = self._task_problem(name)
        if problem is not None:
            return self._remind(f"I can't read the task {name!r} back: {problem}.")
        program = self._load(name)
        if program is None:
            return Reply(f"I don't have a task called {name!r}. " + self._abilities())
        graph = Graph.of(program)
        ends = [v.id for v in program.vertices if isinstance(v.content, End)]
        text = wording.read_back(outline(graph, ends[0] if len(ends) == 1 else None), lambda v: None,
                                 lambda v: False)
        return self._remind(f"{name!r} is:\n{text}\n")

