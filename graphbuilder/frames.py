"""From a parsed Doc to steps: clauses, then a frame for each (an action, a condition, a control word).

The small English model misparses many spoken imperatives (a turn verb read as
a noun, "if you see X take a picture" with X as the subject of "take"), so no
single arc is trusted: a clause's verb is found by the lexicon among its
tokens (whatever their tag), its objects by the landmark spans, its numbers by
the quantity spans, and the parse is used where it is reliable — sentence
boundaries, noun phrases, what a preposition governs.
"""

from __future__ import annotations

import copy
import math
import re
from dataclasses import dataclass, field
from typing import Literal

from spacy.tokens import Doc, Span, Token

from .lexicon import lexicon

CONNECTIVES = (("and", "then"), ("after", "that"), ("and", "after", "that"), ("then",), ("next",),
               ("afterwards",), ("afterward",), ("finally",), ("lastly",), ("first",), ("and", "finally"),
               ("once", "that", "is", "done"), ("when", "you", "are", "done"), ("after", "which"),
               ("either", "way"), ("in", "any", "case"), ("after", "this"), ("and", "next"),
               # "once you're there, wait": after arriving, not a condition to check
               ("once", "you", "'re", "there"), ("when", "you", "'re", "there"), ("once", "you", "are", "there"),
               ("when", "you", "are", "there"), ("once", "you", "get", "there"), ("when", "you", "get", "there"),
               ("once", "there"), ("when", "you", "arrive"), ("once", "you", "arrive"), ("once", "you", "'ve",
               "done", "that"), ("when", "you", "'ve", "done", "that"), ("after", "you", "'ve", "done", "that"),
               ("when", "you", "'re", "done"), ("once", "you", "'re", "done"), ("once", "you", "'ve", "arrived"),
               ("when", "you", "'ve", "arrived"), ("when", "you", "get", "back"), ("once", "you", "'re", "back"))
CONDITION_MARKERS = {"until": "until", "till": "until", "til": "until", "if": "if", "when": "if",
                     "whenever": "if", "once": "if", "while": "while", "unless": "unless", "as": "while"}
ELSE_MARKERS = (("otherwise",), ("else",), ("or", "else"), ("if", "not"), ("if", "you", "do", "not"),
                ("if", "you", "don't"), ("if", "you", "can't"), ("if", "it", "is", "not"), ("if", "it", "isn't"),
                ("if", "there", "is", "not"), ("if", "there", "isn't"), ("if", "not", ",",))
REFERENCE_WORDS = {"it", "there", "them", "that", "him", "her", "this"}


@dataclass
class Condition:
    kind: Literal["visible", "stop", "obstacle", "told", "asked"]
    landmark: str | None = None  # canonical name (None: unknown in the world)
    mention: str = ""  # the words the teacher used for it
    distance: float = 0.5
    text: str = ""  # Told's word or Asked's question
    negated: bool = False


@dataclass
class Action:
    kind: Literal["move", "turn", "face", "photo", "navigate", "say", "wait", "unable", "search", "look_at"]
    dx: float = 0.0
    dy: float = 0.0
    dtheta: float = 0.0
    v: float = 0.5
    w: float = 0.5
    heading: float | None = None  # Face, or a compass leg before a move
    landmark: str | None = None
    mention: str = ""
    text: str = ""
    seconds: float = 0.0
    missing: str | None = None  # "distance", "direction", "text", "duration", "place", "heading"
    until: Condition | None = None
    words: str = ""


@dataclass
class Step:
    kind: Literal["actions", "if", "while", "repeat", "goto", "end"]
    actions: list[Action] = field(default_factory=list)
    condition: Condition | None = None
    then: list[Step] = field(default_factory=list)
    orelse: list[Step] | None = None
    count: int = 0  # repeat: how many copies to add
    scope: Literal["all", "last"] = "all"  # repeat: everything said before ("repeat that"), or the last step
    target: int | Literal["start", "previous"] | None = None  # goto: a step number, or a word
    words: str = ""
    each: bool = False  # "… at each", "in every room": this step and the rest happen at every place just named


@dataclass
class Reading:
    steps: list[Step]
    unknown_verbs: list[str] = field(default_factory=list)
    unknown_landmarks: list[tuple[str, Action | Condition]] = field(default_factory=list)


# -- clauses -----------------------------------------------------------------------------
def _match(words: list[str], i: int, phrases: tuple[tuple[str, ...], ...]) -> tuple[str, ...] | None:
    return next((p for p in sorted(phrases, key=len, reverse=True) if tuple(words[i:i + len(p)]) == p), None)


def _starts_step(words: list[str], i: int) -> bool:
    """Whether a new step may begin at words[i] (after "and" or a comma)."""
    lex = lexicon()
    if i >= len(words):
        return False
    w = words[i]
    if words[i:i + 2] in (["at", "each"], ["in", "each"], ["at", "every"], ["in", "every"]):
        return True  # "… and at each one say hi"
    if w in ("hang", "hook", "take", "pull", "swing", "bang", "chuck") and words[i + 1:i + 2] == ["a"] and \
            words[i + 2:i + 3] and words[i + 2] in ("left", "right", "u-turn", "uey"):
        return True  # "…, hang a right"
    return (lex.verb_kind(w) is not None or w in lex.photo_verbs or w in lex.unable or w in CONDITION_MARKERS
            or _match(words, i, ELSE_MARKERS) is not None or w in ("repeat", "do", "stop", "start", "try",
                                                                    "then", "keep", "every")
            or (w in ("make",) and i + 2 < len(words) and words[i + 2] in ("turn", "left", "right")))


def clauses(doc: Doc) -> list[Span]:
    """The utterance cut into steps at sentences and connectives ("then", "and then", "after that", …).

    A comma or "and" cuts only where a new step begins; the words of `say …`
    are never cut except by a sentence end or "then".
    """
    words = [t.lower_ for t in doc]
    cuts: list[tuple[int, int]] = []  # (start of removed words, end of removed words)
    i = 0
    in_say = False
    while i < len(words):
        w = words[i]
        if in_say and w in ("?", "!") and (i + 1 == len(words) or words[i + 1] in ("then", "and", ".", '"')):
            i += 1  # "say can I get a coffee please?": the question mark is part of what is said
            continue
        if w in (".", "!", "?", ";") or (i > 0 and doc[i].is_sent_start and not in_say):
            cuts.append((i, i + 1) if doc[i].is_punct else (i, i))
            in_say = False
            i += 1
            continue
        conn = _match(words, i, CONNECTIVES)
        if conn in (("next",), ("and", "next")) and not (_starts_step(words, i + len(conn))
                                                          or words[i + len(conn):i + len(conn) + 1] == [","]):
            conn = None  # "next to the crate" is a place, not a connective
        if conn is not None and not (conn == ("first",) and i > 0 and words[i - 1] not in (",", "and")):
            if conn == ("then",) and _inside_if(words, i):
                i += 1
                continue
            start = i - 1 if i > 0 and words[i - 1] == "," else i
            cuts.append((start, i + len(conn)))
            in_say = False
            i += len(conn)
            continue
        if i > 0 and w in ("otherwise", "else") and _match(words, i, ELSE_MARKERS):
            cuts.append((i - 1, i) if words[i - 1] == "," else (i, i))  # "… otherwise turn left": the else
            in_say = False
            i += 1
            continue
        if in_say and w == "and" and i + 1 < len(words) and words[i + 1] in ("that's", "then", "stop", "done",
                                                                              "after", "finally", "that"):
            cuts.append((i, i + 1))  # "say goodbye and that's the end"
            in_say = False
            i += 1
            continue
        if in_say and w in (",", "and") and _starts_step(words, i + 1) and words[i + 1] not in ("then",):
            cuts.append((i, i + 1))  # "say hello, go forward two meters": the say ends at the next step
            in_say = False
            i += 1
            continue
        if in_say:
            i += 1
            continue
        if w in ("say", "announce", "shout", "yell") or (w == "tell" and i + 1 < len(words)):
            in_say = True
        elif w == "and" and i + 1 < len(words) and words[i + 1] == "face" and words[i - 1:i] == ["turn"] \
                and (i == 1 or words[i - 2] in (",", ".", "then")):
            cuts.append((i - 1, i + 1))  # "turn and face south" is one step: Face
        elif w in (",", "and") and (_starts_step(words, i + 1) or (
                w == "and" and i + 1 < len(doc) and doc[i + 1].pos_ == "VERB" and doc[i + 1].tag_ == "VB"
                and words[i + 1] not in ("be", "have", "do", "see", "let", "make"))):
            cuts.append((i, i + 1))  # "… and water the plants": a verb of its own starts a step of its own
        elif w == "," and i + 1 < len(words) and words[i + 1] == "and" and _starts_step(words, i + 2):
            cuts.append((i, i + 2))
            i += 2
            continue
        i += 1
    spans: list[Span] = []
    strong: list[bool] = []
    pos = 0
    for start, end in [*cuts, (len(doc), len(doc))]:
        if start > pos:
            spans.append(doc[pos:start])
            strong.append(not spans[:-1] or _strong_cut(words, pos))
        pos = max(pos, end)
    kept = [(s, k) for s, k in zip(spans, strong, strict=True) if any(not t.is_punct for t in s)]
    _STRENGTH.clear()
    _STRENGTH.update({(s.start, s.end): k for s, k in kept})
    return [s for s, _ in kept]


