"""Corrections of an errand already taught, said the way people say them in a later turn.

"no wait, not Marco, ask Wei instead", "sorry, not Ben, just Lena and Hannah", "skip 13 and 14": the
errand reader (graphbuilder.errands) asks rather than add steps for these, because an added step would be
wrong.  Here the chat makes the change itself, on the task's graph: a person's visit and question are
taken out or given to someone else (their kept answer renamed everywhere it is said), a room's visit and
what was done there are taken out.  Anything else stays a question.  Every change is one undoable step,
said back with the steps it touched.
"""

from __future__ import annotations

import re
from typing import Any

from interpreter.ast import Call, Do, If

from .teaching import Reply, Teaching

ROOM_INSTEAD = re.compile(r"\W*(?:(?:oh|no|sorry|wait|hang on|hold on|actually|ok|okay|erm|um)[ ,!.]+)*"
                          r"(?:(?:make (?:it|that)|i meant?|change (?:it|that) to|go to|check|try)\s+)(?P<where>.+?)"
                          r"(?:\s+instead)?(?:\s+please)?\W*", re.IGNORECASE)
PLACES_TOO = re.compile(r"\W*(?P<lead>(?:(?:oh|and|also|plus|ok|okay|actually)[ ,]+)+)?(?:(?:check|do|try|look in|"
                        r"search)\s+)?(?P<where>.+?)\s*,?\s*(?P<too>too|as well|also|while you're at it|while you are "
                        r"at it|while you're there|while you are there)?(?:\s+please)?\W*", re.IGNORECASE)


