"""Robot signatures: the typed actions and conditions a program may call.

The language is generic over its robot (the paper's `a` and `cnd`); a
signature, loaded from a data file, says which calls exist, their parameters,
units and allowed ranges, so the checker can type a program against it and a
person can read what the robot can do.
"""

from __future__ import annotations

import difflib
from functools import cache
from pathlib import Path
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from .datafile import read_yaml

SIGNATURES = Path(__file__).with_name("signatures")


class Parameter(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")

    name: str
    type: Literal["number", "string", "choices"]
    unit: str | None = None
    min: float | None = None
    max: float | None = None
    landmark: bool = Field(default=False, description="a string naming a landmark of the world")
    person: bool = Field(default=False, description="a string naming a person of the world ('' for whoever is here)")
    kind: bool = Field(default=False, description="a string naming a kind of thing or room of the world")
    meaning: str = ""

    def describe_range(self) -> str:
        unit = f" {self.unit}" if self.unit else ""
        if self.min is not None and self.max is not None:
            return f"between {self.min:g} and {self.max:g}{unit}"
        if self.min is not None:
            return f"at least {self.min:g}{unit}"
        if self.max is not None:
            return f"at most {self.max:g}{unit}"
        return "any number"


class Operation(BaseModel):
    """One action or condition: its name, parameters and a one-line meaning."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    name: str = Field(pattern=r"^[A-Za-z_][A-Za-z0-9_]*$")
    meaning: str
    params: tuple[Parameter, ...] = ()
    result_values: tuple[str, ...] = Field(default=(), description="values `do a -> K` may keep")
    result_from: str | None = Field(default=None, description="a choices parameter whose values it may keep too")

    def usage(self) -> str:
        return f"{self.name}({', '.join(p.name for p in self.params)})"


class Signature(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")

    robot: str
    actions: tuple[Operation, ...]
    conditions: tuple[Operation, ...]

    @model_validator(mode="after")
    def _names_unique(self) -> Signature:
        names = [op.name for op in (*self.actions, *self.conditions)]
        dupes = sorted({n for n in names if names.count(n) > 1})
        if dupes:
            raise ValueError(f"names declared twice: {', '.join(dupes)}")
        return self

    def action(self, name: str) -> Operation | None:
        return next((op for op in self.actions if op.name == name), None)

    def condition(self, name: str) -> Operation | None:
        return next((op for op in self.conditions if op.name == name), None)


def did_you_mean(word: str, choices: list[str] | tuple[str, ...]) -> str | None:
    """The closest known name, ignoring case, for 'did you mean …?' messages."""
    lowered = {c.lower(): c for c in choices}
    match = difflib.get_close_matches(word.lower(), list(lowered), n=1, cutoff=0.6)
    return lowered[match[0]] if match else None


class SignatureError(Exception):
    pass


def load_signature(path: str | Path) -> Signature:
    path = Path(path)
    data = read_yaml(path, SignatureError, "signature")
    try:
        return Signature.model_validate(data)
    except ValidationError as err:
        problems = "; ".join(
            f"{'.'.join(str(p) for p in e['loc']) or 'top level'}: {e['msg']}" for e in err.errors())
        raise SignatureError(f"{path}: not a valid signature: {problems}") from None


@cache
def turtlebot() -> Signature:
    """The default TurtleBot signature, which later layers rely on exactly."""
    return load_signature(SIGNATURES / "turtlebot.yaml")
