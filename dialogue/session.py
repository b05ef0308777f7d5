"""A teaching session: turns in, replies out, the task kept as the teacher's own words.

The task is held as *segments*, the instructions the teacher gave, in order.
Each change (an answer, a correction, a new step) edits the segments, and the
whole task is translated again from them — so an answer is simply more words
("move forward" + "two meters"), a correction is the builder's own
self-correction ("…, no, left"), and a saved task used inside a new one is
inlined by its words.  Holes come from the translation, one question at a
time, the most important first.  Every state is kept on an undo stack.
"""

from __future__ import annotations

import collections
import copy
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from graphbuilder.assemble import ABILITIES, Hole
from graphbuilder.translate import Translation, translate
from interpreter.describe import vertex_label
from interpreter.printer import print_program
from interpreter.signature import turtlebot
from interpreter.statics import check

DONE = {"that's all", "that's it", "done", "then stop", "that is all", "that is it", "i'm done", "we're done",
        "finished", "the end", "nothing else", "that's everything", "stop", "end"}
NOTHING = {"nothing", "just continue", "continue", "no", "nothing else", "keep going", "do nothing", "never mind",
           "carry on", "go on", "skip it", "nothing, just continue"}
RUN = {"go", "run it", "do it", "try it", "run", "start", "go ahead", "run the task", "try it out", "execute"}
PLAN = {"what's the plan", "what is the plan", "read it back", "read back", "what's the plan?", "plan",
        "what have you got", "say it back", "repeat the plan", "what do you have"}
SHOW = {"show me the program", "show the program", "show program", "program", "print the program"}
ABILITY = {"what can you do", "what can you do?", "help", "what do you know", "abilities"}


EDIT = re.compile(
    r"^(?:(?P<verb>delete|remove|drop) (?P<ref>.+?)(?P<rest>)"
    r"|(?P<verb2>change) (?P<ref2>step \w+|.+?) to (?P<rest2>.+)"
    r"|insert (?P<rest3>.+?) (?P<verb3>after|before) (?P<ref3>step \w+|.+))$")
SAVE = re.compile(r"^(?:call this task|save this as|save it as|call it|name it|save this task as)\s+(.+)$")
CORRECTION = re.compile(r"^(?:no|actually|sorry)[, ]+(?:i meant |i mean |make it |make that )?(.+)$")
NUMBERISH = re.compile(r"\d|\b(one|two|three|four|five|six|seven|eight|nine|ten|half)\b")


@dataclass
class State:
    segments: list[str] = field(default_factory=list)
    finished: bool = False
    quiet: set[str] = field(default_factory=set)  # questions the teacher answered with "nothing"


@dataclass
class Reply:
    text: str
    program: str | None = None
    run: dict[str, Any] | None = None


StopHandler = Callable[[int, str], "tuple[str, int] | None"]
"""Called when the teacher stops a run at a vertex with words such as "stop, turn right instead":
the new program text and the vertex to go on from, or None to leave the run stopped."""
Runner = Callable[[str, StopHandler], dict[str, Any]]


