"""The builder's own spaCy components, each doing one thing to the Doc.

Order in the pipeline (see `pipeline.py`):

    tokenizer → igl_normalise → igl_numbers → igl_corrections      (before the model: they rewrite the words)
              → tok2vec, tagger, parser, attribute_ruler, lemmatizer (en_core_web_sm)
              → igl_quantities → igl_landmarks                       (after: they read the parse)

The first three return a *new* Doc with the cleaned words, so the tagger and
parser see "move forward 2 meters" rather than "uh move um forward two
meters"; the original text is kept in `doc.user_data["igl_original"]`.
"""

from __future__ import annotations

import re
from typing import Any

from spacy.lang.en.stop_words import STOP_WORDS
from spacy.language import Language
from spacy.matcher import Matcher, PhraseMatcher
from spacy.tokens import Doc, Span, Token
from spacy.util import filter_spans

from .lexicon import lexicon
from .numbers import format_value, read_number

if not Span.has_extension("quantity"):
    Span.set_extension("quantity", default=None)  # (kind, value in metres / radians / seconds)
if not Span.has_extension("landmark"):
    Span.set_extension("landmark", default=None)  # canonical name, or None if not in the world
if not Token.has_extension("number"):
    Token.set_extension("number", default=None)


def _rebuild(doc: Doc, words: list[str], spaces: list[bool]) -> Doc:
    new = Doc(doc.vocab, words=words, spaces=spaces)
    new.user_data.update(doc.user_data)
    return new


# -- spoken-style normalisation --------------------------------------------------
HESITATIONS = {"uh", "uhh", "uhm", "um", "umm", "er", "erm", "hmm", "mm", "ah"}

