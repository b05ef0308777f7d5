"""Steps into an instruction graph, and the holes where the teacher left something out.

The graph is built back to front, so every vertex knows where it goes next
when it is made: the task's `end` first, then each step pointing at the one
after it.  Branches rejoin at the next step; a `while` is an If whose body
leads back to it; repeats are unrolled copies (the language has no counters);
"go back to step K" is a goto resolved once every step has its first vertex.
Finally the vertices are renumbered 1..n depth-first, as `igl fmt --canonical`
does, so that equal tasks give equal programs.
"""

from __future__ import annotations

import copy
import re
from dataclasses import dataclass, field
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict

from interpreter.ast import Call, Do, DoUntil, End, GoTo, If, Program, Vertex
from interpreter.printer import relabel, renumbering

from .frames import Action, Condition, Reading, Step
from .lexicon import lexicon

ABILITIES = "I can move, turn, face a direction, go to a place, say something, take a picture and wait."
CARRY_INSTEAD = ("I can go there and ask someone for it, look whether it is there and tell you, or take a "
                 "picture of it.")


def _to_listener(words: str) -> str:
    """The teacher's words said back by the robot: "bring me my coat" → "bring you your coat"."""
    swaps = {"me": "you", "my": "your", "mine": "yours", "myself": "yourself", "us": "you", "our": "your"}
    return re.sub(r"\b(me|my|mine|myself|us|our)\b", lambda m: swaps[m.group(1).lower()], words, flags=re.IGNORECASE)

HoleKind = Literal["missing_parameter", "missing_else", "next_step", "unknown_landmark", "unknown_verb",
                   "ambiguous_step", "bad_step", "unread"]
Expects = Literal["distance_or_condition", "distance", "direction", "heading", "landmark", "instruction", "text",
                  "duration", "step", "steps"]
PRIORITY = {"unknown_verb": 0, "unknown_landmark": 1, "bad_step": 2, "ambiguous_step": 2, "unread": 2,
            "missing_parameter": 3,
            "missing_else": 4, "next_step": 5}


class Hole(BaseModel):
    """Something the builder needs from the teacher, at a vertex of the partial graph."""

    model_config = ConfigDict(frozen=True)

    vertex: int
    kind: HoleKind
    question: str
    expects: Expects
    parameter: str | None = None
    choices: tuple[str, ...] = ()


@dataclass
class _Vertex:
    kind: str
    call: Call | None = None
    cond: Call | None = None
    then: Any = None  # a label, or ("step", index) until resolved
    orelse: Any = None


@dataclass
class Assembly:
    program: Program
    holes: list[Hole]
    assumptions: list[str]
    step_entries: list[int] = field(default_factory=list)  # first vertex of each step, after renumbering
    sources: dict[int, str] = field(default_factory=dict)  # vertex id -> the words (normalised) it came from
    gotos: dict[int, int | str | None] = field(default_factory=dict)  # goto vertex -> the step it was told to go to


