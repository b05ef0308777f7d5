"""Coverage: every content word of an utterance is used by a step, a filler, or reported as not understood.

The frames reader takes what it recognises and ignores the rest, which is how
"go to the kitchen by the back stairs" became `Navigate("kitchen")` with no word
about the stairs. This module accounts for each word after the reading: a word
is *used* when a step holds it (a landmark a step names, a quantity, the words
of a Say or of a question, a word of the reader's vocabulary), *filler* when it
carries no instruction (function words, politeness, fillers, manner), and
*unread* otherwise. The unread words, grouped into the phrases they stand in
("by the back stairs"), are said back, and a phrase that names a place no step
uses becomes a question rather than a silent drop.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from dataclasses import dataclass
from functools import cache, lru_cache
from typing import Any

from spacy.tokens import Doc, Token

from .frames import CONDITION_MARKERS, SPARE, Action, Condition, Reading, Step
from .lexicon import lexicon
from .numbers import FRACTIONS, ORDINALS


@dataclass(frozen=True)
class Coverage:
    """What became of each word: `unread` holds the phrases no step, filler or vocabulary accounts for."""

    used: tuple[str, ...]
    unread: tuple[str, ...]  # phrases, in the order said ("by crossing the bathroom door")
    places: tuple[str, ...]  # unread phrases with a noun or a verb: these are asked about, not only reported
    unread_at: frozenset[int] = frozenset()  # the unread words' token indices

    @property
    def complete(self) -> bool:
        return not self.unread


@cache
def spelling_words() -> frozenset[str]:
    """The words a misspelling is most likely to be of: the verbs, directions, units, numbers and markers."""
    from .numbers import ONES, TENS

    lex = lexicon()
    words: set[str] = set(ONES) | set(TENS) | set(CONDITION_MARKERS) | lex.see | lex.reach | lex.photo_nouns
    for group in (*lex.verbs.values(), *lex.directions.values()):
        words |= group
    words |= {u for u in lex.units if len(u) > 3} | {"picture", "degrees", "meters", "metres", "until", "seconds",
                                                    "first", "then", "take", "please", "around", "hello"}
    return frozenset(w for w in words if len(w) > 2 and w.isalpha())


def one_slip(typed: str, word: str) -> bool:
    """Whether `typed` is `word` with one slip of the fingers: a letter swapped with its neighbour, replaced,
    left out or doubled (Damerau's four), the first letter kept."""
    if typed == word or typed[:1] != word[:1] or abs(len(typed) - len(word)) > 1:
        return False
    if len(typed) == len(word):
        diff = [k for k in range(len(word)) if typed[k] != word[k]]
        return len(diff) == 1 or (len(diff) == 2 and diff[1] == diff[0] + 1 and typed[diff[0]] == word[diff[1]]
                                  and typed[diff[1]] == word[diff[0]])
    short, long_ = (typed, word) if len(typed) < len(word) else (word, typed)
    return any(long_[:k] + long_[k + 1:] == short for k in range(len(long_)))


@cache
def noun_spellings() -> frozenset[str]:
    """The vocabulary's nouns: what a word inside a noun phrase may be a slip of ("a pictrue", "three meteres")."""
    from .numbers import ONES, TENS

    lex = lexicon()
    return frozenset(w for w in lex.photo_nouns | set(lex.units) | set(ONES) | set(TENS) |
                     {"picture", "degrees", "meters", "metres", "seconds"} if len(w) > 3)


_AMOUNT_WORDS = frozenset((*ORDINALS, *FRACTIONS, "sixth", "seventh", "eighth", "ninth", "hundredth", "thousandth"))


def respelled(doc: Doc, coverage: Coverage, world: Any = None) -> dict[int, str]:
    """Words one slip from a word of the vocabulary ("foward", "tunr", "nintety"): index → the word meant.

    Candidates are the words nothing else read, and an unknown place's word where a clause opens ("and sya
    hello").  Inside a noun phrase a word may only be a slip of a noun ("a pictrue"), never of a verb ("the
    cone" is not "the come"); a place's own name is never respelled ("kitchn" is asked about: "did you mean
    the kitchen?", since driving to a wrong place costs more than a question).  Only when one word fits."""
    spans = doc.spans.get("landmarks", ())
    unread = set(coverage.unread_at)
    phrases = {k for span in spans for k in range(span.start, span.end)
               if k > span.start or (k > 0 and doc[k - 1].pos_ in ("DET", "PRON", "ADJ", "NUM"))}
    unknown = {k for span in spans if span._.landmark is None and world is not None
               for k in range(span.start, span.end)}
    names = name_words(world)
    out: dict[int, str] = {}
    vocabulary = spelling_words()
    for token in doc:
        word = token.lower_
        if not word.isalpha() or word in known_words() or len(word) < 3 or word in names:
            continue  # a word of a place's name is a real word, whatever it is one slip from ("cone", "come")
        if word.rstrip("s") in _AMOUNT_WORDS:
            continue  # "a fifth of a turn" is not "a fifty": an amount's own word is asked about, never changed
        opens = token.i == 0 or doc[token.i - 1].lower_ in ("and", ",", "then", ".", "please")
        if (token.i in unread and token.i not in phrases) or (token.i in unknown and opens):
            pool = vocabulary
        elif token.i in phrases and token.i in unread:
            pool = noun_spellings()
        else:
            continue
        fits = {w for w in pool if one_slip(word, w) and (len(word) > 3 or sorted(word) == sorted(w))}
        if not fits and len(word) == 3 and opens and token.i in unread:
            # "tke a photo", "mve forward": a short word that opens a clause, one letter short of one verb
            fits = {w for w in _verbs() if len(w) == 4 and one_slip(word, w)}
        if len(fits) == 1:
            out[token.i] = fits.pop()
    return out


@lru_cache(maxsize=1)
def _verbs() -> frozenset[str]:
    lex = lexicon()
    return frozenset(w for group in (*lex.verbs.values(), lex.photo_verbs, {"take"}) for w in group if w.isalpha())


@lru_cache(maxsize=8)
def name_words(world: Any) -> frozenset[str]:
    """The words of the world's names and aliases (none without a world)."""
    if world is None:
        return frozenset()
    names = [n for item in (*world.landmarks, *world.doorways) for n in (item.name, *item.aliases)]
    return frozenset(w for n in names for w in n.lower().split() if len(w) > 3 and w.isalpha())


@cache
def known_words() -> frozenset[str]:
    """The reader's vocabulary: the lexicon's words and the words the frames reader keys on."""
    lex = lexicon()
    words: set[str] = set()
    for group in lex.verbs.values():
        words |= group
    for group in lex.directions.values():
        words |= group
    words |= lex.photo_nouns | lex.photo_verbs | lex.unable | lex.see | lex.reach | lex.blocked | lex.fillers
    words |= set(lex.compass) | set(lex.units) | set(CONDITION_MARKERS) | SPARE | lex.reader_words | lex.manner
    for phrase in (*lex.end_phrases, *lex.filler_phrases):
        words |= set(phrase.split())
    return frozenset(words | EDIT_WORDS)


EDIT_WORDS = frozenset({"swap", "swaps", "swapping", "swapped", "delete", "deleted", "remove", "removed", "undo",
                        "redo", "insert", "inserted", "replace", "replaced", "rename", "switch", "switched", "change",
                        "changed", "scrap", "cancel", "forget", "save", "reorder", "exchange", "substitute", "put",
                        "shift", "bring", "done", "plan", "program", "task", "step", "steps"})
"""The chat's own command words: real words, never respelled into the reader's ("swap" is not "snap")."""


def _mentions(steps: list[Step]) -> Iterator[Action | Condition]:
    for step in steps:
        yield from step.actions
        if step.condition is not None:
            yield step.condition
        yield from _mentions(step.then)
        yield from _mentions(step.orelse or [])
    for step in steps:
        for action in step.actions:
            if action.until is not None:
                yield action.until


def _step_words(reading: Reading) -> tuple[set[str], set[str]]:
    """The landmark mentions and the free words (Say's text, a question) the steps hold."""
    mentions: set[str] = set()
    free: set[str] = set()
    for item in _mentions(reading.steps):
        if item.mention:
            mentions.add(item.mention.lower())
        if item.landmark:
            mentions.add(item.landmark.lower())
        if item.text:
            free |= set(re.findall(r"[\w']+", item.text.lower()))
    for name, _ in reading.unknown_landmarks:
        mentions.add(name.lower())
    for verb in reading.unknown_verbs:
        free |= set(verb.lower().split())
    return mentions, free


def _is_content(token: Token) -> bool:
    return token.is_alpha and len(token.text) > 1 and not token.is_stop and \
        token.pos_ in ("NOUN", "PROPN", "VERB", "ADJ", "ADV")


def cover(doc: Doc, reading: Reading) -> Coverage:
    """Account for every content word of `doc` against what `reading` made of it."""
    known = known_words()
    mentions, free = _step_words(reading)
    status: dict[int, str] = {}  # token index -> "used" | "unread"
    for span in doc.spans.get("quantities", ()):
        for k in range(span.start, span.end):
            status[k] = "used"
    for span in doc.spans.get("landmarks", ()):
        said = span.text.lower()
        used = said in mentions or (span._.landmark or "").lower() in mentions or \
            any(said in m or m in said for m in mentions if m)
        for k in range(span.start, span.end):
            token = doc[k]
            if used or not _is_content(token) or token.lower_ in known or token.lower_ in free:
                status[k] = "used"
            else:
                status[k] = "unread_place"
    for token in doc:
        if token.i in status:
            continue
        word, lemma = token.lower_, token.lemma_.lower()
        if not _is_content(token) or word in known or lemma in known or word in free or token._.number is not None:
            status[token.i] = "used"
        else:
            status[token.i] = "unread"
    return _phrases(doc, status)


def _phrases(doc: Doc, status: dict[int, str]) -> Coverage:
    """Group unread words into the phrase each stands in: from the preposition that leads it to its noun."""
    unread: list[str] = []
    places: list[str] = []
    used = tuple(t.text for t in doc if status.get(t.i) == "used" and _is_content(t))
    i = 0
    while i < len(doc):
        if not status.get(i, "").startswith("unread"):
            i += 1
            continue
        start, end = i, i + 1
        while end < len(doc) and (status.get(end, "").startswith("unread") or
                                  (not doc[end].is_punct and not _is_content(doc[end]) and
                                   end + 1 < len(doc) and status.get(end + 1, "").startswith("unread"))):
            end += 1
        while start > 0 and not doc[start - 1].is_punct and doc[start - 1].is_stop and \
                doc[start - 1].lower_ not in ("and", "then", "or", "but") and start > i - 3:
            start -= 1  # the words that lead it: "by crossing", "in the"
        phrase = " ".join(t.lower_ for t in doc[start:end]).strip(" ,.")
        unread.append(phrase)
        if any(status.get(k) == "unread_place" or doc[k].pos_ in ("NOUN", "PROPN", "VERB") for k in range(i, end)):
            places.append(phrase)  # a thing, a place or a doing: it may change the step, so it is asked about
        i = end
    at = frozenset(k for k, v in status.items() if v.startswith("unread"))
    return Coverage(used=used, unread=tuple(unread), places=tuple(places), unread_at=at)
