"""Edits of any step by reference: delete, replace, insert before or after, move, swap.

A reference is resolved against the read-back (`references`); two steps that fit make a
question, none makes an honest "I can't find", and every edit is said back exactly.
"""

from __future__ import annotations

import re
from typing import Any

from graphbuilder.translate import Translation
from interpreter.ast import Do, DoUntil, If
from interpreter.edit import Fragment
from interpreter.outline import Outline

from . import wording
from .corrections import _quantity
from .references import read_reference, resolve, words_of
from .task import Open, Taught, fragment_of
from .teaching import (
    Option,
    Pending,
    Reply,
    Teaching,
    _bind,
    _count_steps,
    _has_verb,
    _is_turn,
    _read,
    _words_for_rereading,
)
from .understand import (
    Edit,
    Reading,
    as_instruction,
    correction_payload,
)


class StepEdits(Teaching):
    """Edits of any step by reference: delete, replace, insert before or after, move, swap."""

    # -- edits by reference -------------------------------------------------------------------------
    def _edit(self, edit: Edit | None, verb: str = "") -> Reply:
        if self.task.empty:
            return Reply("There are no steps yet to change. Tell me what to do first.")
        o = self._numbers()
        if edit is None:  # the words sound like an edit, but not which step or what to do with it
            return Reply(f"Which step, and what should I do with it? For example: delete step 2, change step 1 to "
                         f"turn right, insert wait 2 seconds before step 3. {self._short_plan(o)}")
        if edit.verb == "move" and not self._names_steps(edit.ref, o) and _has_verb(as_instruction(edit.ref)):
            # "put a wait after step 1": a new step, not one of the task's
            edit = Edit("insert", edit.ref2, new=as_instruction(edit.ref), position=edit.position)
        if edit.verb == "replace" and not edit.new:  # "change step 2 to": ask for the new step, change nothing yet
            named = edit.ref

            def replace_with(words: str) -> Reply:
                return self._edit(Edit("replace", named, new=as_instruction(words)))

            question = f"What should {named} be instead? (for example: turn right)"
            self.pending = Pending(question, [], on_text=replace_with)
            return Reply(question)
        if edit.verb == "replace" and not self._names_steps(edit.ref, o):
            edit = self._split_replace(edit, o)
        steps = [(i.number, i.content) for i in o.steps() if i.number]
        if edit.verb == "insert" and not edit.new and edit.position != "start":
            return self._insert_split(edit, o, steps)
        if edit.verb == "insert" and edit.position == "start":
            return self._insert(edit.new, o.steps()[0].vertex, "before", o)
        if edit.verb == "move" and edit.position == "swap":
            return self._swap(edit, o, steps)
        if re.fullmatch(r"(?:it all|all of it|everything|the whole thing|all the steps|all steps|the lot|"
                        r"the whole task|all)", edit.ref.strip()):
            return self._restart("start over")
        ref = read_reference(edit.ref)
        if ref.empty:
            if edit.verb == "delete" and self.history:
                return self._ask_which_act(Reading("undo", 0.5, {"undo": 0.5, "delete": 0.4}), edit.ref,
                                           Translation(status="not_understood", program=None, partial=None))
            return Reply(f"Which step? {self._short_plan(o)}")
        numbers = resolve(ref, steps, self._specific())
        known = {n for n, _ in steps}
        if not numbers:
            return Reply(f"I can't find a step like {edit.ref!r}, so I changed nothing. {self._short_plan(o)}")
        missing = [n for n in numbers if n not in known]
        if missing:
            return Reply(f"There is no step {missing[0]}: the task has {_count_steps(len(known))}, so I changed "
                         f"nothing. "
                         f"{self._short_plan(o)}")
        by_number = {i.number: i for i in o.steps() if i.number}
        if len(numbers) > 1:
            options = [Option(f"step {n} ({self._describe(by_number[n].vertex, o.numbers)})",
                              set(words_of(self._describe(by_number[n].vertex, o.numbers))) | {str(n)}, n,
                              _bind(self._apply_edit, edit, by_number[n].vertex)) for n in numbers]
            question = "Do you mean " + " or ".join(opt.label for opt in options) + "?"
            self.pending = Pending(question, options)
            return Reply(question)
        return self._apply_edit(edit, by_number[numbers[0]].vertex)

    def _split_replace(self, edit: Edit, o: Outline) -> Edit:
        """ "make the second turn a right one": where the reference ends, found against the task."""
        tokens = f"{edit.ref} {edit.new}".split()
        splits = [(" ".join(tokens[:k]), " ".join(tokens[k:])) for k in range(1, len(tokens))]
        head = edit.ref.split()
        kept = [(" ".join(head[:k]), edit.new) for k in range(len(head), 0, -1)] if edit.new else []
        ranked = kept + [sp for sp in splits if read_reference(sp[0]).words] + \
            [sp for sp in splits if not read_reference(sp[0]).words and read_reference(sp[0]).number is not None]
        for ref, new in ranked:
            new = re.sub(r"\s*\binstead$", "", new)
            if not self._names_steps(ref, o):
                continue
            if _has_verb(as_instruction(new)) or _quantity(new) is not None or \
                    re.fullmatch(r"(?:an? )?(?:left|right)(?: one| turn)?|the other way", new):
                return Edit("replace", ref, new=as_instruction(new) if _has_verb(as_instruction(new)) else new)
        return edit

    def _apply_edit(self, edit: Edit, vertex: int) -> Reply:
        o = self._numbers()
        if edit.verb == "delete":
            return self._delete_vertex(vertex, o)
        if edit.verb == "replace":
            return self._replace_step(vertex, edit.new, o)
        if edit.verb == "insert":
            position = edit.position
            if position == "between":
                position = "after"
            return self._insert(edit.new, vertex, position, o)
        if edit.verb == "move":
            return self._move(vertex, edit, o)
        return Reply("I don't know how to do that to a step.")

    def _delete_vertex(self, vertex: int, o: Outline) -> Reply:
        n = o.numbers.get(vertex, "?")
        description = self._describe(vertex, o.numbers)
        before = self.task.copy()
        gone = self.task.graph.delete(vertex, self.task.end)
        self.task.forget(gone)
        extra = f", with the {len(gone) - 1} steps inside it" if len(gone) > 2 else \
            (", with the step inside it" if len(gone) == 2 and isinstance(before.graph.vertices[vertex], If) else "")
        said = f"Deleted step {n} ({description}{extra})."
        self._ask_for_emptied_loops(before)
        self._commit(said, before)
        return Reply(self._next_question(said))

    def _ask_for_emptied_loops(self, before: Any) -> None:
        """A loop whose body was deleted repeats nothing: its body is asked for, and the task is not complete
        until it is answered ("nothing" leaves it waiting there)."""
        for v, content in self.task.graph.vertices.items():
            if not isinstance(content, If):
                continue
            for edge in ("then", "orelse"):
                was = before.graph.vertices.get(v)
                if getattr(content, edge) == v and not (isinstance(was, If) and getattr(was, edge) == v):
                    n = self._numbers().numbers.get(v, "?")
                    holds = wording.condition(content.condition, edge == "then")
                    question = (f"Step {n} has nothing left to repeat: what should I do as long as {holds}? "
                                "(or say \"nothing\" to just wait there)")
                    self.task.holes.append(Open(v, "missing_else", question, "instruction", "else", edge))

    def _replace_step(self, vertex: int, new: str, o: Outline) -> Reply:
        content = self.task.graph.vertices[vertex]
        if isinstance(content, Do | DoUntil):  # "make the turn a left one": the same turn, its until kept
            flipped = self._flip_direction(Taught("", [vertex], vertex), new)
            if flipped is not None:
                return flipped
        new = re.sub(r"^(?:a |an )?(left|right)(?: one| turn)?$", r"turn \1", new.strip()) \
            if isinstance(content, Do) and _is_turn(content) else new
        translation = _read(new, self.world)
        is_instruction = translation.partial is not None and _has_verb(new)
        if not is_instruction:  # "change the wait to ten seconds": the step's own words, corrected
            valued = self._set_value([vertex], new)
            if valued is not None:
                return valued
            if isinstance(content, Do) and content.action.name == "Say":  # "change what you say to goodbye"
                said = new.strip(" \"'“”")
                return self._set_content(vertex, lambda c: c.model_copy(update={"action": c.action.model_copy(
                    update={"args": (said,)})}), verb="Changed")
            flipped = self._flip_direction(Taught("", [vertex], vertex), new)
            if flipped is not None:
                return flipped
            words = self.task.origin.get(vertex) or wording.content(content)
            last = Taught(words, [vertex], vertex)
            corrected = self._corrected_words(last, correction_payload(new) or new)
            if corrected is None:
                return Reply(f"I didn't understand {new!r} as a step. What should step {o.numbers.get(vertex)} be?")
            retranslated = _read(corrected, self.world)
            built = fragment_of(retranslated) if retranslated.partial is not None else None
            if built is None or (isinstance(content, Do | DoUntil) and len(built[0].vertices) > 1):  # both kept
                return Reply(f"I didn't understand {new!r} as a step. What should step {o.numbers.get(vertex)} be?")
            return self._replace_taught(last, corrected, retranslated)
        if isinstance(content, Do | DoUntil):
            return self._replace_vertex(vertex, new, translation, verb="Replaced")
        # an if or a loop: the whole block goes, the new steps take its place
        last = Taught(self.task.origin.get(vertex, ""), sorted(self.task.graph.block(vertex)[0]) if
                      isinstance(content, If) else [vertex], vertex)
        return self._replace_taught(last, new, translation, verb="Replaced")

    def _replace_vertex(self, vertex: int, words: str, translation: Translation, verb: str) -> Reply:
        built = fragment_of(translation)
        if built is None:
            return Reply("I didn't understand that as a step.")
        n = self._number_of(vertex)
        old = self._describe(vertex)
        before = self.task.copy()
        fragment, program = built
        ids = self.task.graph.replace(vertex, fragment)
        self.task.forget({vertex})
        self.task.adopt(translation, ids, self.turns, words)
        added = [ids[v.id] for v in program.vertices if v.id in ids]
        self.task.last = Taught(_words_for_rereading(words), added, ids.get(fragment.entry, 0))
        o2 = self._numbered_from(ids[fragment.entry], n) if fragment.entry in ids and n else self._numbers()
        _where, steps = self._steps_line(added, o2)
        said = f"{verb.format(n=n)}: {steps}." if verb.startswith("Step") else f"{verb} step {n}: {old} → {steps}."
        self._commit(said, before)
        return Reply(self._next_question(said))

    def _insert(self, new: str, vertex: int, position: str, o: Outline) -> Reply:
        translation = _read(new, self.world)
        built = fragment_of(translation)
        if built is None or translation.status == "not_understood" or not _has_verb(new):
            return Reply(f"I didn't understand {new!r} as a step to put in, so I changed nothing.")
        n = o.numbers.get(vertex, 0)
        before = self.task.copy()
        fragment, program = built
        content = self.task.graph.vertices[vertex]
        graph = self.task.graph
        if position == "after":
            if isinstance(content, Do | DoUntil):
                ids = graph.insert_after(vertex, fragment)
            else:  # after an if or a loop: where it goes on
                _block, after = graph.block(vertex) if isinstance(content, If) else ({vertex}, None)
                ids = graph.insert_before(after if after is not None else self.task.end, fragment)
        else:
            ids = graph.insert_before(vertex, fragment)
        self.task.adopt(translation, ids, self.turns, new)
        added = [ids[v.id] for v in program.vertices if v.id in ids]
        self.task.last = Taught(_words_for_rereading(new), added, ids.get(fragment.entry, 0))
        _, steps = self._steps_line(added, self._numbers())
        said = f"Inserted {'after' if position == 'after' else 'before'} step {n}: {steps}."
        self._commit(said, before)
        return Reply(self._next_question(said))

    def _saved_task_block(self, words: str, o: Outline) -> list[int]:
        """The steps a saved task put into this one, in reading order, when `words` name the task ("the lap")."""
        name = re.sub(r"^(?:the|my|your|our)\s+|\s+(?:task|routine|bit|part)$", "", words.strip().lower())
        if not name or name not in {n.lower() for n in self._saved_names()}:
            return []
        return [i.vertex for i in o.steps() if i.number and self.task.origin.get(i.vertex, "").lower() == name]

    def _insert_split(self, edit: Edit, o: Outline, steps: list[tuple[int, Any]]) -> Reply:
        """ "ahead of the turn(,) say ready": the reference is the shortest start that names a step."""
        rest = edit.ref
        parts = [p.strip() for p in rest.split(",", 1)] if "," in rest else []
        candidates: list[tuple[str, str]] = [(parts[0], parts[1])] if len(parts) == 2 and parts[1] else []
        tokens = rest.replace(",", " ").split()
        for k in range(1, len(tokens)):
            candidates.append((" ".join(tokens[:k]), " ".join(tokens[k:])))
        by_number = {i.number: i for i in o.steps() if i.number}
        for ref_words, new in candidates:
            block = self._saved_task_block(ref_words, o)
            if block and _has_verb(new):  # "before the recharge, say hi": the saved task's steps, inlined here
                return self._insert(new, block[0] if edit.position == "before" else block[-1],
                                    "before" if edit.position == "before" else "after", o)
            ref = read_reference(ref_words)
            if ref.empty or not _has_verb(new):
                continue
            numbers = resolve(ref, steps, self._specific())
            if not numbers or any(n not in by_number for n in numbers):
                continue
            position = edit.position
            if position == "between" and len(numbers) >= 2:
                return self._insert(new, by_number[numbers[0]].vertex, "after", o)
            if len(numbers) > 1:
                options = [Option(f"step {n} ({self._describe(by_number[n].vertex, o.numbers)})",
                                  set(words_of(self._describe(by_number[n].vertex, o.numbers))) | {str(n)}, n,
                                  _bind(self._apply_edit, Edit("insert", ref_words, new, position),
                                        by_number[n].vertex)) for n in numbers]
                question = "Do you mean " + " or ".join(opt.label for opt in options) + "?"
                self.pending = Pending(question, options)
                return Reply(question)
            return self._insert(new, by_number[numbers[0]].vertex, "after" if position == "between" else position, o)
        for ref_words, new in candidates:  # a step named that the task does not have
            if not read_reference(ref_words).empty and _has_verb(new) and read_reference(ref_words).words:
                return Reply(f"I can't find a step like {ref_words!r}, so I changed nothing. {self._short_plan(o)}")
        return Reply(f"I couldn't tell which step you mean or what to put there, so I changed nothing. "
                     f"{self._short_plan(o)}")

    def _move(self, vertex: int, edit: Edit, o: Outline) -> Reply:
        content = self.task.graph.vertices[vertex]
        if not isinstance(content, Do | DoUntil):
            return Reply("I can only move a single action, not an if or a loop with its steps.")
        n = o.numbers.get(vertex, 0)
        description = self._describe(vertex, o.numbers)
        target: int | None = None
        position = edit.position
        if position in ("before", "after") and edit.ref2:
            steps = [(i.number, i.content) for i in o.steps() if i.number]
            numbers = resolve(read_reference(edit.ref2), steps, self._specific())
            by_number = {i.number: i.vertex for i in o.steps() if i.number}
            numbers = [m for m in numbers if m != n]
            if len(numbers) != 1 or numbers[0] not in by_number:
                return Reply(f"{position.capitalize()} which step? {self._short_plan(o)}")
            target = by_number[numbers[0]]
            where = f"{position} step {numbers[0]}"
        elif position == "position" and read_reference(edit.ref2).number is not None:
            number = read_reference(edit.ref2).number or 1
            by_number = {i.number: i.vertex for i in o.steps() if i.number}
            if number >= n:
                number += 1  # the step moves out of the way first
            if number not in by_number:
                position, where = "end", "to the end"
            else:
                position, target = "before", by_number[number]
                where = f"before step {number if number < n else number - 1}"
        elif position == "start":
            where = "before step 1"
        elif position == "end":
            where = "to the end"
        else:
            return Reply(f"Where should step {n} go? (say: to the start, to the end, before step 3 …)")
        before = self.task.copy()
        graph = self.task.graph
        words = self.task.origin.get(vertex, "")
        turn = self.task.turn_of.get(vertex, self.turns)
        holes = self.task.open_at(vertex)
        gone = graph.delete(vertex, self.task.end)
        self.task.forget(gone)
        single = Fragment.single(content, content.then)
        if position == "start":
            ids = graph.insert_before(graph.start, single)
        elif position == "end":
            ids = graph.splice_at_end(self.task.end, single)
        elif position == "before":
            assert target is not None
            ids = graph.insert_before(target, single)
        else:
            assert target is not None
            t = graph.vertices[target]
            ids = graph.insert_after(target, single) if isinstance(t, Do | DoUntil) else \
                graph.insert_before(graph.block(target)[1] or self.task.end, single)
        new_id = ids[0]
        self.task.origin[new_id] = words
        self.task.turn_of[new_id] = turn
        self.task.holes += [Open(new_id, h.kind, h.question, h.expects, h.parameter, h.edge, h.choices) for h in holes]
        said = f"Moved step {n} ({description}) {where}."
        self._commit(said, before)
        return Reply(self._next_question(said))

    def _swap(self, edit: Edit, o: Outline, steps: list[tuple[int, Any]]) -> Reply:
        by_number = {i.number: i.vertex for i in o.steps() if i.number}
        ref, ref2 = edit.ref, edit.ref2
        both = re.fullmatch(r"(?:the )?steps? (?P<a>\w+)", ref.strip())
        if both and re.fullmatch(r"(?:step )?\w+", ref2.strip()):  # "swap steps 1 and 3": "steps 1" and "3"
            ref, ref2 = f"step {both.group('a')}", f"step {ref2.strip().removeprefix('step ')}"
        a = resolve(read_reference(ref), steps, self._specific())
        b = resolve(read_reference(ref2), steps, self._specific())
        if len(a) != 1 or len(b) != 1 or a == b or a[0] not in by_number or b[0] not in by_number:
            return Reply(f"Which two steps should I swap? {self._short_plan(o)}")
        va, vb = by_number[a[0]], by_number[b[0]]
        ca, cb = self.task.graph.vertices[va], self.task.graph.vertices[vb]
        if not isinstance(ca, Do | DoUntil) or not isinstance(cb, Do | DoUntil):
            return Reply("I can only swap two single actions.")
        before = self.task.copy()
        da, db = self._describe(va, o.numbers), self._describe(vb, o.numbers)
        self.task.graph.vertices[va] = cb.model_copy(update={"then": ca.then}) if isinstance(cb, Do) else \
            DoUntil(action=cb.action, until=cb.until, then=ca.then)
        self.task.graph.vertices[vb] = ca.model_copy(update={"then": cb.then}) if isinstance(ca, Do) else \
            DoUntil(action=ca.action, until=ca.until, then=cb.then)
        if isinstance(cb, Do) and isinstance(ca, DoUntil):
            self.task.graph.vertices[va] = Do(action=cb.action, then=ca.then)
        if isinstance(ca, Do) and isinstance(cb, DoUntil):
            self.task.graph.vertices[vb] = Do(action=ca.action, then=cb.then)
        oa, ob = self.task.origin.get(va, ""), self.task.origin.get(vb, "")
        self.task.origin[va], self.task.origin[vb] = ob, oa
        said = f"Swapped step {a[0]} ({da}) and step {b[0]} ({db})."
        self._commit(said, before)
        return Reply(self._next_question(said))