class Normaliser:
    """Drops what is not the instruction: transcript markers, fillers, stutters."""

    def __init__(self, nlp: Language) -> None:
        lex = lexicon()
        self.tokenizer = nlp.tokenizer
        self.markers = re.compile("|".join(lex.markers), re.IGNORECASE)
        # each phrase as written and as the tokenizer splits it ("i'd like you to" is i / 'd / like / you / to)
        forms = {tuple(p.split()) for p in lex.filler_phrases} | \
            {tuple(t.lower_ for t in nlp.tokenizer(p)) for p in lex.filler_phrases}
        self.phrases = sorted((list(f) for f in forms), key=len, reverse=True)
        self.fillers = lex.fillers
        self.start_only = lex.start_only_fillers
        self.misspellings = lex.misspellings
        self.rewrites = [(re.compile(p, re.IGNORECASE), r) for p, r in lex.rewrites.items()]
        self.world: Any = None
        self.named: list[tuple[str, ...]] = []

    def use_world(self, world: Any) -> None:
        """The world's names that hold a filler word ("the robot arm", "the like button"): those words are
        the name's, not fillers, wherever the whole name is said."""
        if world is self.world:
            return
        self.world = world
        names = {tuple(t.lower_ for t in self.tokenizer(phrase))
                 for item in (*world.landmarks, *world.doorways) for phrase in (item.name, *item.aliases)} \
            if world is not None else set()
        self.named = sorted((n for n in names if any(w in self.fillers for w in n)), key=len, reverse=True)

    def __call__(self, doc: Doc) -> Doc:
        original = doc.text
        text = self.markers.sub(" ", original)
        text = text.replace("’", "'").replace("“", '"').replace("”", '"')
        for pattern, replacement in self.rewrites:
            text = pattern.sub(replacement, text)
        text = re.sub(r"\s+", " ", text).strip()
        cleaned = self.tokenizer(text)
        words = [self.misspellings.get(t.lower_, t.text) for t in cleaned]
        spaces = [bool(t.whitespace_) for t in cleaned]
        keep = self._keep(words)
        out_w = [w for w, k in zip(words, keep, strict=True) if k]
        out_s = [s for s, k in zip(spaces, keep, strict=True) if k]
        new = _rebuild(doc, out_w, out_s)
        new.user_data["igl_original"] = original
        return new

    def _keep(self, words: list[str]) -> list[bool]:
        lower = [w.lower() for w in words]
        keep = [True] * len(words)
        named = {k for i in range(len(lower)) for n in self.named if tuple(lower[i:i + len(n)]) == n
                 for k in range(i, i + len(n))}
        in_quote = False
        saying = False
        i = 0
        while i < len(lower):
            if lower[i] in ("say", "tell", "announce", "shout", "yell"):
                saying = True
            elif lower[i] in (".", "!", "?", ";", "then", ",", "and"):
                saying = False
            if lower[i] == '"':
                in_quote = not in_quote
            if in_quote:
                i += 1
                continue
            phrase = next((p for p in self.phrases if lower[i:i + len(p)] == p), None)
            if phrase is not None and phrase[0] == "you" and i > 0 and \
                    lower[i - 1] not in (",", ".", "!", "?", ";", "and", "then", "so", "now", "okay", "ok"):
                phrase = None  # "you can go" opens a request; in "if you can see the crate" it is the condition
            if phrase is not None:
                for k in range(i, i + len(phrase)):
                    keep[k] = False
                i += len(phrase)
                continue
            w = lower[i]
            if saying and w not in ("then",) and (lower[i - 1] != "say" or w not in HESITATIONS):
                i += 1  # the words to say are the person's own: only an "um" right after "say" is dropped
                continue
            at_start = not any(keep[:i]) or lower[i - 1] in (",", ".", "!", "?", ";")
            nxt = lower[i + 1] if i + 1 < len(lower) else ""
            if w == "right":
                # a direction, except as an opener: "right, go forward" (but "no, right, and …" corrects)
                opener = i == 0 or lower[i - 1] in (".", "!", "?", ";") or not any(keep[:i])
                after = lower[i + 2] if i + 2 < len(lower) else ""
                if at_start and opener and (nxt in (",", ".") or lexicon().verb_kind(nxt) is not None):
                    keep[i] = False
                elif at_start and opener and nxt in ("then", "so", "okay", "ok") and after == ",":
                    keep[i] = keep[i + 1] = False  # "right then, …": British for "well", not a turn
            elif (w in self.fillers or (at_start and w in self.start_only)) and i not in named:
                keep[i] = False
            elif w.endswith("-") and len(w) > 1 and i + 1 < len(lower) and lower[i + 1].startswith(w[:-1]):
                keep[i] = False  # "tu- turn"
            elif len(w) >= 2 and w.isalpha() and w not in STOP_WORDS and i + 1 < len(lower) and \
                    len(lower[i + 1]) > len(w) and lower[i + 1].startswith(w) and not saying and \
                    lexicon().verb_kind(w) is None and lexicon().direction(w) is None and w not in lexicon().units:
                keep[i] = False  # "five fe feet" (a cut-off word, once the transcript's <disfl> is gone)
            elif i + 1 < len(lower) and lower[i + 1] == w and w.isalpha() and w not in ("that", "had") \
                    and not saying:
                keep[i] = False  # "go go forward" (but "say beep beep" keeps its words)
            elif i + 2 < len(lower) and lower[i + 1] == "," and lower[i + 2] == w and w.isalpha() and not saying \
                    and lexicon().verb_kind(w) is not None:
                keep[i] = keep[i + 1] = False  # "keep, keep turning left"
            i += 1
        # a trailing comma or "and" left alone by removals
        while keep and any(keep) and lower[max(i for i, k in enumerate(keep) if k)] in (",", "and"):
            keep[max(i for i, k in enumerate(keep) if k)] = False
        return keep


@Language.factory("igl_normalise")
def make_normaliser(nlp: Language, name: str) -> Normaliser:
    return Normaliser(nlp)


