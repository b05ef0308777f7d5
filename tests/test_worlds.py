"""The built-in worlds and world files: what loads, what the layouts promise, and how mistakes are reported."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import pytest
import yaml
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

from sim.world import Body, Doorway, Marker, Place, World, WorldError, load_world, load_world_file, world_names

Segment = tuple[tuple[float, float], tuple[float, float]]

# The camera, from sim/robots/turtlebot2.yaml: 160x120 at 60 degrees vertical, so about 75 degrees across.
HALF_FOV = math.atan(math.tan(math.radians(30)) * 160 / 120)
CAMERA_FORWARD = 0.10
VISIBLE_RANGE = 6.0


def _crosses(p: tuple[float, float], q: tuple[float, float], a: tuple[float, float], b: tuple[float, float]) -> bool:
    """Whether segments p-q and a-b intersect (properly)."""
    def orient(o: tuple[float, float], s: tuple[float, float], t: tuple[float, float]) -> float:
        return (s[0] - o[0]) * (t[1] - o[1]) - (s[1] - o[1]) * (t[0] - o[0])

    d1, d2 = orient(a, b, p), orient(a, b, q)
    d3, d4 = orient(p, q, a), orient(p, q, b)
    return d1 * d2 < 0 and d3 * d4 < 0


def _walls_between(world: World, p: tuple[float, float], q: tuple[float, float]) -> list[str]:
    return [wall.name for wall, a, b in world.wall_segments() if _crosses(p, q, a, b)]


def _camera(world: World) -> tuple[tuple[float, float], float]:
    s = world.start
    return (s.x + CAMERA_FORWARD * math.cos(s.heading), s.y + CAMERA_FORWARD * math.sin(s.heading)), s.heading


def _bearing(origin: tuple[float, float], heading: float, target: tuple[float, float]) -> float:
    angle = math.atan2(target[1] - origin[1], target[0] - origin[0]) - heading
    return math.atan2(math.sin(angle), math.cos(angle))


# -- the built-in worlds -----------------------------------------------------------
def test_both_worlds_load_and_are_listed() -> None:
    assert {"office", "coffee"} <= set(world_names())
    office, coffee = load_world("office"), load_world("coffee")
    assert office.name == "office" and coffee.name == "coffee"
    assert office.floor.max == (16, 10) and office.description and coffee.description


def test_office_has_the_rooms_doorways_and_landmarks_the_brief_names() -> None:
    office = load_world("office")
    for name in ("barista", "coffee machine", "crate", "water bottle", "red cone", "blue cone", "hard hats",
                 "shovel", "door"):
        assert isinstance(office.find(name), Body), name
    for name in ("kitchen", "lab", "office", "hallway"):
        assert isinstance(office.find(name), Place), name
    for name in ("kitchen door", "lab door", "office door"):
        door = office.find(name)
        assert isinstance(door, Doorway) and door.width >= 0.9, name
    barista = office.find("barista")
    kitchen = office.find("kitchen")
    assert isinstance(barista, Body) and isinstance(kitchen, Place)
    assert kitchen.min[0] < barista.pose.x < kitchen.max[0] and kitchen.min[1] < barista.pose.y < kitchen.max[1]
    assert barista.shape == "cylinder" and barista.size == (0.5, 0.5, 1.7)
    hallway = office.find("hallway")
    assert isinstance(hallway, Place)
    assert hallway.min[0] < office.start.x < hallway.max[0] and hallway.min[1] < office.start.y < hallway.max[1]
    assert office.start.heading == 0.0  # facing east


def test_find_by_alias_ignores_case_and_spacing() -> None:
    office = load_world("office")
    door = office.find("kitchen door")
    assert door is not None
    assert office.find("The Kitchen Doorway") is door
    assert office.find("  the   KITCHEN door ") is door
    assert office.find("Red Traffic Cone") is office.find("red cone")
    assert office.find("sofa") is None
    assert load_world("coffee").find("The Barista") is load_world("coffee").find("landmark[3]")


def test_doorways_cut_gaps_in_their_walls() -> None:
    office = load_world("office")
    segments = office.wall_segments()
    for door in office.doorways:
        cx, cy = office.doorway_centre(door)
        pieces = [(a, b) for wall, a, b in segments if wall.name == door.wall]
        assert len(pieces) >= 2
        for a, b in pieces:  # no built piece reaches into the gap
            for t in (i / 50 for i in range(51)):
                x, y = a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t
                assert math.dist((x, y), (cx, cy)) >= door.width / 2 - 1e-9, (door.name, (x, y))
    # hallway_north (10.5 m) holds two 1 m doorways: 8.5 m of wall is built, in three pieces.
    north = [(a, b) for wall, a, b in segments if wall.name == "hallway_north"]
    assert len(north) == 3 and sum(math.dist(a, b) for a, b in north) == pytest.approx(8.5)


def test_office_the_hallway_ahead_of_the_start_is_clear_up_to_a_wall() -> None:
    office = load_world("office")
    s = office.start
    far = (s.x + 20 * math.cos(s.heading), s.y + 20 * math.sin(s.heading))
    hits = []
    for wall, a, b in office.wall_segments():
        if _crosses((s.x, s.y), far, a, b):
            hits.append((abs(a[0] - s.x), wall.name))
    distance, first = min(hits)
    assert first == "hallway_end" and 5.0 < distance < 10.0
    # Nothing solid within 0.6 m of the robot's track on the way there.
    for lm in office.landmarks:
        if isinstance(lm, Body) and s.x < lm.pose.x < s.x + distance:
            assert abs(lm.pose.y - s.y) - max(lm.size[0], lm.size[1]) / 2 > 0.6, lm.name


def test_office_red_cone_in_plain_view_and_crate_hidden_by_a_wall() -> None:
    office = load_world("office")
    camera, heading = _camera(office)
    for name, walls in (("red cone", []), ("crate", ["office_north"])):
        lm = office.find(name)
        assert isinstance(lm, Body)
        target = (lm.pose.x, lm.pose.y)
        # Both are where the camera looks and within its range: only a wall can hide one of them.
        assert abs(_bearing(camera, heading, target)) < HALF_FOV - math.radians(5), name
        assert math.dist(camera, target) < VISIBLE_RANGE - 0.5, name
        assert _walls_between(office, camera, target) == walls, name
        # ...and the same holds for the lines to its corners or sides, not just the centre.
        r = max(lm.size[0], lm.size[1]) / 2
        for dx, dy in ((r, r), (r, -r), (-r, r), (-r, -r)):
            assert _walls_between(office, camera, (target[0] + dx, target[1] + dy)) == walls, name
    office_north = [w for w in office.walls if w.name == "office_north"]
    assert office_north[0].height > 1.7  # taller than anything behind it, seen from a camera 0.45 m up


def test_coffee_world_lays_out_the_get_coffee_program() -> None:
    """Follow getcoffee.ig through the geometry, as the simulator's conditions read it."""
    coffee = load_world("coffee")
    lm1, lm2, lm3 = (coffee.find(f"landmark[{i}]") for i in (1, 2, 3))
    assert isinstance(lm1, Marker) and isinstance(lm2, Marker) and isinstance(lm3, Body)
    assert lm1.colour != lm2.colour
    s = coffee.start
    assert (s.x, s.y, s.heading) == (1.0, 4.0, 0.0)

    def nearest_point_distance(marker: Marker, x: float, y: float) -> float:
        hx, hy = marker.size[0] / 2, marker.size[1] / 2
        if marker.shape == "cylinder":
            return max(0.0, math.dist((x, y), (marker.pose.x, marker.pose.y)) - hx)
        return math.hypot(max(abs(x - marker.pose.x) - hx, 0.0), max(abs(y - marker.pose.y) - hy, 0.0))

    # V1: drive east until within 0.1 m of landmark[1] - within 5 m.
    x = lm1.pose.x - lm1.size[0] / 2 - 0.1
    assert nearest_point_distance(lm1, x, s.y) == pytest.approx(0.1)
    assert nearest_point_distance(lm1, x - 0.01, s.y) > 0.1 and nearest_point_distance(lm1, s.x, s.y) > 0.1
    assert 1.0 < x - s.x < 5.0
    # V2: the turn in place does not move the centre; landmark[2] is right there, even after an overshoot.
    for overshoot in (0.0, 0.1, 0.19):
        assert nearest_point_distance(lm2, x + overshoot, s.y) <= 0.1, overshoot
    # V3, V4: 5 m on, then a right turn: facing south.
    end = (x + 5.0, s.y)
    camera = (end[0], end[1] - CAMERA_FORWARD)
    barista = (lm3.pose.x, lm3.pose.y)
    # V5: the barista is straight ahead, a couple of metres off, nothing in between.
    assert abs(_bearing(camera, -math.pi / 2, barista)) < math.radians(10)
    assert 1.0 < math.dist(camera, barista) < 4.0
    assert _walls_between(coffee, camera, barista) == []
    # Walls keep at least 1 m from the robot's track.
    for wall, a, b in coffee.wall_segments():
        for px in (s.x, end[0]):
            if a[0] == b[0]:
                assert abs(a[0] - px) >= 1.0, wall.name
            else:
                assert abs(a[1] - s.y) >= 1.0, wall.name
    # Nothing solid on the track itself.
    for lm in coffee.landmarks:
        if isinstance(lm, Body):
            assert abs(lm.pose.y - s.y) - max(lm.size[0], lm.size[1]) / 2 > 1.0, lm.name