class _Builder:
    def __init__(self, world: Any, whole_task: bool = True) -> None:
        self.world = world
        self.whole_task = whole_task
        self.vertices: dict[int, _Vertex] = {}
        self.holes: list[tuple[int, Hole]] = []
        self.assumptions: list[str] = []
        self.entries: list[int] = []
        self.end = 0
        self.sources: dict[int, str] = {}

    def new(self, vertex: _Vertex) -> int:
        label = len(self.vertices) + 1
        self.vertices[label] = vertex
        return label

    def hole(self, label: int, kind: HoleKind, question: str, expects: Expects, parameter: str | None = None,
             choices: tuple[str, ...] = ()) -> None:
        self.holes.append((label, Hole(vertex=label, kind=kind, question=question, expects=expects,
                                       parameter=parameter, choices=choices)))

    # -- steps -----------------------------------------------------------------------------
    def block(self, steps: list[Step], after: Any, top: bool = False) -> Any:
        """The entry of `steps` run in order, then `after`."""
        entry = after
        for index in range(len(steps) - 1, -1, -1):
            entry = self.step(steps[index], entry)
            if top:
                self.entries[index] = entry
        return entry

    def step(self, step: Step, after: Any) -> Any:
        if step.kind == "actions":
            entry = after
            for action in reversed(step.actions):
                entry = self.action(action, entry)
            return entry
        if step.kind == "end":
            return self.new(_Vertex("end"))  # "stop" where it is said; the task's own end may go unused
        if step.kind == "goto":
            return self.new(_Vertex("goto", then=("goto", step.target, step.words)))
        if step.kind == "if":
            assert step.condition is not None
            then_entry = self.block(step.then, after)
            else_entry = self.block(step.orelse, after) if step.orelse is not None else after
            if step.orelse is None and self.whole_task:
                self.assumptions.append(f"if not {self._phrase(step.condition)}: go on with the next step")
            if step.condition.negated:
                then_entry, else_entry = else_entry, then_entry
            label = self.new(_Vertex("if", cond=self.condition(step.condition), then=then_entry,
                                     orelse=else_entry))
            self._check_condition(label, step.condition)
            if step.orelse is None and not self.whole_task:  # in a dialogue, the agent asks
                # the else edge is taken when the condition as said does not hold: for "if you don't
                # see X" that is when it is seen
                question = f"What should I do if {self._phrase(step.condition, holds=step.condition.negated)}?"
                self.hole(label, "missing_else", question, "steps", parameter="else")
            return label
        if step.kind == "while":
            assert step.condition is not None
            label = self.new(_Vertex("if", cond=self.condition(step.condition)))
            if not step.then:  # "as long as the crate is there": a loop with nothing in it would only spin
                self.hole(label, "missing_parameter", f"What should I keep doing while "
                          f"{self._phrase(step.condition, holds=not step.condition.negated)}?", "steps",
                          parameter="body")
            body = self.block(step.then, label)
            loop, leave = (body, after) if not step.condition.negated else (after, body)
            self.vertices[label].then, self.vertices[label].orelse = loop, leave
            self._check_condition(label, step.condition)
            return label
        raise AssertionError(step.kind)  # repeats are unrolled before building

    def action(self, action: Action, after: Any) -> int:
        call = self.call(action)
        if action.until is not None:
            label = self.new(_Vertex("do_until", call=call, cond=self.condition(action.until), then=after))
            self._check_condition(label, action.until)
        else:
            label = self.new(_Vertex("do", call=call, then=after))
        self.sources[label] = action.words
        self._action_holes(label, action)
        return label

    def call(self, a: Action) -> Call:
        if a.kind == "move":
            return Call(name="Move", args=(a.dx, a.dy, 0.0, a.v, a.w))
        if a.kind == "turn":
            return Call(name="Move", args=(0.0, 0.0, a.dtheta or 1.5708, a.v, a.w))
        if a.kind == "face":
            return Call(name="Face", args=(a.heading if a.heading is not None else 0.0,))
        if a.kind == "photo":
            return Call(name="Photo")
        if a.kind == "navigate":
            return Call(name="Navigate", args=(a.landmark or a.mention.lower(),))
        if a.kind == "look_at":
            return Call(name="LookAt", args=(a.landmark or a.mention.lower(),))
        if a.kind == "say":
            return Call(name="Say", args=(a.text,))
        if a.kind == "wait":
            return Call(name="Wait", args=(a.seconds or 1.0,))
        return Call(name="Wait", args=(0.0,))  # "unable": a placeholder the hole replaces

    def condition(self, c: Condition) -> Call:
        if c.kind == "visible":
            return Call(name="Visible", args=(c.landmark or c.mention.lower(),))
        if c.kind == "stop":
            return Call(name="Stop", args=(c.distance, c.landmark or c.mention.lower()))
        if c.kind == "obstacle":  # "until you're a foot from the wall": that far; else half a metre
            return Call(name="Obstacle", args=(c.distance if c.distance else 0.5,))
        if c.kind == "told":
            return Call(name="Told", args=(c.text,))
        return Call(name="Asked", args=(c.text,))

    def _phrase(self, c: Condition, holds: bool = True) -> str:
        """The condition in the agent's words, holding or not: "I see the shovel" / "I don't see the shovel"."""
        name = c.landmark or c.mention
        if c.kind == "visible":
            verb = "see" if holds else "don't see"
            return f"I {verb} the {name}"
        if c.kind == "stop":
            return f"I am {'' if holds else 'not '}at the {name}"
        if c.kind == "obstacle":
            return "something is in the way" if holds else "nothing is in the way"
        if c.kind == "told":
            verb = "say" if holds else "don't say"
            return f"you {verb} {c.text}"
        return f"the answer to {c.text!r} is {'yes' if holds else 'no'}"

    # -- holes ------------------------------------------------------------------------------
    def _unknown(self, label: int, mention: str) -> None:
        if self.world is None:
            return
        from interpreter.signature import did_you_mean

        known = [lm.name for lm in self.world.landmarks] + [d.name for d in self.world.doorways]
        phrase = mention.lower()
        for article in ("the ", "a ", "an ", "my ", "your "):
            phrase = phrase.removeprefix(article)
        suggestion = did_you_mean(phrase, known)
        plural = phrase.endswith("s") and not phrase.endswith(("ss", "us"))
        article = "any" if plural else "an" if phrase[:1] in "aeiou" else "a"
        question = f"I don't know {article} {phrase} here. " + \
            (f"Did you mean the {suggestion}? " if suggestion else "") + _known_names(phrase, known)
        self.hole(label, "unknown_landmark", question, "landmark", parameter=phrase, choices=tuple(known))

    def _check_condition(self, label: int, c: Condition) -> None:
        if c.kind in ("visible", "stop") and c.landmark is None and self.world is not None:
            self._unknown(label, c.mention)
        if c.kind == "asked" and not c.text.strip(" ?"):
            self.hole(label, "missing_parameter", "Until what? Tell me what should make me stop "
                      "(for example: until you see the crate, until you reach the wall).", "distance_or_condition",
                      parameter="condition")

    def _action_holes(self, label: int, a: Action) -> None:
        if a.kind == "unable" and a.missing == "number":
            advice = "" if "for example" in a.text else " Say that step again with an amount I can use (for " \
                "example: move forward 2 meters, turn left 45 degrees, wait 5 seconds)."
            self.hole(label, "unknown_verb", f"I can't {a.text}.{advice}", "instruction", parameter=a.text)
        elif a.kind == "unable":
            verb = _to_listener(a.text or (a.words.split()[0] if a.words else "do that"))
            first = verb.split()[0].lower() if verb.split() else ""
            if first in lexicon().carry:  # "bring me a coffee": it has no arm; say so, and what it can do
                self.hole(label, "unknown_verb", f"I can't {verb}: I can't carry things (I have no arm). "
                          f"{CARRY_INSTEAD}", "instruction", parameter=verb)
            elif first in ("the", "a", "an", "my", "your", "this", "that"):  # "… and then the crate": no verb
                self.hole(label, "unknown_verb", f"What should I do with {verb}? Say it with what to do (for example: "
                          f"go to {verb}, take a picture of {verb}).", "instruction", parameter=verb)
            else:
                self.hole(label, "unknown_verb", f"I can't {verb}. {ABILITIES}", "instruction", parameter=verb)
        elif a.kind in ("navigate", "look_at") and a.landmark is None and self.world is not None:
            self._unknown(label, a.mention)
        elif a.missing == "distance":
            way = "forward" if a.dx > 0 else "back" if a.dx < 0 else "to the left" if a.dy > 0 else "to the right"
            self.hole(label, "missing_parameter", f"How far should I move {way}, or until what?",
                      "distance_or_condition", parameter="distance")
        elif a.missing == "direction":
            angle = f" {round(abs(a.dtheta) * 57.29578)} degrees" if a.dtheta else ""
            self.hole(label, "missing_parameter", f"Which way should I turn{angle}, left or right?", "direction",
                      parameter="direction", choices=("left", "right"))
        elif a.missing == "heading":
            self.hole(label, "missing_parameter", "Which way should I face: north, south, east or west?", "heading",
                      parameter="heading", choices=("north", "south", "east", "west"))
        elif a.missing == "text":
            self.hole(label, "missing_parameter", "What should I say?", "text", parameter="text")
        elif a.missing == "duration":
            self.hole(label, "missing_parameter", "How long should I wait?", "duration", parameter="seconds")

    # -- finishing -----------------------------------------------------------------------------
    def finish(self, entry: Any, steps: list[Step]) -> Assembly:
        resolved: dict[int, int] = {}
        told: dict[int, int | str | None] = {}
        for label, v in self.vertices.items():
            if v.kind == "goto":
                _, target, words = v.then
                told[label] = target
                self.sources[label] = words
                index = len(steps) if target is None else (0 if target == "start" else
                                                           self._goto_index(label, target, words, steps))
                resolved[label] = self.entries[index] if 0 <= index < len(self.entries) else self.end
        for label, v in self.vertices.items():
            if v.kind == "goto":
                v.then = resolved[label]
        vertices = []
        for label, v in self.vertices.items():
            content: Do | DoUntil | If | GoTo | End
            if v.kind == "do":
                assert v.call is not None
                content = Do(action=v.call, then=v.then)
            elif v.kind == "do_until":
                assert v.call is not None and v.cond is not None
                content = DoUntil(action=v.call, until=v.cond, then=v.then)
            elif v.kind == "if":
                assert v.cond is not None
                content = If(condition=v.cond, then=v.then, orelse=v.orelse)
            elif v.kind == "goto":
                content = GoTo(target=v.then)
            else:
                content = End()
            vertices.append(Vertex(id=label, content=content))
        start = next(v for v in vertices if v.id == entry)
        program = Program(vertices=(start, *(v for v in vertices if v is not start)))
        # Only what the start reaches is the task (words after "stop" are dropped).
        mapping = renumbering(program)
        reachable = _reachable(program)
        program = relabel(Program(vertices=tuple(v for v in program.vertices if v.id in reachable)),
                          {k: v for k, v in mapping.items() if k in reachable})
        holes = sorted((h.model_copy(update={"vertex": mapping[label]}) for label, h in self.holes
                        if label in reachable), key=lambda h: (PRIORITY[h.kind], h.vertex))
        entries = [mapping.get(e, 0) for e in self.entries]
        sources = {mapping[k]: v for k, v in self.sources.items() if k in reachable}
        gotos = {mapping[k]: v for k, v in told.items() if k in reachable}
        return Assembly(program, holes, self.assumptions, entries, sources, gotos)

    def _goto_index(self, label: int, target: int | str, words: str, steps: list[Step]) -> int:
        if target == "previous":
            here = next((i for i, e in enumerate(self.entries) if e == label), len(steps))
            return max(here - 1, 0)
        assert isinstance(target, int)
        if not 1 <= target <= len(steps):
            self.hole(label, "bad_step", f"There is no step {target}: the task has {len(steps)} steps. "
                      "Which step should I go back to?", "step", parameter="step")
            return 0
        return target - 1


