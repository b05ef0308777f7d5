"""graphbuilder.patterns: `re`'s functions, compiled through a larger cache, give what `re` gives."""

from __future__ import annotations

import re

from hypothesis import given
from hypothesis import strategies as st

from graphbuilder import patterns

PATTERNS = [r"\b(ask|tell)\b", r"(?P<who>[A-Z][a-z]+)'s (office|desk)", r"\s+", r"^(?:um+|uh+),?\s*",
            r"(\d+)\s*to\s*(\d+)"]


@given(st.sampled_from(PATTERNS), st.text(alphabet="abc ASKTELL'sofdu,m0123456789 to", max_size=40),
       st.sampled_from([0, re.IGNORECASE]))
def test_each_function_agrees_with_re(pattern: str, text: str, flags: int) -> None:
    assert patterns.sub(pattern, "_", text, flags=flags) == re.sub(pattern, "_", text, flags=flags)
    assert patterns.findall(pattern, text, flags) == re.findall(pattern, text, flags)
    assert patterns.split(pattern, text, flags=flags) == re.split(pattern, text, flags=flags)
    for name in ("match", "fullmatch", "search"):
        ours, theirs = getattr(patterns, name)(pattern, text, flags), getattr(re, name)(pattern, text, flags)
        assert (ours and ours.span()) == (theirs and theirs.span())
    assert [m.span() for m in patterns.finditer(pattern, text, flags)] == \
        [m.span() for m in re.finditer(pattern, text, flags)]


def test_a_pattern_is_compiled_once_however_many_others_come_between() -> None:
    first = patterns.compile(r"\bonce\b")
    for i in range(1000):  # more than re's own cache holds
        patterns.compile(rf"\bother{i}\b")
    assert patterns.compile(r"\bonce\b") is first
    assert patterns.compile(first) is first