# -- world files with mistakes -----------------------------------------------------
def _base() -> dict[str, Any]:
    return {
        "name": "test",
        "floor": {"max": [6, 4]},
        "walls": [{"name": "south", "start": [0, 0], "end": [6, 0]},
                  {"name": "middle", "start": [3, 0], "end": [3, 4]}],
        "doorways": [{"name": "gap", "wall": "middle", "at": 2.0}],
        "landmarks": [
            {"kind": "place", "name": "left room", "min": [0, 0], "max": [3, 4]},
            {"kind": "marker", "name": "spot", "colour": "red", "pose": {"x": 1, "y": 1}},
            {"kind": "body", "name": "crate", "size": [0.5, 0.5, 0.5], "pose": {"x": 4, "y": 2}},
        ],
        "start": {"x": 1, "y": 2},
    }


def _write(tmp_path: Path, data: object, name: str = "world.yaml") -> Path:
    path = tmp_path / name
    path.write_text(data if isinstance(data, str) else yaml.safe_dump(data, sort_keys=False))
    return path


def test_a_good_test_world_loads(tmp_path: Path) -> None:
    world = load_world_file(_write(tmp_path, _base()))
    assert [lm.name for lm in world.landmarks] == ["left room", "spot", "crate", "home"]  # home: the start


