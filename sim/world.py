"""Worlds as data: floor, walls, named doorways, landmarks and the robot's start.

A world file is YAML validated by these pydantic models, so a mistake is
reported with the file, the field and the reason (`WorldError`).  Walls are
written as whole segments and doorways cut named gaps into them, the way a
person describes a floor plan ("the kitchen door is in the hallway's north
wall").  A landmark is a solid body, a flat marker the robot can drive over,
or a place (a room) with an area instead of a body.
"""

from __future__ import annotations

import math
from functools import cache
from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import (
    BaseModel,
    ConfigDict,
    Discriminator,
    Field,
    Tag,
    ValidationError,
    field_validator,
    model_validator,
)

from interpreter.datafile import read_yaml

WORLDS = Path(__file__).with_name("worlds")

Vec2 = tuple[float, float]

COLOURS: dict[str, tuple[float, float, float]] = {
    "red": (0.85, 0.1, 0.1), "blue": (0.1, 0.25, 0.85), "green": (0.1, 0.65, 0.2),
    "yellow": (0.95, 0.85, 0.1), "orange": (1.0, 0.5, 0.0), "white": (0.95, 0.95, 0.95),
    "black": (0.1, 0.1, 0.1), "grey": (0.5, 0.5, 0.5), "gray": (0.5, 0.5, 0.5),
    "brown": (0.55, 0.35, 0.2), "purple": (0.55, 0.2, 0.7), "cyan": (0.1, 0.8, 0.85),
    "pink": (0.95, 0.5, 0.7), "beige": (0.9, 0.85, 0.7),
}


