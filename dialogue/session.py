"""A teaching session: turns in, replies out, the task kept as an instruction graph (`task.Task`).

One place reads the words (`understand` and the pipeline's dialogue-act scores), one place
owns the state (the `Task`, with an undo stack of whole states), and this module decides
what to do and says exactly what it did: "Added step 3: turn 90° right.", "Deleted step 2
(take a photo).", "Changed step 1: move forward 0.91 m → move forward 1.22 m."  When the
act or the step meant is unclear it asks, and changes nothing until it is answered.
"""

from __future__ import annotations

import json
import math
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from graphbuilder.acts import score_text
from graphbuilder.assemble import ABILITIES
from graphbuilder.translate import Translation, read_turn
from interpreter.ast import Do, DoUntil, End, GoTo, If, Program, Vertex
from interpreter.edit import Fragment
from interpreter.outline import Item, Outline, outline
from interpreter.signature import turtlebot
from interpreter.statics import check
from interpreter.syntax import parse

from . import wording
from .references import Reference, read_reference, resolve, words_of
from .task import Open, Task, Taught, fragment_of, inline_fragment, with_argument
from .understand import (
    CORRECTION_CUE,
    DESTRUCTIVE,
    QUERY,
    REPEAT,
    SURE,
    Edit,
    Reading,
    as_instruction,
    clean_name,
    correction_payload,
    means_nothing,
    read_shape,
    repeat_count,
    strip,
    without_politeness,
)

FINISHING = re.compile(r"[,;.]?\s*(?:and |then )?(?:that's it|that is it|that's all|that is all|that's everything|"
                       r"then we're done|and we're done|we're done|then you're done|and you're done|then stop there|"
                       r"and that's the task|that's the whole task|and done|then done)\W*$", re.IGNORECASE)
YES_NO = re.compile(r"^(?:y|n|yes|yeah|yep|yup|ya|sure|ok|okay|correct|right|exactly|absolutely|definitely|of course|"
                    r"affirmative|mhm|uh huh|no|nope|nah|not|never|negative|nay)\b")
AMBIGUOUS_VERBS = {"take", "go", "run", "back", "start", "stop", "keep", "get", "come", "return", "show", "do", "try"}
RESTART = re.compile(r"\b(?:start|begin|do it|do everything|do the whole thing) (?:all )?(?:over|again|afresh|fresh|anew|"
                     r"from (?:scratch|the top|the beginning))\b|"
                     r"\b(?:do|try|teach you|learn) (?:something|anything) (?:else|different|new)\b|"
                     r"\b(?:a |another |some )?(?:new|different|fresh|another|next|second|other) (?:task|one|job|routine|"
                     r"lesson|thing)\b|\bfrom scratch\b|\bclean slate\b|\bwipe (?:it|everything|the slate)\b|"
                     r"\b(?:scrap|bin|ditch|delete|clear|forget|drop) (?:the whole|all of it|everything|it all|the lot)\b")
FINISH = re.compile(r"\b(?:that's|that is|that'll be|that will be|that'd be|that would be) (?:it|all|everything|"
                    r"the whole \w+|the lot|the end|enough)\b|\b(?:we're|we are|i'm|i am|you're|you are) (?:done|finished|"
                    r"all set|all done|through)\b|\bdone (?:with|for)\b|\bgot it all\b|\bnothing (?:more|else)\b|"
                    r"\bthe end\b|\ball done\b|^(?:ok |okay |right |and )?(?:done|finished|finish|fin)\W*$|"
                    r"\bno more steps\b|\bthat'll do\b|\bend of (?:the )?task\b|"
                    r"\b(?:task|lesson) (?:is )?(?:complete|over|done)\b")
MAX_TURN = 2000  # characters in one turn: a paste longer than this is not something said
RUN = {"go", "run", "run it", "do it", "try it", "start", "execute"}
META = {"undo", "restart", "finish", "run", "readback", "show", "save", "help", "query_task", "use_task"}
WHAT_NEXT = "What should I do next?"


@dataclass
class Reply:
    text: str
    program: str | None = None
    run: dict[str, Any] | None = None


@dataclass
class Option:
    """One way to take an unclear turn, offered back to the teacher."""

    label: str  # "step 2 (take a photo)", "undo the last change"
    keywords: set[str]
    number: int | None
    act: Callable[[], Reply]


@dataclass
class Pending:
    """A question the robot asked that is not a hole of the task: which step, or which act."""

    question: str
    options: list[Option]
    on_yes: Callable[[], Reply] | None = None  # a yes/no question


StopHandler = Callable[[int, str], "tuple[str, int] | None"]
"""Called when the teacher stops a run at a vertex with words such as "stop, turn right instead":
the new program text and the vertex to go on from, or None to leave the run stopped."""
Runner = Callable[[str, StopHandler], dict[str, Any]]


@dataclass
class _Change:
    before: Task
    said: str  # how it was said back, for "Undone: …"