def _error(path: Path) -> str:
    with pytest.raises(WorldError) as info:
        load_world_file(path)
    message = str(info.value)
    assert message.startswith(str(path)), message
    return message


def test_bad_yaml(tmp_path: Path) -> None:
    message = _error(_write(tmp_path, "name: [unclosed\nfloor: {max: [1, 1]\n"))
    assert "not valid YAML" in message


def test_a_missing_field_is_named_with_the_landmark(tmp_path: Path) -> None:
    data = _base()
    del data["landmarks"][2]["size"]
    message = _error(_write(tmp_path, data))
    assert "landmarks[2] (crate).size: Field required" in message


def test_a_doorway_in_an_unknown_wall(tmp_path: Path) -> None:
    data = _base()
    data["doorways"][0]["wall"] = "north"
    message = _error(_write(tmp_path, data))
    assert "doorways[0] (gap).wall: there is no wall called 'north'" in message


def test_a_doorway_that_does_not_fit(tmp_path: Path) -> None:
    data = _base()
    data["doorways"][0]["at"] = 3.8
    assert "doorways[0] (gap).at: a 0.9 m doorway at 3.8 m does not fit in wall 'middle'" in _error(
        _write(tmp_path, data))


def test_an_unknown_colour(tmp_path: Path) -> None:
    data = _base()
    data["landmarks"][1]["colour"] = "mauve"
    message = _error(_write(tmp_path, data))
    assert "landmarks[1] (spot).colour: unknown colour 'mauve'" in message


def test_a_duplicate_name_even_by_alias_and_case(tmp_path: Path) -> None:
    data = _base()
    data["landmarks"][2]["aliases"] = ["the crate", "Spot"]
    message = _error(_write(tmp_path, data))
    assert "landmarks[2] (crate).aliases: the name 'Spot' is already used by landmarks[1] (spot)" in message
    data = _base()
    data["doorways"][0]["name"] = "crate"
    assert "doorways[0] (crate).name: the name 'crate' is already used by landmarks[2] (crate)" in _error(
        _write(tmp_path, data))


