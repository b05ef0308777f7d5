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
from functools import cache, cached_property
from pathlib import Path
from typing import Annotated, Any, Literal, NamedTuple

from pydantic import (
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Discriminator,
    Field,
    Tag,
    ValidationError,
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


MAX_COORDINATE = 1e7
"""How far from the origin (in metres) anything may be: ten thousand kilometres.  The planner refuses a
floor larger than about 200 x 200 m on its own, with a message; past this the arithmetic itself goes wrong."""
MAX_HEIGHT = 100.0
"""The tallest body or wall (metres): a world is a building's floor."""


class _Model(BaseModel):
    # allow_inf_nan: every number in a world is finite (a NaN heading or an infinite wall end has no place)
    model_config = ConfigDict(frozen=True, extra="forbid", allow_inf_nan=False)


Coordinate = Annotated[float, Field(ge=-MAX_COORDINATE, le=MAX_COORDINATE)]
Point = tuple[Coordinate, Coordinate]
"""A point in a world file: finite and within `MAX_COORDINATE`."""
Extent = Annotated[float, Field(gt=0, le=2 * MAX_COORDINATE)]
"""A size across the floor: positive; no larger than the floor is checked with the floor (`World`)."""


class Pose(_Model):
    x: Coordinate
    y: Coordinate
    heading: float = Field(default=0.0, description="radians; 0 east, pi/2 north")


class Floor(_Model):
    min: Point = (0.0, 0.0)
    max: Point

    @model_validator(mode="after")
    def _ordered(self) -> Floor:
        if not (self.max[0] > self.min[0] and self.max[1] > self.min[1]):
            raise ValueError("max must be above and to the right of min")
        return self


class Wall(_Model):
    name: str
    start: Point
    end: Point
    thickness: Extent = 0.1
    height: float = Field(default=1.0, gt=0, le=MAX_HEIGHT)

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
    at: float = Field(ge=0, le=2 * MAX_COORDINATE)
    width: Extent = 0.9
    aliases: tuple[str, ...] = ()


def _colour(value: Any) -> Any:
    """A colour's name, or [r, g, b] with each between 0 and 1, checked as one field (so that a mistake is
    one message at `….colour`, not one for each way the value fails to be a string or a triple)."""
    if isinstance(value, str):
        if value not in COLOURS:
            raise ValueError(f"unknown colour {value!r}; known: {', '.join(sorted(COLOURS))}, or [r, g, b]")
        return value
    if isinstance(value, list | tuple) and len(value) == 3 and \
            all(isinstance(c, int | float) and not isinstance(c, bool) for c in value):
        if not all(math.isfinite(c) and 0 <= c <= 1 for c in value):
            shown = ", ".join(f"{c:g}" for c in value)
            raise ValueError(f"[{shown}]: each of r, g and b must be a number from 0 to 1")
        return tuple(float(c) for c in value)
    raise ValueError(f"a colour is a name ({', '.join(sorted(COLOURS))}) or [r, g, b] with each from 0 to 1")


Colour = Annotated[str | tuple[float, float, float], BeforeValidator(_colour)]


class _Landmark(_Model):
    name: str
    aliases: tuple[str, ...] = ()
    colour: Colour = "grey"
    category: str | None = Field(default=None, description="what kind of room or thing: 'office', 'first-aid kit'")

    @property
    def rgb(self) -> tuple[float, float, float]:
        return COLOURS[self.colour] if isinstance(self.colour, str) else self.colour


class Body(_Landmark):
    """A solid object: it blocks the robot and the camera."""

    kind: Literal["body"] = "body"
    shape: Literal["box", "cylinder", "sphere"] = "box"
    size: tuple[Extent, Extent, Annotated[float, Field(gt=0, le=MAX_HEIGHT)]] = Field(
        description="box: x, y, z; cylinder and sphere: diameter, diameter, height")
    pose: Pose


class Marker(_Landmark):
    """A flat marker on the floor: the robot drives over it and the camera sees it."""

    kind: Literal["marker"] = "marker"
    shape: Literal["box", "cylinder"] = "cylinder"
    size: tuple[Extent, Extent] = Field(default=(0.3, 0.3), description="x, y extent (cylinder: diameter)")
    pose: Pose


class Place(_Landmark):
    """A region such as a room: no body, an axis-aligned area."""

    kind: Literal["place"] = "place"
    min: Point
    max: Point
    unreachable: str | None = Field(
        default=None, description="why the robot cannot get in, as it would say it: 'the storeroom is locked'")

    @property
    def centre(self) -> Vec2:
        return ((self.min[0] + self.max[0]) / 2, (self.min[1] + self.max[1]) / 2)


class Answer(_Model):
    """What a simulated person says when asked a question that contains one of `about` (whole words)."""

    about: tuple[str, ...] = Field(min_length=1)
    says: str = Field(min_length=1)

    def fits(self, question: str) -> bool:
        words = f" {_plain(question)} "
        return any(f" {_plain(phrase)} " in words for phrase in self.about)


def _plain(text: str) -> str:
    """Lower case, punctuation as spaces (apostrophes kept): how questions and topics are compared."""
    return " ".join("".join(ch if ch.isalnum() or ch == "'" else " " for ch in text.lower()).split())


PERSON_SIZE = (0.5, 0.5, 1.7)
"""A person stands as a cylinder this big: the robot goes round them and the camera sees them."""


class Spot(_Model):
    x: Coordinate
    y: Coordinate


class Person(_Model):
    """Someone who works here: in a room, in today or not, with the answers they give when asked."""

    name: str
    aliases: tuple[str, ...] = ()
    room: str
    present: bool = True
    spot: Spot | None = Field(default=None, description="where they stand when present; default the room's centre")
    colour: Colour = "green"
    answers: tuple[Answer, ...] = ()

    def answer(self, question: str) -> str | None:
        """Their answer to `question`, or None: a question they have no answer for goes to the teacher."""
        return next((a.says for a in self.answers if a.fits(question)), None)


_VISITS: dict[tuple[int, str, Any], tuple[Any, tuple[list[str], dict[str, str]]]] = {}

HOME = "home"
"""The landmark every world has: where the teacher is ("come back", "return to me")."""
HOME_ALIASES = ("where you started", "the start", "your start", "the teacher")
HOME_SIZE = 0.6
"""Home is a small place (no body, nothing the camera sees) of this side, around the teacher's spot."""


def _people_as_landmarks(data: Any) -> Any:
    """A world file's people and home made into what everything else already knows: landmarks.

    A present person is a body (a cylinder at their spot, `category: person`), so the planner goes round
    them, the camera sees them and "go to Priya" has somewhere to end; their room gets the names people
    use for it ("Priya's office", "Priya's room"); home is a floor marker (or extra names for a landmark).
    Done on the raw data, before validation, so that mistakes are still reported where they are written.
    """
    if not isinstance(data, dict):
        return data
    people = data.get("people")
    home = data.get("home")
    landmarks = data.get("landmarks")
    if not isinstance(landmarks, list):
        return data
    data = dict(data)
    landmarks = [dict(lm) if isinstance(lm, dict) else lm for lm in landmarks]
    rooms = {lm["name"]: lm for lm in landmarks if isinstance(lm, dict) and lm.get("kind") == "place" and
             isinstance(lm.get("name"), str)}  # a name that is not text is the validation's to report
    for person in people if isinstance(people, list) else ():
        if not isinstance(person, dict) or not isinstance(person.get("name"), str):
            continue
        name = person["name"]
        room = rooms.get(person["room"]) if isinstance(person.get("room"), str) else None
        if room is not None and isinstance(room.get("aliases", []), list | tuple):
            kind = room.get("category") or "room"
            own = [f"{name}'s {kind}", f"{name}'s room"] if kind != "room" else [f"{name}'s room"]
            room["aliases"] = [*room.get("aliases", []), *(a for a in own if a not in room.get("aliases", []))]
        if person.get("present", True) is True and room is not None:
            spot = person.get("spot")
            if spot is None and isinstance(room.get("min"), list | tuple) and isinstance(room.get("max"), list | tuple):
                try:
                    spot = [(room["min"][0] + room["max"][0]) / 2, (room["min"][1] + room["max"][1]) / 2]
                except (TypeError, IndexError):
                    spot = None
            if isinstance(spot, list | tuple) and len(spot) == 2:
                spot = {"x": spot[0], "y": spot[1]}
            if isinstance(spot, dict) and "x" in spot and "y" in spot:
                landmarks.append({"kind": "body", "name": name, "aliases": list(person.get("aliases", [])),
                                  "shape": "cylinder", "size": list(PERSON_SIZE), "category": "person",
                                  "colour": person.get("colour", "green"),
                                  "pose": {"x": spot["x"], "y": spot["y"]}})
    names = {str(lm.get("name", "")).lower() for lm in landmarks if isinstance(lm, dict)}
    if HOME not in names:
        start = data.get("start")
        if isinstance(home, str):
            for lm in landmarks:
                if isinstance(lm, dict) and str(lm.get("name", "")).lower() == home.lower():
                    lm["aliases"] = [*lm.get("aliases", []), HOME, *HOME_ALIASES]
        else:
            where = home if isinstance(home, dict) else start
            if isinstance(where, dict) and "x" in where and "y" in where:
                try:
                    x, y, h = float(where["x"]), float(where["y"]), HOME_SIZE / 2
                except (TypeError, ValueError):
                    x = y = math.nan
                if math.isfinite(x) and math.isfinite(y):
                    landmarks.append({"kind": "place", "name": HOME, "aliases": list(HOME_ALIASES),
                                      "colour": "white", "category": "home", "min": [x - h, y - h],
                                      "max": [x + h, y + h]})
    data["landmarks"] = landmarks
    return data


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
    return f"{section}[{index}] ({_short_name(name)})"


class World(_Model):
    name: str
    description: str = ""
    floor: Floor
    walls: tuple[Wall, ...] = ()
    doorways: tuple[Doorway, ...] = ()
    landmarks: tuple[Landmark, ...] = ()
    people: tuple[Person, ...] = ()
    home: Pose | str | None = Field(default=None, description="where the teacher is: a pose, a landmark's "
                                                               "name, or (unset) the robot's start")
    start: Pose

    @model_validator(mode="before")
    @classmethod
    def _with_people(cls, data: Any) -> Any:
        return _people_as_landmarks(data)

    @model_validator(mode="after")
    def _consistent(self) -> World:
        """Checks across fields, each reported at the entry it concerns (`doorways[1] (lab door).wall`)."""
        problems: list[tuple[str, str]] = []
        walls: dict[str, Wall] = {}
        for i, w in enumerate(self.walls):
            if w.name in walls:
                problems.append((f"{_label('walls', i, w.name)}.name",
                                 f"another wall is also called {_quoted(w.name)}"))
            walls.setdefault(w.name, w)
        for i, d in enumerate(self.doorways):
            where = _label("doorways", i, d.name)
            if d.wall not in walls:
                known = ", ".join(walls) or "none"
                problems.append((f"{where}.wall", f"there is no wall called {_quoted(d.wall)} (walls: {known})"))
            elif d.at - d.width / 2 < 0 or d.at + d.width / 2 > walls[d.wall].length + 1e-9:
                problems.append((f"{where}.at", f"a {d.width:g} m doorway at {d.at:g} m does not fit in wall "
                                                f"{_quoted(d.wall)} ({walls[d.wall].length:g} m long)"))
        seen: dict[str, str] = {}
        entries: list[tuple[str, int, Body | Marker | Place | Doorway]]
        entries = [("landmarks", i, item) for i, item in enumerate(self.landmarks)]
        entries += [("doorways", i, item) for i, item in enumerate(self.doorways)]
        for section, i, item in entries:
            where = _label(section, i, item.name)
            for field, n in [("name", item.name), *(("aliases", a) for a in item.aliases)]:
                key = " ".join(n.lower().split())
                if key in seen and seen[key] != where:
                    problems.append((f"{where}.{field}", f"the name {_quoted(n)} is already used by {seen[key]}"))
                seen.setdefault(key, where)
        x0, y0 = self.floor.min
        x1, y1 = self.floor.max
        for i, lm in enumerate(self.landmarks):
            if isinstance(lm, Place):
                continue
            if not (x0 <= lm.pose.x <= x1 and y0 <= lm.pose.y <= y1):
                problems.append((f"{_label('landmarks', i, lm.name)}.pose", "outside the floor"))
        across = max(x1 - x0, y1 - y0)
        sized = [(_label("landmarks", i, lm.name), "size", max(lm.size[:2])) for i, lm in enumerate(self.landmarks)
                 if isinstance(lm, Body | Marker)]
        sized += [(_label("walls", i, w.name), "thickness", w.thickness) for i, w in enumerate(self.walls)]
        for where, field, extent in sized:  # a body as big as the floor is a mistake in the file (1e9 m, say)
            if extent > across:
                problems.append((f"{where}.{field}",
                                 f"{extent:g} m is larger than the floor ({x1 - x0:g} x {y1 - y0:g} m)"))
        if not (x0 < self.start.x < x1 and y0 < self.start.y < y1):
            problems.append(("start", "the robot's start is outside the floor"))
        rooms = {lm.name for lm in self.landmarks if isinstance(lm, Place)}
        people: set[str] = set()
        for i, person in enumerate(self.people):
            where = _label("people", i, person.name)
            if person.name.lower() in people:
                problems.append((f"{where}.name", f"another person is also called {_quoted(person.name)}"))
            people.add(person.name.lower())
            if person.room not in rooms:
                problems.append((f"{where}.room", f"there is no place called {_quoted(person.room)} "
                                                  f"(places: {', '.join(sorted(rooms)) or 'none'})"))
        if isinstance(self.home, str) and self.find(self.home) is None:
            problems.append(("home", f"there is no landmark called {_quoted(self.home)}"))
        if isinstance(self.home, Pose) and not (x0 < self.home.x < x1 and y0 < self.home.y < y1):
            problems.append(("home", "outside the floor"))
        for i, lm in enumerate(self.landmarks):
            if isinstance(lm, Place) and not (lm.max[0] > lm.min[0] and lm.max[1] > lm.min[1]):
                problems.append((f"{_label('landmarks', i, lm.name)}.max", "must be above and to the right of min"))
        if problems:
            raise _Problems(problems)
        return self

    # -- lookups -------------------------------------------------------------------
    def person(self, name: str) -> Person | None:
        """Someone by their name or an alias, ignoring case."""
        key = " ".join(name.lower().split())
        return next((p for p in self.people
                     if key == p.name.lower() or key in (" ".join(a.lower().split()) for a in p.aliases)), None)

    def of_kind(self, category: str) -> list[Body | Marker | Place]:
        """The rooms or things of a kind ("office", "first-aid kit"), in the file's order."""
        key = " ".join(category.lower().split())
        return [lm for lm in self.landmarks if lm.category is not None and " ".join(lm.category.lower().split()) == key]

    def visiting_order(self, category: str, from_xy: Vec2 | None = None) -> tuple[list[str], dict[str, str]]:
        """The rooms or things of a kind nearest first (walking), and those left out with why: what the builder
        needs from a world to expand "every office" (`sim.errands.every`), without importing the simulator."""
        from .errands import every

        key = (id(self), category, from_xy)
        held = _VISITS.get(key)
        if held is None or held[0] is not self:  # a plan of fourteen offices costs 0.1-0.4 s: once per world
            visits = every(self, category, from_xy)
            if len(_VISITS) > 256:
                _VISITS.clear()
            held = _VISITS[key] = (self, (visits.order, visits.left_out))
        order, left_out = held[1]
        return list(order), dict(left_out)

    def categories(self) -> list[str]:
        return list(dict.fromkeys(lm.category for lm in self.landmarks if lm.category is not None))

    def room_of(self, x: float, y: float) -> Place | None:
        """The smallest place that holds the point (a room inside a wing is the room)."""
        holding = [lm for lm in self.landmarks if isinstance(lm, Place) and lm.category != "home"
                   and lm.min[0] <= x <= lm.max[0] and lm.min[1] <= y <= lm.max[1]]
        return min(holding, key=lambda p: (p.max[0] - p.min[0]) * (p.max[1] - p.min[1]), default=None)

    def landmark_names(self) -> list[str]:
        return [lm.name for lm in self.landmarks] + [d.name for d in self.doorways]

    def find(self, name: str) -> Body | Marker | Place | Doorway | None:
        """A landmark or doorway by its name or an alias, ignoring case."""
        landmarks, doorways, index = self._by_name
        if landmarks is not self.landmarks or doorways is not self.doorways:  # a model_copy(update=...) of them
            del self.__dict__["_by_name"]
            index = self._by_name[2]
        return index.get(_name_key(name))

    @cached_property
    def _by_name(self) -> tuple[tuple[Landmark, ...], tuple[Doorway, ...], dict[str, Body | Marker | Place | Doorway]]:
        """Every name and alias → its item, the first item in the file winning, with the tuples it was built
        from.  A world is frozen, so this is built once: `Visible` looks its landmark up on every tick."""
        index: dict[str, Body | Marker | Place | Doorway] = {}
        for item in (*self.landmarks, *self.doorways):
            for text in (item.name, *item.aliases):
                index.setdefault(_name_key(text), item)
        return self.landmarks, self.doorways, index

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

    def wall_pieces(self) -> list[WallPiece]:
        """The wall pieces as built, the one geometry the scene, the planner, the map and the recording share.

        A piece ends flat at a doorway, so the gap is exactly as wide as the file says; at a wall's own
        ends it runs on by half its thickness, so that two walls meeting at a corner close it.
        """
        out = []
        for wall, a, b in self.wall_segments():
            length = math.dist(a, b)
            ux, uy = (b[0] - a[0]) / length, (b[1] - a[1]) / length
            grow = wall.thickness / 2
            head = grow if math.dist(a, wall.start) < 1e-6 else 0.0
            tail = grow if math.dist(b, wall.end) < 1e-6 else 0.0
            out.append(WallPiece(wall, (a[0] - ux * head, a[1] - uy * head), (b[0] + ux * tail, b[1] + uy * tail)))
        return out

    def doorway_centre(self, doorway: Doorway) -> Vec2:
        wall = next(w for w in self.walls if w.name == doorway.wall)
        t = doorway.at / wall.length
        return (wall.start[0] + (wall.end[0] - wall.start[0]) * t, wall.start[1] + (wall.end[1] - wall.start[1]) * t)


class WallPiece(NamedTuple):
    """One built box of a wall: from `start` to `end` along its centre line, `wall.thickness` across."""

    wall: Wall
    start: Vec2
    end: Vec2

    @property
    def centre(self) -> Vec2:
        return ((self.start[0] + self.end[0]) / 2, (self.start[1] + self.end[1]) / 2)

    @property
    def half_extents(self) -> Vec2:
        return (math.dist(self.start, self.end) / 2, self.wall.thickness / 2)

    @property
    def heading(self) -> float:
        return math.atan2(self.end[1] - self.start[1], self.end[0] - self.start[0])


def _short_name(text: object, limit: int = 60) -> str:
    """A name in an error message, cut when it is long (a damaged file's 10,000-letter name)."""
    said = str(text)
    return said if len(said) <= limit else said[: limit - 1] + "…"


def _quoted(text: object) -> str:
    return repr(_short_name(text))


def _name_key(text: str) -> str:
    return " ".join(text.lower().split())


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
            problems.append(f"  {_cut(loc)}: {_cut(e['msg'].removeprefix('Value error, '))}")
        raise WorldError(f"{path}: not a valid world:\n" + "\n".join(problems)) from None


MAX_PROBLEM = 300
"""The longest a line of a world file's problems gets: a pasted 10,000-character colour is named, not echoed."""


def _cut(text: str) -> str:
    return text if len(text) <= MAX_PROBLEM else f"{text[:MAX_PROBLEM - 60]}… ({len(text):,} characters in all)"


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


def world_path(name_or_path: str) -> Path:
    """The file a world's name stands for: the path itself, or a built-in world's file (maybe not there)."""
    path = Path(name_or_path)
    if path.suffix in (".yaml", ".yml") or path.exists():
        return path
    return WORLDS / f"{name_or_path}.yaml"


@cache
def load_world(name_or_path: str) -> World:
    """A built-in world by name (`office`, `coffee`), or a world file by path."""
    path = world_path(name_or_path)
    if path != Path(name_or_path) and not path.exists():  # a name, and no built-in world has it
        raise WorldError(f"there is no world called {name_or_path!r}; known worlds: {', '.join(world_names())}")
    return load_world_file(path)
