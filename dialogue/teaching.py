"""What every part of the teaching chat shares: the reply, the robot's own questions, and saying back.

`Teaching` holds the session's state (the task, the undo history, the question the robot asked)
and the ways a change is said back ("Added step 3: turn 90° right.").  The parts of the chat
(`answers`, `corrections`, `step_edits`, `library`, `policy`) are mixins over it; `session.Session`
puts them together.  Cross-part calls are declared here, so each part reads on its own.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from graphbuilder.assemble import ABILITIES
from graphbuilder.translate import Translation, read_turn
from interpreter.ast import Do, DoUntil, End, GoTo, If, Program, as_float
from interpreter.outline import Outline, outline

from . import wording
from .references import read_reference, resolve, words_of
from .task import Open, Task, Taught
from .task_files import SavedTask
from .understand import (
    Edit,
    Reading,
    strip,
)


@dataclass
class Reply:
    text: str
    program: str | None = None
    run: dict[str, Any] | None = None
    saved: Path | None = None  # the task file this turn wrote: journalled, so a resume knows the save happened


@dataclass
class Option:
    """One way to take an unclear turn, offered back to the teacher."""

    label: str  # "step 2 (take a photo)", "undo the last change"
    keywords: set[str]
    number: int | None
    act: Callable[[], Reply]


@dataclass
class Pending:
    """A question the robot asked that is not a hole of the task: which step, or which act."""

    question: str
    options: list[Option]
    on_yes: Callable[[], Reply] | None = None  # a yes/no question
    on_text: Callable[[str], Reply | None] | None = None  # a question whose answer is the words themselves (a name)


UNDO_DEPTH = 500
"""How many changes "undo" can take back, one after another."""


@dataclass
class _Change:
    before: Task
    said: str  # how it was said back, for "Undone: …"
    restore: Callable[[], str] | None = None  # what else an undo puts back (the library), and what it says of it


StopHandler = Callable[[int, str], "tuple[str, int] | None"]


Runner = Callable[[str, StopHandler], dict[str, Any]]


WHAT_NEXT = "What should I do next?"


META = {"undo", "restart", "finish", "run", "readback", "show", "save", "help", "query_task", "use_task"}


RUN = {"go", "run", "run it", "do it", "try it", "start", "execute"}


MAX_TURN = 2000  # characters in one turn: a paste longer than this is not something said


def _bind(f: Callable[[Edit, int], Reply], edit: Edit, vertex: int) -> Callable[[], Reply]:
    return lambda: f(edit, vertex)


def _read(words: str, world: Any) -> Translation:
    return read_turn(words, world, whole_task=False)[0]


def _graph_of(translation: Translation) -> Any:
    from interpreter.edit import Graph

    assert translation.partial is not None
    return Graph.of(translation.partial)


def _summary_of(translation: Translation) -> str:
    """A translation's steps on one line, before they are part of the task ("move forward 4 m; take a photo")."""
    assert translation.partial is not None
    exit_vertex = next((h.vertex for h in translation.holes if h.kind == "next_step"), None)
    o = outline(_graph_of(translation), exit_vertex)
    return wording.summary(o.items, o.numbers, lambda v: None)


def _calls(content: Any) -> list[Any]:
    out = []
    for name in ("action", "until", "condition"):
        call = getattr(content, name, None)
        if call is not None:
            out.append(call)
    return out


def _reads_as_steps(translation: Translation) -> bool:
    """The builder read steps it can do (not only verbs it can't, not only "stop")."""
    if translation.partial is None or translation.status == "not_understood":
        return False
    unable = {h.vertex for h in translation.holes if h.kind == "unknown_verb"}
    real = [v for v in translation.partial.vertices if not isinstance(v.content, End) and v.id not in unable]
    return bool(real) or _only_stop(translation)


def _only_stop(translation: Translation) -> bool:
    """ "done", "then stop": a turn that is nothing but the task's end."""
    p = translation.partial
    return p is not None and all(isinstance(v.content, End) for v in p.vertices) and \
        not any(h.kind == "next_step" for h in translation.holes)


def _kinds(contents: Any) -> list[str]:
    """The kinds of step (Move, Say, if …) in order, to tell a changed value from a changed step."""
    out = []
    for c in contents:
        if isinstance(c, Do | DoUntil) and c.action.name == "Move":
            out.append("turn" if _is_turn(Do(action=c.action, then=0)) else "move")
        elif isinstance(c, Do | DoUntil):
            out.append(c.action.name)
        elif isinstance(c, If):
            out.append("if")
    return out


def _is_turn(content: Do) -> bool:
    a = content.action.args
    return content.action.name == "Move" and len(a) == 5 and a[2] != 0 and a[0] == 0 and a[1] == 0


