"""What a turn changed in the plan, computed from the plan itself (issue 20).

A reply that describes the edit the chat *meant* can be wrong about the edit it *made*: "Changed step
9: …" while the plan now holds both moves, "Undone: deleted step 11" when undo brought step 11 back.
So the words said back about a change come from the difference between the plan before the turn and
after it, never from the edit's intent.  `Plan` is the numbered read-back as data (one line a step,
keyed by the step's vertex, which survives renumbering); `diff` pairs two plans; `said` words a diff;
`claims` reads the change claims out of a reply, so that a reply can be checked against its diff.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

from . import wording
from .task import Task

Kind = Literal["added", "deleted", "changed", "moved"]


@dataclass(frozen=True)
class Step:
    number: int
    vertex: int
    words: str  # the step's own line of the read-back, lower case, without its branches


@dataclass(frozen=True)
class Plan:
    steps: tuple[Step, ...]

    @staticmethod
    def of(task: Task, words: dict[int, tuple[object, str | None, str]] | None = None) -> Plan:
        """The plan as the read-back numbers and words it; `words` keeps each step's words for as long as its
        content is the same object and nothing is missing from it anew (a turn on a task of 500 steps words
        only what changed)."""
        if task.empty:
            return Plan(())
        o = task.outline()
        steps = []
        for item in o.steps():
            missing = task.missing(item.vertex)
            kept = words.get(item.vertex) if words is not None and item.kind not in ("jump", "loop", "if") else None
            if kept is not None and kept[0] is item.content and kept[1] == missing:
                text = kept[2]
            else:
                text = wording.item_line(item, o.numbers, task.missing)
                if words is not None:
                    words[item.vertex] = (item.content, missing, text)
            steps.append(Step(item.number or 0, item.vertex, text))
        return Plan(tuple(steps))

    def by_vertex(self) -> dict[int, Step]:
        return {s.vertex: s for s in self.steps}


@dataclass(frozen=True)
class Change:
    kind: Kind
    number: int  # the step's number after the turn (before it, for a deleted step)
    words: str  # what the step says now (what it said, for a deleted step)
    was: str = ""  # a changed step's words before; a moved step's number before, as text


def diff(before: Plan, after: Plan) -> list[Change]:
    """The steps added, deleted, changed and moved, in the order of the plan after (deletions first).

    A step is the same step when its vertex is: a step replaced in place (a new vertex where an old one
    was, the only one added and deleted between the same neighbours) is a change, not an add and a delete.
    """
    old, new = before.by_vertex(), after.by_vertex()
    gone = [s for s in before.steps if s.vertex not in new]
    came = [s for s in after.steps if s.vertex not in old]
    replaced: dict[int, Step] = {}  # new vertex -> the old step it took the place of

    def pair(s: Step, same: Callable[[Step, Step], bool]) -> None:
        taken = {t.vertex for t in replaced.values()}
        twin = next((g for g in gone if g.vertex not in taken and same(g, s)), None)
        if twin is not None and s.vertex not in replaced:
            replaced[s.vertex] = twin

    for s in came:  # a step taken out and put back elsewhere, word for word: moved (or not moved at all)
        pair(s, _same_words)
    if len(gone) == len(came):
        for s in came:  # a new step where an old one was: the old one changed
            pair(s, _same_place)
    taken = {t.vertex for t in replaced.values()}
    out = [Change("deleted", g.number, g.words) for g in gone if g.vertex not in taken]
    common = [s.vertex for s in after.steps if s.vertex in old]
    stay = _kept_in_order([old[v].number for v in common])
    for s in after.steps:
        if s.vertex in replaced and replaced[s.vertex].words == s.words:
            if replaced[s.vertex].number != s.number:
                out.append(Change("moved", s.number, s.words, str(replaced[s.vertex].number)))
        elif s.vertex in replaced:
            out.append(Change("changed", s.number, s.words, replaced[s.vertex].words))
        elif s.vertex not in old:
            out.append(Change("added", s.number, s.words))
        elif old[s.vertex].words != s.words and not _renumbered_only(old[s.vertex].words, s.words):
            out.append(Change("changed", s.number, s.words, old[s.vertex].words))
        elif old[s.vertex].number not in stay:
            out.append(Change("moved", s.number, s.words, str(old[s.vertex].number)))
    return _swaps(out)


def _swaps(changes: list[Change]) -> list[Change]:
    """Two steps whose words changed places ("swap steps 1 and 3" edits them in place): moved, not changed."""
    out = list(changes)
    for i, a in enumerate(out):
        for j in range(i + 1, len(out)):
            b = out[j]
            if a.kind == b.kind == "changed" and a.words == b.was and b.words == a.was:
                out[i] = Change("moved", a.number, a.words, str(b.number))
                out[j] = Change("moved", b.number, b.words, str(a.number))
    return out


def _same_words(a: Step, b: Step) -> bool:
    return a.words == b.words


def _same_place(a: Step, b: Step) -> bool:
    return a.number == b.number


def _renumbered_only(a: str, b: str) -> bool:
    """ "go back to step 3" → "go back to step 4": the target moved, the step did not change."""
    return re.sub(r"\bstep \d+", "step N", a) == re.sub(r"\bstep \d+", "step N", b)


def _kept_in_order(numbers: list[int]) -> set[int]:
    """The longest increasing run of old numbers: the steps that stayed while others moved around them.

    Patience sorting, O(n log n): a turn on a task of 500 steps must not pay for it quadratically."""
    tails: list[int] = []  # tails[k]: index in `numbers` of the smallest tail of an increasing run of length k+1
    before: list[int] = [-1] * len(numbers)
    for i, n in enumerate(numbers):
        k = _bisect(numbers, tails, n)
        before[i] = tails[k - 1] if k else -1
        if k == len(tails):
            tails.append(i)
        else:
            tails[k] = i
    out: set[int] = set()
    i = tails[-1] if tails else -1
    while i >= 0:
        out.add(numbers[i])
        i = before[i]
    return out


def _bisect(numbers: list[int], tails: list[int], n: int) -> int:
    lo, hi = 0, len(tails)
    while lo < hi:
        mid = (lo + hi) // 2
        if numbers[tails[mid]] < n:
            lo = mid + 1
        else:
            hi = mid
    return lo


def said(changes: list[Change]) -> str:
    """The change in words: "Step 3 is now: turn 90° left until I see the blue cone (was: …)." """
    parts: list[str] = []
    for kind, run in _runs(changes):
        if kind == "added":  # "Added steps 3-4: go to office 4; ask Marco …": one run, said once
            parts.append(f"Added {_span([c.number for c in run])}: {'; '.join(c.words for c in run)}")
            continue
        for c in run:
            parts.append(_said_one(c))
    return "; ".join(parts) + "." if parts else "Nothing changed."


def _said_one(c: Change) -> str:
    words = c.words[:1].upper() + c.words[1:]
    if c.kind == "deleted":
        return f"Deleted step {c.number}: {words}"
    if c.kind == "changed":
        return f"Step {c.number} is now: {c.words} (was: {c.was})"
    return f"Moved “{c.words}” from step {c.was} to step {c.number}"


_NUMBERS = r"steps? (\d+)(?:\s*(?:-|–|to|and)\s*(\d+))?"
_CLAIMS: tuple[tuple[Kind, re.Pattern[str]], ...] = (
    ("added", re.compile(rf"\b(?:added|inserted|put in)(?: it as| as)? (?:a new )?{_NUMBERS}", re.IGNORECASE)),
    ("deleted", re.compile(rf"\b(?:deleted|removed|took out|dropped) {_NUMBERS}", re.IGNORECASE)),
    ("changed", re.compile(rf"\b(?:changed|replaced) {_NUMBERS}|\b{_NUMBERS} is now\b", re.IGNORECASE)),
    ("moved", re.compile(rf"\b(?:moved|swapped) {_NUMBERS}", re.IGNORECASE)),
)


_UNDONE = re.compile(r"\bUndone:.*?(?:\.(?=\s|$)|$)", re.DOTALL)


def claims(reply: str) -> set[tuple[Kind, int]]:
    """The changes a reply says it made, as (kind, step number) pairs, read from the chat's own phrasings."""
    out: set[tuple[Kind, int]] = set()
    reply = _UNDONE.sub(" ", reply)  # an undo is said from its diff ("Undone: deleted step 2 (…) is back")
    for kind, pattern in _CLAIMS:
        for m in pattern.finditer(reply):
            numbers = [int(g) for g in m.groups() if g]
            if len(numbers) == 2 and re.search(r"\d\s*(?:-|–|to)\s*\d", m.group(0)):
                numbers = list(range(numbers[0], numbers[1] + 1))
            out.update((kind, n) for n in numbers)
    return out