_STRENGTH: dict[tuple[int, int], bool] = {}


def _strong_cut(words: list[str], pos: int) -> bool:
    """Whether the cut before words[pos] was a sentence end or a connective ("then", "after that"), not a
    comma or "and": a strong cut closes an open if/while/otherwise body."""
    j = pos - 1
    while j >= 0 and words[j] in (",",):
        j -= 1
    if j < 0:
        return True
    if words[j] in (".", "!", "?", ";"):
        return True
    return any(tuple(words[j - len(c) + 1:j + 1]) == c for c in CONNECTIVES if c not in (("first",),))


def _inside_if(words: list[str], i: int) -> bool:
    """ "if you see X then take a picture": that "then" belongs to the if."""
    j = i - 1
    while j >= 0 and words[j] not in (".", "!", "?", ";", "then", ","):
        if words[j] in ("if", "when", "whenever", "once"):
            return True
        j -= 1
    return False


# -- frames --------------------------------------------------------------------------------
class Reader:
    """Reads clauses into steps, remembering the last landmark for "it" and "there"."""

    def __init__(self, doc: Doc, world: object | None) -> None:
        self.doc = doc
        self.world = world
        self.last_landmark: tuple[str | None, str] | None = None
        self.unknown_verbs: list[str] = []
        self.unknown_landmarks: list[tuple[str, Action | Condition]] = []
        self.open: list[Step] | None = None  # the if/while/otherwise body that weak clauses still add to
        self.top: list[Step] = []
        self.every: float | None = None  # "every two meters, …": the leg length for the next look-for

    def read(self) -> Reading:
        steps = self.top
        for clause in clauses(self.doc):
            if _STRENGTH.get((clause.start, clause.end), True):
                self.open = None
            self._clause(clause, steps if self.open is None else self.open)
        _loop_steps(steps)  # now that every loop has all its body
        _at_each(steps)
        return Reading(steps, self.unknown_verbs, self.unknown_landmarks)

    # -- a clause ---------------------------------------------------------------------------
    def _clause(self, clause: Span, steps: list[Step]) -> None:
        words = [t.lower_ for t in clause]
        while words and (words[0] in (",", "and", "so", "also", "now", "first", "finally", "lastly", "next") or
                         (words[0] == "then" and len(words) > 1)):
            clause, words = clause[1:], words[1:]
        while len(words) > 1 and words[-1] in ("once", ".", "!") and words[-2] not in ("at",):
            clause, words = clause[:-1], words[:-1]  # "spin around once": once is how often, not a condition

        if not words:
            return
        text = " ".join(words)
        lex = lexicon()
        if words[0] in ("what", "where", "who", "why", "which", "whose", "how") and words[:2] != ["how", "about"]:
            return  # a question to the robot, not an instruction
        if _describes(words):
            return  # "there is an easel to your left", "is there a doorway on your left": not an instruction
        spoken = clause.text.lower().strip(" ,.!")  # "that's it" as written, not as tokens
        bare_stop = words[0] == "stop" and len(words) <= 2 and all(w in ("stop", "there", "now", ",") for w in words)
        if spoken in lex.end_phrases or text.strip(" ,.!") in lex.end_phrases or spoken == "you're done" or bare_stop:
            steps.append(Step("end", words=text))
            return
        if words[0] == "stop" and len(words) > 1 and (words[1] in CONDITION_MARKERS or words[1] in ("at", "in")):
            self._stop_when(clause[1:], steps)
            return
        else_marker = _match(words, 0, ELSE_MARKERS)
        if else_marker is not None:
            body = clause[len(else_marker):]
            while len(body) and body[0].lower_ in (",", "then"):
                body = body[1:]
            last_if = next((s for s in reversed(self.top) if s.kind == "if"), None)
            if last_if is not None:
                if last_if.orelse is None:
                    last_if.orelse = []
                self.open = last_if.orelse
                if len(body):
                    self._clause(body, last_if.orelse)
                return
        marker = CONDITION_MARKERS.get(words[0])
        if words[0] == "as" and not (len(words) > 2 and words[1:3] == ["long", "as"]):
            marker = None
        later = next((k for k in range(1, len(words)) if words[k] == "while" or words[k:k + 3] == ["as", "long", "as"]),
                     None)
        if marker is None and later is not None and words[0] not in ("say", "tell", "announce", "shout"):
            # "keep turning left while you can't see the barista": the loop said after what it repeats
            skip = 3 if words[later] == "as" else 1
            loop = Step("while", condition=self._condition(clause[later + skip:]), then=[], words=text)
            self._clause(clause[:later], loop.then)
            steps.append(loop)
            return
        if marker in ("if", "unless", "while"):
            self._conditional(clause, marker, steps)
            return
        after = _trailing_condition(words) if marker is None else None
        if after is not None:
            # "take a picture if you see the crate", "say hi if the barista is there": the step, then its guard
            condition = self._condition(clause[after + 1:])
            if words[after] == "unless":
                condition.negated = not condition.negated
            guarded = Step("if", condition=condition, then=[], words=text)
            self._clause(clause[:after], guarded.then)
            if guarded.then:
                steps.append(guarded)
                self.open = guarded.then
                return
        if marker == "until" and steps and steps[-1].kind == "actions" and steps[-1].actions:
            steps[-1].actions[-1].until = self._condition(clause[1:])
            return
        control = self._control(words)
        if control is not None:
            steps.append(control)
            return
        times = _trailing_count(words)
        if times is not None:  # "turn right twice", "say hello three times": that step, that often
            size, count = times
            self._clause(clause[:len(words) - size], steps)
            steps.append(Step("repeat", count=count - 1, scope="last", words=text))
            return
        if words[0] in ("to", "into", "through", "toward", "towards", "the") and steps and steps[-1].kind == "actions" \
                and steps[-1].actions and steps[-1].actions[-1].kind == "navigate":
            mark = self._landmark_in(clause)  # "drive to the kitchen and then to the lab"
            if mark is not None:
                steps.append(Step("actions", actions=[Action("navigate", landmark=mark[0], mention=mark[1],
                                                              words=text)], words=text))
                return
        if "every" in words:
            k = words.index("every")
            legs = [q for q in self.doc.spans["quantities"] if q.start == clause.start + k + 1
                    and q._.quantity[0] == "length"]
            if legs:  # "every two meters look for x": legs of that length until x is seen
                self.every = round(legs[0]._.quantity[1], 4)
                if steps and steps[-1].kind == "actions" and steps[-1].actions and \
                        steps[-1].actions[-1].missing == "distance":
                    steps.pop()  # "go forward and every two meters …": the legs are the going forward
                for part in (clause[:k], clause[legs[0].end - clause.start:]):
                    if any(not t.is_punct and t.lower_ not in ("stop", "and") for t in part):
                        self._clause(part, steps)
                return
        actions = self._actions(clause)
        if not actions and _unknown_verb_leads(clause):
            # "wave to the barista", "make me a cup of tea": an order the robot cannot carry out, said so
            what = " ".join(words[:7]).strip(" ,.?!")
            self.unknown_verbs.append(what)
            actions = [Action("unable", text=what, words=text)]
        if not actions and (steps is not self.top or self.top):
            unread = _content_words(clause)
            if unread and not _describes(words):
                # a clause that made no step, among clauses that did: said back, never dropped in silence
                what = " ".join(words[:7]).strip(" ,.?!")
                self.unknown_verbs.append(what)
                actions = [Action("unable", text=what, words=text)]
        if actions:
            each = bool(EACH.search(" ".join(words)))
            for a in actions:
                if a.kind == "say" and each:
                    a.text = EACH.sub("", a.text).strip(" ,")  # "say hi at every one": the words are "hi"
            steps.append(Step("actions", actions=actions, words=text, each=each))

    def _stop_when(self, rest: Span, steps: list[Step]) -> None:
        """ "go forward and stop when you see the crate": the move becomes a DoUntil."""
        words = [t.lower_ for t in rest]
        body = rest[1:] if words and words[0] in CONDITION_MARKERS else rest
        condition = self._condition(body) if words and words[0] in CONDITION_MARKERS else \
            self._reach(rest[1:] if words and words[0] in ("at", "in") else rest)
        last = steps[-1] if steps else None
        if last is not None and last.kind == "actions" and last.actions and last.actions[-1].until is None:
            last.actions[-1].until = condition
            if last.actions[-1].missing == "distance":
                last.actions[-1].missing = None
        else:
            steps.append(Step("end", words="stop"))

    def _conditional(self, clause: Span, marker: str, steps: list[Step]) -> None:
        words = [t.lower_ for t in clause]
        if marker == "while" and words[:3] == ["as", "long", "as"]:
            clause, words = clause[3:], words[3:]
        else:
            clause, words = clause[1:], words[1:]
        cond_end = self._condition_end(clause)
        condition = self._condition(clause[:cond_end])
        if marker == "unless":
            condition.negated = not condition.negated
        body_span = clause[cond_end:]
        body: list[Step] = []
        kind: Literal["if", "while"] = "while" if marker == "while" else "if"
        last = steps[-1].actions[-1] if steps and steps[-1].kind == "actions" and steps[-1].actions else None
        if kind == "if" and words[:1] != ["if"] and not condition.negated and last is not None and \
                last.missing == "distance" and last.until is None and condition.kind in ("stop", "visible", "obstacle"):
            # "drive forward and when you reach the door take a photo": the drive goes until then
            last.until, last.missing = condition, None
            if len(body_span):
                self._clause(body_span, steps)
            self.open = None
            return
        if kind == "if" and not condition.negated and _already_holds(condition, steps):
            # "go to the lab. when you get there take a picture": the previous step makes it true
            if len(body_span):
                self._clause(body_span, steps)
            self.open = None
            return
        step = Step(kind, condition=condition, then=body, words=" ".join(words))
        steps.append(step)
        if len(body_span):
            self._clause(body_span, body)
        self.open = body

    def _condition_end(self, clause: Span) -> int:
        """Where a condition ends and the action it guards begins (in the same clause).

        After the condition's object (its first landmark), an action verb starts the body ("if you see
        the shovel take a picture"); otherwise a comma or "then" does.
        """
        words = [t.lower_ for t in clause]
        lex = lexicon()
        landmarks = [s for s in self.doc.spans["landmarks"] if clause.start <= s.start < clause.end]
        start = landmarks[0].end - clause.start if landmarks else 1
        ends = {tuple(p.split()) for p in lex.end_phrases} | {("you", "are", "done"), ("you're", "done"),
                                                               ("you", "'re", "done")}
        for i in range(1, len(words)):
            w = words[i]
            if w in (",", "then"):
                return i + 1
            if i >= start and tuple(words[i:]) in ends:
                return i  # "if the door is closed you're done"
            if i < start:
                continue
            prev = words[i - 1]
            if prev in ("to", "can", "not", "n't", "'t", "will", "'ll") and lex.verb_kind(w) == "move":
                continue  # "if you can go", "until I tell you to go": still the condition
            if w == "stop" and (i + 1 == len(words) or words[i + 1] in (",", ".", "there")):
                return i  # "if you see the crate stop, otherwise …"
            if words[i:i + 2] in (["try", "again"], ["start", "over"], ["start", "again"]):
                return i  # "if you can't see the crate try again"
            if lex.verb_kind(w) in ("turn", "move") and words[i + 1:i + 2] and \
                    lex.direction(words[i + 1]) in ("left", "right", "forward", "back", "around"):
                return i  # "if there's an obstacle turn right" (even when the parse made "obstacle turn" a noun)
            if w in ("keep", "continue") and i + 1 < len(words) and words[i + 1].endswith("ing") and \
                    (lex.verb_kind(clause[i + 1].lemma_.lower()) or lex.verb_kind(words[i + 1][:-3])
                     or clause[i + 1].lemma_.lower() in lex.photo_verbs):
                return i  # "as long as there's a crate ahead keep going": the body begins at "keep"
            if w == "look" and words[i + 1:i + 2] == ["at"]:
                return i  # "if you see the barista look at her and take a picture": the body begins at "look"
            acting = lex.verb_kind(w) is not None and w not in ("get", "come", "keep", "hold", "stay", "stop", "look",
                                                               "check", "find", "see", "reach")
            photo = w in lex.photo_verbs and any(x in lex.photo_nouns for x in words[i:i + 4])
            if acting or photo:
                return i
        return len(words)

    # -- conditions ---------------------------------------------------------------------------
    def _condition(self, span: Span) -> Condition:
        spelled = {"n't": "not", "nt": "not", "ca": "can", "wo": "will", "'re": "are", "'m": "am"}
        words = [spelled.get(t.lower_, t.lower_) for t in span if t.lower_ not in (",", "then")]
        lex = lexicon()
        negated = False
        for neg in (("do", "not"), ("don't",), ("dont",), ("can", "not"), ("can't",), ("cannot",), ("not",),
                    ("doesn't",), ("isn't",), ("aren't",), ("isnt",), ("cant",), ("doesnt",), ("arent",),
                    ("out", "of", "sight"), ("out", "of", "view"), ("no", "longer"), ("nowhere",)):
            if any(tuple(words[i:i + len(neg)]) == neg for i in range(len(words))):
                negated = True
                break
        # the person's word: "until I say stop", "until I tell you to stop"
        for i, w in enumerate(words):
            if (w in ("say", "says", "tell", "shout", "yell") and words[:1] in (["i"], ["someone"], ["you"])) or \
                    (w in ("say", "tell") and i > 0 and words[i - 1] == "i"):
                rest = [x for x in words[i + 1:] if x not in ("you", "to", "so", "it", '"', "'")]
                return Condition("told", text=rest[0] if rest else "stop")
        if any(w in ("move", "go") for w in words) and negated and ("anymore" in words or "further" in words
                                                                   or "forward" in words or "farther" in words):
            return Condition("obstacle")
        if "stuck" in words or "blocked" in words:
            return Condition("obstacle")
        if ("nothing" in words and any(w in ("front", "ahead", "way") for w in words)) or \
                ("clear" in words and any(w in ("way", "path", "road") for w in words)):
            return Condition("obstacle", negated=True)  # "if there is nothing in front of you"
        if any(w in lex.blocked for w in words) and not any(w in lex.see for w in words[:1]) and (
                not self._landmark_in(span)
                or all(w in lex.blocked or w not in self._landmark_words(span) for w in words)):
            lengths = [q for q in self.doc.spans["quantities"] if span.start <= q.start < span.end
                       and q._.quantity[0] == "length"]
            far = round(lengths[0]._.quantity[1], 4) if lengths and any(
                w in ("within", "away", "from", "of", "short", "off") for w in words) else None
            # "until you're a foot from the wall": that far from it (the default half a metre only when unsaid)
            return Condition("obstacle", negated=negated and any(w in lex.see for w in words),
                             distance=far if far is not None else 0.5)
        within = self._within(span)
        if within is not None:
            within.negated = negated  # "while you're not within two feet of the crate"
            return within
        if ("out" in words and "sight" in words) or ("out" in words and "view" in words):
            mark = self._landmark_in(span)
            if mark is not None:  # "as long as the water bottle is out of sight"
                return Condition("visible", landmark=mark[0], mention=mark[1], negated=True)
        if any(w in lex.see or (w.endswith("s") and w[:-1] in lex.see) for w in words):
            mark = self._landmark_in(span)
            if mark is not None:
                name, mention = mark
                return Condition("visible", landmark=name, mention=mention, negated=negated)
        reaching = any(w in lex.reach or w in ("get", "arrive", "at", "to", "next", "reached", "reaching")
                       or w.rstrip("es") in lex.reach for w in words)
        people = ("someone", "somebody", "anyone", "anybody", "nobody", "no one", "everyone", "everybody", "people",
                  "a person", "he", "she", "they")
        if reaching and words[:1] and (words[0] in people or " ".join(words[:2]) in people):
            reaching = False  # "if someone is at the door": where a person is, not where the robot is
        if reaching:
            mark = self._landmark_in(span)
            if mark is not None:
                name, mention = mark
                if name in lex.blocked or (mention.split()[-1:] and mention.split()[-1] in lex.blocked):
                    return Condition("obstacle")
                return Condition("stop", landmark=name, mention=mention, negated=negated)
        mark = self._landmark_in(span)  # "if the door is open go through it": "it" is the door
        seeable = ("view", "sight", "visible", "around", "there", "here", "ahead", "present", "nearby", "appears",
                   "appear", "shows", "show", "front", "seen", "spotted", "about", "anywhere", "close")
        states = ("open", "closed", "shut", "on", "off", "hot", "cold", "busy", "free", "empty", "full", "working",
                  "broken", "ready", "locked", "clean", "dirty", "done", "asleep", "awake", "happy", "available")
        if mark is not None and (mark[0] is not None or self.world is None) and \
                any(w in seeable for w in words) and not any(w in states for w in words):
            # "while the blue cone is in view", "if the barista is around": the camera can tell
            return Condition("visible", landmark=mark[0], mention=mark[1], negated=negated)
        if negated:
            words = [w for w in words if w not in ("not", "don't", "doesn't", "isn't", "aren't")]
        return Condition("asked", text=_question(words), negated=negated, mention=mark[1] if mark else "")

    def _reach(self, span: Span) -> Condition:
        """ "stop at the door": being there, or the wall ahead."""
        lex = lexicon()
        mark = self._landmark_in(span)
        if mark is None:
            return Condition("obstacle") if any(t.lower_ in lex.blocked for t in span) else \
                Condition("asked", text=_question([t.lower_ for t in span]))
        name, mention = mark
        if name in lex.blocked or (mention.split()[-1:] and mention.split()[-1] in lex.blocked):
            return Condition("obstacle")
        return Condition("stop", landmark=name, mention=mention)

    def _within(self, span: Span) -> Condition | None:
        words = [t.lower_ for t in span]
        quantities = [q for q in self.doc.spans["quantities"] if span.start <= q.start < span.end
                      and q._.quantity[0] == "length"]
        if quantities and any(w in ("within", "shy", "away", "from", "of", "short") for w in words):
            mark = self._landmark_in(span)
            if mark is not None:
                name, mention = mark
                return Condition("stop", landmark=name, mention=mention, distance=round(quantities[0]._.quantity[1], 4))
        return None

    # -- landmarks -------------------------------------------------------------------------------
    def _landmark_words(self, span: Span) -> set[str]:
        out: set[str] = set()
        for s in self.doc.spans["landmarks"]:
            if span.start <= s.start < span.end:
                out.update(t.lower_ for t in s)
        return out

    def _landmark_in(self, span: Span, after: int | None = None) -> tuple[str | None, str] | None:
        """The first landmark mentioned in `span` (after token index `after`): (canonical name, words)."""
        for s in self.doc.spans["landmarks"]:
            if span.start <= s.start < span.end and (after is None or s.start > after):
                self.last_landmark = (s._.landmark, s.text)
                return s._.landmark, s.text
        for t in span:
            if t.lower_ in REFERENCE_WORDS and (after is None or t.i > after) and self.last_landmark is not None \
                    and t.lower_ != "that":
                return self.last_landmark
        return None

    # -- control words ------------------------------------------------------------------------------
    def _control(self, words: list[str]) -> Step | None:
        text = " ".join(words)
        numbers = [float(w) for w in words if _is_number(w)]
        starts = words[0] in ("repeat", "do", "again", "once", "twice", "thrice", "and") or _is_number(words[0]) \
            or words[:2] in (["one", "more"], ["all", "over"])
        if starts and ("repeat" in words or "again" in words or "times" in words or "time" in words or "once" in words
                       or words[0] in ("twice", "thrice") or text in ("once more", "one more time")):
            if "again" in words and words[0] == "try":
                return Step("goto", target="previous", words=text)
            more = "more" in words or "again" in words or "additional" in words
            if "twice" in words:
                count = 2
            elif "thrice" in words:
                count = 3
            elif numbers and ("times" in words or "time" in words):
                count = int(numbers[0])
            elif "again" in words or words == ["repeat"] or (words[:2] in (["repeat", "that"], ["repeat", "it"]) \
                    and len(words) <= 3) or "once" in words:
                count, more = 1, True
            else:
                return None
            if words[0] not in ("repeat", "do") and not ("times" in words or "twice" in words or "again" in words
                                                           or "time" in words):
                return None
            if words[0] == "do" and len(words) > 1 and words[1] not in ("that", "it", "this", "the", "again",
                                                                         "twice", "thrice", "all", "everything",
                                                                         "those", "these"):
                return None
            return Step("repeat", count=count if more else max(count - 1, 0), words=text)
        if text in ("start over", "start again", "start from the beginning", "begin again", "go back to the start",
                    "go back to the beginning", "start over again", "from the top", "do it all again",
                    "do everything again", "start all over"):
            return Step("goto", target="start", words=text)
        if text in ("try again", "try that again", "try it again"):
            return Step("goto", target="previous", words=text)
        if "step" in words and (words[:3] in (["go", "back", "to"], ["return", "to", "step"], ["jump", "back", "to"],
                                              ["loop", "back", "to"], ["skip", "back", "to"], ["head", "back", "to"])
                                or words[0] in ("goto",)
                                or words[:2] in (["back", "to"], ["jump", "to"], ["repeat", "from"], ["loop", "to"])):
            k = words.index("step")
            if k + 1 < len(words) and words[k + 1] in ("number", "no", "#"):
                k += 1
            nxt = words[k + 1] if k + 1 < len(words) else ""
            prev = words[k - 1] if k > 0 else ""
            from .numbers import ORDINALS

            if _is_number(nxt):
                return Step("goto", target=int(float(nxt)), words=text)
            if prev in ORDINALS:
                return Step("goto", target=ORDINALS[prev], words=text)
        return None

    # -- actions -------------------------------------------------------------------------------------
    def _actions(self, clause: Span) -> list[Action]:
        lex = lexicon()
        words = [t.lower_ for t in clause]
        lemmas = [t.lemma_.lower() for t in clause]
        text = clause.text
        # until/when inside the clause belongs to the action
        until_at = next((i for i, w in enumerate(words) if w in ("until", "till", "til")
                         or (w in ("when", "once") and i > 0 and words[i + 1:i + 2] not in (
                             ["to"], ["more"], ["left"], ["right"], ["around"], [","], ["again"], ["and"]))), None)
        body = clause[:until_at] if until_at is not None else clause
        until = self._condition(clause[until_at + 1:]) if until_at is not None else None
        if until is not None and not any(not t.is_punct for t in clause[until_at + 1:]):  # type: ignore[operator]
            until = Condition("asked", text="")  # "go forward until": until what? (a hole)
        bwords = words[: len(body)]
        blemmas = lemmas[: len(body)]
        # the verb: "keep going" reads as "go"
        kind, verb_at = self._verb(bwords, blemmas)
        quantities = [q for q in self.doc.spans["quantities"] if body.start <= q.start < body.end]
        lengths = [q._.quantity[1] for q in quantities if q._.quantity[0] == "length"]
        angles = [q._.quantity[1] for q in quantities if q._.quantity[0] == "angle"]
        times = [q._.quantity[1] for q in quantities if q._.quantity[0] == "time"]
        directions = [d for d in (lex.direction(w) for w in bwords) if d is not None]
        compass = _compass(bwords)
        v = w = 0.5
        if any(x in ("slowly", "slow", "carefully", "gently") for x in bwords):
            v = w = 0.2
        if any(x in ("quickly", "fast", "quick", "rapidly", "speedily") for x in bwords):
            v, w = 0.7, 3.0
        if kind == "unable":
            what = " ".join(bwords[verb_at:verb_at + 7]).strip(" ,.?!")
            self.unknown_verbs.append(what)
            return [Action("unable", text=what, words=text)]
        if kind is None:
            if any(x in lex.unable for x in bwords[:2]):
                at = next(k for k, x in enumerate(bwords[:2]) if x in lex.unable)
                what = " ".join(bwords[at:at + 7]).strip(" ,.?!")
                self.unknown_verbs.append(what)
                return [Action("unable", text=what, words=text)]
            if lengths or (directions and directions[0] in ("forward", "back")):
                kind = "move"
            elif angles or directions:
                kind = "turn"
            elif compass:
                kind = "face"
            else:
                if bwords and clause[0].pos_ == "VERB" and clause[0].dep_ == "ROOT" and len(bwords) <= 4 \
                        and bwords[0] not in ("is", "are", "was", "there", "it", "i", "you", "we", "thank", "thanks",
                                              "cheers", "please", "sorry", "excuse", "hello", "hi", "bye"):
                    self.unknown_verbs.append(bwords[0])
                    return [Action("unable", words=text)]
                if self.top and len(bwords) <= 6 and clause[0].pos_ in ("VERB", "NOUN") and \
                        clause[0].lower_ not in lex.fillers and any(t.pos_ == "NOUN" for t in clause[1:]) and \
                        not _describes(bwords):
                    # "go into the lab and water the plants": a verb the lexicon does not know, after steps it
                    # did read, is said back as something it cannot do rather than dropped
                    what = " ".join(bwords[:7]).strip(" ,.?!")
                    self.unknown_verbs.append(what)
                    return [Action("unable", text=what, words=text)]
                return []
        problem = _unusable(kind, lengths, angles, times)
        if problem is not None:  # "turn left zero degrees", "move forward minus three meters": asked, not guessed
            return [Action("unable", text=problem, missing="number", words=text)]
        action: Action
        if kind == "photo":
            actions: list[Action] = []
            if compass:
                actions.append(Action("face", heading=compass[0], words=text))
            of = next((i for i, x in enumerate(bwords) if x == "of" and i > verb_at), None)
            aimed = self._landmark_in(body, after=body.start + of) if of is not None and not compass else None
            generic = ("yourself", "me", "us", "everyone", "it", "object", "objects", "thing", "things", "stuff",
                       "scene", "view", "area", "surroundings", "whatever", "everything", "something", "front")
            if aimed is not None and aimed[0] is None and aimed[1].lower().split()[-1:] and \
                    aimed[1].lower().split()[-1] in generic:
                aimed = None  # "a picture of the object on your left": no landmark to face
            count = next((int(x) for x in bwords[verb_at + 1:verb_at + 4] if x.isdecimal() and 1 < int(x) <= 20), 1)
            if any(bwords[k:k + 3] == ["a", "couple", "of"] for k in range(verb_at, verb_at + 3)):
                count = 2
            if aimed is not None and not any(x in generic[:5] for x in bwords[of:]):
                # "take a picture of the barista": face the barista first, so the picture is of it;
                # "pictures of the red cone and the blue cone": each in turn
                for name, mention in [aimed, *self._more_landmarks(body, aimed[1])]:
                    actions.append(Action("look_at", landmark=name, mention=mention, words=text))
                    actions += [Action("photo", words=text) for _ in range(count)]
                return actions
            actions += [Action("photo", words=text) for _ in range(count)]  # "take two pictures"
            return actions
        if kind == "say":
            said = self._say_text(clause, verb_at)
            asked_for = re.match(r"^(?:(?:the|a|an) [\w ]+?|him|her|them|someone|somebody|anyone|people|everyone) "
                                 r"for (.+)$", said, flags=re.IGNORECASE) if bwords[verb_at] == "ask" else None
            whom = ""
            if asked_for:  # "ask the barista for a latte": asking for it, of whoever is there
                whom = said[:asked_for.start(1) - len(" for ")]
                said = f"for {asked_for.group(1)}"
            if bwords[verb_at] == "ask" and said.lower().startswith("for "):
                said = f"Can I get {said[4:]} please?"  # "ask for a coffee", as the paper's robot does
            return [Action("say", text=said, words=text, mention=whom, missing=None if said else "text")]
        if kind == "wait":
            if times:
                return [Action("wait", seconds=round(times[0], 4), until=until, words=text)]
            if until is not None:
                return [Action("wait", seconds=1.0, until=until, words=text)]
            return [Action("wait", missing="duration", words=text)]
        if kind == "search":
            # "search in the corridor for the jar": what is looked for follows "for", wherever it comes
            sought = next((k for k in range(verb_at + 1, len(bwords)) if bwords[k] == "for"), verb_at)
            mark = self._landmark_in(body, after=body.start + sought) or \
                self._landmark_in(body, after=body.start + verb_at)
            sign = -1.0 if "right" in directions else 1.0
            where = self._landmark_in(body[:sought], after=body.start + verb_at) if sought != verb_at else None
            going: list[Action] = []
            if mark is not None and where is not None and where[1] != mark[1]:
                # "search the kitchen for the barista": go there, then look around for it
                go = Action("navigate", landmark=where[0], mention=where[1], words=text)
                if where[0] is None:
                    self.unknown_landmarks.append((where[1], go))
                going = [go]
            if mark is not None:
                cond = Condition("visible", landmark=mark[0], mention=mark[1])
                if self.every is not None:  # "every two meters look for x": drive legs until it is seen
                    leg, self.every = self.every, None
                    return [Action("move", dx=leg, v=v, w=w, until=cond, words=text)]
                return going + [Action("turn", dtheta=sign * 0.2618, v=v, w=w, until=c, words=text)
                                for c in [cond, *(Condition("visible", landmark=n, mention=m)
                                                  for n, m in self._more_landmarks(body, mark[1]))]]
            if "around" in directions:
                return [Action("turn", dtheta=6.2832, v=v, w=w, words=text)]
            if directions and directions[0] in ("left", "right"):
                return [Action("turn", dtheta=sign * 1.5708, v=v, w=w, words=text)]
            return [Action("turn", missing="direction", v=v, w=w, words=text)]
        if kind == "face" or (kind == "turn" and compass and not angles):
            if compass:
                return [Action("face", heading=compass[0], words=text)]
            mark = self._landmark_in(body, after=body.start + verb_at)
            if mark is not None:
                cond = Condition("visible", landmark=mark[0], mention=mark[1])
                return [Action("turn", dtheta=0.2618, v=v, w=w, until=cond, words=text)]
            if directions and directions[0] in ("left", "right", "around", "back"):
                kind = "turn"
            else:
                return [Action("face", missing="heading", words=text)]
        if kind == "turn":
            sign = {"left": 1.0, "right": -1.0}.get(next((d for d in directions if d in ("left", "right")), ""), 0.0)
            spin = any(x in ("spin", "spins", "spinning", "360") for x in bwords) or \
                (bwords[:2] == ["do", "a"] and "360" in bwords)
            if until is not None:
                return [Action("turn", dtheta=(sign or 1.0) * 0.2618, v=v, w=w, until=until, words=text)]
            if angles:
                theta = angles[0]
                if sign == 0.0:
                    if ("around" in directions and not any(d in ("left", "right") for d in directions)) or \
                            round(theta, 4) in (3.1416, 6.2832):  # half and whole turns end the same either way
                        return [Action("turn", dtheta=round(theta, 4), v=v, w=w, words=text)]
                    return [Action("turn", dtheta=round(theta, 4), v=v, w=w, missing="direction", words=text)]
                return [Action("turn", dtheta=round(sign * theta, 4), v=v, w=w, words=text)]
            bare = next((float(x) for x in bwords if x in ("90", "180", "270")), None)
            if bare is None:  # "turn left sixty": a bare number with a turn is degrees
                bare = next((float(x) for x in bwords if x.isdecimal() and 0 < int(x) <= 360), None)
            if bare is not None and not spin:  # "do a one eighty"
                return [Action("turn", dtheta=round((sign or 1.0) * bare * 0.017453292519943295, 4), v=v, w=w,
                               words=text)]
            if spin or "360" in bwords:
                return [Action("turn", dtheta=(sign or 1.0) * 6.2832, v=v, w=w, words=text)]
            if "around" in directions or "back" in directions:
                return [Action("turn", dtheta=(-1.0 if sign < 0 else 1.0) * 3.1416, v=v, w=w, words=text)]
            if sign and any(x in SMALL for x in bwords):  # "turn slightly right": not a quarter turn; how far?
                return [Action("unable", text="tell how far “" + next(x for x in bwords if x in SMALL) +
                               "” is: say the angle, for example turn right 15 degrees", missing="number",
                               words=text)]
            if sign:
                return [Action("turn", dtheta=sign * 1.5708, v=v, w=w, words=text)]
            return [Action("turn", missing="direction", v=v, w=w, words=text)]
        # move (and navigate)
        target = self._target(body, verb_at)
        if target is not None:
            name, mention = target
            if name in lex.blocked or (mention.split()[-1:] and mention.split()[-1] in lex.blocked):
                return [Action("move", dx=1.0, v=v, w=w, until=Condition("obstacle"), words=text)]
            action = Action("navigate", landmark=name, mention=mention, until=until, words=text)
            if name is None:
                self.unknown_landmarks.append((mention, action))
            out = [action]
            first = next((s for s in self.doc.spans["landmarks"] if s.text == mention and body.start <= s.start), None)
            for s in self.doc.spans["landmarks"] if first is not None else ():  # "the kitchen and the lab": each
                assert first is not None
                between = [t.lower_ for t in self.doc[first.end:s.start]] if s.start >= first.end else []
                if body.start <= s.start < body.end and s.start > first.start and between and \
                        all(t in ("and", ",", "then", "the", "to", "also", "after", "that") for t in between):
                    more = Action("navigate", landmark=s._.landmark, mention=s.text, words=text)
                    if s._.landmark is None:
                        self.unknown_landmarks.append((s.text, more))
                    out.append(more)
                    first = s
            return out
        back = "back" in directions or bwords[:1] == ["back"] or "backwards" in bwords or \
            any(x.startswith("revers") or x == "backing" for x in bwords)
        if angles and not lengths and until is None:  # "move thirty degrees right": degrees mean turning
            sign = {"left": 1.0, "right": -1.0}.get(next((d for d in directions if d in ("left", "right")), ""), 0.0)
            if sign:
                return [Action("turn", dtheta=round(sign * angles[0], 4), v=v, w=w, words=text)]
            return [Action("turn", dtheta=round(angles[0], 4), v=v, w=w, missing="direction", words=text)]
        if until is None and not lengths and (" as far as " in f" {text} " or "as far as you" in text or
                                               "until you can't" in text or "till you can't" in text):
            until = Condition("obstacle")  # "as far as you can": until something is in the way
        side = next((d for d in directions if d in ("left", "right")), None)
        actions = []
        if compass:
            actions.append(Action("face", heading=compass[0], words=text))
        if lengths:
            d = round(lengths[0], 4)
            if side is not None and not back:
                action = Action("move", dy=d if side == "left" else -d, v=v, w=w, until=until, words=text)
            else:
                action = Action("move", dx=-d if back else d, v=v, w=w, until=until, words=text)
        elif until is not None:
            action = Action("move", dx=-1.0 if back else 1.0, v=v, w=w, until=until, words=text)
        elif side is not None and not back:
            action = Action("move", dy=1.0 if side == "left" else -1.0, v=v, w=w, missing="distance", words=text)
        else:
            action = Action("move", dx=-1.0 if back else 1.0, v=v, w=w, missing="distance", words=text)
        actions.append(action)
        return actions

    def _more_landmarks(self, body: Span, mention: str) -> list[tuple[str | None, str]]:
        """The landmarks said after `mention` and joined to it ("the red cone and the blue cone")."""
        spans = [s for s in self.doc.spans["landmarks"] if body.start <= s.start < body.end]
        first = next((k for k, s in enumerate(spans) if s.text == mention), None)
        out: list[tuple[str | None, str]] = []
        if first is None:
            return out
        prev = spans[first]
        for s in spans[first + 1:]:
            between = [t.lower_ for t in self.doc[prev.end:s.start]]
            if not between or not all(t in ("and", ",", "then", "the", "also", "of", "one", "a") for t in between):
                break
            out.append((s._.landmark, s.text))
            prev = s
        return out

    def _verb(self, words: list[str], lemmas: list[str]) -> tuple[str | None, int]:
        lex = lexicon()
        for i, (w, lemma) in enumerate(zip(words, lemmas, strict=True)):
            if w in lex.photo_nouns and i <= 2 and (i == 0 or words[i - 1] in ("a", "an", "another", "one")) and \
                    not any(lex.verb_kind(x) for x in words[:i]):
                return "photo", i  # "then a picture of the crate": the verb said once for both
            if (w in lex.photo_verbs or lemma in lex.photo_verbs) and \
                    any(x in lex.photo_nouns for x in words[i + 1:i + 5]):
                return "photo", i
            if w in lex.photo_nouns and w in ("photograph", "snap") and i == 0:
                return "photo", i
            if w in ("keep", "continue") and i + 1 < len(words) and words[i + 1].endswith("ing"):
                if lemmas[i + 1] in lex.photo_verbs and any(x in lex.photo_nouns for x in words[i + 2:i + 5]):
                    return "photo", i + 1  # "keep taking pictures"
                inner = lex.verb_kind(lemmas[i + 1]) or lex.verb_kind(words[i + 1][:-3])
                if inner is not None:
                    return ("search" if inner == "look" else inner), i + 1
            if w == "make" and i + 2 < len(words) and "turn" in words[i + 1:i + 4]:
                return "turn", i
            if w == "turn" and (words[i + 1:i + 2] in (["on"], ["off"]) or (
                    words[i + 1:i + 2] in (["it"], ["them"], ["this"], ["that"]) and words[i + 2:i + 3] in (["on"],
                                                                                                      ["off"]))):
                return "unable", i  # "turn it off" is not a turn, and not something it can do
            if w == "tell" and i + 1 < len(words) and words[i + 1] in ("me", "us"):
                return None, i  # "tell me what you see": a question, not something to say
            if w in ("do", "doing", "pull", "make") and any(x in ("90", "180", "270", "360")
                                                            for x in words[i + 1:i + 3]):
                return "turn", i  # "do a 360", "pull a one eighty"
            kind = lex.verb_kind(w) or lex.verb_kind(lemma)
            if kind is not None:
                if kind == "look":
                    if w in ("check", "see") and i + 1 < len(words) and words[i + 1] in ("if", "whether", "that") \
                            and not any(x in lex.see or x in ("there", "visible", "view", "sight")
                                        for x in words[i + 2:i + 6]):
                        return "unable", i  # "check whether the oven is hot": nothing here can tell
                    if lemma in ("find", "locate", "seek", "hunt") or w in ("find", "locate", "seek", "hunt"):
                        return "search", i  # "find the water bottle": turn until it is seen
                    if i + 1 < len(words) and words[i + 1] in ("for", "at", "around", "left", "right", "if",
                                                                "whether", "out"):
                        return "search", i
                    if w in ("search", "scan", "explore", "hunt") and "for" in words[i + 1:i + 8]:
                        return "search", i  # "search in the corridor for the jar"
                    continue
                if kind == "move" and w in ("get",) and not (i + 1 < len(words) and words[i + 1] in ("to", "back")):
                    continue
                return kind, i
            if w in lex.unable and i <= 1:
                return None, i
        return None, 0

    def _target(self, body: Span, verb_at: int) -> tuple[str | None, str] | None:
        """ "go to the kitchen", "head toward it", "return to landmark 2", "approach the crate"."""
        words = [t.lower_ for t in body]
        if verb_at < len(words) and words[verb_at] in ("approach", "navigate", "return", "visit", "tour"):
            mark = self._landmark_in(body, after=body.start + verb_at)
            if mark is not None:
                return mark
        for i, w in enumerate(words):
            if w in ("to", "toward", "towards", "through", "into", "thru") and i >= verb_at:
                nxt = words[i + 1:i + 2]
                if nxt and (nxt[0] in ("your", "the") and i + 2 < len(words)
                            and lexicon().direction(words[i + 2]) in ("left", "right", "back")):
                    continue  # "to your right", "to the left" (but "to the front desk" is a place)
                mark = self._landmark_in(body, after=body.start + i)
                if mark is not None:
                    return mark
        return None

    @staticmethod
    def _say_text(clause: Span, verb_at: int) -> str:
        words = clause[verb_at + 1:]
        text = words.text.strip()
        if clause[verb_at].lower_ in ("tell", "ask"):  # "tell them I'm charging": what is said, not to whom
            for person in ("them that ", "them ", "him that ", "him ", "her that ", "her ", "everyone that ",
                           "everyone ", "everybody ", "people ", "us ", "me ", "the person ", "whoever is there ",
                           "whoever's there "):
                if text.lower().startswith(person):
                    text = text[len(person):]
                    break
        for lead in ("out loud ", "aloud ", "the words ", "that ", ": "):
            if text.lower().startswith(lead):
                text = text[len(lead):]
        text = text.strip(" \"'“”:,.")
        if text.lower() in ("something", "anything", "a thing", "stuff", "a few words", "some words", "a word",
                            "something nice", "something to them", "something for me"):
            return ""  # "say something": what to say is still to be asked
        return text


