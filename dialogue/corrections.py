"""Corrections of the step just taught: a value ("four feet, not three"), a direction, a place, the whole step.

A value or a direction is set on the graph, keeping what was not mentioned (a left turn made 45°
stays a left turn); anything else re-reads the last instruction's words with the builder's
self-correction (", no, the blue cone") and replaces what it made.  A value that would turn a
step into another kind of step is asked about first.
"""

from __future__ import annotations

import functools
import math
import re
from typing import Any

from graphbuilder.translate import Translation
from interpreter.ast import Do, DoUntil, as_float

from .task import Taught, fragment_of, with_argument
from .teaching import Pending, Reply, Teaching, _calls, _diff, _flip, _has_verb, _kinds, _read, _summary_of, _tidy


def _quantity(payload: str) -> tuple[str | None, float, float | None] | None:
    """A value alone ("10 seconds", "forty five degrees", "2.5", "five feet instead", "a 45 degree left"):
    its kind (length, angle, time, or None for a bare number), its amount (metres, radians, seconds, or
    the bare number) and a direction it names (1 left, -1 right), or None if the words are more than a value."""
    from graphbuilder.numbers import read_number
    from graphbuilder.translate import parse_utterance

    words = re.sub(r"\b(?:instead|please|then|rather|exactly|about|around|roughly|approximately|only|just|a|an|"
                   r"make it|make that|it|of|more like|like|or so|ish|i guess|i think|the)\b", " ",
                   payload.lower().replace("-", " ")).split()
    direction = None
    for d, sign in (("left", 1.0), ("right", -1.0)):
        if d in words:
            direction = sign
            words.remove(d)
    words = [w for w in words if w not in ("turn", "one", "way", "side")] or words
    if not words:
        return None
    doc = parse_utterance(" ".join(words))
    quantities = list(doc.spans.get("quantities", []))
    if len(quantities) == 1:
        span = quantities[0]
        others = [t for t in doc if not (span.start <= t.i < span.end) and not t.is_punct]
        if not others:
            kind, value = span._.quantity
            return str(kind), float(value), direction
        return None
    found = read_number(words, 0)
    if found is not None and found[1] == len(words):
        return None, float(found[0]), direction
    return None


def _sideways_or_turning(content: Any) -> bool:
    """A Move that turns or goes sideways: a step a direction alone can correct."""
    if not isinstance(content, Do | DoUntil) or content.action.name != "Move" or len(content.action.args) != 5:
        return False
    return bool(as_float(content.action.args[2]) or as_float(content.action.args[1]))


def _is_direction(payload: str) -> bool:
    return bool(re.fullmatch(r"(?:to the |turn |go |a |an )?(?:left|right|the other way|other way|the other direction|"
                             r"the opposite way|the opposite direction|opposite|clockwise|anticlockwise|"
                             r"counterclockwise)(?: one| turn| instead| then| please)?", payload.strip()))