def _reachable(program: Program) -> set[int]:
    by_id = {v.id: v for v in program.vertices}
    seen: set[int] = set()
    stack = [program.start.id]
    while stack:
        n = stack.pop()
        if n in seen or n not in by_id:
            continue
        seen.add(n)
        stack.extend(by_id[n].content.targets())
    return seen


MAX_TIMES = 50  # copies a repeat may unroll to; more is a loop to say ("keep going until …"), or a mistake
MAX_UNROLLED = 2000  # vertices a whole utterance may unroll to


def _size(step: Step) -> int:
    return max(len(step.actions), 1) + sum(_size(s) for s in step.then) + sum(_size(s) for s in step.orelse or [])


def unroll(steps: list[Step]) -> list[Step]:
    """`repeat that N times` and friends become copies of the step before them.

    A count past `MAX_TIMES` (or copies past `MAX_UNROLLED` steps) is refused as a step of its own, said
    back ("I can't repeat that 100000000 times …"), so memory stays bounded on any count.
    """
    out: list[Step] = []
    for step in steps:
        if step.kind == "repeat":
            if step.scope == "all":  # "repeat that": everything said before it
                body = [s for s in out if s.kind in ("actions", "if", "while")]
            else:
                body = [s for s in out[-1:] if s.kind in ("actions", "if", "while")]
            size = sum(_size(s) for s in body)
            if step.count + 1 > MAX_TIMES or size * (step.count + 1) > MAX_UNROLLED:
                what = f"do that {step.count + 1:,} times: I repeat steps at most {MAX_TIMES} times"
                out.append(Step("actions", actions=[Action("unable", text=what, words=step.words)],
                                words=step.words))
                continue
            for _ in range(step.count):
                out.extend(copy.deepcopy(body))
            continue
        if step.kind in ("if", "while"):
            step.then = unroll(step.then)
            if step.orelse is not None:
                step.orelse = unroll(step.orelse)
        out.append(step)
    return out