EACH = re.compile(r"\b(?:at|in) (?:each|every)(?: one| of them| place| room| stop| spot| location)?\b|"
                  r"\beach (?:one|place|room|time)\b|\beverywhere\b|\bat all of them\b")


def _at_each(steps: list[Step]) -> None:
    """ "go to the kitchen and the lab and take a picture at each": the places said just before, each followed
    by the steps said with "at each" (and what comes after them)."""
    at = next((i for i, s in enumerate(steps) if s.each), None)
    if at is None:
        return
    j, places = at, list[Action]()
    while j > 0 and steps[j - 1].kind == "actions" and steps[j - 1].actions and \
            all(a.kind == "navigate" for a in steps[j - 1].actions):
        places = steps[j - 1].actions + places
        j -= 1
    if len(places) < 2:
        return
    tail = steps[at:]
    rebuilt = steps[:j]
    for place in places:
        rebuilt.append(Step("actions", actions=[place], words=place.words))
        rebuilt.extend(copy.deepcopy(tail))
    steps[:] = rebuilt


SPARE = {"please", "thanks", "thank", "okay", "ok", "robot", "there", "here", "now", "then", "again", "too", "also",
         "just", "really", "way", "bit", "lot", "thing", "time", "moment", "second", "sec", "guess", "think", "mean",
         "sure", "right", "alright", "yeah", "yes", "no", "stuff", "one", "cool", "great", "good", "nice",
         "fine", "awesome", "perfect", "done", "finished", "go", "stop", "wait", "hello", "hi", "hey", "send", "end",
         "over", "back", "s", "cheers", "ta", "mate", "buddy", "pal", "lovely", "brilliant", "ace", "sweet"}


