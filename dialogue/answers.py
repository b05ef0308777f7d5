"""Answers to the question the task has open: how far, which way, what to say, what otherwise, which place.

An answer completes the step it belongs to: the step's own words are read again with the answer
("move forward" + "um about three meters I guess"), or the value is set on the step itself
(what to say), and only that step changes.
"""

from __future__ import annotations

import re

from graphbuilder.numbers import ONES, TENS
from graphbuilder.translate import Translation
from interpreter.ast import End, GoTo, If, Program, Vertex

from . import wording
from .references import read_reference
from .task import Open, Taught, fragment_of, with_argument
from .teaching import (
    Option,
    Pending,
    Reply,
    Teaching,
    _count_steps,
    _has_verb,
    _kinds,
    _read,
    _reads_as_steps,
    _summary_of,
    _words_for_rereading,
)
from .understand import (
    SURE,
    Reading,
    correction_payload,
    means_nothing,
    strip,
)

HEDGES = re.compile(r"\b(?:i guess|i think|i suppose|i reckon|maybe|perhaps|probably|roughly|approximately|about|"
                    r"around|or so|ish|let's say|lets say|say|like|sorry|um+|uh+|er+m?|hmm+|just|please|thanks|"
                    r"make it|how about|go with|i'd say|i would say|should be|it's|it is|i meant|i mean|"
                    r"no|yeah|yes|ok|okay|well|so)\b", re.IGNORECASE)


def _answer_words(text: str) -> str:
    """An answer without hedges and politeness: "um about three meters I guess" → "three meters"."""
    t = " ".join(text.replace("—", ",").replace("–", ",").split())
    m = re.match(r"^(?P<new>.+?),? not (?:the )?[\w ]+$", t, flags=re.IGNORECASE)
    if m:
        t = m.group("new")
    cleaned = HEDGES.sub(" ", t)
    cleaned = re.sub(r"[!?]+|[,.](?!\d)|(?<!\d),", " ", cleaned)
    # (but "0.00001" and "1,000" keep theirs: a number's point and commas are part of it)
    return " ".join(cleaned.split())


LEAVE_OUT = re.compile(r"^(?:y|yes|yeah|yep|yup|ya|sure|ok|okay|fine|right|correct|please do|go ahead|do that|"
                       r"leave it(?: out)?|skip(?: it)?|drop it|ignore it|forget (?:it|that)|never ?mind|"
                       r"that's fine|thats fine|that is fine|just do (?:it|that)|just that)\b")


SEQUENCING = re.compile(r"^(?:(?:oh|ok|okay|right|and|cheers|thanks|so|um+|uh+|er+m?)[, ]+)*(?:and then|then|next|"
                        r"after that|afterwards|after this|and after that)\b")
_NUMBER_WORDS = (r"\d|\ban? (?:metre|meter|foot|yard|bit|little|second|minute|moment|tad|step|inch|hour)|\b(?:" +
                 "|".join(sorted((set(ONES) | set(TENS)) - {"oh"})) +  # the reader's numbers; "oh" is a filler here
                 r"|hundred|half|quarter|couple|few)\b")
_GIVES = {
    "distance": re.compile(_NUMBER_WORDS + r"|\b(?:until|till|til|unless|as far as|all the way|up to)\b"),
    "seconds": re.compile(_NUMBER_WORDS),
    "direction": re.compile(r"\b(?:left|right|clockwise|anti ?clockwise|counter ?clockwise|port|starboard)\b"),
    "heading": re.compile(r"\b(?:north|south|east|west|up|down)\b"),
    "condition": re.compile(r"\b(?:until|till|til|see|spot|reach|get to|hit|find|wall|bump|obstacle|there|arrive)"),
}


def _instead_of_answer(hole: Open, text: str, translation: Translation) -> bool:
    """Whether a turn said while a step's value is asked for is a new instruction, not the answer: it reads as
    steps of its own, starts as an instruction does, and says nothing of the kind the question asks for."""
    gives = _GIVES.get(hole.parameter or "")
    bare = strip(text)
    foreign = _FOREIGN_UNITS.get(hole.parameter or "")
    if foreign is not None and _has_verb(text) and _reads_as_steps(translation):
        bare = foreign.sub(" ", bare)  # "how far?" — "and then turn right 45 degrees": 45 is no distance
    if gives is None and hole.parameter == "text":  # "oh and then head to the kitchen": the sequencing said
        sequenced = SEQUENCING.match(bare) or SEQUENCING.match(" ".join(text.lower().split()))
        return bool(sequenced) and _reads_as_steps(translation) and _has_verb(text)
    if gives is None or gives.search(bare.split(" then ")[0] if hole.parameter != "direction" else bare):
        return False
    verb = _has_verb(text) or _has_verb(translation.normalised)  # "tke a photo": the reader's respelling
    return _reads_as_steps(translation) and verb and not any(
        h.kind == "unknown_verb" for h in translation.holes)


