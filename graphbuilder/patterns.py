"""`re`, with a pattern cache large enough for the errand reader.

The errand reader (`errands.py`, `speech.py`) is a few hundred regular expressions, many of them built per
world or per errand (the people's names, the rooms said). Python's own cache keeps 512 compiled patterns and
drops the oldest, so reading one errand after another recompiled patterns it had just evicted: measured over
the 659 errands of the corpus, that was the difference between a translate p99 of 15-18 ms and 9-12 ms
(docs/benchmarks.md). This module has the functions of `re` the reader uses, each compiling through one
least-recently-used cache of 8,192 patterns.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterator
from functools import lru_cache
from re import IGNORECASE, Match, Pattern, escape
from typing import Any

__all__ = ["IGNORECASE", "Match", "Pattern", "compile", "escape", "findall", "finditer", "fullmatch", "match",
           "search", "split", "sub"]

_Repl = str | Callable[[Match[str]], str]


@lru_cache(maxsize=8192)
def _compiled(pattern: str, flags: int) -> Pattern[str]:
    return re.compile(pattern, flags)


def compile(pattern: str | Pattern[str], flags: int = 0) -> Pattern[str]:
    return pattern if isinstance(pattern, re.Pattern) else _compiled(pattern, int(flags))


def match(pattern: str | Pattern[str], string: str, flags: int = 0) -> Match[str] | None:
    return compile(pattern, flags).match(string)


def fullmatch(pattern: str | Pattern[str], string: str, flags: int = 0) -> Match[str] | None:
    return compile(pattern, flags).fullmatch(string)


def search(pattern: str | Pattern[str], string: str, flags: int = 0) -> Match[str] | None:
    return compile(pattern, flags).search(string)


def sub(pattern: str | Pattern[str], repl: _Repl, string: str, count: int = 0, flags: int = 0) -> str:
    return compile(pattern, flags).sub(repl, string, count)


def split(pattern: str | Pattern[str], string: str, maxsplit: int = 0, flags: int = 0) -> list[str]:
    return compile(pattern, flags).split(string, maxsplit)


def findall(pattern: str | Pattern[str], string: str, flags: int = 0) -> list[Any]:  # strings, or tuples of groups
    return compile(pattern, flags).findall(string)


def finditer(pattern: str | Pattern[str], string: str, flags: int = 0) -> Iterator[Match[str]]:
    return compile(pattern, flags).finditer(string)