def _content_words(clause: Span) -> list[str]:
    """The words of a clause that carry meaning (nouns, verbs, adjectives), fillers and politeness aside."""
    lex = lexicon()
    return [t.lower_ for t in clause if t.pos_ in ("VERB", "NOUN", "PROPN", "ADJ") and t.lower_ not in SPARE
            and t.lower_ not in lex.fillers and not t.is_punct and len(t.lower_) > 1]


def _loop_steps(steps: list[Step], inside: bool = False) -> None:
    """Inside a while loop, an action with no amount is one step of the loop: driving a metre (no "how far?"),
    turning 15° (the step of a turn until something is seen), to the left when no side is said."""
    for step in steps:
        if step.kind in ("if", "while"):
            _loop_steps(step.then, inside or step.kind == "while")
            _loop_steps(step.orelse or [], inside)
        if not inside:
            continue
        for a in step.actions if step.kind == "actions" else ():
            if a.kind == "move" and a.missing == "distance" and a.until is None:
                a.missing = None
            if a.kind == "turn" and a.until is None and a.missing == "direction" and \
                    not any(x.isdecimal() for x in a.words.split()):
                a.dtheta, a.missing = 0.2618, None  # "keep turning while …": no side given, to the left
            if a.kind == "turn" and a.until is None and abs(a.dtheta) == 1.5708 and \
                    not any(x.isdecimal() or x in ("degrees", "degree", "quarter", "ninety") for x in a.words.split()):
                a.dtheta = 0.2618 if a.dtheta > 0 else -0.2618  # a loop turns a step at a time, looking