def _flip(content: Any) -> str | None:
    """The opposite direction of a turn or a move, in words."""
    if not isinstance(content, Do | DoUntil) or content.action.name != "Move":
        return None
    dx, dy, dtheta = (as_float(x) for x in content.action.args[:3])
    if dtheta:
        return "right" if dtheta > 0 else "left"
    if dy:
        return "right" if dy > 0 else "left"
    if dx:
        return "backwards" if dx > 0 else "forward"
    return None


VERBISH = re.compile(r"\b(?:go|move|drive|turn|rotate|spin|take|snap|photograph|say|tell|announce|wait|pause|face|"
                     r"head|back|reverse|come|return|navigate|stop|look|shout|greet|ask|hold|stay|walk|roll|"
                     r"travel|proceed|continue|keep|get|grab|shoot|capture|sit|rest|point|pivot|veer|advance|"
                     r"do|if|when|until|while|repeat|speak|yell|creep|inch|scoot|swing|hang|hook|make)\b")


def _has_verb(words: str) -> bool:
    return bool(VERBISH.search(words.lower()))


def _words_for_rereading(text: str) -> str:
    return re.sub(r"^(?:and then|then|and|next|after that)\s+", "", text.strip(), flags=re.IGNORECASE)


def _diff(verb: str, old: list[tuple[int, str]], new: list[tuple[int, str]]) -> str:
    """ "Changed step 2: move forward 0.91 m → move forward 1.22 m." — only the steps that differ."""
    i = 0
    while i < min(len(old), len(new)) and old[i][1] == new[i][1]:
        i += 1
    j = 0
    while j < min(len(old), len(new)) - i and old[-1 - j][1] == new[-1 - j][1]:
        j += 1
    o = old[i:len(old) - j] or old
    n = new[i:len(new) - j] or new
    number = (n[0][0] if n else 0) or (o[0][0] if o else 0)
    return f"{verb} step {number}: {'; '.join(s for _, s in o)} → {'; '.join(s for _, s in n)}."


def _tidy(x: float) -> float:
    return 0.0 if x == 0 else x


def _end(text: str) -> str:
    """A sentence's end: a full stop unless it already ends with a question ("— how far?")."""
    return text if text.endswith(("?", ".", "!")) else text + "."


def _count_steps(n: int) -> str:
    return f"{n} step" + ("s" if n != 1 else "")



def _lower(text: str) -> str:
    return text[:1].lower() + text[1:]