@dataclass
class Session:
    """One teacher, one task at a time, in one world."""

    world: Any
    library: Path
    runner: Runner | None = None
    replaying: bool = False  # resuming from a journal: read the turns again, write nothing to the library
    task: Task = field(default_factory=Task)
    history: list[_Change] = field(default_factory=list)
    pending: Pending | None = None
    turns: int = 0
    last_reading: Reading | None = None

    # -- the task, for the chat, the corpus and runs ------------------------------------------
    def final_program_text(self) -> str | None:
        """The task as it runs and is saved: None while empty or while a question is open."""
        if self.task.empty or self.task.holes:
            return None
        return self.task.program_text()

    def partial_program(self) -> Program | None:
        return None if self.task.empty else self.task.canonical()[0]

    def saved_tasks(self) -> dict[str, str]:
        if not self.library.exists():
            return {}
        return {self._name_of(p): p.read_text(encoding="utf-8") for p in sorted(self.library.glob("*.ig"))}

    def where_we_are(self) -> str:
        return self._next_question(self._plan_line())

    # -- a turn ----------------------------------------------------------------------------
    def turn(self, said: str) -> Reply:
        self.turns += 1
        cleaned = re.sub(r"\x1b\[[0-9;?]*[A-Za-z]|\x1b[@-_]", " ", said)  # terminal escape sequences
        text = " ".join("".join(ch if ch.isprintable() else " " for ch in cleaned).split())
        if not text and said.replace("\x00", " ").strip():
            return Reply("That is not an instruction I can follow. " + ABILITIES)  # only control characters
        if not text or text.startswith("#"):
            return Reply("I'm listening. Tell me what to do, one or more steps at a time.")
        if len(text) > MAX_TURN:
            return Reply(f"That is {len(text)} characters, too long for me to follow as one turn. "
                         "Tell me a step or a few steps at a time.")
        if "P(" in text and "V(" in text:
            return Reply("That looks like a program, not an instruction. I learn tasks from what you say; "
                         "`igl check` and `igl run` take programs.")
        if self.pending is not None:
            pending, self.pending = self.pending, None
            chosen = self._choose(pending, text)
            if chosen is not None:
                return chosen
        text = self._resolve_pronouns(text)
        translation, scores = read_turn(text, self.world, whole_task=False, acts=True)
        if not re.search(r"[^\W_]", translation.normalised) and translation.partial is None and \
                self.task.first_hole() is None:
            return self._not_instruction(text, translation)  # emoji, "[noise]", "<no speech>": no words at all
        reading = self._understand(text, translation, scores)
        self.last_reading = reading
        return self._act(reading, text, translation)

    def _resolve_pronouns(self, text: str) -> str:
        """ "and then go to it", "take a picture of it", "go there": the place or thing the last step named."""
        if not re.search(r"\b(?:it|there|them)\b", text, flags=re.IGNORECASE):
            return text
        name = self._last_landmark()
        if name is None:
            return text
        out = re.sub(r"\b(to|at|of|towards|toward|near|by|from|past|around|facing|face) (?:it|them)\b",
                     rf"\1 the {name}", text, flags=re.IGNORECASE)
        out = re.sub(r"(?<!you )\b(go|head|drive|move|come|walk|get|return|navigate|back) there\b",
                     rf"\1 to the {name}", out, flags=re.IGNORECASE)  # not "when you get there": that is a time
        return out

    def _last_landmark(self) -> str | None:
        """The landmark the most recent step that names one names (its action or its condition)."""
        graph = self.task.graph
        for vertex in sorted(graph.vertices, reverse=True):  # ids grow with time: the newest first
            for call in _calls(graph.vertices[vertex]):
                if call.name in ("Navigate", "Visible", "Stop", "LookAt") and call.args:
                    name = call.args[-1]
                    if isinstance(name, str):
                        return name
        return None

    # -- understanding ---------------------------------------------------------------------------
    def _understand(self, text: str, translation: Translation, scores: dict[str, float]) -> Reading:
        bare = strip(text)
        scores = _blend(scores, text, bare)
        top, score = max(scores.items(), key=lambda kv: kv[1]) if scores else ("instruction", 0.0)
        shape, edit, _, name, _ = read_shape(text)
        if shape == "save":
            return Reading("save", 1.0, scores, name=name)
        saved = self._saved_names()
        query = QUERY.match(re.sub(r"^(?:remind me|tell me|so|and|ok|okay|hey|wait|quick question)[,:] ", "", bare))
        asked = clean_name(re.sub(r"^(?:in|inside|of|about|on|for) ", "", query.group("name"))) if query else ""
        if query and asked in saved:
            return Reading("query_task", 1.0, scores, name=asked)
        mention = self._mentioned_task(bare, saved)
        if mention and _said_inside(mention, translation):
            mention = None  # "say patrol complete": the name is in the words to say, not a use of the task
        if mention and shape not in ("delete", "replace", "insert", "move"):
            return Reading("use_task", 1.0, scores, name=mention)
        if RESTART.search(text.lower()) and shape in ("", "delete") and not _reads_as_steps(translation):
            return Reading("restart", 0.9, scores)
        if shape and edit is not None and not self.task.empty and self._reference_names_a_step(edit):
            return Reading(shape, 1.0, scores, edit=edit)
        if bare in RUN:
            return Reading("run", 1.0, scores)
        if bare in ("undo", "undo that", "undo it", "undo last", "undo the last one"):
            return Reading("undo", 1.0, scores)
        hole = self.task.first_hole()
        steps = _reads_as_steps(translation) or _leads_with_unable(translation, bare)
        if top == "smalltalk" and without_politeness(text):
            inner = score_text(without_politeness(text))  # "done, thanks": the thanks is politeness around the act
            inner_top, inner_score = max(inner.items(), key=lambda kv: kv[1])
            if inner_top not in ("smalltalk", "not_instruction", "instruction", "answer") and inner_score >= 0.5:
                top, score = inner_top, inner_score
        strong = score >= 0.85
        led = (_verb_led(bare) or _verb_led(strip(translation.normalised))) and _reads_as_steps(translation) \
            and not shape
        if hole is not None:
            if shape or (top in META | {"smalltalk", "help"} and strong):
                return Reading(top if not shape else shape, score, scores, edit=edit)
            if top == "finish" and score >= SURE:
                return Reading("finish", score, scores)
            if top in ("undo", "restart") and score >= SURE and not self._fills(hole, text, translation):
                return Reading(top, score, scores)
            return Reading("answer", score, scores, payload=text)
        clean = steps and not any(h.kind not in ("next_step",) for h in translation.holes)
        lower = text.lower()
        payload = correction_payload(text)
        cue = bool(CORRECTION_CUE.search(lower)) and not self.task.empty
        whole_step = cue and bool(re.match(r"^\W*(?:(?:oh|oops|hmm+|um+|uh+|wait)[, ]+)*(?:no+|nope|actually|sorry|"
                                           r"i meant|i mean|rather)\b", lower) or re.search(r"\binstead\W*$", lower))
        if cue and (_quantity(payload) is not None or _is_direction(payload)):
            return Reading("correct", max(score, 0.6), scores, payload=payload)  # "make that 60 degrees", "no, left"
        if re.match(r"^undo\b", bare):
            return Reading("undo", 1.0, scores)
        if re.search(r"\bthank(?:s| you)(?: so much| very much)? again\b", lower):
            return Reading("smalltalk", 1.0, scores)
        if led and not whole_step and not (bare.split()[0] in AMBIGUOUS_VERBS and score >= 0.95 and
                                           top in ("undo", "restart", "finish", "run", "readback", "show", "save")):
            return Reading("instruction", score, scores)  # "back up", "say hello": an action verb leads

        if top in ("delete", "replace", "insert", "move") and steps and not shape:
            return Reading("instruction", score, scores)  # an edit's act with no edit's shape, and it reads as steps
        if top in ("readback", "show") and re.search(r"\b(?:code|program|source|igl|syntax|raw)\b", lower):
            return Reading("show", score, scores)
        if RESTART.search(lower) and not clean:
            return Reading("restart", max(score, 0.8), scores)
        if FINISH.search(lower) and (not clean or _only_stop(translation)) and top not in ("run",):
            return Reading("finish", max(score, 0.8), scores)
        if _leads_with_unable(translation, bare) and not (top in ("readback", "show", "help", "query_task", "save")
                                                          and score >= 0.5):
            return Reading("instruction", score, scores)  # "jump": said as an instruction; the reply says I can't
        if top not in ("instruction", "answer", "correct", "no", "yes", "not_instruction") and \
                score >= (0.85 if clean else 0.5) and not (top == "repeat" and steps and not REPEAT.search(bare)):
            if top in ("delete", "replace", "insert", "move"):
                return Reading(top, score, scores, edit=edit if edit is not None and shape == top else None)
            if top == "repeat":
                return Reading("repeat", score, scores, count=repeat_count(bare))
            return Reading(top, score, scores, name=name)
        if cue and (not steps or top == "correct" or not _has_verb(payload) or whole_step):
            return Reading("correct", max(score, 0.6), scores, payload=payload)
        if top == "correct" and score >= SURE and not self.task.empty and not steps:
            return Reading("correct", score, scores, payload=correction_payload(text))
        if REPEAT.search(bare) and not steps and top not in ("use_task", "smalltalk") and \
                (top == "repeat" or len(bare.split()) <= 5):
            return Reading("repeat", max(score, 0.5), scores, count=repeat_count(bare))
        if steps:
            if top == "not_instruction" and score >= 0.5:
                return Reading("not_instruction", score, scores)
            if _only_stop(translation):
                return Reading("finish", max(score, 0.6), scores)
            return Reading("instruction", score, scores)
        if top in ("delete", "replace", "insert", "move"):
            return Reading(top, score, scores, edit=edit if edit is not None and shape == top else None)
        if top in ("answer", "correct", "instruction") and not self.task.empty and translation.partial is None:
            return Reading("answer", score, scores, payload=correction_payload(text))
        if score < 0.35 and top not in ("not_instruction", "smalltalk", "help", "readback", "show", "yes", "no"):
            return Reading(top, score, scores, name=name)  # unsure: `_act` offers the readings back
        return Reading(top, score, scores, name=name)

    def _fills(self, hole: Open, text: str, translation: Translation) -> bool:
        """Whether the words would answer the open question (tried on the side, nothing changes)."""
        if hole.kind == "missing_else":
            return means_nothing(text) or _reads_as_steps(translation)
        if hole.kind == "missing_parameter":
            words = self.task.origin.get(hole.vertex, "")
            answer = _answer_words(text)
            t = _read(f"{words} {answer}", self.world)
            return t.partial is not None and not any(h.kind == hole.kind and h.parameter == hole.parameter
                                                     for h in t.holes)
        if hole.kind == "unknown_landmark":
            return self._landmark_in(text) is not None
        return _reads_as_steps(translation)

    def _reference_names_a_step(self, edit: Edit) -> bool:
        if edit.verb == "insert" and not edit.new:
            return True  # "before the photo, face north": the split is found against the task
        if edit.verb == "insert" and edit.position == "start":
            return True
        ref = read_reference(edit.ref)
        return not ref.empty and ref.words != ("everything",)

    # -- acting --------------------------------------------------------------------------------
    def _act(self, reading: Reading, text: str, translation: Translation) -> Reply:
        act = reading.act
        if act in DESTRUCTIVE and reading.score < SURE and act not in ("correct",) and reading.edit is None:
            return self._ask_which_act(reading, text, translation)
        if act in ("run", "finish", "save", "use_task", "query_task", "repeat") and reading.score < 0.35 and \
                not reading.name and not reading.count:
            return self._ask_which_act(reading, text, translation)
        handler = {
            "instruction": lambda: self._instruction(text, translation),
            "answer": lambda: self._answer(text, translation, reading),
            "correct": lambda: self._correct(reading.payload or correction_payload(text), text),
            "undo": self._undo,
            "delete": lambda: self._edit(reading.edit),
            "replace": lambda: self._edit(reading.edit),
            "insert": lambda: self._edit(reading.edit),
            "move": lambda: self._edit(reading.edit),
            "restart": lambda: self._restart(text),
            "finish": self._finish,
            "run": self._run,
            "readback": lambda: Reply(self._plan()),
            "show": self._show,
            "save": lambda: self._save(reading.name),
            "use_task": lambda: self._use(reading.name, text),
            "query_task": lambda: self._query(reading.name or clean_name(strip(text))),
            "repeat": lambda: self._repeat(reading.count or 1),
            "help": lambda: Reply(self._abilities()),
            "yes": lambda: self._remind("Yes to what?" if self.task.empty else "OK.") if YES_NO.match(strip(text))
            else self._not_instruction(text, translation),
            "no": lambda: self._remind("OK, nothing changed.") if YES_NO.match(strip(text))
            else self._not_instruction(text, translation),
            "smalltalk": lambda: self._smalltalk(text),
            "not_instruction": lambda: self._not_instruction(text, translation),
        }.get(act)
        if handler is None:
            return self._not_instruction(text, translation)
        return handler()

    def _ask_which_act(self, reading: Reading, text: str, translation: Translation) -> Reply:
        """The classifier leans to a change but is not sure: offer the readings, change nothing."""
        first = reading.act
        second, _ = reading.runner_up()
        options = [self._option_for(first, text, translation)]
        if second and second != first:
            options.append(self._option_for(second, text, translation))
        options = [o for o in options if o is not None]
        if not options:
            return self._not_instruction(text, translation)
        labels = " or ".join(o.label for o in options)
        question = f"Should I {labels}?" if len(options) > 1 else f"Should I {options[0].label}?"
        self.pending = Pending(question, options, on_yes=options[0].act if len(options) == 1 else None)
        return Reply(question)

    def _option_for(self, act: str, text: str, translation: Translation) -> Option | None:
        last = self.history[-1].said if self.history else ""
        if act == "undo":
            return Option(f"undo the last change ({_lower(last)})" if last else "undo the last change",
                          {"undo", "back"}, None, self._undo) if self.history else None
        if act == "restart":
            return Option("start over with an empty task", {"start", "over", "restart", "empty", "new"}, None,
                          lambda: self._restart(text))
        if act == "instruction" and translation.partial is not None:
            steps = wording.summary(outline(_graph_of(translation)).items, {}, lambda v: None)
            return Option(f"add {steps}", {"add", "step", "new"} | set(words_of(steps)), None,
                          lambda: self._instruction(text, translation))
        if act == "correct" and self.task.last is not None:
            return Option("change the last step", {"change", "correct", "last"}, None,
                          lambda: self._correct(correction_payload(text), text))
        if act in ("delete", "replace", "insert", "move"):
            return Option(f"{act} a step", {act}, None, lambda: self._edit(None))
        if act == "finish":
            return Option("finish the task", {"finish", "done", "end"}, None, self._finish)
        if act == "smalltalk" or act == "no" or act == "not_instruction":
            return Option("wait a moment", {"wait", "nothing", "moment", "neither"}, None,
                          lambda: self._remind("OK, nothing changed."))
        return None

    def _choose(self, pending: Pending, text: str) -> Reply | None:
        """The answer to the robot's own question (which step, which act), or None: then it is a new turn."""
        bare = strip(text)
        words = set(words_of(bare))
        if re.match(r"^(?:no+|nope|nah|neither|none|none of them|never ?mind|cancel|forget it|leave it|"
                    r"nothing|don't|no thanks)\b", bare) and not any(o.number is not None and str(o.number) in words
                                                                     for o in pending.options):
            if pending.on_yes is not None or re.match(r"^(?:neither|none|never ?mind|cancel|forget it|leave it|"
                                                      r"nothing)", bare) or bare in ("no", "nope", "nah"):
                return self._remind("OK, nothing changed.")
        if pending.on_yes is not None and re.match(r"^(?:y|yes|yeah|yep|yup|sure|ok|okay|correct|right|"
                                                   r"please do|do it|go ahead|that's right|exactly|absolutely|"
                                                   r"of course|definitely|affirmative|mhm|uh huh)\b", bare):
            return pending.on_yes()
        ref = read_reference(bare)
        numbered = [o for o in pending.options if o.number is not None]
        if ref.number is not None and numbered and not ref.words:
            picked = [o for o in numbered if o.number == ref.number]
            if not picked and 1 <= ref.number <= len(numbered) and not re.search(r"\bstep\b", bare):
                picked = [numbered[ref.number - 1]]  # "the second one" of the steps offered
            if picked:
                return picked[0].act()
        if ref.ordinal is not None and not ref.words:
            index = ref.ordinal - 1 if ref.ordinal > 0 else ref.ordinal
            if -len(pending.options) <= index < len(pending.options):
                return pending.options[index].act()
        fitting = [o for o in pending.options if words and (set(ref.words) or words) <= o.keywords]
        if not fitting:
            fitting = [o for o in pending.options if set(ref.words) & o.keywords]
        if len(fitting) == 1:
            return fitting[0].act()
        if ref.ordinal is not None and len(fitting) > 1:
            index = ref.ordinal - 1 if ref.ordinal > 0 else ref.ordinal
            if -len(fitting) <= index < len(fitting):
                return fitting[index].act()
        if len(fitting) > 1:
            self.pending = pending
            return Reply(f"Which one? {pending.question}")
        return None

    # -- changes and how they are said back --------------------------------------------------
    def _push(self, said: str) -> None:
        self.history.append(_Change(self.task.copy(), said))

    def _commit(self, said: str, before: Task) -> None:
        self.history.append(_Change(before, said))

    def _next_question(self, said: str) -> str:
        hole = self.task.first_hole()
        if hole is not None:
            return f"{said} {hole.question}".strip()
        if self.task.finished:
            return f"{said} The task is complete; say \"go\" to try it, or tell me more.".strip()
        if self.task.empty:
            return f"{said} What should I do first?".strip()
        if not self.task.open_end_reachable():
            return f"{said} The task never goes past its last step, so it is complete; say \"go\" to try it.".strip()
        return f"{said} {WHAT_NEXT}".strip()

    def _remind(self, said: str) -> Reply:
        return Reply(self._next_question(said))

    def _numbers(self) -> Outline:
        return self.task.outline()

    def _describe(self, vertex: int, numbers: dict[int, int] | None = None) -> str:
        c = self.task.graph.vertices.get(vertex)
        if isinstance(c, GoTo):
            return f"go back to step {(numbers or self._numbers().numbers).get(c.target, '?')}"
        if isinstance(c, If) and self.task.graph.loops_back(vertex):
            o = self._numbers()
            item = next((i for i in o.steps() if i.vertex == vertex), None)
            if item is not None:
                return wording.item_line(item, o.numbers, self.task.missing)
        return wording.content(c, self.task.missing(vertex))

    def _steps_line(self, vertices: list[int], o: Outline) -> tuple[str, str]:
        """ "step 3" / "steps 3-5" and the steps in words, for vertices just added."""
        numbers = sorted(o.numbers[v] for v in vertices if v in o.numbers)
        if not numbers:
            return "", ""
        items = [i for i in o.steps() if i.vertex in set(vertices)]
        top = [i for i in items if not any(i in (p.then + p.orelse) for p in items)]
        text = wording.summary(top, o.numbers, self.task.missing)
        where = f"step {numbers[0]}" if len(numbers) == 1 else f"steps {numbers[0]}-{numbers[-1]}"
        return where, text

    # -- new steps ---------------------------------------------------------------------------------
    def _instruction(self, text: str, translation: Translation, *, said_prefix: str = "") -> Reply:
        ending = FINISHING.search(text)
        if ending and ending.start() > 0:  # "take a photo and that's it": the steps, then the end of the task
            head = text[:ending.start()]
            reply = self._instruction(head, _read(head, self.world))
            if reply.text.startswith("Added") and not self.task.holes:
                done = self._finish()
                return Reply(reply.text.split(WHAT_NEXT)[0].strip() + " " + done.text, program=done.program)
            return reply
        built = fragment_of(translation)
        if built is None or translation.status == "not_understood":
            return self._not_instruction(text, translation)
        if not self.task.open_end_reachable() and not self.task.empty:
            return Reply(f"The task never goes past step {self.task.size} (it ends or loops there), so I can't "
                         "add after it. Say where, for example: insert … before step 2.")
        before = self.task.copy()
        fragment, program = built
        ids = self.task.graph.splice_at_end(self.task.end, fragment)
        self.task.adopt(translation, ids, self.turns, text)
        self._resolve_gotos(translation, ids, before)
        cannot = self._drop_unable(set(ids.values()))
        added = [ids[v.id] for v in program.vertices if v.id in ids and ids[v.id] in self.task.graph.vertices]
        if not added:
            self.task = before
            return self._remind(cannot.strip() or "That is not an instruction I can follow, so I changed nothing.")
        self.task.last = Taught(_words_for_rereading(text), added, ids.get(fragment.entry, self.task.end))
        self.task.finished = False
        self.pending = None
        return self._said_added(added, before, said_prefix, cannot=cannot)

    def _drop_unable(self, vertices: set[int]) -> str:
        """A verb the robot cannot do is said so ("I can't open doors"), not kept as a placeholder step."""
        verbs = []
        for h in [h for h in self.task.holes if h.vertex in vertices and h.kind == "unknown_verb"]:
            if h.vertex in self.task.graph.vertices and isinstance(self.task.graph.vertices[h.vertex], Do | DoUntil):
                verbs.append(h.parameter or "do that")
                self.task.forget(self.task.graph.delete(h.vertex, self.task.end))
        if not verbs:
            return ""
        return f" I can't {' or '.join(dict.fromkeys(verbs))}. {ABILITIES}"

    def _said_added(self, added: list[int], before: Task, prefix: str = "", when: str = "",
                    cannot: str = "") -> Reply:
        o = self._numbers()
        where, steps = self._steps_line(added, o)
        said = f"{prefix}Added {where}{when}: {_end(steps)}" if where else f"{prefix}Nothing to add."
        self._commit(f"added {where}{when} ({steps.rstrip('?.')})", before)
        return Reply(self._next_question(said + cannot))

    def _resolve_gotos(self, translation: Translation, ids: dict[int, int], before: Task) -> None:
        """ "go back to step 2" means the task's step 2 (as read back), not the second step of this turn."""
        if not translation.gotos:
            return
        numbers = before.outline().numbers
        by_number = {n: v for v, n in numbers.items()}
        for old, target in translation.gotos.items():
            vertex = ids.get(old)
            if vertex is None:
                continue
            self.task.holes = [h for h in self.task.holes if not (h.vertex == vertex and h.kind == "bad_step")]
            goal: int | None = None
            if target == "start" and not before.empty:
                goal = before.graph.start
            elif isinstance(target, int) and target in by_number:
                goal = by_number[target]
            elif isinstance(target, int):
                local = {n: v for v, n in self.task.outline().numbers.items()}
                goal = local.get(target)
                if goal is None:
                    self.task.holes.append(Open(vertex, "bad_step", f"There is no step {target}: the task has "
                                                f"{_count_steps(self.task.size)}. Which step should I go back to?", "step",
                                                "step"))
                    continue
            if goal is not None:
                self.task.graph.vertices[vertex] = GoTo(target=goal)

    # -- answers -------------------------------------------------------------------------------------
    def _answer(self, text: str, translation: Translation, reading: Reading) -> Reply:
        hole = self.task.first_hole()
        if hole is None:
            if self.task.empty:
                return self._instruction(text, translation) if translation.partial is not None else \
                    self._not_instruction(text, translation)
            if translation.partial is not None and reading.scores.get("instruction", 0) > 0.2:
                return self._instruction(text, translation)
            return self._correct(correction_payload(text), text)
        bare = strip(text)
        finishing = (reading.scores.get("finish", 0.0) >= SURE)
        if hole.kind == "missing_else":
            if means_nothing(text) or finishing or bare in ("no", "nope", "nah"):
                return self._else_nothing(hole, finish=finishing)
            return self._else_steps(hole, text, translation)
        if finishing:
            return Reply(f"Before we finish I need to know: {hole.question}")
        if hole.kind == "unknown_landmark":
            return self._answer_landmark(hole, text)
        if hole.kind == "unknown_verb":
            if means_nothing(text) or bare in ("skip", "skip it", "forget it", "never mind"):
                return self._delete_vertex(hole.vertex, self._numbers())
            if translation.partial is None:
                return Reply(f"I still can't follow that. {hole.question}")
            return self._replace_vertex(hole.vertex, text, translation, verb="Step {n} is now")
        if hole.kind == "bad_step":
            ref = read_reference(bare)
            number = ref.number
            by_number = {n: v for v, n in self._numbers().numbers.items()}
            if number is None or number not in by_number:
                return Reply(f"Sorry, which step? {hole.question}")
            before = self.task.copy()
            self.task.graph.vertices[hole.vertex] = GoTo(target=by_number[number])
            self.task.holes.remove(hole)
            said = f"Step {self._numbers().numbers.get(hole.vertex, '?')} is now: go back to step {number}."
            self._commit(said, before)
            return Reply(self._next_question(said))
        return self._answer_parameter(hole, text)

    def _answer_parameter(self, hole: Open, text: str) -> Reply:
        """ "How far?" — "um about three meters I guess": the step's own words read again with the answer."""
        if hole.parameter == "text":  # "What should I say?" — the answer is the words, as said
            said = re.sub(r"^\W*(?:(?:um+|uh+|er+m?|ok|okay|so|well|just|oh)\b[\s,]*)+", "", text).strip()
            said = re.sub(r"^(?:say|tell them|tell him|tell her|tell everyone|you say|just say)\s+", "", said,
                          flags=re.IGNORECASE).strip(" \"'“”")
            if not said:
                return Reply(f"Sorry, I didn't catch that. {hole.question}")
            return self._set_content(hole.vertex, lambda c: c.model_copy(update={"action": c.action.model_copy(
                update={"args": (said,)})}), hole)
        words = self.task.origin.get(hole.vertex, "")
        answer = _answer_words(text)
        if not answer:
            return Reply(f"Sorry, I didn't catch that. {hole.question}")
        joined = f"{words} {answer}" if not (hole.parameter == "condition") else f"{words} until {answer}"
        translation = _read(joined, self.world)
        fixed = translation.partial is not None and not any(
            h.kind == hole.kind and h.parameter == hole.parameter for h in translation.holes)
        if not fixed and hole.parameter == "distance" and not re.search(r"\d", translation.normalised):
            joined = f"{words} until {answer}"
            translation = _read(joined, self.world)
            fixed = translation.partial is not None and not any(
                h.kind == hole.kind and h.parameter == hole.parameter for h in translation.holes)
        if not fixed:
            return Reply(f"Sorry, I didn't get that as an answer. {hole.question}")
        translation = self._only_the_step(hole.vertex, words, translation)
        return self._replace_vertex(hole.vertex, joined, translation, verb="Step {n} is now")

    def _only_the_step(self, vertex: int, words: str, translation: Translation) -> Translation:
        """ "go north" made two steps (face north; move forward — how far?): the answer re-reads the words,
        and only the step that was asked about is replaced."""
        siblings = [v for v in sorted(self.task.origin) if self.task.origin[v] == words
                    and self.task.turn_of.get(v) == self.task.turn_of.get(vertex)]
        program = translation.partial
        if program is None or len(siblings) < 2 or vertex not in siblings:
            return translation
        steps = [v for v in program.vertices if not isinstance(v.content, End)]
        if len(steps) != len(siblings):
            return translation
        keep = steps[siblings.index(vertex)]
        exit_vertex = next((h.vertex for h in translation.holes if h.kind == "next_step"), None)
        if exit_vertex is None:
            return translation
        from interpreter.edit import retarget

        content = keep.content
        for t in content.targets():
            content = retarget(content, t, exit_vertex)
        single = Program(vertices=(Vertex(id=keep.id, content=content), Vertex(id=exit_vertex, content=End())))
        holes = tuple(h for h in translation.holes if h.vertex in (keep.id, exit_vertex))
        return translation.model_copy(update={"partial": single, "holes": holes})

    def _set_content(self, vertex: int, change: Callable[[Any], Any], hole: Open | None = None,
                     verb: str = "Step {n} is now") -> Reply:
        """A step changed in place (its words, its value), said back."""
        o = self._numbers()
        old = self._describe(vertex, o.numbers)
        before = self.task.copy()
        self.task.graph.vertices[vertex] = change(self.task.graph.vertices[vertex])
        if hole is not None:
            self.task.holes = [h for h in self.task.holes if h is not hole]
        n = o.numbers.get(vertex, "?")
        new = self._describe(vertex, o.numbers)
        said = f"{verb.format(n=n)}: {new}." if verb.startswith("Step") else f"{verb} step {n}: {old} → {new}."
        self._commit(said, before)
        return Reply(self._next_question(said))

    def _answer_landmark(self, hole: Open, text: str) -> Reply:
        name = self._landmark_in(text)
        if name is None:
            return Reply(f"I don't know that one either. {hole.question}")
        before = self.task.copy()
        old = hole.parameter or ""
        content = self.task.graph.vertices[hole.vertex]
        changed = with_argument(content, old, name)
        if changed == content:  # the step holds the name as the builder wrote it
            for call in (getattr(content, "action", None), getattr(content, "until", None),
                         getattr(content, "condition", None)):
                for arg in (call.args if call is not None else ()):
                    if isinstance(arg, str) and old and old.split()[-1] in arg.lower():
                        changed = with_argument(content, arg, name)
        self.task.graph.vertices[hole.vertex] = changed
        self.task.holes = [h for h in self.task.holes if h is not hole]
        n = self._numbers().numbers.get(hole.vertex, "?")
        said = f"Step {n} is now: {self._describe(hole.vertex)}."
        self._commit(said, before)
        return Reply(self._next_question(said))

    def _else_nothing(self, hole: Open, finish: bool = False) -> Reply:
        before = self.task.copy()
        self.task.holes = [h for h in self.task.holes if h is not hole]
        content = self.task.graph.vertices[hole.vertex]
        assert isinstance(content, If)
        holds = hole.edge == "then"
        said = f"All right: if {wording.condition(content.condition, holds)}, I'll just go on."
        if finish:
            self.task.finished = True
            said = f"All right: nothing otherwise, and that is the whole task ({_count_steps(self.task.size)})."
        self._commit(said, before)
        return Reply(self._next_question(said))

    def _else_steps(self, hole: Open, text: str, translation: Translation) -> Reply:
        stripped = re.sub(r"^\W*(?:(?:ok|okay|well|um+|uh+|and|so)[, ]+)*(?:if not|if you don't|if you do not|if it isn't|"
                          r"if it's not|if there isn't|if there's not|if no|if nobody|if they're not|otherwise|else|"
                          r"or else|in that case|then)\b[, ]*(?:then\b[, ]*)?", "", text, flags=re.IGNORECASE)
        if stripped != text and stripped.strip():
            text = stripped
            translation = _read(text, self.world)
        built = fragment_of(translation)
        if built is None or translation.status == "not_understood":
            return Reply(f"Sorry, I didn't get that. {hole.question} (or say \"nothing\")")
        before = self.task.copy()
        fragment, program = built
        ids = self.task.graph.set_edge(hole.vertex, hole.edge or "orelse", fragment)
        self.task.holes = [h for h in self.task.holes if h is not hole]
        self.task.adopt(translation, ids, self.turns, text)
        content = before.graph.vertices[hole.vertex]
        assert isinstance(content, If)
        added = [ids[v.id] for v in program.vertices if v.id in ids]
        self.task.last = Taught(_words_for_rereading(text), added, ids.get(fragment.entry, 0))
        when = f" (if {wording.condition(content.condition, hole.edge == 'then')})"
        return self._said_added(added, before, when=when)

    # -- corrections of the last step -------------------------------------------------------------
    def _correct(self, payload: str, text: str) -> Reply:
        last = self.task.last
        if last is None or any(v not in self.task.graph.vertices for v in last.vertices):
            if self.task.empty:
                return self._remind("There is nothing to correct yet.")
            vertex = self._last_step()
            if vertex is None:
                return self._remind("There is nothing to correct yet.")
            last = Taught(self.task.origin.get(vertex, ""), [vertex], vertex)
        if not payload:
            return Reply("What should I change it to?")
        flipped = self._flip_direction(last, payload)
        if flipped is not None:
            return flipped
        valued = self._set_value(last.vertices, payload)
        if valued is not None:
            return valued
        new_words = self._corrected_words(last, payload)
        if new_words is None:
            return Reply(f"I'm not sure what to change. The last step is: {self._describe(last.vertices[-1])}. "
                         "Tell me the new step or value.")
        translation = _read(new_words, self.world)
        if translation.partial is None:
            return Reply(f"I didn't understand {payload!r} as a change of {self._describe(last.vertices[-1])}. "
                         "Tell me the new step or value.")
        if not _has_verb(payload) and _kinds(self.task.graph.vertices.get(v) for v in last.vertices) != \
                _kinds(v.content for v in translation.partial.vertices):
            # a value alone ("four feet") that would turn a step into another kind of step: ask first
            def go() -> Reply:
                return self._replace_taught(last, new_words, translation)

            question = (f"Should I change {self._describe(last.vertices[-1])} to "
                        f"{wording.summary(outline(_graph_of(translation)).items, {}, lambda v: None)}?")
            self.pending = Pending(question, [], on_yes=go)
            return Reply(question)
        return self._replace_taught(last, new_words, translation)

    def _set_value(self, vertices: list[int], payload: str, verb: str = "Changed") -> Reply | None:
        """ "make it 10 seconds", "45 degrees", "no, 2.5", "five feet instead": a new value for the step that has one.

        The value is set on the graph (keeping the step's direction), so a correction never loses what
        it does not mention ("turn left" made 45 degrees stays a left turn).
        """
        value = _quantity(payload)
        if value is None:
            return None
        kind, amount, direction = value
        for vertex in reversed(vertices):
            c = self.task.graph.vertices.get(vertex)
            if not isinstance(c, Do | DoUntil):
                continue
            call = c.action
            args = list(call.args)
            if call.name == "Wait" and kind in ("time", None):
                args = [amount]
            elif call.name == "Move" and len(args) == 5:
                dx, dy, dtheta = (float(a) for a in args[:3])  # type: ignore[arg-type]
                if dtheta and not (dx or dy) and kind in ("angle", None):
                    sign = direction if direction is not None else (1.0 if dtheta > 0 else -1.0)
                    args[2] = round(sign * (amount if kind == "angle" else math.radians(amount)), 4)
                elif (dx or dy) and not dtheta and kind in ("length", None) and not isinstance(c, DoUntil):
                    if dx:
                        args[0] = round(amount * (1.0 if dx > 0 else -1.0), 4)
                    else:
                        args[1] = round(amount * (direction if direction is not None else (1.0 if dy > 0 else -1.0)),
                                        4)
                else:
                    continue
            else:
                continue
            new_call = call.model_copy(update={"args": tuple(_tidy(float(a)) if isinstance(a, int | float) else a
                                                              for a in args)})
            if new_call == call:
                return Reply(f"Step {self._numbers().numbers.get(vertex, '?')} is already "
                             f"{self._describe(vertex)}, so I changed nothing. What should be different?")
            holes = [h for h in self.task.open_at(vertex) if h.kind == "missing_parameter"]
            return self._set_content(vertex, lambda c, new_call=new_call: c.model_copy(update={"action": new_call}),
                                     holes[0] if holes else None, verb=verb)
        return None

    def _flip_direction(self, last: Taught, payload: str) -> Reply | None:
        """ "no, left" / "the other way" on a turn or a sideways move: the same step the other way round."""
        p = re.sub(r"^(?:to the |turn |go |a |an )", "", payload.strip())
        p = re.sub(r" (?:one|turn|instead|then|please)$", "", p)
        if p not in ("left", "right", "the other way", "other way", "the other direction", "the opposite way",
                     "the opposite direction", "opposite", "the opposite", "the other side", "clockwise",
                     "anticlockwise", "counterclockwise", "counter clockwise", "anti clockwise"):
            return None
        turns = [v for v in last.vertices if isinstance(self.task.graph.vertices.get(v), Do | DoUntil)
                 and self.task.graph.vertices[v].action.name == "Move"  # type: ignore[union-attr]
                 and (float(self.task.graph.vertices[v].action.args[2]) or  # type: ignore[union-attr, arg-type]
                      float(self.task.graph.vertices[v].action.args[1]))]  # type: ignore[union-attr, arg-type]
        if not turns:
            return None
        vertex = turns[-1]
        content = self.task.graph.vertices[vertex]
        assert isinstance(content, Do | DoUntil)
        dx, dy, dtheta, v, w = (float(x) for x in content.action.args)  # type: ignore[arg-type]
        want = {"left": 1.0, "anticlockwise": 1.0, "counterclockwise": 1.0, "counter clockwise": 1.0,
                "anti clockwise": 1.0, "right": -1.0, "clockwise": -1.0}.get(p)
        if dtheta:
            sign = want if want is not None else (-1.0 if dtheta > 0 else 1.0)
            args = (dx, dy, abs(dtheta) * sign, v, w)
        else:
            sign = want if want is not None else (-1.0 if dy > 0 else 1.0)
            args = (dx, abs(dy) * sign, dtheta, v, w)
        if args == tuple(float(x) for x in content.action.args):  # type: ignore[arg-type]
            return Reply(f"Step {self._numbers().numbers.get(vertex, '?')} already goes {p}: "
                         f"{self._describe(vertex)}. What should be different?")
        o = self._numbers()
        old = self._describe(vertex, o.numbers)
        before = self.task.copy()
        self.task.graph.vertices[vertex] = content.model_copy(
            update={"action": content.action.model_copy(update={"args": tuple(_tidy(a) for a in args)})})
        said = f"Changed step {o.numbers.get(vertex, '?')}: {old} → {self._describe(vertex, o.numbers)}."
        self._commit(said, before)
        return Reply(self._next_question(said))

    def _corrected_words(self, last: Taught, payload: str) -> str | None:
        """The last instruction's words with the correction said the way the builder reads self-corrections."""
        content = self.task.graph.vertices.get(last.vertices[-1])
        p = payload.strip()
        if re.fullmatch(r"(?:the )?(?:other|opposite) (?:way|direction|side)|the other one", p) or p == "other way":
            flipped = _flip(content)
            if flipped is None and not p.endswith("one"):
                return None
            if flipped is not None:
                p = flipped
        m = re.fullmatch(r"(?:the )?other (?P<noun>[\w ]+)", p)
        if m and self.world is not None:
            noun = m.group("noun")
            used = {a.lower() for v in last.vertices for c in _calls(self.task.graph.vertices.get(v))
                    for a in c.args if isinstance(a, str)}
            names = [lm.name for lm in self.world.landmarks if noun in lm.name and lm.name.lower() not in used]
            if len(names) == 1:
                p = f"the {names[0]}"
        p = re.sub(r"^(?:a |an )?(left|right)(?: one| turn)?$", r"\1", p)
        marker = ", make it " if re.search(r"\d|\b(?:one|two|three|four|five|six|seven|eight|nine|ten|twenty|thirty|"
                                           r"forty|fifty|sixty|ninety|half|hundred)\b", p) and \
            not re.search(r"\b(?:go|turn|take|say|wait|face|move|drive)\b", p) else ", no, "
        return f"{last.words}{marker}{p}"

    def _replace_taught(self, last: Taught, new_words: str, translation: Translation, verb: str = "Changed") -> Reply:
        built = fragment_of(translation)
        assert built is not None
        fragment, program = built
        o = self._numbers()
        old_steps = [(o.numbers.get(v, 0), self._describe(v, o.numbers)) for v in last.vertices]
        before = self.task.copy()
        graph = self.task.graph
        old = set(last.vertices)
        exits = {t for v in old for t in graph.vertices[v].targets() if t not in old}
        after = exits.pop() if len(exits) == 1 else self.task.end
        entering = [k for k in graph.predecessors(last.entry) if k not in old]
        was_start = graph.start == last.entry
        ids = graph.add(fragment, after)
        entry = ids.get(fragment.entry, after)
        for k in entering:
            from interpreter.edit import retarget

            graph.vertices[k] = retarget(graph.vertices[k], last.entry, entry)
        if was_start:
            graph.start = entry
        for v in old:
            graph.vertices.pop(v, None)
        gone = old | graph.collect(keep=self.task.end)
        self.task.forget(gone)
        self.task.adopt(translation, ids, self.turns, new_words)
        added = [ids[v.id] for v in program.vertices if v.id in ids]
        self.task.last = Taught(new_words, added, entry)
        o2 = self._numbers()
        new_steps = [(o2.numbers.get(v, 0), self._describe(v, o2.numbers)) for v in added]
        if [s for _, s in old_steps] == [s for _, s in new_steps]:
            self.task = before
            return Reply(f"That gives the same step(s) as before ({'; '.join(s for _, s in old_steps)}), so I "
                         "changed nothing. What should be different?")
        said = _diff(verb, old_steps, new_steps)
        self._commit(said, before)
        return Reply(self._next_question(said))

    def _last_step(self) -> int | None:
        steps = self._numbers().steps()
        return steps[-1].vertex if steps else None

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
            return Reply(f"There is no step {missing[0]}: the task has {_count_steps(len(known))}, so I changed nothing. "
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

    def _specific(self) -> frozenset[str]:
        """The words that name things in this world: a reference using one must find it."""
        if self.world is None:
            return frozenset()
        names = [lm.name for lm in self.world.landmarks] + [d.name for d in getattr(self.world, "doorways", [])]
        return frozenset(w for n in names for w in words_of(n) if w not in ("door",)) | frozenset(
            w for n in names for w in words_of(n))

    def _names_steps(self, phrase: str, o: Outline) -> bool:
        ref = read_reference(phrase)
        if ref.empty:
            return False
        steps = [(i.number, i.content) for i in o.steps() if i.number]
        numbers = resolve(ref, steps, self._specific())
        return bool(numbers) and all(n in {m for m, _ in steps} for n in numbers)

    def _split_replace(self, edit: Edit, o: Outline) -> Edit:
        """ "make the second turn a right one": where the reference ends, found against the task."""
        tokens = f"{edit.ref} {edit.new}".split()
        splits = [(" ".join(tokens[:k]), " ".join(tokens[k:])) for k in range(1, len(tokens))]
        ranked = [sp for sp in splits if read_reference(sp[0]).words] + \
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
        self._commit(said, before)
        return Reply(self._next_question(said))

    def _replace_step(self, vertex: int, new: str, o: Outline) -> Reply:
        content = self.task.graph.vertices[vertex]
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
            if retranslated.partial is None:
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
        o = self._numbers()
        n = o.numbers.get(vertex, 0)
        old = self._describe(vertex, o.numbers)
        before = self.task.copy()
        fragment, program = built
        ids = self.task.graph.replace(vertex, fragment)
        self.task.forget({vertex})
        self.task.adopt(translation, ids, self.turns, words)
        added = [ids[v.id] for v in program.vertices if v.id in ids]
        self.task.last = Taught(_words_for_rereading(words), added, ids.get(fragment.entry, 0))
        o2 = self._numbers()
        where, steps = self._steps_line(added, o2)
        if verb.startswith("Step"):
            said = f"{verb.format(n=n)}: {steps}."
        else:
            said = f"{verb} step {n}: {old} → {steps}."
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
                block, after = graph.block(vertex) if isinstance(content, If) else ({vertex}, None)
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
        a = resolve(read_reference(edit.ref), steps, self._specific())
        b = resolve(read_reference(edit.ref2), steps, self._specific())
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

    def _repeat(self, count: int) -> Reply:
        """ "and again", "three more of those": the last instruction's steps, added again at the end."""
        last = self.task.last
        if last is None or not last.words:
            return self._remind("There is nothing to repeat yet.")
        if count > 50:
            return Reply(f"{count} more times is more than I will add in one go; say a smaller number.")
        if not self.task.open_end_reachable():
            return Reply("The task never goes past its last step, so I can't add after it.")
        saved = self._load(last.words) if last.words in self._saved_names() else None
        copied = self._fragment_of_vertices(last.vertices, last.entry)
        before = self.task.copy()
        added: list[int] = []
        round_ids: list[int] = []
        for _ in range(count):
            if saved is not None or copied is not None:
                fragment = inline_fragment(saved) if saved is not None else copied
                assert fragment is not None
                ids = self.task.graph.splice_at_end(self.task.end, fragment)
                for old, new in ids.items():
                    self.task.origin[new] = self.task.origin.get(old, last.words)
                    self.task.turn_of[new] = self.turns
                    self.task.holes += [Open(new, h.kind, h.question, h.expects, h.parameter, h.edge, h.choices)
                                        for h in before.open_at(old)]
                round_ids = [ids[v] for v in (last.vertices if copied is not None and saved is None else ids)]
                added += round_ids
                continue
            translation = _read(last.words, self.world)
            built = fragment_of(translation)
            if built is None:
                return Reply("I can't repeat that.")
            ids = self.task.graph.splice_at_end(self.task.end, built[0])
            self.task.adopt(translation, ids, self.turns, last.words)
            round_ids = [ids[v.id] for v in built[1].vertices if v.id in ids]
            added += round_ids
        self.task.last = Taught(last.words, round_ids, round_ids[0] if round_ids else self.task.end)
        return self._said_added(added, before)

    def _fragment_of_vertices(self, vertices: list[int], entry: int) -> Fragment | None:
        """Steps of the task as a fragment to copy; they must leave to one place (steps in a row, an if and its branches)."""
        graph = self.task.graph
        inside = set(vertices)
        if not inside or any(v not in graph.vertices for v in inside) or entry not in inside:
            return None
        exits = {t for v in inside for t in graph.vertices[v].targets() if t not in inside}
        if len(exits) != 1:
            return None
        return Fragment({v: graph.vertices[v] for v in vertices}, entry, exits.pop())

    # -- session moves -----------------------------------------------------------------------------
    def _undo(self) -> Reply:
        if not self.history:
            return self._remind("There is nothing to undo.")
        change = self.history.pop()
        self.task = change.before
        self.pending = None
        return Reply(self._next_question(f"Undone: {_lower(change.said).rstrip('.')}."))  # as it was said back

    def _restart(self, text: str) -> Reply:
        new = bool(re.search(r"\b(?:new|different|another|next|other|fresh|second)\b", text.lower()))
        unsaved = not self.task.empty
        self._push("started over" if not new else "started a new task")
        self.task = Task()
        self.pending = None
        said = "Started a new task." if new else "Started over; the task is empty."
        if unsaved:
            said += " The one before was not saved; say \"undo\" to get it back."
        return Reply(f"{said} What should I do first?")

    def _finish(self) -> Reply:
        if self.task.empty:
            return self._remind("There is nothing to finish yet.")
        hole = self.task.first_hole()
        if hole is not None and hole.kind == "missing_else":
            return self._else_nothing(hole, finish=True)
        if hole is not None:
            return Reply(f"Before we finish I need to know: {hole.question}")
        question = self._checker_question()
        if question is not None:
            return question
        before = self.task.copy()
        self.task.finished = True
        said = f"Done: that is the whole task ({_count_steps(self.task.size)})."
        self._commit(said, before)
        notes = self._checker_notes()
        return Reply(f"{said}{notes} Say \"go\" to try it, or tell me more.", program=self.task.program_text())

    def _checker_question(self, then: Callable[[], Reply] | None = None) -> Reply | None:
        """The statics' warnings, put to the teacher as questions (a loop with no way out)."""
        report = check(self.task.canonical()[0], turtlebot())
        _, mapping = self.task.canonical()
        back = {new: old for old, new in mapping.items()}
        numbers = self._numbers().numbers
        for d in report.warnings:
            if d.code != "loop.never_ends" or d.message in self.task.confirmed:
                continue
            vertex = back.get(d.vertex or 0)
            n = numbers.get(vertex or 0, d.vertex)
            message = d.message

            def yes(message: str = message) -> Reply:
                self.task.confirmed.add(message)
                return then() if then is not None else self._finish()

            question = f"Step {n} repeats forever unless you tell me to stop — is that what you want?"
            self.pending = Pending(question, [], on_yes=yes)
            return Reply(question)
        return None

    def _checker_notes(self) -> str:
        notes = []
        numbers = self._numbers().numbers
        for v, c in self.task.graph.vertices.items():
            for call in _calls(c):
                if call.name == "Asked" and call.args:
                    notes.append(f"at step {numbers.get(v, '?')} I can't tell by myself whether "
                                 f"{str(call.args[0]).rstrip('?')}, so I will ask you then")
        return (" Note: " + "; ".join(notes) + ".") if notes else ""

    def _run(self) -> Reply:
        if self.task.empty:
            return Reply("There is nothing to run yet. What should I do?")
        hole = self.task.first_hole()
        if hole is not None:
            return Reply(f"I can't run it yet: {hole.question}")
        question = self._checker_question(then=self._run)
        if question is not None:
            return question
        program = self.task.program_text()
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
        _, mapping = self.task.canonical()
        back = {new: old for old, new in mapping.items()}
        target = back.get(vertex)
        if target is None or not isinstance(self.task.graph.vertices.get(target), Do | DoUntil):
            return None
        translation = _read(replacement, self.world)
        if translation.partial is None or (translation.holes and any(h.kind != "next_step" for h in translation.holes)):
            return None
        reply = self._replace_vertex(target, replacement, translation, verb="Replaced")
        if self.final_program_text() is None:
            self._undo()
            return None
        entry = self.task.last.entry if self.task.last is not None else None
        _, mapping = self.task.canonical()
        del reply
        return self.task.program_text(), mapping.get(entry or 0, 1)

    def _show(self) -> Reply:
        if self.task.empty:
            return Reply("There is no program yet.")
        program = self.task.program_text()
        return Reply(program, program=program)

    # -- reading back ----------------------------------------------------------------------------
    def _plan(self) -> str:
        if self.task.empty:
            return "There is no plan yet. What should I do first?"
        return wording.read_back(self._numbers(), self.task.missing, self.task.else_open)

    def _plan_line(self) -> str:
        if self.task.empty:
            return ""
        o = self._numbers()
        return f"So far: {wording.summary(o.items, o.numbers, self.task.missing)}."

    def _short_plan(self, o: Outline) -> str:
        steps = [i for i in o.steps() if i.number]
        shown = steps[:12]
        text = "; ".join(f"{i.number}. {wording.item_line(i, o.numbers, self.task.missing)}" for i in shown)
        return f"The steps are: {text}{' …' if len(steps) > len(shown) else ''}."

    def _abilities(self) -> str:
        tasks = sorted(self._saved_names())
        known = f" Tasks you taught me: {', '.join(tasks)}." if tasks else " You have not saved any tasks yet."
        return (ABILITIES + known + " You can also say: undo, delete/change/insert a step, what's the plan, "
                "show me the program, call this task NAME, that's all, go.")

    def _smalltalk(self, text: str) -> Reply:
        t = text.lower()
        if re.search(r"\b(?:thank|thanks|cheers|ta|appreciate)\b", t):
            return self._remind("You're welcome.")
        if re.search(r"\b(?:hi|hello|hey|morning|afternoon|evening|howdy|yo)\b", t):
            return self._remind("Hello!")
        if re.search(r"\b(?:good|great|nice|well done|awesome|perfect|brilliant|cool|excellent)\b", t):
            return self._remind("Thanks!")
        return self._not_instruction(text, Translation(status="not_understood", program=None, partial=None))

    def _not_instruction(self, text: str, translation: Translation) -> Reply:
        from graphbuilder.lexicon import lexicon

        first = strip(text).split()[:1]
        if first and first[0] in lexicon().unable:
            return self._remind(f"I can't {strip(text)}. {ABILITIES}")
        if text.rstrip().endswith("?"):
            return self._remind("I can't answer questions about the world yet, only learn tasks.")
        return self._remind("That is not an instruction I can follow, so I changed nothing. " + ABILITIES)

    # -- saved tasks --------------------------------------------------------------------------------
    def _task_file(self, name: str) -> Path:
        slug = re.sub(r"[^a-z0-9]+", "_", name.lower()).strip("_") or "task"
        return self.library / f"{slug}.ig"

    def _name_of(self, path: Path) -> str:
        meta = path.with_suffix(".json")
        if meta.exists():
            try:
                return str(json.loads(meta.read_text(encoding="utf-8"))["name"])
            except (ValueError, KeyError):
                pass
        return path.stem.replace("_", " ")

    def _saved_names(self) -> dict[str, Path]:
        if not self.library.exists():
            return {}
        return {self._name_of(p).lower(): p for p in self.library.glob("*.ig")}

    def _mentioned_task(self, bare: str, saved: dict[str, Path]) -> str | None:
        for name in sorted(saved, key=len, reverse=True):
            if re.search(r"(?:^|\b)(?:the )?" + re.escape(name) + r"(?:\b|$)", bare):
                return name
        return None

    def _save(self, name: str) -> Reply:
        name = clean_name(name)
        if not name:
            self.pending = Pending("What should I call it?", [], on_yes=None)
            self.pending.options = [Option("name", set(), None, lambda: Reply(""))]
            self.pending = None
            return Reply("What should I call it? Say: call this task NAME.")
        if self.task.empty:
            return Reply("There is nothing to save yet.")
        hole = self.task.first_hole()
        if hole is not None:
            return Reply(f"I can't save it yet: {hole.question}")
        program = self.task.program_text()
        path = self._task_file(name)
        steps = _count_steps(self.task.size)
        if not self.replaying:
            self.library.mkdir(parents=True, exist_ok=True)
            path.write_text(program, encoding="utf-8")
            path.with_suffix(".json").write_text(json.dumps({"name": name}), encoding="utf-8")
        note = ""
        ordinary = _read(name, self.world)
        if ordinary.partial is not None and ordinary.status != "not_understood":
            note = f" Note: {name!r} is also something I understand on its own; in a task it will now mean yours."
        self._push(f"saved {name!r} and started a new task")
        self.task = Task()
        return Reply(f"Saved {name!r} ({steps}, {path}) and started a new task.{note} "
                     f"Use it by name, for example: \"then do {name}\". What should I do first?")

    def _load(self, name: str) -> Program | None:
        path = self._saved_names().get(name.lower())
        if path is None:
            return None
        try:
            return parse(path.read_text(encoding="utf-8"))
        except Exception:
            return None

    def _use(self, name: str, text: str) -> Reply:
        if not name:
            names = sorted(self._saved_names())
            return Reply(f"Which task? I know: {', '.join(names)}." if names else
                         "You have not saved any tasks yet. Teach me one and say: call this task NAME.")
        program = self._load(name)
        if program is None:
            return Reply(f"I can't read the task {name!r} from the library.")
        bare = strip(text)
        m = re.search(r"(?:\bthe )?" + re.escape(name), bare)
        head, tail = (bare[:m.start()], bare[m.end():]) if m else ("", "")
        before_words = _content_words(head)
        after_words = _content_words(tail)
        if not self.task.open_end_reachable() and not self.task.empty:
            return Reply("The task never goes past its last step, so I can't add after it.")
        before = self.task.copy()
        added: list[int] = []
        for part in (before_words, None, after_words):
            if part is None:
                ids = self.task.graph.splice_at_end(self.task.end, inline_fragment(program))
                for old, new in ids.items():
                    self.task.origin[new] = name
                    self.task.turn_of[new] = self.turns
                added += list(ids.values())
            elif part:
                translation = _read(part, self.world)
                built = fragment_of(translation)
                if built is not None and _reads_as_steps(translation) and \
                        not any(h.kind == "unknown_verb" for h in translation.holes):
                    ids = self.task.graph.splice_at_end(self.task.end, built[0])
                    self.task.adopt(translation, ids, self.turns, part)
                    added += [ids[v.id] for v in built[1].vertices if v.id in ids]
        self.task.last = Taught(name, added, added[0] if added else self.task.end)
        self.task.finished = False
        o = self._numbers()
        where, steps = self._steps_line(added, o)
        said = f"Using your task {name!r}. Added {where}: {_end(steps)}"
        self._commit(said, before)
        return Reply(self._next_question(said))

    def _query(self, name: str) -> Reply:
        program = self._load(name)
        if program is None:
            return Reply(f"I don't have a task called {name!r}. " + self._abilities())
        from interpreter.edit import Graph

        graph = Graph.of(program)
        ends = [v.id for v in program.vertices if isinstance(v.content, End)]
        text = wording.read_back(outline(graph, ends[0] if len(ends) == 1 else None), lambda v: None,
                                 lambda v: False)
        return self._remind(f"{name!r} is:\n{text}\n")

    def _landmark_in(self, text: str) -> str | None:
        if self.world is None:
            words = strip(text).removeprefix("the ")
            return words or None
        t = " " + " ".join(words_of(text)) + " "
        best: tuple[int, str] | None = None
        for lm in list(self.world.landmarks) + list(getattr(self.world, "doorways", [])):
            names = [lm.name, *getattr(lm, "aliases", [])]
            for n in names:
                at = t.rfind(" " + n.lower() + " ")
                if at >= 0 and (best is None or at > best[0]):
                    best = (at, lm.name)
        return best[1] if best else None

    # -- the recording's view of the task ---------------------------------------------------------
    def translation(self) -> Any:
        """For the teaching view: an object with `.partial`, the task as a program."""
        return _Partial(self.partial_program())


@dataclass
class _Partial:
    partial: Program | None


def _bind(f: Callable[[Edit, int], Reply], edit: Edit, vertex: int) -> Callable[[], Reply]:
    return lambda: f(edit, vertex)


def _read(words: str, world: Any) -> Translation:
    return read_turn(words, world, whole_task=False)[0]


def _graph_of(translation: Translation) -> Any:
    from interpreter.edit import Graph

    assert translation.partial is not None
    return Graph.of(translation.partial)


def _calls(content: Any) -> list[Any]:
    out = []
    for name in ("action", "until", "condition"):
        call = getattr(content, name, None)
        if call is not None:
            out.append(call)
    return out


def _reads_as_steps(translation: Translation) -> bool:
    """The builder read steps it can do (not only verbs it can't, not only "stop")."""
    if translation.partial is None or translation.status == "not_understood":
        return False
    unable = {h.vertex for h in translation.holes if h.kind == "unknown_verb"}
    real = [v for v in translation.partial.vertices if not isinstance(v.content, End) and v.id not in unable]
    return bool(real) or _only_stop(translation)


def _blend(scores: dict[str, float], text: str, bare: str) -> dict[str, float]:
    """The classifier on the words as typed and without their fillers, averaged: either may be the clearer."""
    if not scores or bare == " ".join(text.lower().split()).strip(" .!?") or not bare:
        return scores
    other = score_text(bare)
    return {act: (value + other.get(act, 0.0)) / 2 for act, value in scores.items()}


def _verb_led(bare: str) -> bool:
    """The turn starts with an action verb the builder knows ("back up", "say hello", "take a photo")."""
    from graphbuilder.lexicon import lexicon

    lex = lexicon()
    bare = re.sub(r"^(?:(?:and|then|after that|after this|afterwards|next|finally|first|lastly|also|now|so)[, ]+)+",
                  "", bare)
    first = bare.split()[:1]
    if not first:
        return False
    w = first[0]
    return (lex.verb_kind(w) is not None or w in lex.photo_verbs or w == "face") and \
        w not in ("keep", "get", "hold", "stay", "look", "check", "come", "make", "return", "run", "do")


def _said_inside(name: str, translation: Translation) -> bool:
    p = translation.partial
    return p is not None and any(isinstance(v.content, Do) and v.content.action.name == "Say" and
                                 name in str(v.content.action.args[0]).lower() for v in p.vertices)


def _leads_with_unable(translation: Translation, bare: str) -> bool:
    """ "now dance", "fly to the office": a verb the robot can't do (one the lexicon knows), said as an instruction."""
    from graphbuilder.lexicon import lexicon

    verbs = [h.parameter for h in translation.holes if h.kind == "unknown_verb" and h.parameter]
    first = bare.split()[:1]
    return bool(first) and first[0] in lexicon().unable and any(first == [v.split()[0]] for v in verbs if v)


def _only_stop(translation: Translation) -> bool:
    """ "done", "then stop": a turn that is nothing but the task's end."""
    p = translation.partial
    return p is not None and all(isinstance(v.content, End) for v in p.vertices) and \
        not any(h.kind == "next_step" for h in translation.holes)


def _kinds(contents: Any) -> list[str]:
    """The kinds of step (Move, Say, if …) in order, to tell a changed value from a changed step."""
    out = []
    for c in contents:
        if isinstance(c, Do | DoUntil) and c.action.name == "Move":
            out.append("turn" if _is_turn(Do(action=c.action, then=0)) else "move")
        elif isinstance(c, Do | DoUntil):
            out.append(c.action.name)
        elif isinstance(c, If):
            out.append("if")
    return out


def _is_turn(content: Do) -> bool:
    a = content.action.args
    return content.action.name == "Move" and len(a) == 5 and a[2] != 0 and a[0] == 0 and a[1] == 0


def _flip(content: Any) -> str | None:
    """The opposite direction of a turn or a move, in words."""
    if not isinstance(content, Do | DoUntil) or content.action.name != "Move":
        return None
    dx, dy, dtheta = (float(x) for x in content.action.args[:3])  # type: ignore[arg-type]
    if dtheta:
        return "right" if dtheta > 0 else "left"
    if dy:
        return "right" if dy > 0 else "left"
    if dx:
        return "backwards" if dx > 0 else "forward"
    return None


VERBISH = re.compile(r"\b(?:go|move|drive|turn|rotate|spin|take|snap|photograph|say|tell|announce|wait|pause|face|"
                     r"head|back|reverse|come|return|navigate|stop|look|shout|greet|ask|hold|stay|walk|roll|"
                     r"travel|proceed|continue|keep|get|grab|shoot|capture|sit|rest|point|pivot|veer|advance|"
                     r"do|if|when|until|while|repeat|speak|yell|creep|inch|scoot|swing|hang|hook|make)\b")


def _has_verb(words: str) -> bool:
    return bool(VERBISH.search(words.lower()))


def _content_words(text: str) -> str:
    """What is left of an instruction around a saved task's name, if it is more than connectives."""
    t = re.sub(r"\b(?:and|then|after that|afterwards|do|run|again|once more|please|the|routine|task|next|"
               r"finally|also|one more time|with|by|finish|start|begin|followed by|go through|perform|execute)\b",
               " ", text)
    t = re.sub(r"[,.;!?]", " ", t).strip()
    return text.strip(" ,.;") if t and _has_verb(t) else ""


def _words_for_rereading(text: str) -> str:
    return re.sub(r"^(?:and then|then|and|next|after that)\s+", "", text.strip(), flags=re.IGNORECASE)


HEDGES = re.compile(r"\b(?:i guess|i think|i suppose|i reckon|maybe|perhaps|probably|roughly|approximately|about|"
                    r"around|or so|ish|let's say|lets say|say|like|sorry|um+|uh+|er+m?|hmm+|just|please|thanks|"
                    r"make it|how about|go with|i'd say|i would say|should be|it's|it is|i meant|i mean|"
                    r"no|yeah|yes|ok|okay|well|so)\b", re.IGNORECASE)


def _answer_words(text: str) -> str:
    """An answer without hedges and politeness: "um about three meters I guess" → "three meters"."""
    t = " ".join(text.replace("—", ",").replace("–", ",").split())
    m = re.match(r"^(?P<new>.+?),? not (?:the )?[\w ]+$", t, flags=re.IGNORECASE)
    if m:
        t = m.group("new")
    cleaned = HEDGES.sub(" ", t)
    cleaned = re.sub(r"[,!?.]+", " ", cleaned)
    return " ".join(cleaned.split())


def _diff(verb: str, old: list[tuple[int, str]], new: list[tuple[int, str]]) -> str:
    """ "Changed step 2: move forward 0.91 m → move forward 1.22 m." — only the steps that differ."""
    i = 0
    while i < min(len(old), len(new)) and old[i][1] == new[i][1]:
        i += 1
    j = 0
    while j < min(len(old), len(new)) - i and old[-1 - j][1] == new[-1 - j][1]:
        j += 1
    o = old[i:len(old) - j] or old
    n = new[i:len(new) - j] or new
    number = (n[0][0] if n else 0) or (o[0][0] if o else 0)
    return f"{verb} step {number}: {'; '.join(s for _, s in o)} → {'; '.join(s for _, s in n)}."


def _quantity(payload: str) -> tuple[str | None, float, float | None] | None:
    """A value alone ("10 seconds", "forty five degrees", "2.5", "five feet instead", "a 45 degree left"):
    its kind (length, angle, time, or None for a bare number), its amount (metres, radians, seconds, or
    the bare number) and a direction it names (1 left, -1 right), or None if the words are more than a value."""
    from graphbuilder.numbers import read_number
    from graphbuilder.translate import parse_utterance

    words = re.sub(r"\b(?:instead|please|then|rather|exactly|about|around|roughly|approximately|only|just|a|an|"
                   r"make it|make that|it|of|more like|like|or so|ish|i guess|i think|the)\b", " ",
                   payload.lower().replace("-", " ")).split()
    direction = None
    for d, sign in (("left", 1.0), ("right", -1.0)):
        if d in words:
            direction = sign
            words.remove(d)
    words = [w for w in words if w not in ("turn", "one", "way", "side")] or words
    if not words:
        return None
    doc = parse_utterance(" ".join(words))
    quantities = list(doc.spans.get("quantities", []))
    if len(quantities) == 1:
        span = quantities[0]
        others = [t for t in doc if not (span.start <= t.i < span.end) and not t.is_punct]
        if not others:
            kind, value = span._.quantity
            return str(kind), float(value), direction
        return None
    found = read_number(words, 0)
    if found is not None and found[1] == len(words):
        return None, float(found[0]), direction
    return None


def _is_direction(payload: str) -> bool:
    return bool(re.fullmatch(r"(?:to the |turn |go |a |an )?(?:left|right|the other way|other way|the other direction|"
                             r"the opposite way|the opposite direction|opposite|clockwise|anticlockwise|"
                             r"counterclockwise)(?: one| turn| instead| then| please)?", payload.strip()))


def _tidy(x: float) -> float:
    return 0.0 if x == 0 else x


def _end(text: str) -> str:
    """A sentence's end: a full stop unless it already ends with a question ("— how far?")."""
    return text if text.endswith(("?", ".", "!")) else text + "."


def _count_steps(n: int) -> str:
    return f"{n} step" + ("s" if n != 1 else "")


def _first_sentence(text: str) -> str:
    return text.split(". ")[0].rstrip(".") + "."


def _lower(text: str) -> str:
    return text[:1].lower() + text[1:]


__all__ = ["Item", "Reference", "Reply", "Session"]
