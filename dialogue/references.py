"""Which step a teacher means: "step 3", "the second turn", "the picture", "the last one", "where you say hello".

A reference is read into an ordinal or a number and a bag of content words; each step of
the task has a bag of the words people use for it (its kind, direction, place, the words
it says).  Every content word of the reference must fit the step.  More than one fit
without an ordinal is ambiguous, and the chat asks which one rather than pick.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

from interpreter.ast import Content, Do, DoUntil, End, GoTo, If, as_float

ORDINALS = {"first": 1, "1st": 1, "second": 2, "2nd": 2, "third": 3, "3rd": 3, "fourth": 4, "4th": 4, "fifth": 5,
            "5th": 5, "sixth": 6, "6th": 6, "seventh": 7, "7th": 7, "eighth": 8, "8th": 8, "ninth": 9, "9th": 9,
            "tenth": 10, "10th": 10, "last": -1, "final": -1, "penultimate": -2}
NUMBERS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8, "nine": 9,
           "ten": 10, "eleven": 11, "twelve": 12, "thirteen": 13, "fourteen": 14, "fifteen": 15, "twenty": 20}
STOP = {"the", "a", "an", "step", "steps", "one", "ones", "bit", "part", "where", "you", "i", "that", "which", "thing",
        "this", "it", "of", "to", "number", "no", "no.", "#", "please", "my", "your", "bits", "action", "instruction",
        "command", "when", "we", "do", "is", "was", "thats", "there", "in", "on", "at", "for", "with", "and", "what",
        "how", "stuff", "piece", "business", "moment", "point", "time", "some", "any", "first", "over", "up",
        "should", "would", "will", "be", "been", "get", "got", "are", "were", "actually", "really", "out",
        "just", "line", "item", "stage", "move", "other", "again", "whole", "entire", "then", "also", "same", "those",
        "these", "them"}
SYNONYMS = {"picture": "photo", "pic": "photo", "pics": "photo", "pictures": "photo", "photos": "photo",
            "snapshot": "photo", "snap": "photo", "shot": "photo", "image": "photo", "photograph": "photo",
            "selfie": "photo", "camera": "photo", "taking": "photo", "take": "photo",
            "turning": "turn", "turns": "turn", "rotate": "turn", "rotation": "turn", "spin": "turn",
            "pivot": "turn", "rotating": "turn",
            "waiting": "wait", "pause": "wait", "pausing": "wait", "break": "wait", "rest": "wait", "delay": "wait",
            "saying": "say", "says": "say", "tell": "say", "speak": "say", "speech": "say", "greeting": "say",
            "message": "say", "talk": "say", "announcement": "say", "announce": "say",
            "facing": "face", "drive": "forward", "driving": "forward", "forwards": "forward", "ahead": "forward",
            "backward": "back", "backwards": "back", "reverse": "back", "reversing": "back", "backing": "back",
            "metres": "meter", "metre": "meter", "meters": "meter", "m": "meter", "foot": "feet", "ft": "feet",
            "going": "goto", "trip": "goto", "visit": "goto", "head": "goto", "heading": "goto", "navigate": "goto",
            "lefthand": "left", "righthand": "right", "seconds": "second", "secs": "second", "sec": "second",
            "condition": "if", "check": "if", "question": "if", "loop": "loop", "while": "loop", "repeat": "loop",
            "jump": "back", "get": "goto", "gets": "goto", "arrive": "goto", "arrives": "goto", "arriving": "goto",
            "reach": "goto", "reaching": "goto", "reached": "goto", "arrived": "goto",
            "hello": "hello", "hi": "hi", "obstacle": "obstacle", "walls": "wall", "bump": "wall", "hit": "wall",
            "photographing": "photo", "shooting": "photo", "snapping": "photo", "speaking": "say", "said": "say",
            "announcing": "say", "waits": "wait", "waited": "wait", "moving": "move", "go": "goto"}


def words_of(text: str) -> list[str]:
    return re.findall(r"[a-z0-9']+|#", text.lower().replace("’", "'"))


def canonical(word: str) -> str:
    return SYNONYMS.get(word, word)


@dataclass
class Reference:
    """What a phrase points at: a step number, an ordinal among fitting steps, and content words."""

    number: int | None = None
    ordinal: int | None = None
    words: tuple[str, ...] = ()
    last: bool = False

    @property
    def empty(self) -> bool:
        return self.number is None and self.ordinal is None and not self.words and not self.last


def read_reference(phrase: str) -> Reference:
    words = words_of(phrase)
    number: int | None = None
    ordinal: int | None = None
    content: list[str] = []
    for i, w in enumerate(words):
        before = words[i - 1] if i else ""
        if (w.isdecimal() or w in NUMBERS) and before in ("step", "steps", "number", "no", "#", "") and \
                number is None and (before or len(words) <= 2):
            number = int(w) if w.isdecimal() else NUMBERS[w]
            continue
        if w in ORDINALS and ordinal is None:
            ordinal = ORDINALS[w]
            continue
        if w == "move" and i > 0 and before in ("the", "that", "this", "forward", "first", "last", "second", "third",
                                               "back", "metre", "meter", "foot", "long", "short", "big", "small"):
            content.append("move")  # "the move", "the forward move": a noun here (a verb before "step 3")
            continue
        if w in STOP or w.isdecimal() or w in NUMBERS:
            continue
        content.append(canonical(w.removesuffix("'s")))
    if ordinal is not None and not content and number is None and ordinal > 0:
        number, ordinal = ordinal, None  # "the third step", "the second one": step 3, step 2
    return Reference(number, ordinal, tuple(dict.fromkeys(content)), ordinal == -1 and not content)


def keywords(c: Content | None) -> set[str]:
    """The words a person may use for this step."""
    out: set[str] = set()
    if isinstance(c, Do | DoUntil):
        call = c.action
        out.add(call.name.lower())
        a = call.args
        if call.name == "Move" and len(a) == 5:
            dx, dy, dtheta = (as_float(x) for x in a[:3])
            if dx or dy:
                out |= {"move", "meter", "feet", "distance"}
                out.add("forward" if dx > 0 else "back" if dx < 0 else "left" if dy > 0 else "right")
                if dy:
                    out |= {"sideways", "side", "strafe"}
            if not (dx or dy):
                out.discard("move")  # "the move" is a drive; a turn in place is "the turn"
            if dtheta:
                out |= {"turn", "left" if dtheta > 0 else "right", "degrees", "degree"}
                if abs(abs(dtheta) - math.pi) < 0.01:
                    out |= {"around", "u-turn", "180"}
                out.add(str(round(math.degrees(abs(dtheta)))))
            if dx:
                out.add(_fmt(abs(dx)))
        elif call.name == "Photo":
            out |= {"photo"}
        elif call.name == "Navigate" and a:
            out |= {"goto", "place", "drive"} | set(words_of(str(a[0])))
        elif call.name == "Say" and a:
            out |= {"say"} | set(words_of(str(a[0])))
        elif call.name == "Wait" and a:
            out |= {"wait", "second", _fmt(as_float(a[0]))}
        elif call.name == "Face" and a:
            out |= {"face", "north", "south", "east", "west", "direction", "heading", "compass"}
        elif call.name == "LookAt" and a:
            out |= {"look", "face"} | set(words_of(str(a[0])))
        if isinstance(c, DoUntil):
            out |= {"until", "till"} | {w for arg in c.until.args if isinstance(arg, str) for w in words_of(arg)}
            if c.until.name == "Obstacle":
                out |= {"wall", "obstacle", "something", "blocked", "way"}
            if c.until.name == "Visible":
                out |= {"see", "spot", "find", "seeing"}
    elif isinstance(c, If):
        out |= {"if", "loop", "otherwise", "else"} | {w for arg in c.condition.args if isinstance(arg, str)
                                                       for w in words_of(arg)}
        out |= {"see", "seeing", "spot"} if c.condition.name == "Visible" else set()
    elif isinstance(c, GoTo):
        out |= {"back", "goto", "loop"}
    elif isinstance(c, End):
        out |= {"stop", "end", "finish"}
    return out


def _fmt(x: float) -> str:
    return str(int(x)) if float(x).is_integer() else str(round(x, 2))


def fits(ref: Reference, c: Content | None) -> bool:
    if not ref.words:
        return True
    have = keywords(c)
    return all(w in have for w in ref.words)


def best_fits(ref: Reference, steps: list[tuple[int, Content | None]],
              specific: frozenset[str] = frozenset()) -> list[int]:
    """The steps that fit every content word; failing that, those that fit the most of them (at least one).

    A `specific` word (a place or a thing in the world) that no step has rules the loose fit out:
    "the part where you go to the kitchen" is no step of a task that never goes to the kitchen.
    """
    if not ref.words:
        return [n for n, _ in steps]
    strict = [n for n, c in steps if fits(ref, c)]
    if strict:
        return strict
    if any(w in specific for w in ref.words):
        return []
    scored = [(sum(w in keywords(c) for w in ref.words), n) for n, c in steps]
    best = max((s for s, _ in scored), default=0)
    return [n for s, n in scored if s == best and s > 0]


def resolve(ref: Reference, steps: list[tuple[int, Content | None]],
            specific: frozenset[str] = frozenset()) -> list[int]:
    """The step numbers `ref` may mean, given the steps (number, content) in reading order."""
    if ref.number is not None and not ref.words:
        return [ref.number]
    fitting = best_fits(ref, steps, specific)
    if ref.number is not None:
        return [ref.number] if ref.number in fitting or not fitting else fitting
    if ref.ordinal is not None:
        index = ref.ordinal - 1 if ref.ordinal > 0 else ref.ordinal
        return [fitting[index]] if -len(fitting) <= index < len(fitting) else []
    if ref.last:
        return fitting[-1:]
    return fitting