# -- numbers -----------------------------------------------------------------------
class Numbers:
    """Number words become one token each ("three hundred and sixty" → "360"), with `token._.number`."""

    def __call__(self, doc: Doc) -> Doc:
        words = [t.text for t in doc]
        lower = [w.lower() for w in words]
        spaces = [bool(t.whitespace_) for t in doc]
        out_w: list[str] = []
        out_s: list[bool] = []
        values: dict[int, float] = {}
        i = 0
        saying = False
        while i < len(words):
            if lower[i] in ("say", "announce", "shout", "yell"):
                saying = True
            elif lower[i] in (".", "!", "?", ";", "then", ",", "and"):
                saying = False
            found = read_number(lower, i) if lower[i] not in ('"',) else None
            if found is not None and saying and not (found[1] < len(lower) and lower[found[1]] in ("times", "more")):
                found = None  # "say one coffee": the person's words, unless it counts ("say hello three times")
            if found is not None and found[1] > i:
                value, j = found
                values[len(out_w)] = value
                out_w.append(format_value(value))
                out_s.append(spaces[j - 1])
                i = j
            else:
                out_w.append(words[i])
                out_s.append(spaces[i])
                i += 1
        new = _rebuild(doc, out_w, out_s)
        for index, value in values.items():
            new[index]._.number = value
        new.user_data["igl_numbers"] = values
        return new


@Language.factory("igl_numbers")
def make_numbers(nlp: Language, name: str) -> Numbers:
    return Numbers()


# -- self-corrections ----------------------------------------------------------------
_CORRECTION_MARKERS = (("or", "actually", "no"), ("or", "actually"), ("actually", "no"), ("no", "wait"),
                       ("scratch", "that"), ("or", "rather"), ("i", "mean"), ("no",), ("actually",), ("sorry",),
                       ("rather",), ("make", "that"), ("make", "it"), ("correction",))
_DETERMINERS = ("the", "a", "an", "my", "your", "this", "that")


def _value_of(word: str) -> float | None:
    found = read_number([word], 0)
    return None if found is None else float(found[0])


