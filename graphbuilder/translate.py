"""`translate`: an utterance, read as a whole task, into a program or the questions to ask.

The result says one of three things: the task is complete (here is the
program), it needs clarification (here is the partial graph and what is
missing, most important first), or the words are not an instruction at all
("okay", "um there was cones"), which is an honest answer, not a made-up
program.
"""

from __future__ import annotations

import re
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict

from interpreter.ast import Program
from interpreter.printer import print_program
from interpreter.signature import turtlebot
from interpreter.statics import check

from .assemble import PRIORITY, Assembly, Hole, assemble
from .coverage import Coverage, cover, respelled
from .errands import ErrandReading, is_background, read_errand, summary
from .frames import read_doc
from .pipeline import load_pipeline

Status = Literal["complete", "needs_clarification", "not_understood"]
# terminal control sequences (CSI "ESC [ … final", OSC "ESC ] … BEL/ST", and two-character escapes)
TERMINAL_ESCAPE = re.compile(r"\x1b\[[0-?]*[ -/]*[@-~]|\x1b\][^\x07\x1b]*(?:\x07|\x1b\\)?|\x1b[@-Z\\-_]|[\x80-\x9f]")
MAX_CHARS = 2000  # a paste longer than this is not one spoken instruction


class Translation(BaseModel):
    model_config = ConfigDict(frozen=True, arbitrary_types_allowed=True)

    status: Status
    program: Program | None  # the complete program, or None
    partial: Program | None  # what was understood, holes and all
    holes: tuple[Hole, ...] = ()
    assumptions: tuple[str, ...] = ()
    normalised: str = ""  # the words after normalisation, for debugging and the chat
    sources: dict[int, str] = {}  # vertex id -> the normalised words of the clause it came from
    gotos: dict[int, int | str | None] = {}  # goto vertex -> the step it was told to go to ("start", a number)
    rest: Program | None = None  # an errand's part it can do, offered when another part is refused
    errand: bool = False  # read by the errand reader (graphbuilder.errands): asking, looking, reporting back
    unread: tuple[str, ...] = ()  # the phrases no step, filler or vocabulary accounts for (graphbuilder.coverage)

    @property
    def questions(self) -> list[str]:
        return [h.question for h in self.holes]

    @property
    def text(self) -> str | None:
        return print_program(self.program) if self.program is not None else None

    def to_json(self) -> dict[str, Any]:
        return {"status": self.status, "program": self.text, "questions": self.questions,
                "assumptions": list(self.assumptions)}


def parse_utterance(text: str, world: Any = None, *, acts: bool = False) -> Any:
    """The Doc of `text`; with `acts`, its `doc.cats` score each dialogue act (the chat's turns)."""
    nlp = load_pipeline()
    nlp.get_pipe("igl_normalise").use_world(world)  # type: ignore[attr-defined]
    nlp.get_pipe("igl_landmarks").use_world(world)  # type: ignore[attr-defined]
    doc = nlp(text, disable=[] if acts else ["igl_dialogue_act"])
    if acts:
        from .acts import act_scores

        doc.cats = act_scores(doc)
    return doc


def translate(text: str, world: Any = None, *, whole_task: bool = True) -> Translation:
    """Read `text` in `world` (a sim.world.World, or None to take landmark names as said).

    `whole_task=False` reads it as one turn of a dialogue: the holes then include what to do
    when an if's condition fails and what comes next.
    """
    return read_turn(text, world, whole_task=whole_task)[0]