class Session:
    """One teacher, one task at a time, in one world."""

    def __init__(self, world: Any, library: Path, runner: Runner | None = None) -> None:
        self.world = world
        self.library = library
        self.runner = runner
        self.state = State()
        self.undo_stack: list[State] = []
        self.last: Translation | None = None
        self.pending: tuple[str, list[int], str] | None = None  # an edit waiting for "which step?"
        self._memo: dict[tuple[str, bool], Translation] = {}

    # -- the task ------------------------------------------------------------------
    def text(self) -> str:
        return ". ".join(s.rstrip(". ") for s in self.state.segments)

    def _translate(self, text: str, whole_task: bool = True) -> Translation:
        """`translate`, remembered: a turn reads the same words (the task, its prefixes) several times."""
        key = (text, whole_task)
        if key not in self._memo:
            if len(self._memo) > 256:
                self._memo.clear()
            self._memo[key] = translate(text, self.world, whole_task=whole_task)
        return self._memo[key]

    def translation(self) -> Translation | None:
        """The task as taught so far, with the dialogue's holes (what if not, what next) until it is finished."""
        if not self.state.segments:
            return None
        return self._translate(self.text(), whole_task=self.state.finished)

    def whole(self) -> Translation | None:
        """The task read as a whole (the last step ends it), as it is run and saved."""
        return self._translate(self.text()) if self.state.segments else None

    def final_program_text(self) -> str | None:
        result = self.whole()
        return print_program(result.program) if result is not None and result.program is not None else None

    def open_holes(self, result: Translation | None) -> list[Hole]:
        if result is None:
            return []
        return [h for h in result.holes if h.question not in self.state.quiet]

    def program_text(self) -> str | None:
        result = self.translation()
        if result is None or result.partial is None:
            return None
        return print_program(result.partial)

    # -- a turn ----------------------------------------------------------------------
    def turn(self, said: str) -> Reply:
        cleaned = re.sub(r"\x1b\[[0-9;?]*[A-Za-z]|\x1b[@-_]", " ", said)  # terminal escape sequences
        text = " ".join("".join(ch if ch.isprintable() else " " for ch in cleaned).split())
        if not text and said.replace("\x00", " ").strip():
            return Reply("That is not an instruction I can follow. " + ABILITIES)  # only control characters
        if not text or text.startswith("#"):
            return Reply("I'm listening. Tell me what to do, one or more steps at a time.")
        if len(text) > 2000:
            return Reply(f"That is {len(text)} characters, too long for me to follow as one turn. "
                         "Tell me a step or a few steps at a time.")
        lower = text.lower().strip(" .!?")
        if "P(" in text and "V(" in text:
            return Reply("That looks like a program, not an instruction. I learn tasks from what you say; "
                         "`igl check` and `igl run` take programs.")
        if lower in ABILITY:
            return Reply(self._abilities())
        if lower in PLAN:
            return Reply(self._plan())
        if lower in SHOW:
            program = self.program_text()
            return Reply(program or "There is no program yet.", program=program)
        if lower == "undo":
            if not self.undo_stack:
                return Reply("There is nothing to undo.")
            self.state = self.undo_stack.pop()
            return self._after_change("Undone.")
        if lower in ("start over", "start again", "forget it", "clear"):
            self._push()
            self.state = State()
            return Reply("Starting over. What should I do first?")
        if lower in RUN:
            return self._run()
        saved = SAVE.match(lower)
        if saved:
            return self._save(saved.group(1))
        if self.pending is not None:
            reply = self._resolve_pending(lower)
            if reply is not None:
                return reply
        edit = EDIT.match(lower)
        if edit and not self.state.segments:
            return Reply("There are no steps yet to change. Tell me what to do first.")
        if edit:
            g = edit.groupdict()
            return self._step_edit(g["verb"] or g["verb2"] or g["verb3"], g["ref"] or g["ref2"] or g["ref3"],
                                   g["rest2"] or g["rest3"] or "", text)
        correction = CORRECTION.match(lower)
        if correction and self.state.segments:
            marker = ", make it " if NUMBERISH.search(correction.group(1)) else ", no, "
            return self._edit(len(self.state.segments) - 1, self.state.segments[-1] + marker + correction.group(1),
                              "Changed.")
        return self._answer_or_add(text, lower)

    # -- answering and adding -------------------------------------------------------------
    def _answer_or_add(self, text: str, lower: str) -> Reply:
        current = self.translation()
        holes = self.open_holes(current)
        hole = holes[0] if holes else None
        finishing = lower in DONE or lower.removeprefix("and ").removeprefix("then ") in DONE
        if hole is not None and hole.kind == "missing_else" and finishing:
            self._push()  # "that's all" while asked what to do otherwise: nothing otherwise, and the task ends
            self.state.quiet.add(hole.question)
            self.state.finished = True
            return self._after_change("All right: nothing otherwise, and that is the whole task.")
        if hole is not None and hole.kind != "next_step" and finishing:
            return Reply(f"Before we finish I need to know: {hole.question}")
        if hole is not None and hole.kind != "next_step":
            index = self._segment_of(hole)
            segment = self.state.segments[index]
            if hole.kind == "missing_else":
                if lower in NOTHING:
                    self._push()
                    self.state.quiet.add(hole.question)
                    return self._after_change("All right, then I'll just go on.")
                return self._edit(index, f"{segment}, otherwise {text}", "Got it.")
            if hole.kind == "unknown_landmark" and hole.parameter:
                new = re.sub(re.escape(hole.parameter), text.lower().removeprefix("the ").strip(), segment,
                             flags=re.IGNORECASE)
                return self._edit(index, new, "Got it.")
            if hole.kind == "unknown_verb":
                return self._edit(index, text, "Got it.")
            if hole.kind == "bad_step":
                return self._edit(index, re.sub(r"step \w+", f"step {text}", segment), "Got it.")
            return self._edit(index, f"{segment} {text}", "Got it.")
        # new steps, or the end of the task
        if lower in DONE or lower.removeprefix("and ").removeprefix("then ") in DONE:
            if not self.state.segments:
                return Reply("There is nothing to finish yet. What should I do?")
            self._push()
            self.state.finished = True
            return self._after_change("Done: that is the whole task.")
        if lower.startswith(("and then ", "then ", "and ", "next ")):
            text = re.sub(r"^(and then|then|and|next)\s+", "", text, flags=re.IGNORECASE)
        library = self._library_text(lower)
        probe = self._translate(library or text)
        if probe.status == "not_understood":
            return Reply("That is not an instruction I can follow. " + ABILITIES)
        self._push()
        self.state.segments.append(library or text)
        self.state.finished = False
        return self._after_change(f"Using the task {lower!r}." if library else "OK.")

    def _edit(self, index: int, new: str, ack: str) -> Reply:
        self._push()
        self.state.segments[index] = new
        return self._after_change(ack)

    # -- editing by step ----------------------------------------------------------------------
    def _vertex_segments(self) -> dict[int, int]:
        """Which segment each read-back step (vertex id) came from.

        Each prefix of the segments is translated; what a segment adds is the steps (by what they do)
        its prefix has more of than the one before.  Those are claimed, in segment order, from the
        whole task's vertices with the same label, so branches (whose vertices the canonical
        numbering puts out of order) are mapped right.
        """
        result = self.whole()
        whole = result.partial if result is not None else None
        if whole is None:
            return {}
        pool: dict[str, list[int]] = {}
        for v in whole.vertices:
            if v.content.kind != "end":
                pool.setdefault(_label(v), []).append(v.id)
        owner: dict[int, int] = {}
        before: collections.Counter[str] = collections.Counter()
        for i in range(len(self.state.segments)):
            prefix = self._translate(". ".join(self.state.segments[:i + 1])).partial
            counts = collections.Counter(_label(v) for v in (prefix.vertices if prefix else ())
                                         if v.content.kind != "end")
            for label, count in counts.items():
                for _ in range(count - before[label]):
                    if pool.get(label):
                        owner[pool[label].pop(0)] = i
            before = counts
        return owner

    def _labels(self) -> dict[int, str]:
        result = self.translation()
        if result is None or result.partial is None:
            return {}
        return {v.id: vertex_label(v).split(": ", 1)[1] for v in result.partial.vertices if v.content.kind != "end"}

    def _step_edit(self, verb: str, ref: str, rest: str, text: str) -> Reply:
        labels = self._labels()
        if not labels:
            return Reply("There are no steps yet.")
        number = _step_number(ref)
        if number is None:  # "delete the left turn": find the step by what it does
            words = [w for w in re.findall(r"[a-z0-9]+", ref.lower()) if w not in ("the", "step", "a", "one")]
            matches = [n for n, label in labels.items() if words and all(
                w in label.lower() or (w == "picture" and "photo" in label.lower()) for w in words)]
            if not matches:
                return Reply(f"I can't find a step like {ref!r}. " + self._plan())
            if len(matches) > 1:
                options = " or ".join(f"step {n} ({labels[n].lower()})" for n in matches)
                self.pending = (verb, matches, rest)
                return Reply(f"Do you mean {options}?")
            number = matches[0]
        if number not in labels:
            return Reply(f"There is no step {number}. " + self._plan())
        return self._apply_step_edit(verb, number, rest)

    def _resolve_pending(self, lower: str) -> Reply | None:
        assert self.pending is not None
        verb, choices, rest = self.pending
        ordinal = {"the first": 0, "first": 0, "the first one": 0, "the second": 1, "second": 1,
                   "the second one": 1, "the last": -1, "the last one": -1, "last": -1}.get(lower)
        if ordinal is not None and len(choices) > (ordinal if ordinal >= 0 else -ordinal - 1):
            number: int | None = choices[ordinal]  # "the second one" of the steps offered
        else:
            number = _step_number(lower)
        self.pending = None
        if number is None or number not in choices:
            return None  # not an answer to that: treat it as a new turn
        return self._apply_step_edit(verb, number, rest)

    def _apply_step_edit(self, verb: str, number: int, rest: str) -> Reply:
        owner = self._vertex_segments()
        index = owner.get(number)
        if index is None:
            return Reply(f"There is no step {number}.")
        segment = self.state.segments[index]
        shared = sorted(n for n, i in owner.items() if i == index)
        task = self.whole()
        clause = task.sources.get(number, "") if task is not None else ""
        words = self._translate(segment).normalised
        inside = len(shared) > 1 and clause and clause in words  # edit that clause, not the whole instruction
        whole = f" (it was part of {segment!r}, steps {shared[0]}-{shared[-1]})" if len(shared) > 1 and not inside \
            else ""
        self._push()
        if verb in ("delete", "remove", "drop"):
            if inside:
                kept = re.sub(r"(?:,?\s*\b(?:and then|then|and|otherwise|else)\b)?\s*" + re.escape(clause), "", words,
                              count=1)
                self.state.segments[index] = kept.strip(" ,")
            else:
                self.state.segments.pop(index)
            return self._after_change(f"Deleted step {number}{whole}.")
        if verb == "change":
            self.state.segments[index] = words.replace(clause, rest, 1) if inside else rest
            return self._after_change(f"Changed step {number}{whole}.")
        # insert … after/before step N
        if inside:
            joined = f"{clause} then {rest}" if verb == "after" else f"{rest} then {clause}"
            self.state.segments[index] = words.replace(clause, joined, 1)
        else:
            self.state.segments.insert(index + 1 if verb == "after" else index, rest)
        return self._after_change(f"Inserted {rest!r} {verb} step {number}.")

    def _push(self) -> None:
        self.undo_stack.append(copy.deepcopy(self.state))

    def _segment_of(self, hole: Hole) -> int:
        """The segment whose words brought `hole` in: the first prefix of segments that has it."""
        for i in range(1, len(self.state.segments) + 1):
            prefix = ". ".join(self.state.segments[:i])
            result = self._translate(prefix)
            if any(h.question == hole.question for h in result.holes) or (
                    hole.kind == "missing_else" and any(h.question == hole.question for h in
                                                        self._translate(prefix, whole_task=False).holes)):
                return i - 1
        return len(self.state.segments) - 1

    def _after_change(self, ack: str) -> Reply:
        result = self.translation()
        self.last = result
        if result is None:
            return Reply(f"{ack} What should I do first?")
        holes = self.open_holes(result)
        understood = self._summary(result)
        warnings = [d.message for d in check(result.partial, turtlebot()).warnings] if result.partial else []
        said = f"{ack} {understood}".strip()
        if warnings:
            said += " Note: " + "; ".join(warnings) + "."
        if holes:
            return Reply(f"{said} {holes[0].question}")
        return Reply(f"{said} The task is complete; say \"go\" to try it, or tell me more.",
                     program=print_program(result.partial) if result.partial else None)

    def _summary(self, result: Translation) -> str:
        if result.partial is None:
            return ""
        steps = [vertex_label(v).split(": ", 1)[1] for v in result.partial.vertices if v.content.kind != "end"]
        if not steps:
            return ""
        return "So far: " + "; ".join(steps) + "."

    # -- reading back, abilities, tasks ------------------------------------------------------
    def _plan(self) -> str:
        result = self.translation()
        if result is None or result.partial is None:
            return "There is no plan yet."
        lines = []
        for v in result.partial.vertices:
            c = v.content
            label = vertex_label(v).split(": ", 1)[1]
            if c.kind == "if":
                line = f"{v.id}. {label}: go to step {c.then}, otherwise step {c.orelse}"
            elif c.kind == "do_until":
                line = f"{v.id}. {label} (repeating until it holds), then step {c.then}"
            elif c.kind == "goto":
                line = f"{v.id}. go back to step {c.target}"
            elif c.kind == "end":
                line = f"{v.id}. end"
            else:
                line = f"{v.id}. {label}, then step {c.then}"
            lines.append(line)
        return "\n".join(lines)

    def _abilities(self) -> str:
        tasks = sorted(p.stem.replace("_", " ") for p in self.library.glob("*.ig"))
        known = f" Tasks you taught me: {', '.join(tasks)}." if tasks else " You have not saved any tasks yet."
        return ABILITIES + known

    def _task_file(self, name: str) -> Path:
        slug = re.sub(r"[^a-z0-9]+", "_", name.lower()).strip("_") or "task"
        return self.library / f"{slug}.ig"

    def _save(self, name: str) -> Reply:
        name = name.strip(" .\"'")
        result = self.translation()
        if result is None or result.partial is None:
            return Reply("There is nothing to save yet.")
        program = self.final_program_text()
        if program is None:
            return Reply(f"I can't save it yet: {self.open_holes(result)[0].question}")
        self.library.mkdir(parents=True, exist_ok=True)
        path = self._task_file(name)
        path.write_text(program, encoding="utf-8")
        path.with_suffix(".txt").write_text(self.text() + "\n", encoding="utf-8")
        return Reply(f"Saved as {name!r} ({path}). Say {name!r} in another task to use it.")

    def _library_text(self, lower: str) -> str | None:
        """A saved task's words, when the teacher names it: "check the hallway"."""
        path = self._task_file(lower).with_suffix(".txt")
        if path.exists():
            return path.read_text(encoding="utf-8").strip()
        return None

    def saved_tasks(self) -> dict[str, str]:
        return {p.stem.replace("_", " "): p.read_text(encoding="utf-8") for p in sorted(self.library.glob("*.ig"))}

    # -- running ---------------------------------------------------------------------------
    def _run(self) -> Reply:
        program = self.final_program_text()
        if program is None:
            holes = self.open_holes(self.translation())
            return Reply("There is nothing to run yet." if not self.state.segments else
                         f"I can't run it yet: {holes[0].question if holes else 'the task is not complete'}")
        if self.runner is None:
            return Reply("There is no simulator here to run it in.")
        report = self.runner(program, self.replace_running_step)
        return Reply(str(report.get("text", "")), run=report)

    def replace_running_step(self, vertex: int, words: str) -> tuple[str, int] | None:
        """ "stop — turn right instead" during a run: replace the step at `vertex`, go on from there."""
        replacement = re.sub(r"^\W*stop\W*", "", words.strip(), flags=re.IGNORECASE)
        replacement = re.sub(r"\s*\binstead\b\W*$", "", replacement, flags=re.IGNORECASE).strip(" ,.;:-—–")
        if not replacement:
            return None
        owner = self._vertex_segments()
        index = owner.get(vertex)
        if index is None:
            return None
        self._push()
        self.state.segments[index] = replacement
        program = self.final_program_text()
        if program is None:
            self.state = self.undo_stack.pop()
            return None
        starts = [v for v, i in self._vertex_segments().items() if i == index]
        return program, min(starts)


def _step_number(ref: str) -> int | None:
    """ "step 3", "3", "step three" → 3."""
    from graphbuilder.numbers import ONES, ORDINALS

    words = ref.lower().replace("#", " ").split()
    for w in words:
        if w.isdigit():
            return int(w)
        if w in ONES and w != "oh":
            return ONES[w]
        if w in ORDINALS:
            return ORDINALS[w]
    return None


def _label(vertex: Any) -> str:
    return str(vertex_label(vertex).split(": ", 1)[1])
