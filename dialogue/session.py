"""A teaching session: turns in, replies out, the task kept as an instruction graph (`task.Task`).

One place reads the words (`understand` and the pipeline's dialogue-act scores), one place
owns the state (the `Task`, with an undo stack of whole states), and this module decides
what to do and says exactly what it did: "Added step 3: turn 90° right.", "Deleted step 2
(take a photo).", "Changed step 1: move forward 0.91 m → move forward 1.22 m."  When the
act or the step meant is unclear it asks, and changes nothing until it is answered.
"""

from __future__ import annotations

import dataclasses
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from graphbuilder.assemble import ABILITIES, Hole
from graphbuilder.errands import is_background
from graphbuilder.translate import Translation, read_turn
from interpreter.ast import Call, Do, DoUntil, End, GoTo, If, Program
from interpreter.edit import Fragment
from interpreter.printer import print_program, renumber, renumbering
from interpreter.signature import turtlebot
from interpreter.statics import check

from .answers import Answers
from .changes import Plan, contradicted, diff, undone, unsaid
from .changes import said as said_changes
from .corrections import Corrections
from .errand_edits import ErrandEdits
from .library import Library
from .policy import FINISHING, YES_NO, Policy
from .references import ORDINALS, read_reference, words_of
from .step_edits import StepEdits
from .task import Open, Task, Taught, fragment_of, inline_fragment
from .teaching import (
    MAX_TURN,
    UNDO_DEPTH,
    WHAT_NEXT,
    Option,
    Pending,
    Reply,
    Runner,
    Teaching,
    _calls,
    _Change,
    _count_steps,
    _lower,
    _read,
    _summary_of,
    _words_for_rereading,
)
from .understand import (
    DESTRUCTIVE,
    SURE,
    Reading,
    clean_name,
    correction_payload,
    strip,
)


@dataclass
class _Partial:
    partial: Program | None


_NOT_THINGS = {"way", "other", "same", "left", "right", "end", "start", "first", "last", "next", "time", "moment",
               "answer", "photo", "picture", "pic", "snap", "shot", "bit", "little", "while", "turn", "step", "task",
               "room", "place", "floor", "wall", "one", "corner", "door", "doorway", "middle", "centre",
               "center", "front", "back", "side"}


FRESH_START = re.compile(r"^\W*(?:(?:ok(?:ay)?|right|alright|so|um+|uh+|er+m?|actually)[, ]+)*(?:(?:a |"
                         r"let's do a )?new one|(?:the )?next one|(?:a )?new task|another (?:one|task)|"
                         r"scrap (?:all )?(?:that|it|this)(?: all)?|forget (?:all )?(?:that|"
                         r"it) (?:and )?start (?:again|over))\s*[,.!:;]+\s*(?P<rest>\S.*)?$", re.IGNORECASE)
"""A new task said before its first steps ("ok new one. go to the kitchen", "scrap all that, start again")."""
SAY_AGAIN = re.compile(r"(?:(?:and|then|now|ok|okay|so|um+|uh+|and then)[, ]+)*say (?:it|that|this|the same(?: thing)?)"
                       r"(?: again| once more| one more time)?(?:,? please)?[.!]*", re.IGNORECASE)

PLACES_ASKED = re.compile(r"\W*(?:(?:erm+|um+|uh+|er+|so|ok|okay|hey|and|oh|right)[, ]+)*(?:what|which) (?:rooms|"
                          r"places|landmarks|locations)(?: (?:have you got|do you know(?: about)?|are there|can you go "
                          r"to|do you have|are around|can you find|are in here))?(?: here)?\s*\??", re.IGNORECASE)
"""A question about the world's places, said so plainly that no act classifier should be asked."""

OTHER_ONE = re.compile(r"(?:(?:sorry|no|oh|actually|wait|hang on|i mean|not that one|nope)[,.!]?\s+)*"
                       r"(?:the other one|the other|other one)(?: please)?[.!]*", re.IGNORECASE)
"""A correction naming no landmark: "sorry, no, the other one"."""

NEXT_PLACE = re.compile(r"^(?:(?:ok|okay|right|so|um+|uh+)[, ]+)*(?:and then|then|next|after that|and)[, ]+"
                        r"(?:on to |onto |to )?(?:the )?(?P<place>[\w' -]+?)(?: next| after that| please)?[.!]*$",
                        re.IGNORECASE)
"""After a step that goes somewhere, "then the storeroom": the next place to go to, the verb left unsaid."""

COMMANDS = ("delete", "remove", "swap", "undo", "insert", "replace", "change", "move", "switch")


VARIANTS = {"swop": "swap", "swopping": "swapping"}
"""Command words spelled another way on purpose (British), not slips."""


