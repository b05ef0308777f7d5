"""The builder's vocabulary as data: fillers, verbs, directions, units, condition words.

Kept in `lexicon.yaml` so that what the robot understands can be read and
extended without touching code; validated here so a typo fails loudly at load.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path
from typing import Literal

import yaml
from pydantic import BaseModel, ConfigDict

LEXICON = Path(__file__).with_name("lexicon.yaml")

ActionKind = Literal["move", "turn", "face", "photo", "say", "wait", "look"]


class Lexicon(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")

    fillers: frozenset[str]
    filler_phrases: tuple[str, ...]
    misspellings: dict[str, str]
    rewrites: dict[str, str]
    start_only_fillers: frozenset[str]
    markers: tuple[str, ...]
    verbs: dict[ActionKind, frozenset[str]]
    photo_nouns: frozenset[str]
    photo_verbs: frozenset[str]
    unable: frozenset[str]
    carry: frozenset[str] = frozenset()  # of the verbs it cannot do, those that carry things (it has no arm)
    directions: dict[Literal["forward", "back", "left", "right", "around"], frozenset[str]]
    compass: dict[str, float]
    units: dict[str, tuple[Literal["length", "angle", "time"], float]]
    see: frozenset[str]
    reach: frozenset[str]
    blocked: frozenset[str]
    reader_words: frozenset[str]
    manner: frozenset[str]
    end_phrases: tuple[str, ...]

    def verb_kind(self, word: str) -> ActionKind | None:
        for kind, words in self.verbs.items():
            if word in words:
                return kind
        return None

    def direction(self, word: str) -> str | None:
        for kind, words in self.directions.items():
            if word in words:
                return kind
        return None


@cache
def lexicon() -> Lexicon:
    return Lexicon.model_validate(yaml.safe_load(LEXICON.read_text(encoding="utf-8")))