def assemble(reading: Reading, world: Any = None, whole_task: bool = True) -> Assembly:
    """The graph of what was said.

    As a whole task (`igl translate`), the last step goes to `end` and an if without an otherwise
    falls through to the next step.  In a dialogue (`whole_task=False`) the same graph comes with
    two more kinds of hole: what to do when an if's condition does not hold, and what comes after
    the last step (at the `end` vertex, which the chat replaces when it is answered).
    """
    steps = unroll(reading.steps)
    builder = _Builder(world, whole_task)
    builder.end = builder.new(_Vertex("end"))
    if not whole_task and not any(s.kind == "end" for s in steps):
        builder.hole(builder.end, "next_step", "What should I do next?", "steps", parameter="next")
    builder.entries = [0] * len(steps)
    entry = builder.block(steps, builder.end, top=True)
    return builder.finish(entry, steps)


def _known_names(phrase: str, known: list[str], most: int = 24) -> str:
    """What the robot knows, said whole in a small world; in a big one ("the tables" among 150 names) the
    names that share a word with what was said, and how to hear the rest."""
    if len(known) <= most:
        return f"I know: {', '.join(known)}."
    stems = {w.rstrip("s") for w in re.findall(r"[a-z]+", phrase.lower()) if len(w) > 2}
    related = [k for k in known if stems & {w.rstrip("s") for w in re.findall(r"[a-z]+", k.lower())}]
    rest = f"I know {len(known)} places and things (ask “what places do you know?” for them all)"
    if related:
        return f"{rest}; with that word: {', '.join(related[:12])}{', …' if len(related) > 12 else ''}."
    return rest + "."