def _command_respelled(text: str) -> str:
    """ "delte step 2", "swpa steps 1 and 3": a command word at the start with one slip, when it is a slip of one
    command only and not a word of its own (the reader's respelling never turns one command into another)."""
    from graphbuilder.coverage import known_words, one_slip

    m = re.match(r"^(\W*(?:(?:um+|uh+|er+m?|ok|okay|so|please|now|and|oh|(?:could|can|would|will) you(?: please)?)"
                 r"[, ]+)*)([A-Za-z]+)\b", text, re.IGNORECASE)
    if not m:
        return text
    word = m.group(2).lower()
    if word in VARIANTS:  # "swop steps 2 and 3": British for swap, not a slip of "stop"
        return text[:m.start(2)] + VARIANTS[word] + text[m.end(2):]
    if word in COMMANDS or word in known_words() or len(word) < 4:
        return text
    fits = [c for c in COMMANDS if one_slip(word, c)]
    if len(fits) != 1 or not re.search(r"\bsteps?\b|\b\d+\b|\bthe\b|\bthat\b|\bit\b", text[m.end():].lower()):
        return text
    return text[:m.start(2)] + fits[0] + text[m.end(2):]


def _rest_as_turn(translation: Translation) -> Translation:
    """The part of an errand the robot can do, as a chat turn of its own (its end is the way on)."""
    assert translation.rest is not None
    end = next(v.id for v in translation.rest.vertices if v.content.kind == "end")
    hole = Hole(vertex=end, kind="next_step", question="What should I do next?", expects="steps", parameter="next")
    return translation.model_copy(update={"status": "needs_clarification", "partial": translation.rest,
                                          "holes": (hole,), "rest": None})


CHAT_WORDS = re.compile(r"\W*(?:(?:ok|okay|so|right|um|erm)[, ]+)?(?:what'?s the plan|what is the plan|what'?s my task|"
                        r"read (?:it|that|the plan|the task) back|what have you got|what do you have|show me|undo|"
                        r"go(?: now| ahead)?\W*$|run it|try it|that'?s (?:all|it|everything)|help\W*$|bye|quit|exit|"
                        r"start (?:again|over)|save\b|call it\b|forget (?:it|that|about it)\W*$|what places)",
                        re.IGNORECASE)
LEAVE_OUT = re.compile(r"\b(?:leave out|leave off|skip|miss out|miss|without|except|forget about|don't (?:do|bother "
                       r"with|go to|check|ask))\b", re.IGNORECASE)
AFTER_THE_REPORT = re.compile(r"^\W*(?:and\s+|oh\s+|ok\s+|okay\s+)?(?:then|after that|afterwards|after you've told me|"
                              r"when you(?:'re| are) back|once you(?:'re| are) back|later|next)\b", re.IGNORECASE)
ON_THE_WAY = re.compile(r"\bon (?:the|your) way(?: back)?\b|\bbefore (?:you )?(?:come|coming|get|getting) back\b",
                        re.IGNORECASE)