class Corrections(Teaching):
    """Corrections of the step just taught (see the module)."""

    # -- corrections of the last step -------------------------------------------------------------
    def _correct(self, payload: str, text: str) -> Reply:
        swapped = self._swap_landmark(text) or self._swap_way(text)
        if swapped is not None:
            return swapped
        last = self.task.last
        if last is None or any(v not in self.task.graph.vertices for v in last.vertices):
            if self.task.empty:
                return self._remind("There is nothing to correct yet.")
            vertex = self._last_step()
            if vertex is None:
                return self._remind("There is nothing to correct yet.")
            last = Taught(self.task.origin.get(vertex, ""), [vertex], vertex)
        if not payload:
            return Reply("What should I change it to?")
        flipped = self._flip_direction(last, payload)
        if flipped is not None:
            return flipped
        valued = self._set_value(last.vertices, payload)
        if valued is not None:
            return valued
        if _quantity(payload) is not None:  # a value the last step has no place for: whose is it? Ask.
            return self._ask_whose_value(last, payload)
        new_words = self._corrected_words(last, payload)
        if new_words is None:
            return Reply(f"I'm not sure what to change. The last step is: {self._describe(last.vertices[-1])}. "
                         "Tell me the new step or value.")
        translation = _read(new_words, self.world)
        if translation.partial is None:
            return Reply(f"I didn't understand {payload!r} as a change of {self._describe(last.vertices[-1])}. "
                         "Tell me the new step or value.")
        if not _has_verb(payload) and _kinds(self.task.graph.vertices.get(v) for v in last.vertices) != \
                _kinds(v.content for v in translation.partial.vertices):
            # a value alone ("four feet") that would turn a step into another kind of step: ask first
            def go() -> Reply:
                return self._replace_taught(last, new_words, translation)

            question = (f"Should I change {self._describe(last.vertices[-1])} to "
                        f"{_summary_of(translation)}?")
            self.pending = Pending(question, [], on_yes=go)
            return Reply(question)
        return self._replace_taught(last, new_words, translation)

    def _swap_landmark(self, text: str) -> Reply | None:
        """ "not the kitchen, the lab" / "the lab, not the kitchen": the newest step naming the one names the other
        (its until, its condition and the rest of it kept); None when the words are not of that shape."""
        if self.world is None:
            return None
        t = re.sub(r"^\W*(?:(?:hmm+|no+|nope|oh|oops|actually|sorry|wait|um+|uh+|er+m?|i mean|i meant)[, ]+)*", "",
                   text.lower()).strip(" .!")
        m = re.fullmatch(r"not (?:the |a |an )?(?P<old>[\w' -]+?),? (?:but |i meant |i mean |rather )?(?:the |a |an )?"
                         r"(?P<new>[\w' -]+?)(?: instead)?", t) or \
            re.fullmatch(r"(?:the |a |an )?(?P<new>[\w' -]+?),? not (?:the |a |an )?(?P<old>[\w' -]+?)", t)
        if not m:
            return None
        old_said, new_said = m.group("old"), m.group("new")
        if old_said.endswith(" one") and len(new_said.split()) > 1:  # "the blue cone, not the red one": red cone
            old_said = f"{old_said[:-4]} {new_said.split()[-1]}"
        if new_said.endswith(" one") and len(old_said.split()) > 1:  # "not the red cone, the blue one"
            new_said = f"{new_said[:-4]} {old_said.split()[-1]}"
        old, new = self.world.find(old_said), self.world.find(new_said)
        if old is None or new is None or old.name == new.name:
            return None
        for item in reversed(self._numbers().steps()):
            content = self.task.graph.vertices.get(item.vertex)
            changed = with_argument(content, old.name, new.name) if content is not None else None
            if changed is not None and changed != content:
                return self._set_content(item.vertex, functools.partial(_renamed, old=old.name, new=new.name),
                                         verb="Changed")
        return None

    def _swap_way(self, text: str) -> Reply | None:
        """ "face north", "go forward 2 metres" — "actually face south, not north": the newest step that says the
        way named as wrong says the other way (read again from its own words); None when the words are not of
        that shape or no step says that way."""
        ways = r"north|south|east|west|left|right|forward|forwards|backward|backwards|back"
        t = re.sub(r"^\W*(?:(?:hmm+|no+|nope|oh|oops|actually|sorry|wait|um+|uh+|er+m?|i mean|i meant)[, ]+)*", "",
                   text.lower()).strip(" .!")
        m = re.fullmatch(rf"(?:(?:face|turn|go|head|move)\s+)?(?P<new>{ways}),? not (?P<old>{ways})", t) or \
            re.fullmatch(rf"not (?P<old>{ways}),? (?:but )?(?:(?:face|turn|go|head|move)\s+)?(?P<new>{ways})", t)
        if not m or m.group("old") == m.group("new"):
            return None
        for item in reversed(self._numbers().steps()):
            words = self.task.origin.get(item.vertex, "")
            if item.vertex in self.task.graph.vertices and re.search(rf"\b{m.group('old')}\b", words.lower()):
                new_words = re.sub(rf"\b{m.group('old')}\b", m.group("new"), words, count=1, flags=re.IGNORECASE)
                translation = _read(new_words, self.world)
                if translation.partial is None or len(translation.partial.vertices) != 2:
                    return None
                return self._replace_taught(Taught(words, [item.vertex], item.vertex), new_words, translation)
        return None

    def _ask_whose_value(self, last: Taught, payload: str) -> Reply:
        """ "make it 45 degrees" just after a step that says something: the newest step that takes such a
        value is offered, and nothing changes until the teacher says yes."""
        kind = (_quantity(payload) or (None, 0.0, None))[0]
        wanted = {"angle": "turn", "length": "move", "time": "Wait", None: None}[kind]
        candidates = [v for v in sorted(self.task.graph.vertices, reverse=True) if v not in last.vertices and
                      _kinds([self.task.graph.vertices[v]])[:1] and
                      (wanted is None or _kinds([self.task.graph.vertices[v]])[0] == wanted)]
        if not candidates:
            return Reply(f"{self._describe(last.vertices[-1]).capitalize()} has no {payload} to change. "
                         "Which step do you mean?")
        vertex = candidates[0]
        n = self._number_of(vertex)

        def go() -> Reply:
            applied = self._set_value([vertex], payload)
            return applied if applied is not None else Reply("I couldn't set that value.")

        question = f"Should I change step {n} ({self._describe(vertex)}) to {payload}?"
        self.pending = Pending(question, [], on_yes=go)
        return Reply(question)

    def _set_value(self, vertices: list[int], payload: str, verb: str = "Changed") -> Reply | None:
        """ "make it 10 seconds", "45 degrees", "no, 2.5", "five feet instead": a new value for the step that has one.

        The value is set on the graph (keeping the step's direction), so a correction never loses what
        it does not mention ("turn left" made 45 degrees stays a left turn).
        """
        value = _quantity(payload)
        if value is None:
            return None
        kind, amount, direction = value
        for vertex in reversed(vertices):
            c = self.task.graph.vertices.get(vertex)
            if not isinstance(c, Do | DoUntil):
                continue
            call = c.action
            args = list(call.args)
            if call.name == "Wait" and kind in ("time", None):
                args = [amount]
            elif call.name == "Move" and len(args) == 5:
                dx, dy, dtheta = (as_float(a) for a in args[:3])
                if dtheta and not (dx or dy) and kind in ("angle", None):
                    sign = direction if direction is not None else (1.0 if dtheta > 0 else -1.0)
                    args[2] = round(sign * (amount if kind == "angle" else math.radians(amount)), 4)
                elif (dx or dy) and not dtheta and kind in ("length", None) and not isinstance(c, DoUntil):
                    if dx:
                        args[0] = round(amount * (1.0 if dx > 0 else -1.0), 4)
                    else:
                        args[1] = round(amount * (direction if direction is not None else (1.0 if dy > 0 else -1.0)),
                                        4)
                else:
                    continue
            else:
                continue
            new_call = call.model_copy(update={"args": tuple(_tidy(float(a)) if isinstance(a, int | float) else a
                                                              for a in args)})
            if new_call == call:
                return Reply(f"Step {self._number_of(vertex)} is already "
                             f"{self._describe(vertex)}, so I changed nothing. What should be different?")
            holes = [h for h in self.task.open_at(vertex) if h.kind == "missing_parameter"]
            def with_call(c: Any, new_call: Any = new_call) -> Any:
                return c.model_copy(update={"action": new_call})

            return self._set_content(vertex, with_call, holes[0] if holes else None, verb=verb)
        return None

    def _flip_direction(self, last: Taught, payload: str) -> Reply | None:
        """ "no, left" / "the other way" on a turn or a sideways move: the same step the other way round."""
        p = re.sub(r"^(?:to the |turn |go |a |an )", "", payload.strip())
        p = re.sub(r" (?:one|turn|instead|then|please)$", "", p)
        if p not in ("left", "right", "the other way", "other way", "the other direction", "the opposite way",
                     "the opposite direction", "opposite", "the opposite", "the other side", "clockwise",
                     "anticlockwise", "counterclockwise", "counter clockwise", "anti clockwise"):
            return None
        turns = [v for v in last.vertices if _sideways_or_turning(self.task.graph.vertices.get(v))]
        if not turns:
            return None
        vertex = turns[-1]
        content = self.task.graph.vertices[vertex]
        assert isinstance(content, Do | DoUntil)
        dx, dy, dtheta, v, w = (as_float(x) for x in content.action.args)
        want = {"left": 1.0, "anticlockwise": 1.0, "counterclockwise": 1.0, "counter clockwise": 1.0,
                "anti clockwise": 1.0, "right": -1.0, "clockwise": -1.0}.get(p)
        if dtheta:
            sign = want if want is not None else (-1.0 if dtheta > 0 else 1.0)
            args = (dx, dy, abs(dtheta) * sign, v, w)
        else:
            sign = want if want is not None else (-1.0 if dy > 0 else 1.0)
            args = (dx, abs(dy) * sign, dtheta, v, w)
        if args == tuple(as_float(x) for x in content.action.args):
            return Reply(f"Step {self._number_of(vertex)} already goes {p}: "
                         f"{self._describe(vertex)}. What should be different?")
        new_action = content.action.model_copy(update={"args": tuple(_tidy(a) for a in args)})
        return self._set_content(vertex, lambda c: c.model_copy(update={"action": new_action}), verb="Changed")

    def _corrected_words(self, last: Taught, payload: str) -> str | None:
        """The last instruction's words with the correction said the way the builder reads self-corrections."""
        content = self.task.graph.vertices.get(last.vertices[-1])
        p = payload.strip()
        if re.fullmatch(r"(?:the )?(?:other|opposite) (?:way|direction|side)|the other one", p) or p == "other way":
            flipped = _flip(content)
            if flipped is None and not p.endswith("one"):
                return None
            if flipped is not None:
                p = flipped
        m = re.fullmatch(r"(?:the )?other (?P<noun>[\w ]+)", p)
        if m and self.world is not None:
            noun = m.group("noun")
            used = {a.lower() for v in last.vertices for c in _calls(self.task.graph.vertices.get(v))
                    for a in c.args if isinstance(a, str)}
            names = [lm.name for lm in self.world.landmarks if noun in lm.name and lm.name.lower() not in used]
            if len(names) == 1:
                p = f"the {names[0]}"
        p = re.sub(r"^(?:a |an )?(left|right)(?: one| turn)?$", r"\1", p)
        marker = ", make it " if re.search(r"\d|\b(?:one|two|three|four|five|six|seven|eight|nine|ten|twenty|thirty|"
                                           r"forty|fifty|sixty|ninety|half|hundred)\b", p) and \
            not re.search(r"\b(?:go|turn|take|say|wait|face|move|drive)\b", p) else ", no, "
        return f"{last.words}{marker}{p}"

    def _replace_taught(self, last: Taught, new_words: str, translation: Translation, verb: str = "Changed") -> Reply:
        built = fragment_of(translation)
        assert built is not None
        fragment, program = built
        old_steps = [(self._number_of(v), self._describe(v)) for v in last.vertices]
        before = self.task.copy()
        graph = self.task.graph
        old = set(last.vertices)
        exits = {t for v in old for t in graph.vertices[v].targets() if t not in old}
        after = exits.pop() if len(exits) == 1 else self.task.end
        entering = [k for k in graph.predecessors(last.entry) if k not in old]
        was_start = graph.start == last.entry
        ids = graph.add(fragment, after)
        entry = ids.get(fragment.entry, after)
        for k in entering:
            from interpreter.edit import retarget

            graph.vertices[k] = retarget(graph.vertices[k], last.entry, entry)
        if was_start:
            graph.start = entry
        for v in old:
            graph.vertices.pop(v, None)
        gone = old | graph.collect(keep=self.task.end)
        self.task.forget(gone)
        self.task.adopt(translation, ids, self.turns, new_words)
        added = [ids[v.id] for v in program.vertices if v.id in ids]
        self.task.last = Taught(new_words, added, entry)
        first = min((n for n, _ in old_steps if n), default=0)
        o2 = self._numbered_from(entry, first) if first and entry in graph.vertices else self._numbers()
        new_steps = [(o2.numbers.get(v, 0), self._describe(v, o2.numbers)) for v in added]
        if [s for _, s in old_steps] == [s for _, s in new_steps]:
            self.task = before
            return Reply(f"That gives the same step(s) as before ({'; '.join(s for _, s in old_steps)}), so I "
                         "changed nothing. What should be different?")
        said = _diff(verb, old_steps, new_steps)
        self._commit(said, before)
        return Reply(self._next_question(said))



def _renamed(content: Any, old: str, new: str) -> Any:
    return with_argument(content, old, new)