class Corrections:
    """Speech self-corrections keep the later words: "two meters, no, one meter" → "one meter"."""

    def __call__(self, doc: Doc) -> Doc:
        words = [t.text for t in doc]
        spaces = [bool(t.whitespace_) for t in doc]
        numbers: dict[int, float] = dict(doc.user_data.get("igl_numbers", {}))
        changed = True
        while changed:
            changed = False
            lower = [w.lower() for w in words]
            for i in range(1, len(lower)):
                marker = next((m for m in _CORRECTION_MARKERS if tuple(lower[i:i + len(m)]) == m), None)
                if marker is None or not self._is_correction(lower, i, marker, numbers):
                    continue
                start, after = self._around(lower, i, len(marker))
                leads = (("make", "it"), ("make", "that"), ("i", "mean"), ("i", "meant"), ("it", "'s"),
                         ("it", "should", "be"), ("let", "'s", "say"), ("no",), ("not",), ("sorry",), ("actually",),
                         ("wait",), ("rather",))
                for _ in range(3):  # "no sorry, the coffee machine", "actually make that one metre"
                    lead = next((ld for ld in leads if tuple(lower[after:after + len(ld)]) == ld), None)
                    if lead is None:
                        break
                    after += len(lead)
                    while after < len(lower) and lower[after] == ",":
                        after += 1
                replacement = words[after:self._end_of(lower, after)]
                rep_lower = [w.lower() for w in replacement]
                before = words[start:i]
                kept = self._replace(before, [w.lower() for w in before], replacement, rep_lower, start, numbers)
                end = after + len(replacement)
                new_words = words[:start] + kept + words[end:]
                new_spaces = spaces[:start] + [True] * len(kept) + spaces[end:]
                numbers = self._renumber(words, new_words, numbers)
                words, spaces = new_words, new_spaces
                changed = True
                break
        new = _rebuild(doc, words, spaces)
        for index, value in numbers.items():
            if index < len(new):
                new[index]._.number = value
        new.user_data["igl_numbers"] = numbers
        return new

    @staticmethod
    def _is_correction(lower: list[str], i: int, marker: tuple[str, ...], numbers: dict[int, float]) -> bool:
        prev = lower[i - 1]
        nxt = lower[i + len(marker)] if i + len(marker) < len(lower) else ""
        if marker == ("no",):
            return prev == "," or nxt == ","
        if marker in (("actually",), ("sorry",), ("rather",), ("correction",), ("scratch", "that")):
            if marker == ("sorry",) and prev in ("say", "tell", "announce", "shout", "yell"):
                return False  # "say sorry, otherwise …": the word said
            return prev == "," or nxt == ","
        if marker in (("make", "that"), ("make", "it")):
            return prev == "," and ((i + 2) in numbers or nxt in _DETERMINERS)
        return True

    @staticmethod
    def _around(lower: list[str], i: int, size: int) -> tuple[int, int]:
        """Where the corrected words start, and where the correction's words start."""
        start = i
        while start > 0 and lower[start - 1] not in (".", "!", "?", ";", "then"):
            start -= 1
        after = i + size
        while after < len(lower) and lower[after] == ",":
            after += 1
        end_before = i
        while end_before > start and lower[end_before - 1] == ",":
            end_before -= 1
        return start, after

    @staticmethod
    def _end_of(lower: list[str], after: int) -> int:
        end = after
        while end < len(lower) and lower[end] not in (".", "!", "?", ";", ",", "then"):
            end += 1
        return end

    @staticmethod
    def _replace(before: list[str], before_l: list[str], rep: list[str], rep_l: list[str], start: int,
                 numbers: dict[int, float]) -> list[str]:
        lex = lexicon()
        while before and before[-1] == ",":
            before, before_l = before[:-1], before_l[:-1]
        if not rep:
            return before
        numeric = [k for k in range(len(before)) if start + k in numbers]
        counts = ("once", "twice", "thrice")
        if rep_l[0] in counts or rep_l[-1:] == ["times"]:
            # "say hello three times, sorry, twice": the count is corrected
            spot = next((k for k in range(len(before_l) - 1, -1, -1) if before_l[k] in counts
                         or (before_l[k] == "times" and k > 0)), None)
            if spot is not None:
                first = spot if before_l[spot] in counts else spot - 1
                return before[:first] + rep + before[spot + 1:]
        rep_is_number = rep_l[0][:1].isdecimal() or _value_of(rep_l[0]) is not None
        if rep_is_number and not numeric and len(rep_l) > 1:
            # "take a photo, no, two photos": the count of a thing said with "a"
            noun = rep_l[-1].rstrip("s")
            spot = next((k for k in range(len(before_l) - 1, -1, -1) if before_l[k].rstrip("s") == noun), None)
            if spot is not None and spot > 0 and before_l[spot - 1] in ("a", "an", "one"):
                return before[:spot - 1] + rep + before[spot + 1:]
        if rep_is_number and numeric:
            k = numeric[-1]
            tail = k + 1
            if tail < len(before_l) and before_l[tail] in lex.units and len(rep_l) > 1 and rep_l[1] in lex.units:
                tail += 1  # "two meters, no, one meter": the unit goes with the number
            return before[:k] + rep + before[tail:]
        if len(rep_l) == 1 and lex.direction(rep_l[0]) is not None:
            dirs = [k for k, w in enumerate(before_l) if lex.direction(w) is not None]
            if dirs:
                k = dirs[-1]
                return before[:k] + rep + before[k + 1:]
        if len(rep_l) == 1 and rep_l[0] in lex.compass:  # "facing west, no, east"
            headings = [k for k, w in enumerate(before_l) if w in lex.compass]
            if headings:
                k = headings[-1]
                return before[:k] + rep + before[k + 1:]
        says = [k for k, w in enumerate(before_l) if w in ("say", "tell", "announce", "shout", "yell")]
        if says and lex.verb_kind(rep_l[0]) is None and rep_l[0] not in lex.photo_verbs and \
                rep_l[0] not in _DETERMINERS:
            return before[:says[-1] + 1] + rep  # "say hello, I mean good morning": the words said are corrected
        if lex.verb_kind(rep_l[0]) is None and rep_l[0] not in lex.photo_verbs:
            # "go to the kitchen, I mean the lab": the later noun phrase replaces the last one
            anchors = [k for k, w in enumerate(before_l) if w in _DETERMINERS] if rep_l[0] in _DETERMINERS \
                else [k for k, w in enumerate(before_l) if w == rep_l[0]]
            if anchors:
                return before[:anchors[-1]] + rep
        return rep

    @staticmethod
    def _renumber(old: list[str], new: list[str], numbers: dict[int, float]) -> dict[int, float]:
        """Numbers follow their words into the new list (by value: digits are unambiguous)."""
        out: dict[int, float] = {}
        for k, w in enumerate(new):
            try:
                value = float(w)
            except ValueError:
                continue
            out[k] = value
        return out