def test_a_landmark_without_a_kind_and_a_start_off_the_floor(tmp_path: Path) -> None:
    data = _base()
    del data["landmarks"][1]["kind"]
    data["start"] = {"x": 10, "y": 2}
    message = _error(_write(tmp_path, data))
    assert "landmarks[1] (spot): needs a kind: body, marker or place" in message
    data = _base()
    data["start"] = {"x": 10, "y": 2}
    assert "start: the robot's start is outside the floor" in _error(_write(tmp_path, data))


def test_a_missing_file_and_an_unknown_world_name(tmp_path: Path) -> None:
    with pytest.raises(WorldError, match="cannot read the world file"):
        load_world_file(tmp_path / "nope.yaml")
    with pytest.raises(WorldError, match=r"there is no world called 'atlantis'; known worlds: .*office"):
        load_world("atlantis")


# -- numbers that are not a place on a floor (issue 19 item 11) -------------------------------------
NAN, INF = float("nan"), float("inf")


def _set(data: dict[str, Any], path: str, value: object) -> dict[str, Any]:
    """`data` with the value at `landmarks.1.colour` (a dotted path; numbers index lists) replaced."""
    *parents, last = [int(k) if k.isdigit() else k for k in path.split(".")]
    node: Any = data
    for key in parents:
        node = node[key]
    node[last] = value
    return data


@pytest.mark.parametrize(("path", "value", "expected"), [
    ("landmarks.1.colour", [500, -3, NAN], "landmarks[1] (spot).colour: [500, -3, nan]: each of r, g and b must "
                                           "be a number from 0 to 1"),
    ("landmarks.1.colour", [1, 2], "landmarks[1] (spot).colour: a colour is a name"),
    ("landmarks.2.pose.heading", INF, "landmarks[2] (crate).pose.heading: Input should be a finite number"),
    ("start.heading", NAN, "start.heading: Input should be a finite number"),
    ("start.x", NAN, "start.x: Input should be a finite number"),
    ("landmarks.2.size", [NAN, 1, 1], "landmarks[2] (crate).size[0]: Input should be a finite number"),
    ("landmarks.1.size", [0.3, -1], "landmarks[1] (spot).size[1]: Input should be greater than 0"),
    ("walls.0.end", [INF, 0], "walls[0] (south).end[0]: Input should be a finite number"),
    ("walls.0.thickness", 50, "walls[0] (south).thickness: 50 m is larger than the floor (6 x 4 m)"),
    ("landmarks.2.size", [1e9, 1e9, 1e9], "landmarks[2] (crate).size[0]: Input should be less than or equal to"),
    ("landmarks.2.size", [100, 1, 1], "landmarks[2] (crate).size: 100 m is larger than the floor (6 x 4 m)"),
    ("landmarks.2.size", [1, 1, 1e9], "landmarks[2] (crate).size[2]: Input should be less than or equal to 100"),
    ("floor.max", [1e300, 4], "floor.max[0]: Input should be less than or equal to 10000000"),
    ("landmarks.0.min", [3, 4], "landmarks[0] (left room).max: must be above and to the right of min"),
])
def test_a_number_that_is_no_place_on_the_floor_is_named_with_its_field(tmp_path: Path, path: str, value: object,
                                                                        expected: str) -> None:
    message = _error(_write(tmp_path, _set(_base(), path, value)))
    assert expected in message, message


def test_a_place_with_min_above_max_is_refused_before_anything_navigates(tmp_path: Path) -> None:
    data = _set(_set(_base(), "landmarks.0.min", [3, 4]), "landmarks.0.max", [0, 0])
    assert "landmarks[0] (left room).max: must be above and to the right of min" in _error(_write(tmp_path, data))


def test_yaml_nested_a_hundred_thousand_deep_is_an_error_for_every_reader(tmp_path: Path,
                                                                       capsys: pytest.CaptureFixture[str]) -> None:
    # read_yaml recursed once per `[`: a RecursionError for a world, a signature and a corpus case alike
    from dialogue.cli import main
    from dialogue.corpus import CaseError, load_program_case
    from interpreter.signature import SignatureError, load_signature

    deep = _write(tmp_path, "[" * 100_000, "deep.yaml")
    assert "nested too deeply to be a world file" in _error(deep)
    with pytest.raises(SignatureError, match="nested too deeply"):
        load_signature(deep)
    with pytest.raises(CaseError, match="nested too deeply"):
        load_program_case(deep)
    program = tmp_path / "p.ig"
    program.write_text("P(V(1, end), nil)\n")
    for argv in (["check", "--signature", str(deep), str(program)], ["chat", "--world", str(deep), "--script", "-"]):
        assert main(argv) == 1
        assert f"igl: {deep}: nested too deeply" in capsys.readouterr().err


