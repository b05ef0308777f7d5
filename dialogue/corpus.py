"""Corpus cases as data: programs with the check result and the runs they must give.

Each `corpus/programs/NAME.ig` has a sidecar `NAME.yaml` holding a
`ProgramCase`.  `compare_program_case` says precisely what differs, so a
failing case reads like a diff rather than a bare "assert False".
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from interpreter.datafile import read_yaml
from interpreter.diagnostics import Diagnostic, IGLError
from interpreter.dynamics import Machine
from interpreter.printer import format_call
from interpreter.signature import turtlebot
from interpreter.statics import check
from interpreter.syntax import parse_source

CORPUS = Path(__file__).resolve().parent.parent / "corpus"


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class ExpectedDiagnostic(_Strict):
    code: str
    message: str = Field(description="a regular expression the message must match")
    line: int | None = None
    column: int | None = None
    vertex: int | None = None


class ExpectedCheck(_Strict):
    errors: list[ExpectedDiagnostic] = []
    warnings: list[ExpectedDiagnostic] = []


class ExpectedTrace(_Strict):
    """A run of the abstract machine (`igl trace`) on the given inputs."""

    input: list[bool | str] = Field(description="condition readings, and the results kept by `do a -> K`, in order")
    ends: Literal["terminated", "waiting"]
    vertex: int
    actions: list[str] | None = Field(default=None, description="the actions done, in order, as printed")


class Near(_Strict):
    """Where the robot must end: within `within` metres of a landmark (its nearest point) or a point."""

    landmark: str | None = None
    point: tuple[float, float] | None = None
    within: float = Field(default=0.5, gt=0)

    @model_validator(mode="after")
    def _one(self) -> Near:
        if (self.landmark is None) == (self.point is None):
            raise ValueError("give a landmark or a point, not both and not neither")
        return self


MAX_CASE_TIME = 3600.0
"""The most simulated seconds a case's run may take: an hour; the longest case needs 1,500."""
Seconds = Annotated[float, Field(ge=0, le=MAX_CASE_TIME, allow_inf_nan=False)]


class ExpectedRun(_Strict):
    """How a run in the simulator must end."""

    world: str = "office"
    status: Literal["terminated", "budget", "action_failed", "interrupted"] = "terminated"
    vertex: int | None = None
    said: list[str] | None = None
    photos: int | None = None
    near: Near | None = None
    tells: list[tuple[Seconds, Annotated[str, Field(min_length=1)]]] = Field(
        default_factory=list, description="(simulated seconds, words) for Told")
    answers: list[bool | str] = Field(default_factory=list,
                                      description="the teacher's answers, in order: Asked questions (yes/no), "
                                                  "and what a person had no answer for (one of its choices)")
    kept: dict[str, str] | None = Field(default=None, description="what the run remembered, key by key")
    asked: list[str] | None = Field(default=None, description="each question and its answer, as the report says it")
    max_time: float = Field(default=300.0, gt=0, le=MAX_CASE_TIME, allow_inf_nan=False,
                            description="simulated seconds the run may take (its time budget)")


class ProgramCase(_Strict):
    about: str
    program: str = Field(description="the .ig file, relative to this file")
    tags: list[str] = []
    check: ExpectedCheck = ExpectedCheck()
    traces: list[ExpectedTrace] = []
    run: ExpectedRun | None = None


class ExpectedReply(_Strict):
    turn: int = Field(ge=1, description="the teacher's turn it answers, counted from 1")
    match: str = Field(description="a regular expression the reply must match (re.search)")