def contradicted(reply: str, changes: list[Change]) -> list[str]:
    """The reply's claims that the diff does not hold: each a claim the teacher would be misled by.

    Only a claim is checked (a reply need not say every change: a new step at the end is read back as
    "So far: …"); a claim holds when a change of the same kind (or a change, for "step N is now") is at
    that number.
    """
    made = {(c.kind, c.number) for c in changes}
    numbers = {c.number for c in changes}
    wrong = []
    for kind, n in sorted(claims(reply)):
        if (kind, n) in made:
            continue
        if kind == "moved" and (n in numbers or any(c.kind == "moved" and c.was == str(n) for c in changes)):
            continue  # "Moved step 3 (…) before step 2" names the old number; a swap claims both places
        wrong.append(f"{kind} step {n}")
    return wrong


def unsaid(reply: str, changes: list[Change]) -> list[Change]:
    """The changes a reply neither claims nor names (by the step's words): a change the teacher is not told of."""
    claimed = {n for _, n in claims(reply)}
    text = reply.lower()
    return [c for c in changes if c.number not in claimed and _gist(c.words) not in text]


def _gist(words: str) -> str:
    """A step's words as a reply may quote them: before any parenthesis or dash ("take a photo (…)")."""
    return re.split(r" \(| — ", words.lower())[0].strip()


