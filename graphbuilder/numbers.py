"""Numbers as people say them: "three hundred and sixty", "two point five", "one and a half".

A pure function over words, so it is tested on its own and used by the
spaCy component `igl_numbers`.
"""

from __future__ import annotations

import math
import re

ONES = {"zero": 0, "oh": 0, "one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7,
        "eight": 8, "nine": 9, "ten": 10, "eleven": 11, "twelve": 12, "thirteen": 13, "fourteen": 14,
        "fifteen": 15, "sixteen": 16, "seventeen": 17, "eighteen": 18, "nineteen": 19}
TENS = {"twenty": 20, "thirty": 30, "forty": 40, "fourty": 40, "fifty": 50, "sixty": 60, "seventy": 70,
        "eighty": 80, "ninety": 90}
SCALES = {"hundred": 100, "thousand": 1000}
FRACTIONS = {"half": 0.5, "quarter": 0.25, "third": 1 / 3}
ORDINALS = {"first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6, "seventh": 7, "eighth": 8,
            "ninth": 9, "tenth": 10}
TIMES = {"once": 1, "twice": 2, "thrice": 3}
DIGITS = re.compile(r"^[+-]?(\d+(,\d{3})*(\.\d+)?|\.\d+)([eE][+-]?\d+)?$")
# After these, "one" is a pronoun ("the red one"), not a number.
_ONE_PRONOUN = {"the", "that", "this", "which", "each", "every", "another", "other", "any", "no", "a", "an",
                "red", "blue", "green", "big", "small", "next", "last", "same", "first", "second"}


def _integer(words: list[str], i: int) -> tuple[float, int] | None:
    """An integer in words from words[i]: "three hundred and sixty", "a hundred eighty", "twenty-five"."""
    total = 0.0
    current = 0.0
    j = i
    seen = False
    if j < len(words) and words[j] in ("a", "an") and j + 1 < len(words) and words[j + 1] in SCALES:
        current, j, seen = 1, j + 1, True
    while j < len(words):
        w = words[j]
        if w in ONES and not (seen and current % 10 and current >= 10 and current % 100 < 20):
            if seen and 0 < current % 100 < 10:
                break  # "two three" is two numbers
            if seen and current % 100 >= 10 and (current % 100) % 10 == 0 and ONES[w] < 10:
                current += ONES[w]
            elif seen and current % 100:
                break
            else:
                current += ONES[w]
            seen = True
        elif w in TENS:
            if seen and current % 100:
                break
            current += TENS[w]
            seen = True
        elif w in SCALES and seen:
            if w == "hundred":
                current = (current or 1) * 100
            else:
                total += (current or 1) * 1000
                current = 0
        elif w == "and" and seen and j + 1 < len(words) and (words[j + 1] in ONES or words[j + 1] in TENS) \
                and (current >= 100 or total >= 1000):
            pass  # "three hundred and sixty"
        elif w == "-" and seen and j + 1 < len(words) and words[j + 1] in ONES:
            pass  # "twenty - five" as the tokenizer splits it
        else:
            break
        j += 1
    if not seen:
        return None
    return total + current, j


def read_number(words: list[str], i: int) -> tuple[float, int] | None:
    """The number starting at words[i] and the index after it, or None.

    Knows digits ("2.5", "1,000"), integers in words, "point" decimals,
    "and a half", "half a", "a quarter", "a couple (of)".
    """
    w = words[i]
    prev = words[i - 1] if i > 0 else ""
    if w in ("minus", "negative") and i + 1 < len(words) and words[i + 1] != "minus":
        found = read_number(words, i + 1)  # "minus three meters": said, so kept, and refused where it is used
        return (-found[0], found[1]) if found is not None else None
    if DIGITS.match(w):
        value, j = float(w.replace(",", "")), i + 1
        if not math.isfinite(value):
            return None  # "1e400": no amount the robot could use
    elif w in ("half",):
        j = i + 1
        if j < len(words) and words[j] in ("a", "an"):
            j += 1  # "half a meter"
        return 0.5, j
    elif w in ("a", "an") and i + 1 < len(words) and words[i + 1] in ("half", "quarter"):
        return FRACTIONS[words[i + 1]], i + 2
    elif w in ("a", "an", "one") and i + 2 < len(words) and words[i + 1] == "third" and words[i + 2] == "of":
        return FRACTIONS["third"], i + 2  # "a third of a turn" ("a third time" is a count, not an amount)
    elif w in ("a", "an") and i + 1 < len(words) and words[i + 1] == "couple":
        j = i + 2
        if j < len(words) and words[j] == "of":
            j += 1
        return 2.0, j
    elif w == "point" and i + 1 < len(words) and words[i + 1] in ONES:
        value, j = 0.0, i
    elif w in ("one", "two", "three") and i + 1 < len(words) and words[i + 1] in TENS \
            and prev in ("a", "the", "turn", "spin", "do", "full", "make"):
        return ONES[w] * 100 + TENS[words[i + 1]], i + 2  # "do a one eighty", "turn three sixty"
    else:
        if w == "one" and (prev in _ONE_PRONOUN or
                           (prev in ("left", "right") and i >= 2 and words[i - 2] in ("a", "the", "that"))):
            return None  # "the red one", "make it a right one" ("move right one metre" is a number)
        found = _integer(words, i)
        if found is None:
            return None
        value, j = found
    # decimals: "two point five", "point seven five"
    if j < len(words) and words[j] == "point" and j + 1 < len(words) and (words[j + 1] in ONES
                                                                          or words[j + 1].isdecimal()):
        digits = ""
        k = j + 1
        while k < len(words) and ((words[k] in ONES and ONES[words[k]] < 10) or words[k].isdecimal()):
            digits += str(ONES[words[k]]) if words[k] in ONES else words[k]
            k += 1
        value, j = float(f"{int(value)}.{digits}"), k
    # "one and a half", "two and a quarter"
    if j + 2 < len(words) + 1 and j + 2 <= len(words) - 1 + 1 and words[j:j + 3] in (["and", "a", "half"],
                                                                                    ["and", "a", "quarter"]):
        value += FRACTIONS[words[j + 2]]
        j += 3
    elif j < len(words) and words[j] in ("quarters", "halves", "thirds") and value:
        value = value * {"quarters": 0.25, "halves": 0.5, "thirds": 1 / 3}[words[j]]
        j += 1
    return value, j


def format_value(value: float) -> str:
    text = f"{value:.6f}".rstrip("0").rstrip(".")
    return text or "0"
