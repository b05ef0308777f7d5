"""The abstract syntax of instruction graphs, as frozen pydantic models.

The shapes follow Benson & Aldrich's grammar one to one, so that a reader with
the paper finds each production here:

    P(v, vs)                  -> Program(vertices=(v, *vs)); the first is the start
    V(n, c)                   -> Vertex(id=n, content=c)
    do a then n               -> Do(action=a, then=n)
    do a -> K then n          -> Do(action=a, then=n, keep=K)     (beyond the paper: a's result kept as K)
    do a until cnd then n     -> DoUntil(action=a, until=cnd, then=n)
    if cnd then n else n'     -> If(condition=cnd, then=n, orelse=n')
    goto n                    -> GoTo(target=n)
    end                       -> End()

Source positions are deliberately *not* part of these models: two programs are
equal when they mean the same graph, however they were written.  The parser
returns positions separately (see `syntax.SourceMap`).
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from typing import Annotated, Literal, TypeAlias

from pydantic import BaseModel, ConfigDict, Field, field_validator

VertexId: TypeAlias = Annotated[
    int, Field(ge=0, lt=10**18, description="A vertex id n: a natural number of at most 18 digits.")]
Argument: TypeAlias = float | str | tuple[str, ...]
"""A number, a string, or a list of strings (an `Ask`'s choices: `["yes", "no"]`)."""
def key_problem(key: str) -> str | None:
    """Why `key` cannot be a memory key ("meeting/Priya", "kit/meeting room 2" can), or None.

    No braces, `=` or `*` (templates use them), no space at either end and not starting with a word of a
    template's (`{count x}` is a count, not the key "count x"), so that every key can be read back as
    `{key}`; `/` groups keys ("kit/…") for counting.
    """
    if not key or len(key) > 200:
        return "a key has 1 to 200 characters"
    if any(ch in key for ch in "{}=*"):
        return "a key has no braces, '=' or '*'"
    if key[0].isspace() or key[-1].isspace():
        return "a key does not start or end with a space"
    if key.split()[0] in ("count", "which", "each") and len(key.split()) > 1:
        return f"a key does not start with {key.split()[0]!r} and a space (that reads as a count)"
    if any("\ud800" <= ch <= "\udfff" for ch in key):
        return "a key is text a file can hold (no lone surrogate code points)"  # else it can't be saved or sent
    return None


class _Node(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")


class Call(_Node):
    """An action `a` or a condition `cnd`: a robot-specific name applied to arguments."""

    name: str = Field(pattern=r"^[A-Za-z_][A-Za-z0-9_]*$")
    args: tuple[Argument, ...] = ()


class Do(_Node):
    kind: Literal["do"] = "do"
    action: Call
    then: VertexId
    keep: str | None = Field(default=None, description="remember the action's result under this key (its answer, "
                                                        "what it saw)")

    @field_validator("keep")
    @classmethod
    def _a_key(cls, key: str | None) -> str | None:
        problem = key_problem(key) if key is not None else None
        if problem:
            raise ValueError(problem)
        return key

    def targets(self) -> tuple[int, ...]:
        return (self.then,)


class DoUntil(_Node):
    kind: Literal["do_until"] = "do_until"
    action: Call
    until: Call
    then: VertexId

    def targets(self) -> tuple[int, ...]:
        return (self.then,)


class If(_Node):
    kind: Literal["if"] = "if"
    condition: Call
    then: VertexId
    orelse: VertexId

    def targets(self) -> tuple[int, ...]:
        return (self.then, self.orelse)


class GoTo(_Node):
    kind: Literal["goto"] = "goto"
    target: VertexId

    def targets(self) -> tuple[int, ...]:
        return (self.target,)


class End(_Node):
    kind: Literal["end"] = "end"

    def targets(self) -> tuple[int, ...]:
        return ()


Content: TypeAlias = Annotated[Do | DoUntil | If | GoTo | End, Field(discriminator="kind")]


class Vertex(_Node):
    id: VertexId
    content: Content


class Program(_Node):
    """P(v, vs): the start vertex followed by the rest, kept as one tuple."""

    vertices: tuple[Vertex, ...] = Field(min_length=1)

    @property
    def start(self) -> Vertex:
        return self.vertices[0]

    def __iter__(self) -> Iterator[Vertex]:  # type: ignore[override]
        return iter(self.vertices)

    def __len__(self) -> int:
        return len(self.vertices)

    def to_json(self, *, indent: int | None = None) -> str:
        # No field but `keep` can be None: a program with nothing kept reads as it always has.
        return self.model_dump_json(indent=indent, exclude_none=True)

    @classmethod
    def from_json(cls, text: str | bytes) -> Program:
        return cls.model_validate_json(text)


def json_schema() -> str:
    """The JSON Schema of a program, for tools outside Python."""
    schema = Program.model_json_schema()
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema["title"] = "Instruction graph program"
    return json.dumps(schema, indent=2, sort_keys=True)


def calls(content: Do | DoUntil | If | GoTo | End) -> tuple[Call, ...]:
    """The action and condition calls a vertex's content holds, in source order."""
    if isinstance(content, Do):
        return (content.action,)
    if isinstance(content, DoUntil):
        return (content.action, content.until)
    if isinstance(content, If):
        return (content.condition,)
    return ()


def as_float(value: Argument) -> float:
    """A numeric argument as a float (a checked program's numbers are numbers; a list is not one)."""
    if isinstance(value, tuple):
        raise TypeError(f"a list of choices is not a number: {value!r}")
    return float(value)