SUBJECTS = {"you", "the", "there", "there's", "it", "it's", "anyone", "anybody", "someone", "somebody", "nobody",
            "everyone", "a", "an", "they", "i", "we", "your", "its", "no", "nothing"}


def _trailing_condition(words: list[str]) -> int | None:
    """Where "A if C" turns from the step to its condition: an "if" or "unless" after an action, before a subject
    ("say hi if you can see the barista"); None when the words have no such guard."""
    for k in range(2, len(words) - 2):
        if words[k] in ("if", "unless") and words[k + 1] in SUBJECTS and words[k - 1] not in ("as", "even", "what",
                                                                                            "only", ","):
            return k
    return None


# Verbs that lead what a person says about the session or the talk, not an order for the robot.
TALK_VERBS = {"forget", "mind", "hang", "hold", "let", "guess", "imagine", "think", "mean", "know", "excuse", "pardon",
              "thank", "cancel", "undo", "save", "name", "repeat", "start", "finish", "stop", "show", "read",
              "listen", "look", "see", "wait", "relax", "calm", "chill", "remember", "store", "use", "run", "try",
              "do", "delete", "remove", "change", "replace", "insert", "move", "swap", "add", "skip",
              "scrap", "ignore", "continue", "resume", "keep", "go", "say", "tell", "make", "get", "have",
              "be", "is", "are", "am", "sorry", "please", "thanks", "hi", "hello", "bye", "cheers", "nevermind",
              "describe", "explain", "list", "help", "call", "redo", "restart", "reset", "clear", "erase", "end",
              "shut", "quit", "exit", "pause", "play", "check", "hear", "trust", "believe", "wonder", "like",
              "love", "want", "need", "hope", "bet", "suppose", "reckon", "consider", "note", "notice"}