@Language.factory("igl_corrections")
def make_corrections(nlp: Language, name: str) -> Corrections:
    return Corrections()


# -- quantities --------------------------------------------------------------------------
TURN_FRACTIONS = {"quarter": 1.5708, "third": 2.0944, "half": 3.1416, "full": 6.2832, "whole": 6.2832,
                  "complete": 6.2832}


class Quantities:
    """Numbers with units as spans in `doc.spans["quantities"]`, `span._.quantity = (kind, SI value)`.

    Token patterns for spaCy's Matcher ("3 feet", "a quarter of a meter", "one more meter", "every
    yard", "a quarter turn"); the longest match wins where they overlap.
    """

    AMBIGUOUS = ("in", "m", "s", "min")  # "a m", "every s": too likely to be something else
    TURNS = ("turn", "turns", "rotation", "rotations", "circle", "circles", "revolution", "revolutions", "spin")

    def __init__(self, nlp: Language) -> None:
        lex = lexicon()
        units = sorted(lex.units)
        safe = [u for u in units if u not in self.AMBIGUOUS]
        number = {"TEXT": {"REGEX": r"^[+-]?(\d+(,\d{3})*(\.\d+)?|\.\d+)$"}}  # igl_numbers made words digits
        self.matcher = Matcher(nlp.vocab)
        self.matcher.add("number_unit", [
            [number, {"ORTH": "-", "OP": "?"}, {"LOWER": {"IN": ["more", "additional", "extra", "further"]},
                                                "OP": "?"}, {"LOWER": {"IN": units}}],
            [number, {"LOWER": "of"}, {"LOWER": {"IN": ["a", "an"]}}, {"LOWER": {"IN": units}}],
        ])
        self.matcher.add("one_unit", [[{"LOWER": {"IN": ["a", "an", "one", "another"]}}, {"LOWER": {"IN": safe}}]])
        self.matcher.add("every_unit", [[{"LOWER": {"IN": ["every", "each", "per"]}}, {"LOWER": {"IN": safe}}]])
        turns = {"LOWER": {"IN": list(self.TURNS)}}
        self.matcher.add("number_turns", [[number, turns], [number, {"LOWER": "of"}, {"LOWER": {"IN": ["a", "an"]}},
                                                            turns]])  # "a third of a turn", "0.75 of a turn"
        self.matcher.add("fraction_turn", [[{"LOWER": {"IN": list(TURN_FRACTIONS)}}, turns]])

    def __call__(self, doc: Doc) -> Doc:
        lex = lexicon()
        spans: list[Span] = []
        for match_id, start, end in self.matcher(doc):
            rule = doc.vocab.strings[match_id]
            if rule in ("number_turns", "fraction_turn"):
                first = doc[start]
                if rule == "fraction_turn":
                    value = TURN_FRACTIONS[first.lower_]
                elif _value(first) > 10:  # "a 180 turn", "do a one eighty turn": degrees, not 180 turns
                    value = _value(first) * 0.017453292519943295
                else:
                    value = _value(first) * 6.2832
                span = Span(doc, start, end, label="angle")
                span._.quantity = ("angle", value)
            else:
                kind, factor = lex.units[doc[end - 1].lower_]
                amount = 1.0 if rule in ("one_unit", "every_unit") else _value(doc[start])
                if rule == "every_unit":
                    start += 1  # the quantity is the unit; "every" is the builder's
                end, amount = _and_a_half(doc, end, amount)
                span = Span(doc, start, end, label=kind)
                span._.quantity = (kind, amount * factor)
            spans.append(span)
        doc.spans["quantities"] = sorted(filter_spans(spans), key=lambda sp: sp.start)
        return doc