_AMOUNT = r"(?:\d+(?:\.\d+)?|[a-z]+(?:[ -][a-z]+)?)\s*"
_FOREIGN_UNITS = {
    "distance": re.compile(_AMOUNT + r"(?:degrees?|deg|°|seconds?|secs?|minutes?|mins?)\b"),
    "seconds": re.compile(_AMOUNT + r"(?:degrees?|deg|°|metres?|meters?|m|feet|foot|ft|yards?|inches?|cm)\b"),
}
"""Amounts a question does not ask for: a turn's degrees are no answer to "how far?"."""


class Answers(Teaching):
    """Answers to the question the task has open: how far, which way, what to say, what otherwise, which place."""

    # -- answers -------------------------------------------------------------------------------------
    def _answer(self, text: str, translation: Translation, reading: Reading) -> Reply:
        hole = self.task.first_hole()
        if hole is None:
            if self.task.empty:
                return self._instruction(text, translation) if translation.partial is not None else \
                    self._not_instruction(text, translation)
            return self._unasked_answer(text, translation)
        bare = strip(text)
        finishing = (reading.scores.get("finish", 0.0) >= SURE)
        if hole.kind == "missing_else":
            if means_nothing(text) or finishing or bare in ("no", "nope", "nah"):
                return self._else_nothing(hole, finish=finishing)
            if SEQUENCING.match(bare) and _reads_as_steps(translation) and _has_verb(text):
                # "what if the barista isn't there?" — "then go to the lab": the next step; otherwise nothing
                self._else_nothing(hole)
                return self._instruction(text, translation)
            return self._else_steps(hole, text, translation)
        if finishing:
            return Reply(f"Before we finish I need to know: {hole.question}")
        if hole.kind == "missing_parameter" and _instead_of_answer(hole, text, translation):
            # "how far?" — "take a photo": a new step, not the answer; the question stays open and is asked again
            return self._instruction(text, translation)
        if hole.kind == "unknown_landmark":
            return self._answer_landmark(hole, text)
        if hole.kind == "unknown_verb":
            if means_nothing(text) or bare in ("skip", "skip it", "forget it", "never mind"):
                return self._delete_vertex(hole.vertex, self._numbers())
            if translation.partial is None:
                return Reply(f"I still can't follow that. {hole.question}")
            return self._replace_vertex(hole.vertex, text, translation, verb="Step {n} is now")
        if hole.kind == "unread":
            return self._answer_unread(hole, text, translation)
        if hole.kind == "bad_step":
            ref = read_reference(bare)
            number = ref.number
            by_number = {n: v for v, n in self._numbers().numbers.items()}
            if number is None or number not in by_number:
                return Reply(f"Sorry, which step? {hole.question}")
            before = self.task.copy()
            self.task.graph.vertices[hole.vertex] = GoTo(target=by_number[number])
            self.task.forget(self.task.graph.collect(keep=self.task.end))
            self.task.holes.remove(hole)
            said = f"Step {self._numbers().numbers.get(hole.vertex, '?')} is now: go back to step {number}."
            self._commit(said, before)
            return Reply(self._next_question(said))
        return self._answer_parameter(hole, text)

    def _answer_unread(self, hole: Open, text: str, translation: Translation) -> Reply:
        """ "I don't know what 'through the doorway' means … leave it out?": yes keeps the step as read;
        the step said another way replaces it; anything else asks again, and nothing changes."""
        bare = strip(text)
        n = self._number_of(hole.vertex)
        if re.fullmatch(r"(?:no+|nope|nah|don't|do not|no (?:don't|do not))\W*", bare):
            return Reply(f"Then tell me step {n} another way (now: {self._describe(hole.vertex)}).")
        if LEAVE_OUT.match(bare) or means_nothing(text):
            before = self.task.copy()
            self.task.holes.remove(hole)
            said = f"Left out “{hole.parameter}”. Step {n} stays: {self._describe(hole.vertex)}."
            self._commit(said, before)
            return Reply(self._next_question(said))
        if translation.partial is None:
            return Reply(f"I still can't follow that. {hole.question}")
        return self._replace_vertex(hole.vertex, text, translation, verb="Step {n} is now")

    def _unasked_answer(self, text: str, translation: Translation) -> Reply:
        """ "four meters", "the lab" with no question open: a change of the last step, or a new step? Ask."""
        from .corrections import _quantity

        options: list[Option] = []
        payload = correction_payload(text)
        vertex = self._last_step()
        content = self.task.graph.vertices.get(vertex) if vertex is not None else None
        value = _quantity(payload)
        fits = {"length": "move", "angle": "turn", "time": "Wait"}.get(value[0] or "") if value else None
        kind = _kinds([content])[:1]
        place = self._landmark_in(text) if value is None else None
        if vertex is not None and ((fits is not None and kind == [fits]) or
                                   (place is not None and kind in (["Navigate"], ["move"]))):
            n = self._number_of(vertex)
            options.append(Option(f"change step {n} ({self._describe(vertex)}) to {payload}", {"change", str(n)}, n,
                                  lambda: self._correct(payload, text)))
        if _reads_as_steps(translation):
            steps = _summary_of(translation)
            options.append(Option(f"add {steps} as a new step", {"add", "new"}, None,
                                  lambda: self._instruction(text, translation)))
        if not options:
            return self._not_instruction(text, translation)
        question = "Should I " + " or ".join(o.label for o in options) + "?"
        self.pending = Pending(question, options, on_yes=options[0].act if len(options) == 1 else None)
        return Reply(question)

    def _answer_parameter(self, hole: Open, text: str) -> Reply:
        """ "How far?" — "um about three meters I guess": the step's own words read again with the answer."""
        if hole.parameter == "text":  # "What should I say?" — the answer is the words, as said
            said = re.sub(r"^\W*(?:(?:um+|uh+|er+m?|ok|okay|so|well|just|oh)\b[\s,]*)+", "", text).strip()
            said = re.sub(r"^(?:say|tell them|tell him|tell her|tell everyone|you say|just say)\s+", "", said,
                          flags=re.IGNORECASE).strip(" \"'“”")
            if not said:
                return Reply(f"Sorry, I didn't catch that. {hole.question}")
            return self._set_content(hole.vertex, lambda c: c.model_copy(update={"action": c.action.model_copy(
                update={"args": (said,)})}), hole)
        words = self.task.origin.get(hole.vertex, "")
        answer = _answer_words(text)
        if not answer:
            return Reply(f"Sorry, I didn't catch that. {hole.question}")
        joined = f"{words} {answer}" if hole.parameter != "condition" else f"{words} until {answer}"
        translation = _read(joined, self.world)
        fixed = translation.partial is not None and not any(
            h.kind == hole.kind and h.parameter == hole.parameter for h in translation.holes)
        if not fixed and hole.parameter == "distance" and not re.search(r"\d", translation.normalised):
            joined = f"{words} until {answer}"
            translation = _read(joined, self.world)
            fixed = translation.partial is not None and not any(
                h.kind == hole.kind and h.parameter == hole.parameter for h in translation.holes)
        refused = next((h for h in translation.holes if h.kind == "unknown_verb"), None)
        if refused is not None:  # "1e-5 seconds", "10^21 metres": said back as the amount it is, step unchanged
            return Reply(f"{refused.question} {hole.question}")
        if not fixed:
            return Reply(f"Sorry, I didn't get that as an answer. {hole.question}")
        translation = self._only_the_step(hole.vertex, words, translation)
        return self._replace_vertex(hole.vertex, joined, translation, verb="Step {n} is now")

    def _only_the_step(self, vertex: int, words: str, translation: Translation) -> Translation:
        """ "go north" made two steps (face north; move forward — how far?): the answer re-reads the words,
        and only the step that was asked about is replaced."""
        siblings = [v for v in sorted(self.task.origin) if self.task.origin[v] == words
                    and self.task.turn_of.get(v) == self.task.turn_of.get(vertex)]
        program = translation.partial
        if program is None or len(siblings) < 2 or vertex not in siblings:
            return translation
        steps = [v for v in program.vertices if not isinstance(v.content, End)]
        if len(steps) != len(siblings):
            return translation
        keep = steps[siblings.index(vertex)]
        exit_vertex = next((h.vertex for h in translation.holes if h.kind == "next_step"), None)
        if exit_vertex is None:
            return translation
        from interpreter.edit import retarget

        content = keep.content
        for t in content.targets():
            content = retarget(content, t, exit_vertex)
        single = Program(vertices=(Vertex(id=keep.id, content=content), Vertex(id=exit_vertex, content=End())))
        holes = tuple(h for h in translation.holes if h.vertex in (keep.id, exit_vertex))
        return translation.model_copy(update={"partial": single, "holes": holes})

    def _answer_landmark(self, hole: Open, text: str) -> Reply:
        name = self._landmark_in(text)
        one = re.fullmatch(r"(?:the\s+)?(?P<which>[a-z]+(?: [a-z]+)?) one", _answer_words(text).lower())
        if name is None and one and hole.parameter:  # "go to the cone" — "the blue one": the blue cone
            name = self._landmark_in(f"the {one.group('which')} {hole.parameter.split()[-1]}")
        if name is None:
            return Reply(f"I don't know that one either. {hole.question}")
        before = self.task.copy()
        old = hole.parameter or ""
        content = self.task.graph.vertices[hole.vertex]
        changed = with_argument(content, old, name)
        if changed == content:  # the step holds the name as the builder wrote it
            for call in (getattr(content, "action", None), getattr(content, "until", None),
                         getattr(content, "condition", None)):
                for arg in (call.args if call is not None else ()):
                    if isinstance(arg, str) and old and old.split()[-1] in arg.lower():
                        changed = with_argument(content, arg, name)
        self.task.graph.vertices[hole.vertex] = changed
        self.task.holes = [h for h in self.task.holes if h is not hole]
        n = self._numbers().numbers.get(hole.vertex, "?")
        said = f"Step {n} is now: {self._describe(hole.vertex)}."
        self._commit(said, before)
        return Reply(self._next_question(said))

    def _else_nothing(self, hole: Open, finish: bool = False) -> Reply:
        before = self.task.copy()
        self.task.holes = [h for h in self.task.holes if h is not hole]
        content = self.task.graph.vertices[hole.vertex]
        assert isinstance(content, If)
        holds = hole.edge == "then"
        said = f"All right: if {wording.condition(content.condition, holds)}, I'll just go on."
        if getattr(content, hole.edge or "orelse") == hole.vertex:  # an emptied loop: it waits, checking
            said = f"All right: as long as {wording.condition(content.condition, holds)}, I'll wait there."
        if finish:
            self.task.finished = True
            said = f"All right: nothing otherwise, and that is the whole task ({_count_steps(self.task.size)})."
        self._commit(said, before)
        return Reply(self._next_question(said))

    def _else_steps(self, hole: Open, text: str, translation: Translation) -> Reply:
        stripped = re.sub(r"^\W*(?:(?:ok|okay|well|um+|uh+|and|so)[, ]+)*(?:if not|if you don't|if you do not|"
                          r"if it isn't|"
                          r"if it's not|if there isn't|if there's not|if no|if nobody|if they're not|otherwise|else|"
                          r"or else|in that case|then)\b[, ]*(?:then\b[, ]*)?", "", text, flags=re.IGNORECASE)
        if stripped != text and stripped.strip():
            text = stripped
            translation = _read(text, self.world)
        built = fragment_of(translation)
        if built is None or translation.status == "not_understood":
            return Reply(f"Sorry, I didn't get that. {hole.question} (or say \"nothing\")")
        before = self.task.copy()
        fragment, program = built
        ids = self.task.graph.set_edge(hole.vertex, hole.edge or "orelse", fragment)
        self.task.holes = [h for h in self.task.holes if h is not hole]
        self.task.adopt(translation, ids, self.turns, text)
        content = before.graph.vertices[hole.vertex]
        assert isinstance(content, If)
        added = [ids[v.id] for v in program.vertices if v.id in ids]
        self.task.last = Taught(_words_for_rereading(text), added, ids.get(fragment.entry, 0))
        when = f" (if {wording.condition(content.condition, hole.edge == 'then')})"
        return self._said_added(added, before, when=when)

