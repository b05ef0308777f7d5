"""Corpus cases as data: programs with the check result and the runs they must give.

Each `corpus/programs/NAME.ig` has a sidecar `NAME.yaml` holding a
`ProgramCase`.  `compare_program_case` says precisely what differs, so a
failing case reads like a diff rather than a bare "assert False".
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError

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

    input: list[bool]
    ends: Literal["terminated", "waiting"]
    vertex: int
    actions: list[str] | None = Field(default=None, description="the actions done, in order, as printed")


class ProgramCase(_Strict):
    about: str
    program: str = Field(description="the .ig file, relative to this file")
    tags: list[str] = []
    check: ExpectedCheck = ExpectedCheck()
    traces: list[ExpectedTrace] = []


class CaseError(Exception):
    pass


def load_program_case(path: Path) -> ProgramCase:
    try:
        return ProgramCase.model_validate(yaml.safe_load(path.read_text(encoding="utf-8")))
    except yaml.YAMLError as err:
        raise CaseError(f"{path}: not YAML: {err}") from None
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