@dataclass
class Session(Policy, Answers, Corrections, StepEdits, Library, ErrandEdits, Teaching):
    """One teacher, one task at a time, in one world."""

    world: Any
    library: Path
    runner: Runner | None = None
    replaying: bool = False  # resuming from a journal: read the turns again, write nothing to the library
    journal_saved: bool = True  # replaying: whether the journal shows this turn's save reached the library
    task: Task = field(default_factory=Task)
    history: list[_Change] = field(default_factory=list)
    pending: Pending | None = None
    turns: int = 0
    written: dict[Path, str] = field(default_factory=dict)  # task files as this session last wrote them
    ordinary_names: dict[str, str | None] = field(default_factory=dict)  # what a task's name means besides
    background: list[str] = field(default_factory=list)  # what the teacher told that is not a step (errands)
    errand_words: list[str] = field(default_factory=list)  # the errand turns that built the task, in order
    _plan_kept: tuple[Any, Plan] | None = field(default=None, repr=False)  # the plan and what it was read of
    _words_kept: dict[int, tuple[object, str | None, str]] = field(default_factory=dict, repr=False)

    # -- the task, for the chat, the corpus and runs ------------------------------------------
    def final_program_text(self) -> str | None:
        """The task as it runs and is saved: None while empty or while a question is open."""
        if self.task.empty or self.task.holes:
            return None
        return self.task.program_text()

    def partial_program(self) -> Program | None:
        return None if self.task.empty else self.task.canonical()[0]

    def place_of(self, vertex: int) -> str:
        """Where a run of the task ended, as the chat says it: "step 5" (the program's ids are the plan's
        numbers), or "the end" (the task's own end, which follows the last step and has no number)."""
        return f"step {vertex}" if vertex <= self.task.size else "the end"

    def from_depth_first(self, vertex: int) -> int:
        """A step's id now, from its id in the depth-first numbering a journal's run changes were written
        in before the ids were the plan's numbers (the same for a task without an otherwise)."""
        graph_vertex = {new: old for old, new in renumbering(self.task.program()).items()}.get(vertex)
        return self.task.canonical()[1].get(graph_vertex, vertex) if graph_vertex is not None else vertex

    def where_we_are(self) -> str:
        return self._next_question(self._plan_line())

    # -- a turn ----------------------------------------------------------------------------
    def turn(self, said: str) -> Reply:
        """One turn; what it says it changed is checked against what the plan shows changed (issue 20), and
        a claim the plan does not hold ("Changed step 9" when step 9 is as it was) is said again from the
        plan's own difference."""
        before = self._plan_now()
        reply = self._turn(said)
        changes = diff(before, self._plan_now())
        if reply.text.startswith(("Started", "Undone")):
            return reply  # a new task (its steps are new, whatever vertices it reuses); an undo, said from the diff
        if contradicted(reply.text, changes):
            reply = dataclasses.replace(reply, text=self._next_question(said_changes(changes)))
        elif reply.saved is None and (self.task.size or not before.steps) and \
                0 < len(missed := unsaid(reply.text, changes)) <= 3:  # a saved, new or restored task is said as such
            reply = dataclasses.replace(reply, text=f"{said_changes(missed)} {reply.text}")
        return reply

    def _plan_now(self) -> Plan:
        """The plan now, kept while the task, its graph and its open questions are as they were."""
        key = (id(self.task), self.task.graph.stamp, tuple((h.vertex, h.kind, h.parameter) for h in self.task.holes))
        if self._plan_kept is None or self._plan_kept[0] != key:
            self._plan_kept = (key, Plan.of(self.task, self._words_kept))
        return self._plan_kept[1]

    def _place_after_place(self, text: str) -> str:
        """ "go to the lab" — "then the storeroom": "then go to the storeroom", only when no question is open, the
        last step goes to a place, and the words after "then" are a place's whole name (else read as they are)."""
        m = NEXT_PLACE.match(text.strip())
        if m is None or self.world is None or self.task.empty or self.task.first_hole() is not None:
            return text
        steps = self._plan_now().steps
        place = m.group("place").lower()
        named = {n.lower(): lm.name for lm in self.world.landmarks for n in (lm.name, *getattr(lm, "aliases", []))}
        if not steps or not steps[-1].words.startswith("go to ") or place not in named:
            return text
        return f"then go to the {named[place]}"

    def _other_one(self, text: str) -> tuple[str, str | None]:
        """ "head to the red cone" — "sorry, no, the other one": the other landmark of that kind, the world having
        exactly two ("no, the blue cone").  When there is no such one, a question (never a guess, nor a fresh
        start); when the words are not this, they as they are.  Only when no question is open."""
        m = OTHER_ONE.fullmatch(text.strip())
        if m is None or self.world is None or self.task.empty or self.task.first_hole() is not None:
            return text, None
        steps = self._plan_now().steps
        last = steps[-1].words if steps else ""
        names = sorted((lm.name for lm in self.world.landmarks), key=len, reverse=True)
        said = next((n for n in names if re.search(rf"\b{re.escape(n.lower())}\b", last)), None)
        if said is None:
            return text, f"The other what? Step {steps[-1].number if steps else 1} names no place or thing to swap."
        head = said.split()[-1]
        others = [n for n in names if n != said and n.split()[-1] == head]
        if len(others) != 1:
            return text, f"Which one do you mean instead of the {said}? Say its name."
        return f"no, the {others[0]}", None

    def _turn(self, said: str) -> Reply:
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
        text = _command_respelled(text)
        fresh = FRESH_START.match(text)
        if fresh and not self.task.empty:  # "ok new one. go to the kitchen": a new task, then its first steps
            rest = fresh.group("rest")
            started = self._restart("new one" if re.search(r"new|next|another", fresh.group(0), re.I) else text)
            if not rest or re.fullmatch(r"(?:start (?:again|over)|from the top|begin again)\W*", rest, re.I):
                return started
            first = self._turn(rest)
            return dataclasses.replace(first, text=started.text.replace(" What should I do first?", "") + " " +
                                       first.text)
        text = self._place_after_place(text)
        known = self._known_here(text) if PLACES_ASKED.fullmatch(text.strip()) else None
        if known is not None:
            return Reply(known)  # "erm, what rooms have you got?": never a read-back
        text, unsure = self._other_one(text)
        if unsure is not None:
            return self._remind(unsure)
        again = SAY_AGAIN.fullmatch(text.strip())
        said_before = self._last_said() if again else None
        if said_before is not None:  # "say it again": the words said last, said once more
            text = f'say "{said_before}"'
        if self.pending is not None:
            pending, self.pending = self.pending, None
            chosen = self._choose(pending, text)
            if chosen is not None:
                return chosen
        if not self.task.empty and getattr(self.world, "people", None) and LEAVE_OUT.search(text):
            changed = self._errand_change(text)  # "actually leave out meeting room 2": its visit and look go
            if changed is not None:
                return changed
        moved = self._room_instead(text) if not self.task.empty and getattr(self.world, "people", None) else None
        if moved is not None:  # "actually make it meeting room 3": the one room looked in becomes that one
            return moved
        text = self._places_too(text)  # "and office 14 while you're at it": the last look there too
        text = self._resolve_pronouns(text)
        translation, scores = read_turn(text, self.world, whole_task=False, acts=True, context=self._so_far(),
                                        background=self.background)
        if not re.search(r"[^\W_]", translation.normalised) and translation.partial is None and \
                self.task.first_hole() is None:
            return self._not_instruction(text, translation)  # emoji, "[noise]", "<no speech>": no words at all
        reading = self._understand(text, translation, scores)
        if reading.act in ("not_instruction", "help", "smalltalk", "query_task", "instruction") and \
                translation.program is None and translation.partial is None and not translation.errand and \
                self.task.first_hole() is None and is_background(text, self.world):
            # "The 3 o'clock's been moved to the boardroom.": news an errand may pass on ("tell Priya")
            self.background = [*self.background[-4:], text.strip()]
            return self._remind("Noted: I'll keep that in mind for the errand (it isn't a step by itself).")
        return self._act(reading, text, translation)

    def _resolve_pronouns(self, text: str) -> str:
        """ "and then go to it", "take a picture of it", "go there": the place or thing the last step named;
        "ask her …" / "tell him …": the person the task last asks."""
        person = self._last_person() if re.search(r"\b(?:her|him)\b", text, flags=re.IGNORECASE) else None
        if person:  # (the task is scanned only when the words have a "her" or "him" to resolve)
            text = re.sub(r"^(\W*(?:(?:and|then|also|now|ok|so)[, ]+)*(?:ask|tell|remind|check with))\s+(?:her|him)\b",
                          rf"\1 {person}", text, flags=re.IGNORECASE)
        pronoun = re.search(r"\b(?:it|there|them)\b", text, flags=re.IGNORECASE)
        if not pronoun:
            return text
        named = self._named_before(text[:pronoun.start()])
        if named == "" or (named and re.search(r"\b(?:if|when|whenever|once)\b", text[:pronoun.start()], re.I) and
                           re.search(r"\b(?:picture|photo|pic|snap|shot|photograph) of (?:it|them)\b", text, re.I)):
            # "if the printer is free, take a picture of it": a thing of this turn, not the last place; "if you see
            # the crate, take a photo of it": the robot looks at what it sees already (a plain photo)
            return text
        name = named or self._last_landmark()
        if name is None:
            return text
        out = re.sub(r"(?<!you're )(?<!you are )(?<!we're )(?<!each )(?<!all )(?<!both )(?<!any )(?<!either )"
                     r"(?<!one )(?<!none )\b(to|at|of|towards|toward|near|by|from|past|around|facing|"
                     r"face) (?:it|them)\b",  # "while you're at it" is an idiom, not a place
                     rf"\1 the {name}", text, flags=re.IGNORECASE)
        out = re.sub(r"(?<!you )\b(go|head|drive|move|come|walk|get|return|navigate|back) there\b",
                     rf"\1 to the {name}", out, flags=re.IGNORECASE)  # not "when you get there": that is a time
        return out

    def _known_here(self, text: str) -> str | None:
        """ "what places do you know?", "where can you go?", "what landmarks do you know?": the world's names."""
        if self.world is None:
            return None
        low = text.lower()
        places = re.search(r"\b(?:places|rooms|where (?:can|could|do) you go|where can i send you|locations)\b|"
                           r"\bwhat (?:place|room)s?\b", low)
        things = re.search(r"\b(?:landmarks?|objects|what (?:things|stuff) (?:can you see|do you see|are (?:there|"
                           r"here|around)|do you know(?: about)?|is (?:there|here|around)))\b", low)
        if not places and not things:
            return None
        kinds: dict[str, list[str]] = {"place": [], "thing": []}
        for lm in self.world.landmarks:
            kinds["place" if lm.kind == "place" else "thing"].append(lm.name)
        parts = [f"Places I know here: {', '.join(kinds['place'])}."]
        if things:
            parts.append(f"Things I can find or look at: {', '.join(kinds['thing'])}.")
        return " ".join(parts) + " " + self._next_question("").strip()

    def _last_said(self) -> str | None:
        graph = self.task.graph
        for vertex in sorted(graph.vertices, reverse=True):  # ids grow with time: the newest first
            c = graph.vertices[vertex]
            if isinstance(c, Do) and c.action.name == "Say" and c.action.args and str(c.action.args[0]).strip():
                return str(c.action.args[0])
        return None

    def _named_before(self, words: str) -> str | None:
        """What the words before a pronoun name: the landmark named last, "" for a thing the world does not know
        ("the printer"), None when they name nothing (then "it" is what the task named last)."""
        if self.world is None:
            return None
        low = words.lower()
        best: tuple[int, str] | None = None
        for lm in self.world.landmarks:
            for alias in (lm.name, *lm.aliases):
                for m in re.finditer(rf"\b{re.escape(alias.lower())}\b", low):
                    if best is None or m.end() > best[0]:
                        best = (m.end(), lm.name)
        things = [m for m in re.finditer(r"\b(?:the|a|an|that|this) ([a-z][a-z-]+)\b", low)
                  if m.group(1) not in _NOT_THINGS]
        if things and (best is None or things[-1].end() > best[0]) and \
                not any(m.group(1) in (lm.name.split()[-1] for lm in self.world.landmarks) for m in things[-1:]):
            return ""
        return best[1] if best else None

    def _home_visit(self) -> int | None:
        """The task's last step that comes back to the teacher, if it is on every way to the end."""
        graph = self.task.graph
        homes = [v for v, c in graph.vertices.items() if isinstance(c, Do) and c.action.name == "Navigate"
                 and c.action.args == ("home",)]
        return max(homes) if len(homes) == 1 else None

    def _before_the_report(self, program: Program, text: str) -> int | None:
        """Where a later turn's questions go when the task ends by coming back to report ("… then come back
        and tell me", then "and ask Marco too"): before coming back, so the answers can be told.  None when
        the turn says it comes after ("then, once you're back, …") or comes back and reports itself."""
        home = self._home_visit()
        if home is None or AFTER_THE_REPORT.search(text):
            return None
        graph = self.task.graph
        after = graph.reachable(home) - {home}
        def reports(c: Any) -> bool:
            return isinstance(c, End | If) or (isinstance(c, Do) and c.action.name == "Say")

        if not after or not all(reports(graph.vertices[k]) for k in after):
            return None  # the task goes on somewhere after coming back: a new step goes at its end
        kept = {c.keep for c in graph.vertices.values() if isinstance(c, Do) and c.keep}
        reported = any((isinstance(c, Do) and "{" in str(c.action.args[0])) or
                       (isinstance(c, If) and c.condition.args[:1] and str(c.condition.args[0]) in kept)
                       for c in (graph.vertices[k] for k in after))  # "Someone is in office 13" / "Nobody …" too
        asks = any(isinstance(v.content, Do) and v.content.action.name in ("Ask", "LookFor") for v in program.vertices)
        own = any(isinstance(c, Do) and (c.action.args == ("home",) or (c.action.name == "Say" and
                                                                      "{" in str(c.action.args[0])))
                  for c in (v.content for v in program.vertices))
        return home if reported and asks and not own else None

    def _tell_too(self, program: Program) -> list[int]:
        """The report of questions added before coming back: said like the report already there for the
        same question ("Priya can make the 3 o'clock: {…}" → "Marco can make …"), unless a report of the
        whole group ("{which kit = yes}") already says them."""
        graph = self.task.graph
        added: list[int] = self._one_report_of_looks(program)
        says = [(k, str(c.action.args[0])) for k, c in graph.vertices.items() if isinstance(c, Do) and
                c.action.name == "Say" and "{" in str(c.action.args[0])]
        kept = {c.keep: c for c in graph.vertices.values() if isinstance(c, Do) and c.keep}
        for v in program.vertices:
            c = v.content
            if not (isinstance(c, Do) and c.keep and c.action.name in ("Ask", "LookFor")):
                continue
            group = c.keep.split("/")[0]
            if any("{" + c.keep + "}" in words for _, words in says):
                continue  # told already ("Office 13: {…}; office 14: {…}")
            if any(re.search(r"\{(?:which|count|each) " + re.escape(group) + r"\b", words) for _, words in says):
                continue  # "{which kit = yes}" tells every kept "kit/…" answer, this one too
            like = next(((key, words) for _, words in says for key, other in kept.items()
                         if key != c.keep and "{" + key + "}" in words and other.action.name == c.action.name and
                         other.action.args[1:] == c.action.args[1:]), None)
            if like is not None:
                words = like[1].replace("{" + like[0] + "}", "{" + c.keep + "}")
                old_who, new_who = like[0].split("/", 1)[-1], c.keep.split("/", 1)[-1]
                words = re.sub(rf"\b{re.escape(old_who)}\b", new_who, words)
            else:
                who = c.keep.split("/", 1)[-1]
                words = f"{who}: {{{c.keep}}}"
            added += self.task.graph.splice_at_end(self.task.end, Fragment.single(
                Do(action=Call(name="Say", args=(words,)), then=1), 1)).values()
        return added

    def _read_with_earlier(self, text: str) -> Reply | None:
        """A turn that reads only with the errand turns before it ("look for the ladder in store cupboard 1" …
        "when you find it take a photo"): the errand read again as one, with this turn, and the task made
        that reading.  Only while the earlier turns alone still read as the task as it is (nothing edited
        since), so nothing taught is lost; said back from the change."""
        if not self.errand_words or self.task.size > 60 or self.task.first_hole() is not None:
            return None
        earlier = " ".join(w.strip() if re.search(r"[.!?]$", w.strip()) else w.strip() + "." for w in self.errand_words)
        was = read_turn(earlier, self.world, background=self.background)[0]
        if was.program is None or print_program(renumber(was.program)) != print_program(renumber(self.task.program())):
            return None
        now = read_turn(f"{earlier} {text}", self.world, background=self.background)[0]
        if now.program is None or now.status != "complete":
            return None
        before = self.task.copy()
        self.task = Task()
        end = next(v.id for v in now.program.vertices if isinstance(v.content, End))
        ids = self.task.graph.splice_at_end(self.task.end, Fragment.of(now.program, end))  # its end: the open end
        self.task.adopt(now, ids, self.turns, f"{earlier} {text}")
        self.errand_words = [*self.errand_words, text]
        self._commit(f"read “{text}” with the turns before it", before)
        return Reply(self._next_question(said_changes(diff(Plan.of(before, self._words_kept),
                                                           Plan.of(self.task, self._words_kept)))))

    def _one_report_of_looks(self, program: Program) -> list[int]:
        """ "is anyone in office 13?" then "and office 14 while you're at it": the answer told both ways
        ("Someone is in office 13" / "Nobody …") becomes one report of every room looked in ("Office 13:
        {…}; office 14: {…}").  Nothing changes when the report is of something else."""
        graph = self.task.graph
        home = self._home_visit()
        first = graph.vertices.get(home) if home is not None else None
        branch = graph.vertices.get(first.then) if isinstance(first, Do) else None
        new = [c for c in (v.content for v in program.vertices) if isinstance(c, Do) and c.action.name == "LookFor"
               and c.keep]
        if not (isinstance(first, Do) and isinstance(branch, If) and new):
            return []
        looks = {c.keep: c for c in graph.vertices.values() if isinstance(c, Do) and c.action.name == "LookFor"
                 and c.keep}
        key = str(branch.condition.args[0]) if branch.condition.args else ""
        if key not in looks or looks[key].action.args != new[0].action.args:
            return []
        self.task.forget(graph.delete(first.then, self.task.end))
        told = [k for k in looks if k.split("/")[0] == key.split("/")[0]]
        words = "; ".join(f"{k.split('/', 1)[-1]}: {{{k}}}" for k in told)
        return list(graph.splice_at_end(self.task.end, Fragment.single(
            Do(action=Call(name="Say", args=(words[:1].upper() + words[1:],)), then=1), 1)).values())

    def _so_far(self) -> Program | None:
        """The task taught so far, for the errand reader's context; None while empty or not yet whole, and
        in a world with nobody to ask (the errand reader reads nothing there, so the task is not built)."""
        if self.task.empty or not getattr(self.world, "people", None):
            return None
        try:
            return self.task.program()
        except ValueError:
            return None

    def _errand_answer(self, errand: str, answer: str) -> Reply | None:
        """The answer to an errand's question, read with the errand: "Hannah. ask her …", then "… , Hannah";
        None when neither reads whole (the answer is then a turn of its own)."""
        if CHAT_WORDS.match(answer):  # "what's the plan", "undo", "go": the chat's own words, never an answer
            return None
        tries = [f"{answer.strip().rstrip('.')}. {errand}", f"{errand.rstrip('.?! ')}, {answer.strip()}"]
        if re.search(r"\bif\b[^,.]*$", errand, re.IGNORECASE):  # "… and if he is" / "tell him Priya wants a word"
            tries.reverse()
        every = re.fullmatch(r"\W*(?:all|all of them|every one|each|each one|everywhere|all \w+)"
                             r"(?: actually| please)?\W*", answer, re.IGNORECASE)
        if every:  # "the meeting room?" "all of them": every one of that kind
            kinds = r"meeting room|office|lab|store cupboard|corridor|printer|whiteboard|plant"
            tries.insert(0, re.sub(rf"\bthe ({kinds})\b", r"every \1", errand, count=1, flags=re.IGNORECASE))
        for words in tries:
            translation, _ = read_turn(words, self.world, whole_task=False, context=self._so_far(),
                                       background=self.background)
            if translation.errand and translation.partial is not None:
                return self._instruction(words, translation)
        return None

    def _last_person(self) -> str | None:
        """The person the newest Ask step asks (by name), if any."""
        graph = self.task.graph
        person = getattr(self.world, "person", None)
        for vertex in sorted(graph.vertices, reverse=True):
            for call in _calls(graph.vertices[vertex]):
                if call.name == "Ask" and call.args and isinstance(call.args[0], str) and call.args[0]:
                    return call.args[0]
                if call.name == "Navigate" and person is not None:  # "go to Jun", then "ask him …"
                    named = [w for w in re.findall(r"[A-Z][a-z]+", self.task.origin.get(vertex, ""))
                             if person(w) is not None]
                    return str(person(named[-1]).name) if named else None
        return None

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

    # -- acting --------------------------------------------------------------------------------
    def _act(self, reading: Reading, text: str, translation: Translation) -> Reply:
        act = reading.act
        if act in DESTRUCTIVE and reading.score < SURE and act not in ("correct",) and reading.edit is None:
            return self._ask_which_act(reading, text, translation)
        if act in ("run", "finish", "save", "use_task", "query_task", "repeat") and reading.score < 0.35 and \
                not reading.name and not reading.count:
            return self._ask_which_act(reading, text, translation)
        handlers: dict[str, Callable[[], Reply]] = {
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
            "forget_task": lambda: self._forget(reading.name),
            "use_task": lambda: self._use(reading.name, text),
            "query_task": lambda: self._query(reading.name or clean_name(strip(text))),
            "repeat": lambda: self._repeat(reading.count or 1),
            "help": lambda: Reply(self._known_here(text) or self._abilities()),
            "yes": lambda: self._remind("Yes to what?" if self.task.empty else "OK.") if YES_NO.match(strip(text))
            else self._not_instruction(text, translation),
            "no": lambda: self._remind("OK, nothing changed.") if YES_NO.match(strip(text))
            else self._not_instruction(text, translation),
            "smalltalk": lambda: self._smalltalk(text),
            "not_instruction": lambda: self._not_instruction(text, translation),
        }
        handler = handlers.get(act)
        if handler is None:
            return self._not_instruction(text, translation)
        return handler()

    def _ask_which_act(self, reading: Reading, text: str, translation: Translation) -> Reply:
        """The classifier leans to a change but is not sure: offer the readings, change nothing."""
        first = reading.act
        second, _ = reading.runner_up()
        offered = [self._option_for(first, text, translation)]
        if second and second != first:
            offered.append(self._option_for(second, text, translation))
        options = [o for o in offered if o is not None]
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
            steps = _summary_of(translation)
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
        if pending.on_text is not None:
            if re.fullmatch(r"(?:no+|nope|nah|never ?mind|cancel|forget it|nothing|don't)\W*", bare):
                return self._remind("OK, nothing changed.")
            return pending.on_text(text)
        refusing = re.match(r"^(?:no+|nope|nah|neither|none|none of them|never ?mind|cancel|forget it|leave it|"
                            r"nothing|don't|no thanks)\b", bare) and \
            not any(o.number is not None and str(o.number) in words for o in pending.options)
        rest = set(words_of(re.sub(r"^\W*(?:no+|nope|nah|neither|none|never ?mind|cancel|don't)\W*", "", bare)))
        if refusing and not any(rest & (o.keywords - {"change", "add", "new", "step"}) for o in pending.options):
            return self._remind("OK, nothing changed.")  # "nah, leave it": none of what was offered
        if pending.on_yes is not None and re.match(r"^(?:y|yes|yeah|yep|yup|sure|ok|okay|correct|right|"
                                                   r"please do|do it|go ahead|that's right|exactly|absolutely|"
                                                   r"of course|definitely|affirmative|mhm|uh huh)\b", bare):
            return pending.on_yes()
        ref = read_reference(bare)
        numbered = [o for o in pending.options if o.number is not None]
        ordinal = next((ORDINALS[w] for w in words_of(bare) if w in ORDINALS), None)
        if ordinal is not None and not re.search(r"\bstep\b", bare) and not ref.words:
            index = ordinal - 1 if ordinal > 0 else ordinal  # "the second one", "the last one": of those offered
            if -len(pending.options) <= index < len(pending.options):
                return pending.options[index].act()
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
        if built is None and translation.status == "needs_clarification" and translation.holes:
            # an errand the builder could not read whole: its question (or its "I can't"), and nothing added;
            # the answer is read with the errand's words ("Hannah" for "who is 'her'?")
            question = translation.holes[0].question
            if translation.holes[0].parameter == "change":  # "sorry, not Ben": a correction of earlier steps
                changed = self._errand_change(text)
                if changed is not None:
                    return changed
            whole = self._read_with_earlier(text) if translation.errand else None
            if whole is not None:  # "when you find it, take a photo": read with the turns it belongs to
                return whole
            if translation.holes[0].kind == "unknown_verb":  # "take the keys to reception": a later "them"
                self.background = [*self.background[-4:], text.strip()]
            if translation.holes[0].parameter == "rest" and translation.rest is not None:
                rest = _rest_as_turn(translation)  # "I can't bring you a coffee … I can do the rest. Shall I?"
                self.pending = Pending(question, [], on_yes=lambda: self._instruction(text, rest))
            elif translation.holes[0].kind != "unknown_verb":
                self.pending = Pending(question, [], on_text=lambda answer: self._errand_answer(text, answer))
            return self._remind(question)
        if built is None or translation.status == "not_understood":
            return self._not_instruction(text, translation)
        if not self.task.open_end_reachable() and not self.task.empty:
            return Reply(f"The task never goes past step {self.task.size} (it ends or loops there), so I can't "
                         "add after it. Say where, for example: insert … before step 2.")
        ends_last = self.task.empty or self.task.ends_last()  # then the new steps read last: number them so
        before = self.task.copy()
        fragment, program = built
        home = self._home_visit() if translation.errand and ON_THE_WAY.search(text) else None
        told = False
        if home is None and translation.errand:
            home = self._before_the_report(program, text)
            told = home is not None
        if home is not None:  # "… and check the kitchen on the way": before coming back, not after
            ids = self.task.graph.insert_before(home, fragment)
        else:
            ids = self.task.graph.splice_at_end(self.task.end, fragment)
        told_ids = self._tell_too(program) if told else []  # "and ask Marco too": his answer is told as well
        self.task.adopt(translation, ids, self.turns, text)
        self.errand_words = [*self.errand_words[-19:], text]  # the turns a later one may be read with
        self._resolve_gotos(translation, ids, before)
        cannot = self._drop_unable(set(ids.values()))
        if cannot and getattr(self.world, "people", None):  # "bring me a coffee": what a later "one" is
            self.background = [*self.background[-4:], text.strip()]
        added = [ids[v.id] for v in program.vertices if v.id in ids and ids[v.id] in self.task.graph.vertices]
        added += [k for k in told_ids if k in self.task.graph.vertices]
        if not added:
            self.task = before
            return self._remind(cannot.strip() or "That is not an instruction I can follow, so I changed nothing.")
        self.task.last = Taught(_words_for_rereading(text), added, ids.get(fragment.entry, self.task.end))
        self.task.finished = False
        self.pending = None
        local = ends_last and not cannot and not translation.gotos and before.open_end_reachable()
        left_out = [note for note in translation.assumptions if note.startswith("I didn't understand")]
        if left_out:  # words the reader left out are said, never dropped in silence
            cannot += " " + " ".join(left_out) + " If it matters, say that part another way."
        return self._said_added(added, before, said_prefix, cannot=cannot,
                                entry=ids.get(fragment.entry) if local else None)

    def _drop_unable(self, vertices: set[int]) -> str:
        """A verb the robot cannot do is said so ("I can't open doors"), not kept as a placeholder step."""
        verbs = []
        said = []
        for h in [h for h in self.task.holes if h.vertex in vertices and h.kind == "unknown_verb"]:
            if h.vertex in self.task.graph.vertices and isinstance(self.task.graph.vertices[h.vertex], Do | DoUntil):
                verbs.append(h.parameter or "do that")
                said.append(h.question)
                self.task.forget(self.task.graph.delete(h.vertex, self.task.end))
        if not verbs:
            return ""
        if len(said) == 1:  # the builder's own words, so the chat and `igl translate` say the same
            return f" {said[0]}"
        return f" I can't {' or '.join(dict.fromkeys(verbs))}. {ABILITIES}"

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
                if goal == vertex:  # "say hello" — "then go back to step 2": step 2 would be this very jump
                    goal = None
                if goal is None:
                    had = len(numbers)
                    question = (f"There is no step {target}: before this step the task had "
                                f"{had} step{'s' if had != 1 else ''}. Which step should I go back to?")
                    self.task.holes.append(Open(vertex, "bad_step", question, "step", "step"))
                    continue
            if goal is not None:
                self.task.graph.vertices[vertex] = GoTo(target=goal)
        self.task.forget(self.task.graph.collect(keep=self.task.end))  # what only the old targets led to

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
        """Steps of the task as a fragment to copy; they must leave to one place (a row of steps, an if)."""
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
            return self._remind("There is nothing to undo." if self.turns <= UNDO_DEPTH
                                else f"There is nothing more to undo: I keep the last {UNDO_DEPTH} changes.")
        change = self.history.pop()
        before = Plan.of(self.task)
        self.task = change.before
        note = change.restore() if change.restore is not None else ""
        self.pending = None
        made = diff(before, Plan.of(self.task))
        # said from what the plan now shows; a change outside the steps (a saved task, a name) as it was said
        task_level = change.said.lower().startswith(("started", "saved", "forgot", "renamed"))  # said as it was
        said = undone(made) if made and not task_level else _lower(change.said).rstrip(".")
        return Reply(self._next_question(f"Undone: {said}.{note}"))

    def _restart(self, text: str) -> Reply:
        new = bool(re.search(r"\b(?:new|different|another|next|other|fresh|second)\b", text.lower()))
        unsaved = not self.task.empty
        self._push("started over" if not new else "started a new task")
        self.task = Task()
        self.errand_words = []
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
        for d in report.warnings:
            if d.code != "loop.never_ends" or d.message in self.task.confirmed:
                continue
            n = d.vertex  # the program's ids are the read-back's numbers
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
                    notes.append(f"at step {numbers.get(v, '?')} I can't tell by myself, so I will ask you "
                                 f"\"{call.args[0]!s}\" then")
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
        if getattr(self.world, "people", None) and re.search(r"\b(?:is|are|was|has|have|been|'s|'re)\b", text):
            # "The 3 o'clock's been moved to the boardroom.": news an errand may pass on ("tell Priya")
            self.background = [*self.background[-4:], text.strip()]
            return self._remind("Noted: I'll keep that in mind for the errand (it isn't a step by itself).")
        return self._remind("That is not an instruction I can follow, so I changed nothing. " + ABILITIES)

    # -- the recording's view of the task ---------------------------------------------------------
    def translation(self) -> Any:
        """For the teaching view: an object with `.partial`, the task as a program."""
        return _Partial(self.partial_program())


__all__ = ["Reply", "Session"]