class ErrandEdits(Teaching):
    """The chat's corrections of errand steps (a mixin of `Session`)."""

    world: Any

    def _errand_change(self, text: str) -> Reply | None:
        """The correction in `text` made on the task, or None when it is not one of the shapes below."""
        people = [p for p in getattr(self.world, "people", ()) if re.search(rf"\b{re.escape(p.name)}\b", text, re.I)]
        asked = self._asks_by_person()
        instead = re.search(r"\b(?:not|instead of)\s+(?P<old>[A-Z][a-z]+)\b.*?\b(?:ask|make (?:that|it)|it's|i meant?|"
                            r"go to|try)\s+(?P<new>[A-Z][a-z]+)\b", text, re.I) or \
            re.search(r"\b(?:ask|make (?:that|it)|i meant?)\s+(?P<new>[A-Z][a-z]+)\s+instead"
                      r"(?: of (?P<old>[A-Z][a-z]+))?", text, re.I)
        if instead and re.search(r"\b(?:if|unless|otherwise|or else|in case|when|should)\b", text[:instead.start()],
                                 re.I):
            return None  # "if she can't, ask Marco instead": a branch on her answer, not a change of person
        if instead:
            old_name = instead.group("old") or (next(iter(asked)) if len(asked) == 1 else None)
            old = self._person(old_name) if old_name else None
            new = self._person(instead.group("new"))
            if old is not None and new is not None and old.name in asked and new.name not in asked:
                return self._give_to(old, new, asked[old.name])
            return None
        just = re.search(r"\bjust\s+(.+)$", text, re.I)
        if just and asked:  # "sorry, not Ben, he's in a meeting, just Lena and Hannah"
            keep = {p.name for p in people if re.search(rf"\b{re.escape(p.name)}\b", just.group(1), re.I)}
            drop = [name for name in asked if name not in keep]
            if keep and drop and keep <= set(asked):
                return self._leave_out(drop, asked)
        out = re.search(r"\b(?:not|skip|leave out|without|forget|miss out|except)\s+(.+)$", text, re.I)
        if out:
            names = [p.name for p in people if p.name in asked and re.search(rf"\b{re.escape(p.name)}\b", out.group(1))]
            if names:
                return self._leave_out(names, asked)
            rooms = self._rooms_named(out.group(1))
            if rooms:
                return self._leave_out_rooms(rooms)
        return None

    def _room_instead(self, text: str) -> Reply | None:
        """ "actually make it meeting room 3", "no hang on, the kitchen": the one room the errand goes to becomes
        that one, and so do its looks and what is said of them.  None unless the task goes to exactly one room
        (besides coming back) and the words name one other room and nothing else."""
        m = ROOM_INSTEAD.fullmatch(text.strip())
        if m is None or self.world is None:
            return None
        rooms = self._only_rooms(m.group("where"))
        if rooms is None or len(rooms) != 1 or not any(isinstance(c, Do) and c.action.name == "LookFor"
                                                       for c in self.task.graph.vertices.values()):
            return None
        new = rooms[0]
        graph = self.task.graph
        visits = [v for v, c in graph.vertices.items() if isinstance(c, Do) and c.action.name == "Navigate" and
                  c.action.args != ("home",)]
        found = [self.world.find(str(c.action.args[0])) for c in (graph.vertices[v] for v in visits)
                 if isinstance(c, Do)]
        places = {f.name for f in found if f is not None}
        if len(places) != 1 or new in places:
            return None
        old = next(iter(places))
        before = self.task.copy()
        renamed: dict[str, str] = {}
        touched: list[int] = []
        for v, c in list(graph.vertices.items()):
            if not isinstance(c, Do):
                continue
            touched.append(v)
            if v in visits:
                graph.vertices[v] = c.model_copy(update={"action": Call(name="Navigate", args=(new,))})
            elif c.keep and c.keep.endswith(f"/{old}"):
                renamed[c.keep] = c.keep[:-len(old)] + new
                graph.vertices[v] = c.model_copy(update={"keep": renamed[c.keep]})
            elif c.action.name == "Say" and re.search(rf"\b{re.escape(old)}\b", str(c.action.args[0]), re.I):
                graph.vertices[v] = c.model_copy(update={"action": Call(name="Say", args=(re.sub(
                    rf"\b{re.escape(old)}\b", new, str(c.action.args[0]), flags=re.IGNORECASE),))})
            else:
                touched.pop()
        self._rename_keys(renamed)
        self.task.finished = False
        said = f"Changed: I'll go to {new} instead of {old} ({self._steps_said(touched)})."
        self._commit(said, before)
        return Reply(self._next_question(said))

    def _places_too(self, text: str) -> str:
        """ "and office 14 while you're at it", "the kitchen too": the task's last look, in those rooms as well
        ("check office 14 for the first-aid kit too"), read like any other errand turn; else `text` as it was."""
        m = PLACES_TOO.fullmatch(text.strip())
        if m is None or not (m.group("lead") or m.group("too")):
            return text
        rooms = self._only_rooms(m.group("where"))
        if not rooms:
            return text  # anything but rooms: not this shape
        looks = [c for c in self.task.graph.vertices.values() if isinstance(c, Do) and c.action.name == "LookFor"]
        if not looks:
            return text
        kind = str(looks[-1].action.args[0])
        what = "anyone" if kind == "person" else f"the {kind}"
        return f"check {', '.join(rooms)} for {what} too"

    def _only_rooms(self, words: str) -> list[str] | None:
        """The world's rooms `words` names, in the order said ("the boardroom" is meeting room 4, "office 13 and
        14" two offices), or None when the words hold anything but rooms, "and", "then" and commas."""
        rooms_by = {n.lower(): lm.name for lm in getattr(self.world, "landmarks", ()) if hasattr(lm, "min")
                    for n in (lm.name, *lm.aliases)}
        if not rooms_by:
            return None
        kinds = "|".join(sorted({re.sub(r"\s*\d+$", "", n) for n in rooms_by.values() if re.search(r"\d$", n)},
                                key=len, reverse=True))
        if kinds:  # "office 13 and 14": office 13, office 14
            words = re.sub(rf"\b({kinds})s?\s+(\d+)((?:\s*(?:,|and|&)\s*\d+)+)",
                           lambda mm: ", ".join(f"{mm.group(1)} {n}" for n in re.findall(r"\d+", mm.group(2) +
                                                                                       mm.group(3))), words,
                           flags=re.IGNORECASE)
        said = re.compile(r"\b(" + "|".join(re.escape(n) for n in sorted(rooms_by, key=len, reverse=True)) + r")\b",
                          re.IGNORECASE)
        rooms = list(dict.fromkeys(rooms_by[x.group(1).lower()] for x in said.finditer(words)))
        left = re.sub(r"\b(?:and|the|then)\b|[,&.!]", " ", said.sub(" ", words)).strip()
        return rooms if rooms and not left else None

    # -- what the task holds -----------------------------------------------------------------------
    def _person(self, name: str) -> Any:
        find = getattr(self.world, "person", None)
        return find(name) if find is not None else None

    def _asks_by_person(self) -> dict[str, list[int]]:
        asked: dict[str, list[int]] = {}
        for vertex, content in sorted(self.task.graph.vertices.items()):
            if isinstance(content, Do) and content.action.name == "Ask" and content.action.args and \
                    isinstance(content.action.args[0], str) and content.action.args[0]:
                asked.setdefault(content.action.args[0], []).append(vertex)
        return asked

    def _visit_before(self, vertex: int, place: str) -> int | None:
        """The Navigate to `place` that leads straight to `vertex` (the visit made for that question)."""
        for v in self.task.graph.predecessors(vertex):
            c = self.task.graph.vertices.get(v)
            if isinstance(c, Do) and c.action.name == "Navigate" and c.action.args and \
                    self._same_place(str(c.action.args[0]), place):
                return v
        return None

    def _same_place(self, a: str, b: str) -> bool:
        find = getattr(self.world, "find", None)
        if find is None:
            return a == b
        fa, fb = find(a), find(b)
        return fa is not None and fb is not None and fa.name == fb.name

    def _rooms_named(self, words: str) -> list[str]:
        numbers = re.findall(r"\b\d+\b", words)
        out = []
        for content in self.task.graph.vertices.values():
            if isinstance(content, Do) and content.action.name == "Navigate" and content.action.args:
                place = str(content.action.args[0])
                if (numbers and place.split()[-1] in numbers and re.match(r"^(?:office|meeting room|store cupboard) ",
                                                                         place)) or place.lower() in words.lower():
                    out.append(place)
        return list(dict.fromkeys(out))

    # -- the changes ------------------------------------------------------------------------------
    def _give_to(self, old: Any, new: Any, asks: list[int]) -> Reply:
        """ "not Marco, ask Wei instead": Marco's visit and question become Wei's, and so does his answer."""
        before = self.task.copy()
        graph = self.task.graph
        renamed: dict[str, str] = {}
        touched: list[int] = []
        for vertex in asks:
            c = graph.vertices[vertex]
            assert isinstance(c, Do)
            visit = self._visit_before(vertex, old.room)
            if visit is not None:
                v = graph.vertices[visit]
                assert isinstance(v, Do)
                graph.vertices[visit] = v.model_copy(update={"action": Call(name="Navigate", args=(new.room,))})
                touched.append(visit)
            keep = c.keep.replace(f"/{old.name}", f"/{new.name}") if c.keep else None
            if c.keep and keep:
                renamed[c.keep] = keep
            args = (new.name, *c.action.args[1:])
            graph.vertices[vertex] = c.model_copy(update={"action": Call(name="Ask", args=args), "keep": keep})
            touched.append(vertex)
        self._rename_keys(renamed)
        self.task.finished = False
        said = f"Changed: I'll ask {new.name} instead of {old.name} ({self._steps_said(touched)})."
        self._commit(said, before)
        return Reply(self._next_question(said))

    def _rename_keys(self, renamed: dict[str, str]) -> None:
        graph = self.task.graph
        for vertex, c in list(graph.vertices.items()):
            if isinstance(c, Do) and c.action.name == "Say" and c.action.args:
                text = str(c.action.args[0])
                for old, new in renamed.items():
                    text = text.replace("{" + old + "}", "{" + new + "}")
                if text != c.action.args[0]:
                    graph.vertices[vertex] = c.model_copy(update={"action": Call(name="Say", args=(text,))})
            if isinstance(c, If) and c.condition.name == "Is" and c.condition.args and c.condition.args[0] in renamed:
                key = renamed[str(c.condition.args[0])]
                graph.vertices[vertex] = c.model_copy(update={"condition": Call(name="Is",
                                                                                args=(key, *c.condition.args[1:]))})

    def _leave_out(self, names: list[str], asked: dict[str, list[int]]) -> Reply | None:
        """ "skip Ben": his visit and his question come out of the task."""
        before = self.task.copy()
        described: list[str] = []
        for name in names:
            person = self._person(name)
            for vertex in asked.get(name, []):
                if self._key_is_read(vertex):
                    self.task = before
                    return None  # an "if she says yes" or a report about the answer: asked about, not guessed
                visit = self._visit_before(vertex, person.room) if person is not None else None
                described += self._delete([vertex] + ([visit] if visit is not None else []), before)
        return self._said_left_out(names, list(reversed(described)), before)

    def _delete(self, vertices: list[int], before: Any) -> list[str]:
        """Delete the vertices still in the task; each one as the read-back before the change said it."""
        numbers = before.outline().numbers
        said = []
        for v in vertices:
            if v in self.task.graph.vertices:
                said.append(self._describe(v, numbers))
                self.task.forget(self.task.graph.delete(v, self.task.end))
        return said

    def _said_left_out(self, what: list[str], described: list[str], before: Any) -> Reply | None:
        if not described:
            self.task = before
            return None
        self.task.finished = False
        said = f"Left out {' and '.join(what)}: deleted {'; '.join(described)}."
        self._commit(said, before)
        return Reply(self._next_question(said))

    def _key_is_read(self, vertex: int) -> bool:
        c = self.task.graph.vertices[vertex]
        key = c.keep if isinstance(c, Do) else None
        if not key:
            return False
        for other in self.task.graph.vertices.values():
            if isinstance(other, If) and other.condition.args and other.condition.args[0] == key:
                return True
            if isinstance(other, Do) and other.action.name == "Say" and "{" + key + "}" in str(other.action.args[0]):
                return True
        return False

    def _leave_out_rooms(self, rooms: list[str]) -> Reply | None:
        """ "skip 13 and 14": the visit to each room and what was done there (up to the next visit) come out."""
        before = self.task.copy()
        described: list[str] = []
        for vertex, c in sorted(before.graph.vertices.items()):
            if not (isinstance(c, Do) and c.action.name == "Navigate" and str(c.action.args[0]) in rooms):
                continue
            chain = [vertex]
            nxt = c.then
            while True:
                n = self.task.graph.vertices.get(nxt)
                if not isinstance(n, Do) or n.action.name in ("Navigate", "Say"):
                    break
                chain.append(nxt)
                nxt = n.then
            # an answer read by name (an "if", a report of it) is asked about; one read only through its group
            # ("{which person = no}") stays right without it
            if any(self._key_is_read(v) for v in chain if v in self.task.graph.vertices):
                self.task = before
                return None
            described += self._delete(chain, before)
        return self._said_left_out(rooms, described, before)

    def _steps_said(self, vertices: list[int]) -> str:
        numbers = self.task.outline().numbers
        return "; ".join(f"step {numbers.get(v, '?')}: {self._describe(v, numbers)}" for v in sorted(
            vertices, key=lambda v: numbers.get(v, 0)))