def _value(tok: Token) -> float:
    if tok._.number is not None:
        return float(tok._.number)
    return float(tok.text.replace(",", ""))


def _and_a_half(doc: Doc, j: int, value: float) -> tuple[int, float]:
    """ "a foot and a half" (the numbers component has made "a half" 0.5): the end and the total."""
    if j + 1 < len(doc) and doc[j].lower_ == "and" and doc[j + 1]._.number is not None and doc[j + 1]._.number < 1:
        return j + 2, value + float(doc[j + 1]._.number)
    return j, value


@Language.factory("igl_quantities")
def make_quantities(nlp: Language, name: str) -> Quantities:
    return Quantities(nlp)


# -- landmarks ----------------------------------------------------------------------------
_DROP = {"the", "a", "an", "this", "that", "these", "those", "my", "your", "his", "her", "its", "our", "their",
         "some", "any", "another", "next", "other"}
_NOT_LANDMARKS = {"it", "that", "this", "them", "there", "here", "me", "you", "yourself", "him", "her", "us",
                  "way", "picture", "photo", "image", "pic", "snapshot", "shot", "something", "anything", "left",
                  "right", "forward", "step", "steps", "time", "times", "task", "turn", "what", "where", "room",
                  "i", "we", "they", "one", "side", "direction", "end", "front", "back", "speed", "moment",
                  "second", "seconds", "minute", "minutes", "look", "degree", "degrees", "bit", "little",
                  "north", "south", "east", "west", "northeast", "northwest", "southeast", "southwest",
                  "north-east", "north-west", "south-east", "south-west"}
_LANDMARK_N = re.compile(r"^landmark (?:number )?(\d+)$")


def landmark_name(words: list[str]) -> str:
    """The convention's landmark name: the phrase without determiner or possessive, lower case."""
    kept = [w.lower() for w in words if w.lower() not in _DROP and w not in ("'s", "’s")]
    name = " ".join(kept).strip(" ,.")
    m = _LANDMARK_N.match(name)
    if m:
        return f"landmark[{int(float(m.group(1)))}]"
    m2 = re.match(r"^landmark ([\d.]+)$", name)
    if m2:
        return f"landmark[{int(float(m2.group(1)))}]"
    return name


class Landmarks:
    """Landmark mentions as spans in `doc.spans["landmarks"]`; `span._.landmark` is the canonical name.

    With a world, a phrase matcher over its names and aliases (colours and
    shapes included: "the red cone") finds them, and other noun phrases are
    kept as unknown candidates (`span._.landmark` None) so the builder can ask
    about them; without a world, every noun phrase is a landmark named by its words.
    """

    def __init__(self, nlp: Language) -> None:
        self.vocab = nlp.vocab
        self.tokenizer = nlp.tokenizer
        self.world: Any = None
        self.matcher: PhraseMatcher | None = None
        self.names: dict[str, str] = {}

    def use_world(self, world: Any) -> None:
        if world is self.world:
            return
        self.world = world
        self.matcher = None
        self.names = {}
        if world is None:
            return
        self.matcher = PhraseMatcher(self.vocab, attr="LOWER")
        for item in (*world.landmarks, *world.doorways):
            for phrase in (item.name, *item.aliases):
                key = phrase.lower()
                self.names[key] = item.name
                self.matcher.add(key, [self.tokenizer(key)])

    def __call__(self, doc: Doc) -> Doc:
        spans: list[Span] = []
        taken: set[int] = set()
        if self.matcher is not None:
            matches = sorted(self.matcher(doc), key=lambda m: (m[1], -(m[2] - m[1])))
            for match_id, start, end in matches:
                if any(k in taken for k in range(start, end)):
                    continue
                key = self.vocab.strings[match_id]
                span = Span(doc, start, end, label="LANDMARK")
                span._.landmark = self.names[key]
                spans.append(span)
                taken.update(range(start, end))
        for start, end in _noun_phrases(doc):
            if any(k in taken for k in range(start, end)):
                continue
            words = [t.text for t in doc[start:end]]
            name = landmark_name(words)
            if not name or name in _NOT_LANDMARKS or all(w in _NOT_LANDMARKS for w in name.split()):
                continue
            span = Span(doc, start, end, label="NP")
            if self.world is None:
                span._.landmark = name
            else:
                found = self.world.find(name)
                span._.landmark = found.name if found is not None else None
            spans.append(span)
            taken.update(range(start, end))
        doc.spans["landmarks"] = sorted(spans, key=lambda s: s.start)
        return doc