def read_turn(text: str, world: Any = None, *, whole_task: bool = True, acts: bool = False,
              context: Program | None = None, background: list[str] | None = None,
              ) -> tuple[Translation, dict[str, float]]:
    """`translate`, and with `acts` the dialogue-act scores of the same words, from one pass of the pipeline."""
    text = TERMINAL_ESCAPE.sub(" ", text)  # "\x1b[31m" is a colour, not "31 m": the whole sequence goes
    cleaned = "".join(ch if ch.isprintable() or ch in "\n\t" else " " for ch in text)
    if len(cleaned) > MAX_CHARS:
        return Translation(status="not_understood", program=None, partial=None,
                           assumptions=(f"that is {len(cleaned)} characters: too long for one instruction; "
                                        "say it a step or a few at a time",)), {}
    if "P(" in cleaned and "V(" in cleaned:
        return Translation(status="not_understood", program=None, partial=None,
                           assumptions=("that looks like a program, not an instruction: "
                                        "`igl check` and `igl run` take programs",)), {}
    errand = read_errand(cleaned, world, context, background or [])
    if errand is not None:  # asking people, looking in rooms, reporting back: read as a whole errand
        cats = parse_utterance(cleaned, world, acts=True).cats if acts else {}
        return _errand_translation(errand, cleaned, whole_task, context is not None), cats
    person = _person_spoken_to(cleaned, world)
    if person is not None:  # the errand reader could not read it: asking Ben is never "say 'Ben …'" aloud
        cats = parse_utterance(cleaned, world, acts=True).cats if acts else {}
        question = (f"I'm not sure what to ask or tell {person} in “{cleaned.strip()[:120]}”. Could you say it "
                    f"another way, with the question or the message in full (for example: ask {person} whether "
                    "they are free at 3)?")
        return Translation(status="needs_clarification", program=None, partial=None,
                           holes=(Hole(vertex=0, kind="unread", question=question, expects="instruction"),),
                           normalised=cleaned, errand=True), cats
    noted: list[str] = []
    said_first = re.match(r"^(?P<why>[^,.;!?]{3,80})[,;]\s+(?P<rest>\S.*)$", cleaned)
    if said_first and getattr(world, "people", None) and is_background(said_first.group("why"), world) and \
            not is_background(said_first.group("rest"), world) and \
            not re.search(r"\b(?:it|its|them|they|there|one|ones|each|every|both|either)\b", said_first.group("rest"),
                          re.IGNORECASE):  # "ur battery's looking low, go to the dock" (not "… a pic in every one")
        noted.append(f"I took “{said_first.group('why').strip()}” as background, not as something to do.")
        cleaned = said_first.group("rest")
    doc = parse_utterance(cleaned, world, acts=acts)
    cats = doc.cats
    reading = read_doc(doc, world)
    coverage = cover(doc, reading)
    assumptions: list[str] = []
    slips = respelled(doc, coverage, world)
    if slips:  # "go foward": read again with the word it is one slip from, and say so
        words = [slips.get(t.i, t.text) + t.whitespace_ for t in doc]
        again = parse_utterance("".join(words), world)
        reread = read_doc(again, world)
        if reread.steps:
            assumptions += [f"I read “{doc[i].text}” as “{word}”." for i, word in sorted(slips.items())]
            doc, reading, coverage = again, reread, cover(again, reread)
    normalised = doc.text
    unread = coverage.unread
    if all(step.kind == "repeat" for step in reading.steps):  # "twice twice twice": a count of nothing
        return Translation(status="not_understood", program=None, partial=None, normalised=normalised,
                           unread=unread), cats
    built = assemble(reading, world, whole_task)
    holes = _unread_holes(built, coverage)
    assumptions += noted + list(built.assumptions)
    asked = {h.parameter for h in holes}
    assumptions += [f"I didn't understand “{phrase}”, so I left it out." for phrase in unread if phrase not in asked]
    for d in check(built.program, turtlebot()).diagnostics:
        assumptions.append(d.message)
    if holes:
        return Translation(status="needs_clarification", program=None, partial=built.program,
                           holes=tuple(holes), assumptions=tuple(assumptions), normalised=normalised,
                           sources=built.sources, gotos=built.gotos, unread=unread), cats
    left = [p for p in unread if p not in asked] if getattr(world, "people", None) and whole_task else []
    if left:  # an errand's words left out ("the contractors want to see …"): asked about, never a program without them
        question = (f"I didn't follow “{left[0]}” in “{cleaned.strip()[:160]}”: what should I do with it? Say that "
                    "part another way, or say it without it.")
        return Translation(status="needs_clarification", program=None, partial=built.program,
                           holes=(Hole(vertex=0, kind="unread", question=question, expects="instruction"),),
                           assumptions=tuple(assumptions), normalised=normalised, sources=built.sources,
                           gotos=built.gotos, unread=unread), cats
    return Translation(status="complete", program=built.program, partial=built.program,
                       assumptions=tuple(assumptions), normalised=normalised, sources=built.sources,
                       gotos=built.gotos, unread=unread), cats