class DialogueCase(_Strict):
    """A teaching conversation and what must come out of it."""

    name: str
    tags: list[str] = Field(min_length=1)
    world: str = "office"
    turns: list[str] = Field(min_length=1, description="the teacher's turns; '@T words' is said T s into the next run")
    replies: list[ExpectedReply] = []
    program: str | None = Field(default=None, description="the final program, its ids the read-back's step numbers "
                                "(the end after the last step); null: none is complete")
    tasks: list[str] | None = Field(default=None, description="names of the saved tasks after the dialogue")
    run: ExpectedRun | None = Field(default=None, description="the outcome of the last run (a turn 'go')")

    @model_validator(mode="after")
    def _sound(self) -> DialogueCase:
        for r in self.replies:
            if r.turn > len(self.turns):
                raise ValueError(f"replies: turn {r.turn} is past the last turn ({len(self.turns)})")
            try:
                re.compile(r.match)
            except re.error as err:
                raise ValueError(f"replies: /{r.match}/ is not a regular expression: {err}") from None
        return self


class CaseError(Exception):
    pass


def load_program_case(path: Path) -> ProgramCase:
    data = read_yaml(path, CaseError, "case")
    try:
        return ProgramCase.model_validate(data)
    except ValidationError as err:
        problems = "; ".join(f"{'.'.join(str(p) for p in e['loc']) or 'top level'}: {e['msg']}"
                             for e in err.errors())
        raise CaseError(f"{path}: {problems}") from None


def program_cases(root: Path = CORPUS / "programs") -> list[Path]:
    return sorted(root.glob("*.yaml"))


def _matches(expected: ExpectedDiagnostic, actual: Diagnostic) -> bool:
    pos = actual.position
    return (expected.code == actual.code and re.search(expected.message, actual.message) is not None
            and (expected.line is None or (pos is not None and pos.line == expected.line))
            and (expected.column is None or (pos is not None and pos.column == expected.column))
            and (expected.vertex is None or expected.vertex == actual.vertex))


def _show(d: Diagnostic) -> str:
    where = f"{d.position.line}:{d.position.column}" if d.position else "?"
    return f"{d.code} at {where} (vertex {d.vertex}): {d.message}"


def _compare_diagnostics(kind: str, expected: list[ExpectedDiagnostic], actual: list[Diagnostic]) -> list[str]:
    out = []
    if len(expected) != len(actual) or not all(_matches(e, a) for e, a in zip(expected, actual, strict=False)):
        out.append(f"{kind} differ:")
        out += [f"  - expected {e.code} at {e.line}:{e.column}: /{e.message}/" for e in expected]
        out += [f"  + actual   {_show(a)}" for a in actual]
    return out


def compare_program_case(path: Path) -> list[str]:
    """Every difference between the case's expectations and what the program does; [] when it passes."""
    case = load_program_case(path)
    source = path.parent / case.program
    text = source.read_text(encoding="utf-8")
    try:
        parsed = parse_source(text, str(source))
    except IGLError as err:
        return _compare_diagnostics("errors", case.check.errors, err.diagnostics)
    result = check(parsed.program, turtlebot(), parsed.source_map)
    out = _compare_diagnostics("errors", case.check.errors, result.errors)
    out += _compare_diagnostics("warnings", case.check.warnings, result.warnings)
    if not result.ok:
        return out
    machine = Machine(parsed.program)
    for trace in case.traces:
        final, _ = machine.final(machine.initial(trace.input), max_steps=100_000)
        ends = "terminated" if machine.terminated(final) else "waiting" if machine.waiting(final) else "running"
        bits = "".join("1" if b else "0" for b in trace.input)
        if (ends, final.vertex) != (trace.ends, trace.vertex):
            out.append(f"trace --input {bits}: expected {trace.ends} at vertex {trace.vertex}, "
                       f"got {ends} at vertex {final.vertex}")
        if trace.actions is not None:
            actions = [format_call(a) for a in reversed(final.done())]
            if actions != trace.actions:
                out.append(f"trace --input {bits}: actions differ:\n  - expected {trace.actions}\n"
                           f"  + actual   {actions}")
    return out