_ADVERBS = {"then", "now", "there", "here", "again", "away", "too", "also", "just", "very", "still", "not", "only",
            "once", "twice", "please", "instead", "first", "next", "soon", "later", "quick", "fast", "slow", "more",
            "less", "further", "farther", "home", "right", "left", "ever", "never", "maybe", "anyway"}


def _misread_noun(doc: Doc, j: int) -> bool:
    """A noun the small model tagged as an adverb because it never saw it ("the fire extinguisher")."""
    lex = lexicon()
    word = doc[j].lower_
    return doc[j].pos_ == "ADV" and j > 0 and doc[j - 1].pos_ in ("NOUN", "ADJ") and word.isalpha() and \
        not word.endswith("ly") and word not in _ADVERBS and lex.direction(word) is None


def _noun_phrases(doc: Doc) -> list[tuple[int, int]]:
    """Noun phrases from the parse, plus "landmark N"; units, numbers and pronouns left out.

    The small model sometimes tags a noun as a verb in a command, so runs of
    nouns/adjectives after a determiner count too.
    """
    lex = lexicon()
    out: list[tuple[int, int]] = []
    for i, tok in enumerate(doc):
        if tok.lower_ == "landmark" and i + 1 < len(doc) and doc[i + 1].like_num:
            out.append((i, i + 2))
    try:
        chunks = [(c.start, c.end) for c in doc.noun_chunks]
    except ValueError:
        chunks = []
    for start, end in chunks:
        while start < end and (doc[start].lower_ in _DROP or doc[start].like_num or doc[start].lower_ in lex.units
                               or doc[start].pos_ == "NUM" or doc[start].lower_ in ("then", "and", "now", ",")):
            start += 1
        while end > start and (doc[end - 1].lower_ in lex.units or doc[end - 1].like_num
                               or doc[end - 1].lower_ in lex.directions.get("left", ()) or doc[end - 1].is_punct
                               or doc[end - 1].lower_ in ("stop", "then", "too", "please")):
            end -= 1
        if start < end and doc[end - 1].pos_ not in ("PRON", "NUM"):
            out.append((start, end))
    # determiner + nouns/adjectives the parser did not chunk ("the shovel take a picture" → "the shovel")
    for i, tok in enumerate(doc):
        if tok.lower_ in ("the", "a", "an") and i + 1 < len(doc):
            j = i + 1
            while j < len(doc) and (doc[j].pos_ in ("NOUN", "PROPN", "ADJ") or _misread_noun(doc, j)) and \
                    doc[j].lower_ not in lex.units and lexicon().verb_kind(doc[j].lower_) is None and \
                    doc[j].lower_ not in ("stop", "then"):
                j += 1
            if j > i + 1:
                out.append((i + 1, j))
    return sorted(set(out), key=lambda span: (span[0], -span[1]))  # the longest phrase at a place first


@Language.factory("igl_landmarks")
def make_landmarks(nlp: Language, name: str) -> Landmarks:
    return Landmarks(nlp)