class _Model(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")


class Pose(_Model):
    x: float
    y: float
    heading: float = Field(default=0.0, description="radians; 0 east, pi/2 north")


class Floor(_Model):
    min: Vec2 = (0.0, 0.0)
    max: Vec2

    @model_validator(mode="after")
    def _ordered(self) -> Floor:
        if not (self.max[0] > self.min[0] and self.max[1] > self.min[1]):
            raise ValueError("max must be above and to the right of min")
        return self


class Wall(_Model):
    name: str
    start: Vec2
    end: Vec2
    thickness: float = Field(default=0.1, gt=0)
    height: float = Field(default=1.0, gt=0)

    @property
    def length(self) -> float:
        return math.dist(self.start, self.end)

    @model_validator(mode="after")
    def _has_length(self) -> Wall:
        # A zero-length wall has no direction: splitting it at doorways would divide by zero.
        if self.length < 1e-6:
            raise ValueError("start and end are the same point")
        return self


class Doorway(_Model):
    """A named gap of `width` metres in `wall`, centred `at` metres along it from its start."""

    name: str
    wall: str
    at: float = Field(ge=0)
    width: float = Field(default=0.9, gt=0)
    aliases: tuple[str, ...] = ()


Colour = str | tuple[float, float, float]


class _Landmark(_Model):
    name: str
    aliases: tuple[str, ...] = ()
    colour: Colour = "grey"

    @property
    def rgb(self) -> tuple[float, float, float]:
        return COLOURS[self.colour] if isinstance(self.colour, str) else self.colour

    @field_validator("colour")
    @classmethod
    def _known_colour(cls, colour: Colour) -> Colour:
        # A field validator (not a model one) so that the error's location ends in `.colour`.
        if isinstance(colour, str) and colour not in COLOURS:
            raise ValueError(f"unknown colour {colour!r}; known: {', '.join(sorted(COLOURS))}, or [r, g, b]")
        return colour


class Body(_Landmark):
    """A solid object: it blocks the robot and the camera."""

    kind: Literal["body"] = "body"
    shape: Literal["box", "cylinder", "sphere"] = "box"
    size: tuple[float, float, float] = Field(
        description="box: x, y, z; cylinder and sphere: diameter, diameter, height")
    pose: Pose


class Marker(_Landmark):
    """A flat marker on the floor: the robot drives over it and the camera sees it."""

    kind: Literal["marker"] = "marker"
    shape: Literal["box", "cylinder"] = "cylinder"
    size: Vec2 = Field(default=(0.3, 0.3), description="x, y extent (cylinder: diameter)")
    pose: Pose


class Place(_Landmark):
    """A region such as a room: no body, an axis-aligned area."""

    kind: Literal["place"] = "place"
    min: Vec2
    max: Vec2

    @property
    def centre(self) -> Vec2:
        return ((self.min[0] + self.max[0]) / 2, (self.min[1] + self.max[1]) / 2)


def _kind(value: Any) -> str | None:
    """The landmark's `kind`, or None (a clear error below) when it is missing or unknown."""
    kind = value.get("kind") if isinstance(value, dict) else getattr(value, "kind", None)
    return kind if kind in ("body", "marker", "place") else None


Landmark = Annotated[
    Annotated[Body, Tag("body")] | Annotated[Marker, Tag("marker")] | Annotated[Place, Tag("place")],
    Discriminator(_kind, custom_error_type="landmark_kind",
                  custom_error_message="needs a kind: body, marker or place"),
]


class _Problems(ValueError):
    """Cross-field problems, each with its own location in the file (a model validator has none)."""

    def __init__(self, problems: list[tuple[str, str]]) -> None:
        self.problems = problems
        super().__init__("; ".join(f"{loc}: {msg}" for loc, msg in problems))


def _label(section: str, index: int, name: str) -> str:
    return f"{section}[{index}] ({name})"


class World(_Model):
    name: str
    description: str = ""
    floor: Floor
    walls: tuple[Wall, ...] = ()
    doorways: tuple[Doorway, ...] = ()
    landmarks: tuple[Landmark, ...] = ()
    start: Pose

    @model_validator(mode="after")
    def _consistent(self) -> World:
        """Checks across fields, each reported at the entry it concerns (`doorways[1] (lab door).wall`)."""
        problems: list[tuple[str, str]] = []
        walls: dict[str, Wall] = {}
        for i, w in enumerate(self.walls):
            if w.name in walls:
                problems.append((f"{_label('walls', i, w.name)}.name", f"another wall is also called {w.name!r}"))
            walls.setdefault(w.name, w)
        for i, d in enumerate(self.doorways):
            where = _label("doorways", i, d.name)
            if d.wall not in walls:
                known = ", ".join(walls) or "none"
                problems.append((f"{where}.wall", f"there is no wall called {d.wall!r} (walls: {known})"))
            elif d.at - d.width / 2 < 0 or d.at + d.width / 2 > walls[d.wall].length + 1e-9:
                problems.append((f"{where}.at", f"a {d.width:g} m doorway at {d.at:g} m does not fit in wall "
                                                f"{d.wall!r} ({walls[d.wall].length:g} m long)"))
        seen: dict[str, str] = {}
        entries: list[tuple[str, int, Body | Marker | Place | Doorway]]
        entries = [("landmarks", i, item) for i, item in enumerate(self.landmarks)]
        entries += [("doorways", i, item) for i, item in enumerate(self.doorways)]
        for section, i, item in entries:
            where = _label(section, i, item.name)
            for field, n in [("name", item.name), *(("aliases", a) for a in item.aliases)]:
                key = " ".join(n.lower().split())
                if key in seen and seen[key] != where:
                    problems.append((f"{where}.{field}", f"the name {n!r} is already used by {seen[key]}"))
                seen.setdefault(key, where)
        x0, y0 = self.floor.min
        x1, y1 = self.floor.max
        for i, lm in enumerate(self.landmarks):
            if isinstance(lm, Place):
                continue
            if not (x0 <= lm.pose.x <= x1 and y0 <= lm.pose.y <= y1):
                problems.append((f"{_label('landmarks', i, lm.name)}.pose", "outside the floor"))
        if not (x0 < self.start.x < x1 and y0 < self.start.y < y1):
            problems.append(("start", "the robot's start is outside the floor"))
        if problems:
            raise _Problems(problems)
        return self

    # -- lookups -------------------------------------------------------------------
    def landmark_names(self) -> list[str]:
        return [lm.name for lm in self.landmarks] + [d.name for d in self.doorways]

    def find(self, name: str) -> Body | Marker | Place | Doorway | None:
        """A landmark or doorway by its name or an alias, ignoring case."""
        def norm(text: str) -> str:
            return " ".join(text.lower().split())

        key = norm(name)
        for item in (*self.landmarks, *self.doorways):
            if key == norm(item.name) or key in (norm(a) for a in item.aliases):
                return item
        return None

    def wall_segments(self) -> list[tuple[Wall, Vec2, Vec2]]:
        """Every wall split at its doorways: the pieces that are built."""
        out = []
        for wall in self.walls:
            gaps = sorted((d.at - d.width / 2, d.at + d.width / 2) for d in self.doorways if d.wall == wall.name)
            length = wall.length
            ux, uy = ((wall.end[0] - wall.start[0]) / length, (wall.end[1] - wall.start[1]) / length)
            cursor = 0.0
            for a, b in [*gaps, (length, length)]:
                if a - cursor > 1e-6:
                    out.append((wall, (wall.start[0] + ux * cursor, wall.start[1] + uy * cursor),
                                (wall.start[0] + ux * a, wall.start[1] + uy * a)))
                cursor = max(cursor, b)
        return out

    def doorway_centre(self, doorway: Doorway) -> Vec2:
        wall = next(w for w in self.walls if w.name == doorway.wall)
        t = doorway.at / wall.length
        return (wall.start[0] + (wall.end[0] - wall.start[0]) * t, wall.start[1] + (wall.end[1] - wall.start[1]) * t)


class WorldError(Exception):
    pass


def load_world_file(path: str | Path) -> World:
    path = Path(path)
    data = read_yaml(path, WorldError, "world file")
    try:
        return World.model_validate(data)
    except ValidationError as err:
        problems = []
        for e in err.errors():
            cause = e.get("ctx", {}).get("error")
            if isinstance(cause, _Problems):  # already located within the file
                problems += [f"  {loc}: {msg}" for loc, msg in cause.problems]
                continue
            loc = _location(data, e["loc"])
            problems.append(f"  {loc}: {e['msg'].removeprefix('Value error, ')}")
        raise WorldError(f"{path}: not a valid world:\n" + "\n".join(problems)) from None


def _location(data: object, loc: tuple[int | str, ...]) -> str:
    """`landmarks[3] (barista).pose.x` rather than `landmarks.3.body.pose.x`."""
    parts: list[str] = []
    node = data
    for key in loc:
        if isinstance(key, int) and isinstance(node, list):
            node = node[key] if key < len(node) else None
            label = f"[{key}]"
            if isinstance(node, dict) and "name" in node:
                label += f" ({node['name']})"
            parts.append(label)
        elif isinstance(node, dict) and key in node:
            node = node[key]
            parts.append(f".{key}")
        elif key in ("body", "marker", "place", "str", "tuple[float, float, float]"):
            continue  # pydantic's name for the union member, not a field in the file
        else:
            node = None
            parts.append(f".{key}")
    return "".join(parts).lstrip(".") or "top level"


def world_names() -> list[str]:
    return sorted(p.stem for p in WORLDS.glob("*.yaml"))


@cache
def load_world(name_or_path: str) -> World:
    """A built-in world by name (`office`, `coffee`), or a world file by path."""
    path = Path(name_or_path)
    if path.suffix in (".yaml", ".yml") or path.exists():
        return load_world_file(path)
    candidate = WORLDS / f"{name_or_path}.yaml"
    if not candidate.exists():
        raise WorldError(f"there is no world called {name_or_path!r}; known worlds: {', '.join(world_names())}")
    return load_world_file(candidate)