def _unknown_verb_leads(clause: Span) -> bool:
    """Whether the clause is an order led by a verb the robot has no action for ("wave to the barista")."""
    lex = lexicon()
    first = clause[0]
    word, lemma = first.lower_, first.lemma_.lower()
    if first.tag_ != "VB" or not word.isalpha() or len(clause) < 2:
        return False
    if lex.verb_kind(word) is not None or lex.verb_kind(lemma) is not None or word in lex.photo_verbs:
        # "make me a tea", "take the knife", "grab the mug": a photo verb with no picture is an order it can't do
        # ("send it to me" after a photo is the same photo: not an order of its own)
        return word in ("take", "make", "grab") and not any(t.lower_ in lex.photo_nouns for t in clause) and \
            not (len(clause) > 1 and clause[1].lower_ in REFERENCE_WORDS)
    return word not in TALK_VERBS and lemma not in TALK_VERBS and word not in lex.fillers and word not in SPARE


def _describes(words: list[str]) -> bool:
    """A description of the scene or a question about it, rather than something to do."""
    first, second = words[0], (words[1] if len(words) > 1 else "")
    if first in ("is", "are", "was", "were", "there", "there's", "it's", "that's", "this", "these", "those",
                 "it", "they", "we", "he", "she", "looks", "seems", "am"):
        return not (first == "that's" and second in ("it", "all", "everything"))
    if first in ("the", "a", "an", "my", "your", "our", "his", "her", "their", "some", "someone", "somebody",
                 "everyone", "nobody") and any(w in ("is", "are", "was", "were", "'s", "looks", "seems", "has", "have",
                                                     "'re", "got", "broke", "left", "arrived") for w in words[1:6]):
        return True  # "the coffee machine is broken again": a remark about the scene
    if first == "i" and second in ("see", "saw", "think", "can", "have", "don't", "do", "am", "'m", "found",
                                   "notice", "believe", "guess", "will", "'ll", "was", "said"):
        return True
    return first in ("can", "could", "do", "does", "did") and second in ("i", "we", "you") and len(words) > 2 \
        and words[2] in ("see", "have", "hear", "get")