# -- utterances: the labelled evaluation set of the English → graph translator ------------------
#
# `corpus/utterances/*.yaml` hold what a person says and what the translator must make of it.  The
# expected programs follow these conventions exactly (each one fixes a single right answer):
#
#  * Units: metres, radians and seconds, rounded to 4 decimals; 1 ft = 0.3048 m, 1 in = 0.0254 m,
#    1 yd = 0.9144 m, 1 minute = 60 s.
#  * Forward / back d: Move(d, 0, 0, 0.5, 0.5), d < 0 to back up; sideways: Move(0, d, 0, ...), left +;
#    turns: Move(0, 0, θ, ...), left +; "turn left/right" alone ±1.5708, "turn around" 3.1416,
#    "spin" / "do a 360" 6.2832 (negative to the right).  "slowly": v = w = 0.2; "quickly": 0.7, 3.
#  * Compass: Face(θ), east 0, north 1.5708, west 3.1416, south -1.5708, diagonals between; "turn
#    east" is Face(0); "go east d" is Face then Move(d); "a picture facing north" is Face then Photo().
#  * Photo(): take / send / snap a picture, photo or image; "and send it to me" is the same photo.
#  * Navigate(x): go to / through, return to, come back to, approach, head to x.
#  * DoUntil: forward until C is `do Move(1, 0, 0, 0.5, 0.5) until C`; turning until C steps
#    ±0.2618 (no side given: +); "every d look for x" is `do Move(d, 0, 0, 0.5, 0.5) until Visible(x)`.
#  * Conditions: see / spot / find / notice x → Visible(x); what no sensor can check → Asked("is the
#    door open?"); reach / get to / arrive at / are at / next to x → Stop(0.5, x); within / N shy of /
#    N away from x → Stop(N, x); the wall, an obstacle, something, can't move → Obstacle(0.5) (so
#    "reach the wall" is Obstacle(0.5): the wall is never a landmark); "I say stop" → Told("stop").
#  * If C then A otherwise B; with no otherwise the else edge goes to the next step (or the end);
#    "if not C" / "unless C" / "if the door isn't open" put A on the else edge.  A new sentence, "after
#    that" or "either way" after an if starts the next step.  "while C, A" is `if C then A else next`
#    with A going back to the if; "while not C, A" puts A on the else edge.
#  * Repeats are unrolled copies: "repeat that / do that N times" is N copies in all, "N more times"
#    is N + 1, "again" / "once more" is 2; "that" is everything said before it in the utterance.
#  * "go back to step K" is a `goto` vertex to the K-th step said; "start over" and "try again" go to
#    step 1.  (Only cases whose steps before K are single vertices use "step K".)
#  * stop / that's it / that's all / done / you're done: the task ends there.  Said last, it is the
#    task's own end; said inside a branch, it is an `end` vertex of its own.
#  * Say(x) keeps the person's words (without quotation marks); landmark names are the noun phrase
#    without determiner or possessive, in lower case ("landmark one" → "landmark[1]"); with a world,
#    its canonical name (office: "the box" → "crate", "the spade" → "shovel").
#  * A whole utterance is a whole task: the last step goes to `end`.  Vertices are numbered by
#    interpreter.printer.renumber (depth-first from the start, then-edge before else-edge).
#  * A self-correction ("two meters, no, one meter", "or actually", "I mean", "make that") replaces
#    what it corrects; fillers, politeness, transcript markers and stutters are not words of the task.

UTTERANCE_CATEGORIES = (
    "move", "turn", "compass", "photo", "navigate", "say", "wait", "until", "if", "while", "every", "repeat",
    "goto", "end", "sequence", "pronoun", "selfcorrection", "noise", "numbers", "holes", "not_instruction",
    # issue 10: teaching speech
    "loop_body", "sensing", "idiom", "count", "inner_correction", "coverage", "aimed_photo", "find", "teaching",
)


