"""Saved tasks: saving closes the task and starts a new one; a saved name is found inside any instruction.

A used task is inlined: its graph is copied into the task being taught, each of its `end`s going on
with the rest.  That keeps the language (and its proofs) unchanged and every saved `.ig` runnable
on its own; the price is that editing a saved task later does not change tasks that used it.
A replayed journal (`--resume`) reads the turns again but never writes the library.
"""

from __future__ import annotations

import hashlib
import re
from collections.abc import Callable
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
    SavedTask,
    by_name,
    file_for,
    name_problem,
    read_library,
    read_task,
    remove_or_restore,
    tidy_name,
    write_task,
)
from .teaching import Pending, Reply, Teaching, _count_steps, _end, _has_verb, _read, _reads_as_steps
from .understand import (
    clean_name,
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


def _restorer(path: Path, old: SavedTask | None) -> Callable[[], None]:
    """How an undo puts the library back as it was before this save."""
    return lambda: remove_or_restore(path, old.text if old else None, old.name if old else "")


class Library(Teaching):
    """Saved tasks: saving closes the task and starts a new one; a saved name is found inside any instruction."""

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
        for name in sorted(saved, key=len, reverse=True):
            if re.search(r"\w", name) and re.search(r"(?:^|\b)(?:the )?" + re.escape(name) + r"(?:\b|$)", bare):
                return name
        return None

    def _save(self, name: str) -> Reply:
        name = tidy_name(clean_name(name))
        if not name:  # "save it": the next words are its name
            self.pending = Pending("What should I call it?", [], on_text=self._save)
            return Reply("What should I call it?")
        problem = name_problem(name)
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
        steps = _count_steps(self.task.size)
        old = read_task(path) if path.is_file() else None
        replaced = ""
        if old is not None:
            mine = self.written.get(path)
            old_program = parse_or_none(old.text)
            old_steps = _count_steps(sum(not isinstance(v.content, End) for v in old_program.vertices)) \
                if old_program is not None else "a task I cannot read"
            if mine is not None and mine != old.text:
                replaced = f" It replaces {old.name!r} ({old_steps}), which another session had changed since I " \
                           "saved it; say \"undo\" to bring that version back."
            else:
                replaced = f" It replaces the task {old.name!r} you had ({old_steps}); say \"undo\" to bring it back."
        if not self.replaying:
            write_task(path, name, program)
            self.written[path] = program
        note = ""
        ordinary = _read(name, self.world)
        if ordinary.partial is not None and ordinary.status != "not_understood":
            note = f" Note: {name!r} is also something I understand on its own; in a task it will now mean yours."
        restore = None if self.replaying else _restorer(path, old)
        self._push(f"saved {name!r} and started a new task", restore=restore)
        self.task = Task()
        note += self._clash_note(name)
        return Reply(f"Saved {name!r} ({steps}, {path}) and started a new task.{replaced}{note} "
                     f"Use it by name, for example: \"then do {name}\". What should I do first?")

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
        m = re.search(r"(?:\bthe )?" + re.escape(name), bare)
        head, tail = (bare[:m.start()], bare[m.end():]) if m else ("", "")
        before_words = _content_words(head)
        after_words = _content_words(tail)
        if not self.task.open_end_reachable() and not self.task.empty:
            return Reply("The task never goes past its last step, so I can't add after it.")
        before = self.task.copy()
        added: list[int] = []
        for part in (before_words, None, after_words):
            if part is None:
                ids = self.task.graph.splice_at_end(self.task.end, inline_fragment(program))
                for _old, new in ids.items():
                    self.task.origin[new] = name
                    self.task.turn_of[new] = self.turns
                added += list(ids.values())
            elif part:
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
        said = f"Using your task {name!r}. Added {where}: {_end(steps)}{self._clash_note(name)}"
        self._commit(said, before)
        return Reply(self._next_question(said))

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

