"""Saved tasks: saving closes the task and starts a new one; a saved name is found inside any instruction.

A used task is inlined: its graph is copied into the task being taught, each of its `end`s going on
with the rest.  That keeps the language (and its proofs) unchanged and every saved `.ig` runnable
on its own; the price is that editing a saved task later does not change tasks that used it.
A replayed journal (`--resume`) reads the turns again but never writes the library.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from pathlib import Path

from interpreter.ast import End, Program
from interpreter.outline import outline
from interpreter.syntax import parse

from . import wording
from .task import Task, Taught, fragment_of, inline_fragment
from .task_files import (
    MAX_NAME,
    SavedTask,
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


def _restorer(path: Path, old: SavedTask | None) -> Callable[[], None]:
    """How an undo puts the library back as it was before this save."""
    return lambda: remove_or_restore(path, old.text if old else None, old.name if old else "")


class Library(Teaching):
    """Saved tasks: saving closes the task and starts a new one; a saved name is found inside any instruction."""

    def saved_tasks(self) -> dict[str, str]:
        tasks, _problems = read_library(self.library)
        return {t.name: t.text for t in tasks}

    # -- saved tasks --------------------------------------------------------------------------------
    def _saved_names(self) -> dict[str, SavedTask]:
        tasks, _problems = read_library(self.library)
        return {t.name.lower(): t for t in tasks}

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
        path = file_for(self.library, name)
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
        return Reply(f"Saved {name!r} ({steps}, {path}) and started a new task.{replaced}{note} "
                     f"Use it by name, for example: \"then do {name}\". What should I do first?")

    def _load(self, name: str) -> Program | None:
        saved = self._saved_names().get(name.lower())
        return parse_or_none(saved.text) if saved is not None else None

    def _use(self, name: str, text: str) -> Reply:
        if not name:
            names = sorted(self._saved_names())
            return Reply(f"Which task? I know: {', '.join(names)}." if names else
                         "You have not saved any tasks yet. Teach me one and say: call this task NAME.")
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
        o = self._numbers()
        where, steps = self._steps_line(added, o)
        said = f"Using your task {name!r}. Added {where}: {_end(steps)}"
        self._commit(said, before)
        return Reply(self._next_question(said))

    def _query(self, name: str) -> Reply:
        program = self._load(name)
        if program is None:
            return Reply(f"I don't have a task called {name!r}. " + self._abilities())
        from interpreter.edit import Graph

        graph = Graph.of(program)
        ends = [v.id for v in program.vertices if isinstance(v.content, End)]
        text = wording.read_back(outline(graph, ends[0] if len(ends) == 1 else None), lambda v: None,
                                 lambda v: False)
        return self._remind(f"{name!r} is:\n{text}\n")