def undone(changes: list[Change]) -> str:
    """What an undo did, as the plan shows it: "took out step 3 (take a photo)", "step 2 is back (…)".

    Said from the diff, so that undoing a deletion never reads as deleting again ("Undone: deleted step 11").
    """
    parts: list[str] = []
    if len(changes) == 2 and all(c.kind == "moved" for c in changes) and \
            {changes[0].was, changes[1].was} == {str(changes[0].number), str(changes[1].number)}:
        a, b = sorted(c.number for c in changes)
        return f"swapped steps {a} and {b} back ({changes[0].words}; {changes[1].words})"
    for kind, run in _runs(changes):
        numbers = _span([c.number for c in run])
        words = "; ".join(c.words for c in run)
        if kind == "deleted":
            parts.append(f"took out {numbers} ({words})")
        elif kind == "added":  # "the deleted step 2 is back"
            parts.append(f"deleted {numbers} ({words}) {'is' if len(run) == 1 else 'are'} back")
        elif kind == "changed":
            parts.append("; ".join(f"changed step {c.number} is back to: {c.words} (instead of: {c.was})" for c in run))
        else:
            parts.append("; ".join(f"moved “{c.words}” is back at step {c.number}" for c in run))
    return "; ".join(parts) if parts else "nothing changed"


def _runs(changes: list[Change]) -> list[tuple[Kind, list[Change]]]:
    """Changes of one kind at consecutive numbers, together."""
    out: list[tuple[Kind, list[Change]]] = []
    for c in changes:
        if out and out[-1][0] == c.kind and out[-1][1][-1].number + 1 == c.number:
            out[-1][1].append(c)
        else:
            out.append((c.kind, [c]))
    return out


def _span(numbers: list[int]) -> str:
    return f"step {numbers[0]}" if len(numbers) == 1 else f"steps {numbers[0]}-{numbers[-1]}"