# -- a fuzz campaign over world files: every built-in world, damaged at random ---------------------------
def _leaves(data: object, path: tuple[object, ...] = ()) -> list[tuple[object, ...]]:
    """The paths to every number and string in a world's YAML data."""
    if isinstance(data, dict):
        return [p for k, v in data.items() for p in _leaves(v, (*path, k))]
    if isinstance(data, list):
        return [p for i, v in enumerate(data) for p in _leaves(v, (*path, i))]
    return [path]


def _replace(data: object, path: tuple[object, ...], value: object) -> object:
    if not path:
        return value
    head, *rest = path
    if isinstance(data, dict):
        return {k: (_replace(v, tuple(rest), value) if k == head else v) for k, v in data.items()}
    assert isinstance(data, list)
    return [(_replace(v, tuple(rest), value) if i == head else v) for i, v in enumerate(data)]


_DAMAGE = st.one_of(st.sampled_from([math.nan, math.inf, -math.inf, 1e308, -1e308, 0, -1, 1e9, "", "x", None, [],
                                     {}, [1, 2, 3, 4], True, "\x1b[31m", "a" * 10_000]),
                    st.floats(allow_nan=True, allow_infinity=True), st.text(max_size=20))


def test_a_pasted_ten_thousand_character_value_is_named_not_echoed(tmp_path: Path) -> None:
    # the fuzz below found it on a fresh clone: a colour of 10,000 characters came back whole in the message
    data = yaml.safe_load((Path(__file__).resolve().parent.parent / "sim" / "worlds" / "office.yaml")
                          .read_text(encoding="utf-8"))
    body = next(lm for lm in data["landmarks"] if lm.get("kind") == "body")
    body["colour"] = "a" * 10_000
    path = tmp_path / "pasted.yaml"
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    with pytest.raises(WorldError) as err:
        load_world_file(path)
    message = str(err.value)
    assert "unknown colour" in message and "characters in all)" in message
    assert len(message) < 1000 and body["name"] in message


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture],
          phases=(Phase.explicit, Phase.reuse, Phase.generate))  # a failure is shown as found: shrinking a world
@given(world=st.sampled_from(sorted(world_names())), picks=st.lists(st.tuples(st.integers(0, 10**6), _DAMAGE),
                                                                    min_size=1, max_size=4))
def test_a_damaged_world_file_loads_or_is_one_named_error(tmp_path: Path, world: str,
                                                          picks: list[tuple[int, object]]) -> None:
    from sim.world import world_path

    data: object = yaml.safe_load(world_path(world).read_text(encoding="utf-8"))
    for at, value in picks:
        leaves = _leaves(data)
        data = _replace(data, leaves[at % len(leaves)], value)
    path = tmp_path / "damaged.yaml"
    path.write_text(yaml.safe_dump(data, allow_unicode=True), encoding="utf-8")
    try:
        loaded = load_world_file(path)
    except WorldError as err:
        message = str(err)
        assert message and "Traceback" not in message and len(message) < 5_000
        return
    numbers = [v for v in _numbers(loaded.model_dump())]
    assert all(math.isfinite(v) for v in numbers)  # what loads is usable: every number a place or a size


def _numbers(data: object) -> list[float]:
    if isinstance(data, dict):
        return [n for v in data.values() for n in _numbers(v)]
    if isinstance(data, list | tuple):
        return [n for v in data for n in _numbers(v)]
    return [float(data)] if isinstance(data, int | float) and not isinstance(data, bool) else []


def test_a_damaged_name_in_a_world_file_is_named_short(tmp_path: Path) -> None:
    # found by the world-file fuzz: a doorway's wall of 10,000 letters was echoed whole (a 10,728-character error)
    import yaml

    from sim.world import WorldError, load_world_file

    data = yaml.safe_load((Path(__file__).resolve().parent.parent / "sim" / "worlds" / "building.yaml").read_text())
    data["doorways"][4]["wall"] = "a" * 10_000
    damaged = tmp_path / "damaged.yaml"
    damaged.write_text(yaml.safe_dump(data), encoding="utf-8")
    with pytest.raises(WorldError) as err:
        load_world_file(damaged)
    said = str(err.value)
    assert "there is no wall called 'aaaa" in said and "…'" in said and len(said) < 2_000