class UtteranceCase(_Strict):
    """One utterance and what the translator must make of it.

    A `complete` case holds the expected program in canonical text (renumbered 1..n and printed by
    `interpreter.printer.print_program`); a `needs_clarification` case holds regular expressions that
    the translator's questions must match (`re.search`), one pattern for each question, in order; a
    `not_understood` case holds neither.
    """

    text: str = Field(min_length=1, description="what the person said, transcript markers and all")
    category: str = Field(description=f"one of: {', '.join(UTTERANCE_CATEGORIES)}")
    world: str | None = Field(default=None, description="'office' when landmark names resolve against that "
                              "world; None when a landmark is the noun phrase itself")
    status: Literal["complete", "needs_clarification", "not_understood"]
    program: str | None = Field(description="the expected program in canonical text; only for complete cases")
    questions: list[str] = Field(default=[], description="regular expressions the questions must match, in order")
    note: str = ""

    @field_validator("category")
    @classmethod
    def _known_category(cls, category: str) -> str:
        if category not in UTTERANCE_CATEGORIES:
            raise ValueError(f"unknown category {category!r}; known: {', '.join(UTTERANCE_CATEGORIES)}")
        return category

    @field_validator("questions")
    @classmethod
    def _regular_expressions(cls, questions: list[str]) -> list[str]:
        for i, pattern in enumerate(questions):
            try:
                re.compile(pattern)
            except re.error as err:
                raise ValueError(f"question {i} is not a regular expression: {err}") from None
        return questions

    @model_validator(mode="after")
    def _fits_status(self) -> UtteranceCase:
        if self.status == "complete" and self.program is None:
            raise ValueError("a complete case needs the expected program")
        if self.status != "complete" and self.program is not None:
            raise ValueError(f"a {self.status} case has no program (program: null)")
        if self.status == "needs_clarification" and not self.questions:
            raise ValueError("a needs_clarification case needs at least one question pattern")
        if self.status != "needs_clarification" and self.questions:
            raise ValueError(f"a {self.status} case asks no questions (questions: [])")
        return self


class UtteranceSet(_Strict):
    """A file of `corpus/utterances/*.yaml`."""

    cases: list[UtteranceCase]


def _field(loc: tuple[int | str, ...]) -> str:
    """`case 3 (program)` rather than pydantic's `cases.3.program`."""
    if len(loc) >= 2 and loc[0] == "cases" and isinstance(loc[1], int):
        rest = ".".join(str(p) for p in loc[2:])
        return f"case {loc[1]}" + (f" ({rest})" if rest else "")
    return ".".join(str(p) for p in loc) or "top level"


def load_utterances(path: Path) -> list[UtteranceCase]:
    """The cases of one utterance file; CaseError names the file, the case (0-based) and the field."""
    data = read_yaml(path, CaseError, "utterance file")
    try:
        return UtteranceSet.model_validate(data).cases
    except ValidationError as err:
        problems = "; ".join(f"{_field(e['loc'])}: {e['msg'].removeprefix('Value error, ')}" for e in err.errors())
        raise CaseError(f"{path}: {problems}") from None


def utterance_files(root: Path = CORPUS / "utterances") -> list[Path]:
    return sorted(root.glob("*.yaml"))


def compare_utterance_case(case: UtteranceCase) -> list[str]:
    """Every difference between what the translator makes of `case.text` and what the case expects."""
    from graphbuilder.translate import translate
    from sim.world import load_world

    world = load_world(case.world) if case.world else None
    result = translate(case.text, world)
    out: list[str] = []
    if result.status != case.status:
        out.append(f"status: expected {case.status}, got {result.status}")
    if case.program is not None and result.text != case.program:
        out.append("program differs:\n  - expected " + case.program.replace("\n", "\n              ")
                   + "\n  + actual   " + (result.text or "None").replace("\n", "\n              "))
    questions = result.questions
    for i, pattern in enumerate(case.questions):
        if i >= len(questions) or re.search(pattern, questions[i]) is None:
            out.append(f"question {i + 1}: expected /{pattern}/, got {questions[i] if i < len(questions) else None!r}")
    return out


def load_dialogue(path: Path) -> DialogueCase:
    data = read_yaml(path, CaseError, "dialogue")
    try:
        return DialogueCase.model_validate(data)
    except ValidationError as err:
        problems = "; ".join(f"{_field(e['loc'])}: {e['msg'].removeprefix('Value error, ')}" for e in err.errors())
        raise CaseError(f"{path}: {problems}") from None


def dialogue_files(root: Path = CORPUS / "dialogues") -> list[Path]:
    return sorted(root.glob("*.yaml"))