def _already_holds(condition: Condition, steps: list[Step]) -> bool:
    """Whether the step before makes `condition` true when it ends (its until, or arriving where it went)."""
    last = steps[-1] if steps else None
    if last is None or last.kind != "actions" or not last.actions:
        return False
    action = last.actions[-1]
    until = action.until
    if until is not None and until.kind == condition.kind and until.landmark == condition.landmark:
        return True
    return action.kind == "navigate" and condition.kind in ("stop", "visible") and \
        condition.landmark is not None and condition.landmark == action.landmark


def _compass(words: list[str]) -> list[float]:
    """Compass headings said, the diagonals as one ("south-west", "south west", "south - west")."""
    lex = lexicon()
    out: list[float] = []
    i = 0
    while i < len(words):
        w = words[i]
        if w in ("north", "south") and i + 1 < len(words):
            j = i + 2 if words[i + 1] == "-" and i + 2 < len(words) else i + 1
            if words[j] in ("east", "west"):
                out.append(lex.compass[f"{w}-{words[j]}"])
                i = j + 1
                continue
        if w in lex.compass:
            out.append(lex.compass[w])
        i += 1
    return out


SMALL = {"slightly", "bit", "little", "tad", "touch", "smidge", "fraction"}
LIMITS = {"length": 1000.0, "angle": 62.8319, "time": 86400.0}  # a kilometre, ten full turns, a day
# the least amount a step can be: below the robot's control (and the 4 decimals a program keeps)
SMALLEST = {"move": 0.005, "turn": math.radians(0.5), "wait": 0.01}
SMALLEST_SAID = {"move": "5 mm", "turn": "half a degree", "wait": "a hundredth of a second"}