def _person_spoken_to(text: str, world: Any) -> str | None:
    """The person `text` asks or tells something ("ask Ben abt the mtg"), in a world with people; else None."""
    people = [p.name for p in getattr(world, "people", None) or ()]
    if not people:
        return None
    names = "|".join(re.escape(n) for n in sorted(people, key=len, reverse=True))
    m = re.search(rf"\b(?:ask|tell|remind|check with|let)\s+(?P<who>{names}|him|her|them)\b", text, re.IGNORECASE)
    if m is None:
        return None
    who = m.group("who")
    return next((n for n in people if n.lower() == who.lower()), who.lower())


def _errand_translation(errand: ErrandReading, text: str, whole_task: bool = True,
                        follows: bool = False) -> Translation:
    """An errand's reading as a translation: the program when every clause was read, else its questions (a
    refusal first: "I can't carry things …"), with no program, so nothing half-read is ever run."""
    assumptions = tuple(errand.assumptions)
    if errand.complete and errand.program is not None:
        problems = check(errand.program, turtlebot()).diagnostics
        if problems and not follows:  # the reader's own program fails its check: a misreading, so ask
            # (a chat turn that follows others is checked with them, where its keys are kept)
            question = (f"I read that as {summary(errand.steps)}, but that doesn't hold together "
                        f"({problems[0].message}). Could you say the errand another way?")
            return Translation(status="needs_clarification", program=None, partial=None,
                               holes=(Hole(vertex=0, kind="unread", question=question, expects="instruction"),),
                               assumptions=assumptions, normalised=text, errand=True)
        assumptions += tuple(d.message for d in problems)
        if not whole_task:  # one turn of a chat: its end is where the next turn goes on
            end = next(v.id for v in errand.program.vertices if v.content.kind == "end")
            next_step = Hole(vertex=end, kind="next_step", question="What should I do next?", expects="steps",
                             parameter="next")
            return Translation(status="needs_clarification", program=None, partial=errand.program,
                               holes=(next_step,), assumptions=assumptions, normalised=text, errand=True)
        return Translation(status="complete", program=errand.program, partial=errand.program,
                           assumptions=assumptions, normalised=text, errand=True)
    rest = errand.program if errand.refusals and not errand.questions and errand.program is not None else None
    offer = f" I can do the rest ({summary(errand.steps)}). Shall I?" if rest is not None else ""
    holes = [Hole(vertex=0, kind="unknown_verb", question=r + (offer if i == 0 else ""), expects="instruction",
                  parameter="rest" if rest is not None else None) for i, r in enumerate(errand.refusals)]
    holes += [Hole(vertex=0, kind="unread", question=q, expects="instruction",
                   parameter="change" if errand.changes_earlier else None) for q in errand.questions]
    return Translation(status="needs_clarification", program=None, partial=None, holes=tuple(holes),
                       assumptions=assumptions, normalised=text, errand=True, rest=rest)


def _unread_holes(built: Assembly, coverage: Coverage) -> list[Hole]:
    """The builder's holes, and a question for each unread phrase with a noun or a verb in it, on the step
    whose words hold it: "through the doorway" may change the step, so it is asked about, not dropped."""
    holes = list(built.holes)
    taken = {h.vertex for h in holes if h.kind == "unknown_verb"}  # that step is already "I can't …"
    for phrase in coverage.places:
        vertex = next((v for v, words in sorted(built.sources.items()) if f" {phrase} " in f" {words} "
                       and v not in taken), None)
        if vertex is None:
            continue
        clause = built.sources[vertex]
        holes.append(Hole(vertex=vertex, kind="unread", expects="instruction", parameter=phrase,
                          question=f"I don't know what “{phrase}” means in “{clause}”. Should I leave it out? "
                                   "(yes, or say that step another way)"))
        taken.add(vertex)
    return sorted(holes, key=lambda h: (PRIORITY[h.kind], h.vertex))
