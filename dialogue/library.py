"""Saved tasks: saving closes the task and starts a new one; a saved name is found inside any instruction.

A used task is inlined: its graph is copied into the task being taught, each of its `end`s going on
with the rest.  That keeps the language (and its proofs) unchanged and every saved `.ig` runnable
on its own; the price is that editing a saved task later does not change tasks that used it.
A replayed journal (`--resume`) reads the turns again but never writes the library.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

from interpreter.ast import End, Program
from interpreter.outline import outline
from interpreter.syntax import parse

from . import wording
from .task import Task, Taught, fragment_of, inline_fragment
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


class Library(Teaching):
    """Saved tasks: saving closes the task and starts a new one; a saved name is found inside any instruction."""

    def saved_tasks(self) -> dict[str, str]:
        if not self.library.exists():
            return {}
        return {self._name_of(p): p.read_text(encoding="utf-8") for p in sorted(self.library.glob("*.ig"))}

    # -- saved tasks --------------------------------------------------------------------------------
    def _task_file(self, name: str) -> Path:
        slug = re.sub(r"[^a-z0-9]+", "_", name.lower()).strip("_") or "task"
        return self.library / f"{slug}.ig"

    def _name_of(self, path: Path) -> str:
        meta = path.with_suffix(".json")
        if meta.exists():
            try:
                return str(json.loads(meta.read_text(encoding="utf-8"))["name"])
            except (ValueError, KeyError):
                pass
        return path.stem.replace("_", " ")

    def _saved_names(self) -> dict[str, Path]:
        if not self.library.exists():
            return {}
        return {self._name_of(p).lower(): p for p in self.library.glob("*.ig")}

    def _mentioned_task(self, bare: str, saved: dict[str, Path]) -> str | None:
        for name in sorted(saved, key=len, reverse=True):
            if re.search(r"(?:^|\b)(?:the )?" + re.escape(name) + r"(?:\b|$)", bare):
                return name
        return None

    def _save(self, name: str) -> Reply:
        name = clean_name(name)
        if not name:  # "save it": the next words are its name
            self.pending = Pending("What should I call it?", [], on_text=self._save)
            return Reply("What should I call it?")
        if self.task.empty:
            return Reply("There is nothing to save yet.")
        hole = self.task.first_hole()
        if hole is not None:
            return Reply(f"I can't save it yet: {hole.question}")
        program = self.task.program_text()
        path = self._task_file(name)
        steps = _count_steps(self.task.size)
        if not self.replaying:
            self.library.mkdir(parents=True, exist_ok=True)
            path.write_text(program, encoding="utf-8")
            path.with_suffix(".json").write_text(json.dumps({"name": name}), encoding="utf-8")
        note = ""
        ordinary = _read(name, self.world)
        if ordinary.partial is not None and ordinary.status != "not_understood":
            note = f" Note: {name!r} is also something I understand on its own; in a task it will now mean yours."
        self._push(f"saved {name!r} and started a new task")
        self.task = Task()
        return Reply(f"Saved {name!r} ({steps}, {path}) and started a new task.{note} "
                     f"Use it by name, for example: \"then do {name}\". What should I do first?")

    def _load(self, name: str) -> Program | None:
        path = self._saved_names().get(name.lower())
        if path is None:
            return None
        try:
            return parse(path.read_text(encoding="utf-8"))
        except Exception:
            return None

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