def _unusable(kind: str | None, lengths: list[float], angles: list[float], times: list[float]) -> str | None:
    """What is wrong with the amount said for this step, if the robot cannot use it as said."""
    said = {"move": lengths, "turn": angles, "wait": times}.get(kind or "", [])
    if not said:
        return None
    value = said[0]
    assert kind is not None
    unit = {"move": "m", "turn": "°", "wait": "s"}[kind]
    shown = round(math.degrees(value)) if kind == "turn" else round(value, 2)
    verb = {"move": "move", "turn": "turn", "wait": "wait"}[kind]
    if value < 0:
        return f"{verb} a negative amount ({shown:g} {unit}); say which way and how much"
    if value == 0:
        return f"{verb} 0 {unit}: that would do nothing"
    least = SMALLEST[kind]
    if value < least:  # "wait 1e-5 seconds": no step the robot can take, and never silently a second instead
        said_as = f"{math.degrees(value):.3g}°" if kind == "turn" else f"{value:.3g} {unit}"
        return f"{verb} {said_as}: that is less than the least I can ({SMALLEST_SAID[kind]})"
    limit = LIMITS[{"move": "length", "turn": "angle", "wait": "time"}[kind]]
    if value > limit:
        most = {"move": "1000 m", "turn": "3600° (ten full turns)", "wait": "a day (86400 s)"}[kind]
        return f"{verb} {shown:g} {unit}: that is more than {most}"
    return None


def _trailing_count(words: list[str]) -> tuple[int, int] | None:
    """ "… twice" → (1, 2); "… three times" → (2, 3): how many words, and how many times in all."""
    if len(words) < 2 or words[0] in ("repeat", "do"):
        return None
    if words[-1] in ("twice", "thrice"):
        return 1, 2 if words[-1] == "twice" else 3
    if words[-1] == "times" and _is_number(words[-2]) and words[-3:-2] != ["more"]:
        return 2, int(float(words[-2]))
    k, agains = len(words), 0  # "turn left and again and again": once, and once more for each "again"
    while k >= 2 and words[k - 1] == "again" and words[k - 2] in ("and", ","):
        k -= 2
        while k >= 1 and words[k - 1] in ("and", ","):
            k -= 1
        agains += 1
    if agains and k >= 1:
        return len(words) - k, agains + 1
    return None


def _is_number(word: str) -> bool:
    try:
        float(word)
    except ValueError:
        return False
    return True


def _question(words: list[str]) -> str:
    """What no sensor can check, as a yes/no question: "the door is open" → "is the door open?"."""
    words = [w for w in words if w not in (",", ".", "?")]
    if not any(w in ("is", "are", "was", "were", "has", "have", "can", "should", "will") for w in words):
        words = [{"'s": "is", "'re": "are"}.get(w, w) for w in words]  # "the door's locked": is the door locked?
    for aux in ("is", "are", "was", "were", "has", "have", "can", "should", "will"):
        if aux in words:
            k = words.index(aux)
            subject = words[:k]
            if subject == ["it's"]:
                subject = ["it"]
            rest = words[k + 1:]
            if subject:
                return " ".join([aux, *subject, *rest]) + "?"
    if words and words[0].endswith("'s"):
        return " ".join(["is", words[0][:-2], *words[1:]]) + "?"
    if words[:1] == ["there's"]:
        return " ".join(["is", "there", *words[1:]]) + "?"
    return " ".join(words) + "?"


def read_doc(doc: Doc, world: object | None = None) -> Reading:
    return Reader(doc, world).read()


def token_text(t: Token) -> str:
    return t.text