class Teaching:
    """The state the parts of the chat share, and how a change is said back."""

    world: Any
    library: Path
    runner: Runner | None
    replaying: bool
    journal_saved: bool
    written: dict[Path, str]
    ordinary_names: dict[str, str | None]
    task: Task
    history: list[_Change]
    pending: Pending | None
    turns: int

    # -- what the other parts provide (see their modules) -----------------------------------------
    def _understand(self, text: str, translation: Translation, scores: dict[str, float]) -> Reading:
        raise NotImplementedError

    def _answer(self, text: str, translation: Translation, reading: Reading) -> Reply:
        raise NotImplementedError

    def _else_nothing(self, hole: Open, finish: bool = False) -> Reply:
        raise NotImplementedError

    def _correct(self, payload: str, text: str) -> Reply:
        raise NotImplementedError

    def _set_value(self, vertices: list[int], payload: str, verb: str = "Changed") -> Reply | None:
        raise NotImplementedError

    def _flip_direction(self, last: Taught, payload: str) -> Reply | None:
        raise NotImplementedError

    def _corrected_words(self, last: Taught, payload: str) -> str | None:
        raise NotImplementedError

    def _replace_taught(self, last: Taught, new_words: str, translation: Translation, verb: str = "Changed") -> Reply:
        raise NotImplementedError

    def _edit(self, edit: Edit | None, verb: str = "") -> Reply:
        raise NotImplementedError

    def _delete_vertex(self, vertex: int, o: Outline) -> Reply:
        raise NotImplementedError

    def _replace_vertex(self, vertex: int, words: str, translation: Translation, verb: str) -> Reply:
        raise NotImplementedError

    def _saved_names(self) -> dict[str, SavedTask]:
        raise NotImplementedError

    def _mentioned_task(self, bare: str, saved: dict[str, SavedTask]) -> str | None:
        raise NotImplementedError

    def _save(self, name: str) -> Reply:
        raise NotImplementedError

    def _forget(self, name: str) -> Reply:
        raise NotImplementedError

    def _load(self, name: str) -> Program | None:
        raise NotImplementedError

    def _broken_task_names(self) -> list[str]:
        raise NotImplementedError

    def _use(self, name: str, text: str) -> Reply:
        raise NotImplementedError

    def _query(self, name: str) -> Reply:
        raise NotImplementedError

    def _ask_which_act(self, reading: Reading, text: str, translation: Translation) -> Reply:
        raise NotImplementedError

    def _instruction(self, text: str, translation: Translation, *, said_prefix: str = "") -> Reply:
        raise NotImplementedError

    def _restart(self, text: str) -> Reply:
        raise NotImplementedError

    def _not_instruction(self, text: str, translation: Translation) -> Reply:
        raise NotImplementedError

    # -- saying back ----------------------------------------------------------------------------------
    # -- changes and how they are said back --------------------------------------------------
    def _push(self, said: str, restore: Callable[[], str] | None = None) -> None:
        self._remember(_Change(self.task.copy(), said, restore))

    def _commit(self, said: str, before: Task) -> None:
        self._remember(_Change(before, said))

    def _remember(self, change: _Change) -> None:
        """One change for "undo"; only the last `UNDO_DEPTH` are kept, since each holds the task as it was
        (10,000 turns kept whole took 5.7 GB)."""
        self.history.append(change)
        if len(self.history) > UNDO_DEPTH:
            del self.history[:len(self.history) - UNDO_DEPTH]

    def _next_question(self, said: str) -> str:
        hole = self.task.first_hole()
        if hole is not None:
            return f"{said} {hole.question}".strip()
        if self.task.finished:
            return f"{said} The task is complete; say \"go\" to try it, or tell me more.".strip()
        if self.task.empty:
            return f"{said} What should I do first?".strip()
        if not self.task.open_end_reachable():
            return f"{said} The task never goes past its last step, so it is complete; say \"go\" to try it.".strip()
        return f"{said} {WHAT_NEXT}".strip()

    def _remind(self, said: str) -> Reply:
        return Reply(self._next_question(said))

    def _numbers(self) -> Outline:
        return self.task.outline()

    def _describe(self, vertex: int, numbers: dict[int, int] | None = None) -> str:
        c = self.task.graph.vertices.get(vertex)
        if isinstance(c, GoTo):
            return f"go back to step {(numbers or self._numbers().numbers).get(c.target, '?')}"
        if isinstance(c, If) and self.task.graph.loops_back(vertex):
            o = self._numbers()
            item = next((i for i in o.steps() if i.vertex == vertex), None)
            if item is not None:
                return wording.item_line(item, o.numbers, self.task.missing)
        return wording.content(c, self.task.missing(vertex))

    def _number_of(self, vertex: int) -> int:
        """A step's number: from the read-back if it is current, else from the numbers just given to new steps,
        else the task is read back for it."""
        hint = self.task.hint
        if self.task.outline_is_current() or hint is None or hint[0] != self.task.graph.stamp or \
                vertex not in hint[1]:
            return self._numbers().numbers.get(vertex, 0)
        return hint[1][vertex]

    def _numbered_from(self, entry: int, first: int) -> Outline:
        """The steps from `entry` on, numbered from `first`: steps that took the place of the step numbered
        `first` have the numbers the read-back would give them (what follows them is read too, so it is
        only cheap near the end of the task, where most changes are)."""
        local = outline(self.task.graph, self.task.end, start=entry, offset=first - 1)
        if any(i.kind == "jump" for i in local.steps()) or self.task.graph.loops_back(entry):
            return self._numbers()
        self.task.hint = (self.task.graph.stamp, dict(local.numbers))
        return local

    def _numbers_from(self, entry: int, before: int) -> Outline:
        """The steps just added at the end, numbered on from the `before` steps there were: the end of the
        task is the end of its read-back, so this is the numbering the whole read-back would give them.
        A jump back to an earlier step needs that step's number: then the whole task is read."""
        local = self._numbered_from(entry, before + 1)
        self.task.carry_ends_last(local.ends_last)
        return local

    def _steps_line(self, vertices: list[int], o: Outline) -> tuple[str, str]:
        """ "step 3" / "steps 3-5" and the steps in words, for vertices just added."""
        numbers = sorted(o.numbers[v] for v in vertices if v in o.numbers)
        if not numbers:
            return "", ""
        items = [i for i in o.steps() if i.vertex in set(vertices)]
        top = [i for i in items if not any(i in (p.then + p.orelse) for p in items)]
        text = wording.summary(top, o.numbers, self.task.missing)
        where = f"step {numbers[0]}" if len(numbers) == 1 else f"steps {numbers[0]}-{numbers[-1]}"
        return where, text

    def _unreachable(self, vertices: list[int]) -> str | None:
        """ "I can't get to the storeroom: it is locked …" when a new step goes where the robot cannot."""
        if self.world is None or not hasattr(self.world, "wall_pieces"):
            return None
        from sim.planner import PlanError, why_unreachable

        for v in vertices:
            for call in _calls(self.task.graph.vertices.get(v)):
                if call.name != "Navigate" or not call.args:
                    continue
                try:
                    why = why_unreachable(self.world, str(call.args[0]))
                except PlanError as err:
                    why = str(err)
                if why:
                    item = self.world.find(str(call.args[0]))
                    name = item.name if item is not None else str(call.args[0])
                    return f"I can't get to the {name}: {why}."
        return None

    def _said_added(self, added: list[int], before: Task, prefix: str = "", when: str = "",
                    cannot: str = "", entry: int | None = None) -> Reply:
        blocked = self._unreachable(added)
        if blocked is not None:  # taught as said, and said at once that it cannot be done as it stands
            cannot = f"{cannot} But {blocked} A run would stop there."
        o = self._numbers() if entry is None else self._numbers_from(entry, before.size)
        where, steps = self._steps_line(added, o)
        said = f"{prefix}Added {where}{when}: {_end(steps)}" if where else f"{prefix}Nothing to add."
        self._commit(f"added {where}{when} ({steps.rstrip('?.')})", before)
        return Reply(self._next_question(said + cannot))

    def _set_content(self, vertex: int, change: Callable[[Any], Any], hole: Open | None = None,
                     verb: str = "Step {n} is now") -> Reply:
        """A step changed in place (its words, its value), said back."""
        n = self._number_of(vertex)
        old = self._describe(vertex)
        before = self.task.copy()
        hint = self.task.hint
        self.task.graph.vertices[vertex] = change(self.task.graph.vertices[vertex])
        if hint is not None and hint[0] == before.graph.stamp:  # the same steps, the same numbers
            self.task.hint = (self.task.graph.stamp, hint[1])
        if hole is not None:
            self.task.holes = [h for h in self.task.holes if h is not hole]
        new = self._describe(vertex)
        said = f"{verb.format(n=n)}: {new}." if verb.startswith("Step") else f"{verb} step {n}: {old} → {new}."
        self._commit(said, before)
        return Reply(self._next_question(said))

    def _short_plan(self, o: Outline) -> str:
        steps = [i for i in o.steps() if i.number]
        shown = steps[:12]
        text = "; ".join(f"{i.number}. {wording.item_line(i, o.numbers, self.task.missing)}" for i in shown)
        return f"The steps are: {text}{' …' if len(steps) > len(shown) else ''}."

    # -- reading back ----------------------------------------------------------------------------
    def _plan(self) -> str:
        if self.task.empty:
            return "There is no plan yet. What should I do first?"
        return wording.read_back(self._numbers(), self.task.missing, self.task.else_open)

    def _plan_line(self) -> str:
        if self.task.empty:
            return ""
        o = self._numbers()
        return f"So far: {wording.summary(o.items, o.numbers, self.task.missing)}."

    def _abilities(self) -> str:
        names = sorted(self._saved_names())
        broken = self._broken_task_names()
        tasks = [n for n in names if n not in broken]
        known = f" Tasks you taught me: {', '.join(tasks)}." if tasks else " You have not saved any tasks yet."
        if broken:  # named, so that the teacher can ask what is wrong with each file
            known += f" Saved tasks I can't use (ask \"what is NAME\" to hear why): {', '.join(broken)}."
        return (ABILITIES + known + " You can also say: undo, delete/change/insert a step, what's the plan, "
                "show me the program, call this task NAME, that's all, go.")

    def _specific(self) -> frozenset[str]:
        """The words that name things in this world: a reference using one must find it."""
        if self.world is None:
            return frozenset()
        names = [lm.name for lm in self.world.landmarks] + [d.name for d in getattr(self.world, "doorways", [])]
        return frozenset(w for n in names for w in words_of(n) if w not in ("door",)) | frozenset(
            w for n in names for w in words_of(n))

    def _last_step(self) -> int | None:
        steps = self._numbers().steps()
        return steps[-1].vertex if steps else None

    def _landmark_in(self, text: str) -> str | None:
        if self.world is None:
            words = strip(text).removeprefix("the ")
            return words or None
        t = " " + " ".join(words_of(text)) + " "
        best: tuple[int, str] | None = None
        for lm in list(self.world.landmarks) + list(getattr(self.world, "doorways", [])):
            names = [lm.name, *getattr(lm, "aliases", [])]
            for n in names:
                at = t.rfind(" " + n.lower() + " ")
                if at >= 0 and (best is None or at > best[0]):
                    best = (at, lm.name)
        return best[1] if best else None

    def _names_steps(self, phrase: str, o: Outline) -> bool:
        ref = read_reference(phrase)
        if ref.empty:
            return False
        steps = [(i.number, i.content) for i in o.steps() if i.number]
        numbers = resolve(ref, steps, self._specific())
        return bool(numbers) and all(n in {m for m, _ in steps} for n in numbers)

