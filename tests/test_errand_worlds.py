"""Worlds for errands: people, kinds of rooms and things, home; the building world; and the simulated
people and the camera answering as the world file says."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from interpreter.behaviour import Status
from interpreter.syntax import parse
from sim.behaviours import Ask, LookFor, Navigate
from sim.errands import every, people_in
from sim.robot import SimRobot
from sim.run import RunOptions, run_program, world_check
from sim.world import HOME, Body, Place, WorldError, load_world, load_world_file


def _write(tmp_path: Path, data: dict[str, object]) -> Path:
    path = tmp_path / "w.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def _small(**extra: object) -> dict[str, object]:
    return {"name": "small", "floor": {"max": [8, 4]},
            "walls": [{"name": "divider", "start": [4, 0], "end": [4, 4]}],
            "doorways": [{"name": "gap", "wall": "divider", "at": 2.0, "width": 1.0}],
            "landmarks": [{"kind": "place", "name": "west room", "category": "office", "min": [0, 0], "max": [4, 4]},
                          {"kind": "place", "name": "east room", "category": "office", "min": [4, 0], "max": [8, 4]}],
            "start": {"x": 1, "y": 1}, **extra}


def test_people_are_bodies_in_their_rooms_and_their_rooms_take_their_names(tmp_path: Path) -> None:
    world = load_world_file(_write(tmp_path, _small(people=[
        {"name": "Ada", "aliases": ["Ada Lovelace"], "room": "east room", "spot": {"x": 6, "y": 2},
         "answers": [{"about": ["tea"], "says": "yes"}]},
        {"name": "Bob", "room": "west room", "present": False}])))
    ada = world.find("Ada Lovelace")
    assert isinstance(ada, Body) and ada.category == "person" and (ada.pose.x, ada.pose.y) == (6, 2)
    assert world.find("Bob") is None  # away today: no body to find
    assert world.find("Ada's office") is world.find("east room")
    assert world.find("Bob's office") is world.find("west room")
    person = world.person("ada")
    assert person is not None and person.answer("Would you like some TEA?") == "yes"
    assert person.answer("Would you like coffee?") is None  # no answer: the teacher is asked
    assert person.answer("steady?") is None  # whole words only: "tea" is not in "steady"


def test_home_is_the_start_unless_the_world_says_where(tmp_path: Path) -> None:
    world = load_world_file(_write(tmp_path, _small()))
    home = world.find("where you started")
    assert isinstance(home, Place) and home.name == HOME and home.centre == (1.0, 1.0)
    world = load_world_file(_write(tmp_path, _small(home={"x": 6, "y": 3})))
    home = world.find("home")
    assert isinstance(home, Place) and home.centre == (6.0, 3.0)


def test_kinds_name_rooms_and_things() -> None:
    building = load_world("building")
    assert [p.name for p in building.of_kind("meeting room")] == [f"meeting room {i}" for i in range(1, 5)]
    assert len(building.of_kind("first-aid kit")) == 5
    assert building.of_kind("nothing of the sort") == []


@pytest.mark.parametrize(("change", "where"), [
    ({"people": [{"name": "Ada", "room": "attic"}]}, "people[0] (Ada).room: there is no place called 'attic'"),
    ({"people": [{"name": "Ada", "room": "east room"}, {"name": "ada", "room": "west room"}]},
     "people[1] (ada).name: another person is also called 'ada'"),
    ({"home": "the moon"}, "home: there is no landmark called 'the moon'"),
    ({"people": [{"name": "Ada", "room": "east room", "answers": [{"about": [], "says": "yes"}]}]},
     "people[0] (Ada).answers[0].about"),
])
def test_a_broken_people_or_home_entry_is_reported_where_it_is_written(tmp_path: Path, change: dict[str, object],
                                                                       where: str) -> None:
    with pytest.raises(WorldError) as err:
        load_world_file(_write(tmp_path, _small(**change)))
    assert where in str(err.value)


# -- the building --------------------------------------------------------------------------
BUILDING = load_world("building")


def test_the_building_is_an_office_floor_as_the_issue_asks() -> None:
    (x0, y0), (x1, y1) = BUILDING.floor.min, BUILDING.floor.max
    assert 35 <= x1 - x0 <= 45 and 20 <= y1 - y0 <= 30
    rooms = [lm for lm in BUILDING.landmarks if isinstance(lm, Place) and lm.category not in ("home", "corridor")]
    assert len(rooms) >= 25
    assert len({r.category for r in rooms}) >= 5
    assert BUILDING.find("lobby") is not None and BUILDING.of_kind("corridor")
    present = [p for p in BUILDING.people if p.present]
    assert len(BUILDING.people) >= 10 and 0 < len(present) < len(BUILDING.people)
    kits = BUILDING.of_kind("first-aid kit")
    assert len({BUILDING.room_of(k.pose.x, k.pose.y).name for k in kits if isinstance(k, Body)}) == len(kits)
    offices = BUILDING.of_kind("office")
    assert any(not people_in(BUILDING, o.name) for o in offices), "some offices are empty"


def test_every_room_of_a_kind_comes_nearest_first_and_locked_ones_are_left_out_with_why() -> None:
    visits = every(BUILDING, "store cupboard")
    assert visits.order == ["store cupboard 1", "store cupboard 2"] or \
        visits.order == ["store cupboard 2", "store cupboard 1"]
    assert "locked" in visits.left_out["store cupboard 3"]
    offices = every(BUILDING, "office")
    assert sorted(offices.order) == sorted(o.name for o in BUILDING.of_kind("office"))
    # from the lobby the first office is one of those nearest to it, not office 1 by its number
    assert offices.order[0] in ("office 4", "office 5", "office 12", "office 13")


def _run(robot: SimRobot, behaviour: Navigate | Ask | LookFor) -> Status:
    behaviour.initialise()
    status = Status.RUNNING
    start = robot.time
    while status is Status.RUNNING and robot.time - start < 300:
        status = behaviour.update()
        if status is Status.RUNNING:
            robot.tick()
    return status


@pytest.mark.slow
def test_looking_round_each_room_finds_exactly_the_things_the_file_puts_there() -> None:
    """The camera, not the file, answers LookFor: so the file must put things where a robot standing in the
    room can see them (not behind a table from the spot "go to the room" ends on)."""
    robot = SimRobot(BUILDING)
    try:
        wrong = []
        for room in [lm for lm in BUILDING.landmarks if isinstance(lm, Place) and lm.category != "home"
                     and not lm.unreachable]:
            assert _run(robot, Navigate(robot, room.name)) is Status.SUCCESS, room.name
            for kind in ("first-aid kit", "printer", "whiteboard", "plant", "person"):
                has = [lm.name for lm in BUILDING.of_kind(kind)
                       if isinstance(lm, Body) and BUILDING.room_of(lm.pose.x, lm.pose.y) is room]
                look = LookFor(robot, kind)
                assert _run(robot, look) is Status.SUCCESS
                if (look.result == "yes") != bool(has):
                    wrong.append((room.name, kind, has, look.result))
        assert not wrong
    finally:
        robot.close()


def test_asking_a_person_hears_the_answer_the_file_gives_and_away_is_not_here() -> None:
    robot = SimRobot(BUILDING)
    try:
        assert _run(robot, Navigate(robot, "Priya's office")) is Status.SUCCESS
        ask = Ask(robot, "Priya", "Can you make the 3 o'clock?", ("yes", "no"))
        assert _run(robot, ask) is Status.SUCCESS
        priya = BUILDING.person("Priya")
        assert priya is not None and ask.result == priya.answer("Can you make the 3 o'clock?")
        assert robot.said[-1][1] == "Priya, can you make the 3 o'clock?"
        assert _run(robot, Navigate(robot, "Tom's office")) is Status.SUCCESS
        away = Ask(robot, "Tom", "Can you make the 3 o'clock?", ("yes", "no"))
        assert _run(robot, away) is Status.SUCCESS and away.result == "not here"
        far = Ask(robot, "Priya", "Tea?", ("yes", "no"))  # she is in, but not here: the task should go there
        assert _run(robot, far) is Status.FAILURE and "go to Priya first" in far.feedback
    finally:
        robot.close()


def test_an_errand_runs_asks_keeps_and_reports_and_the_teacher_answers_what_nobody_knows() -> None:
    text = '''P(V(1, do Navigate("Ben's office") then 2),
V(2, do Ask("Ben", "Is the parcel for you?", ["yes", "no"]) -> "parcel/Ben" then 3)
::V(3, do Navigate("home") then 4)
::V(4, if Is("parcel/Ben", "yes") then 5 else 6)
::V(5, do Say("Ben says the parcel is his") then 7)
::V(6, do Say("Ben says it is not his") then 7)
::V(7, end)
::nil)'''
    program = parse(text)
    assert not [d for d in world_check(program, BUILDING) if d.severity == "error"]
    ben = BUILDING.person("Ben")
    assert ben is not None and ben.answer("Is the parcel for you?") is None  # the file gives him no answer
    asked: list[str] = []

    def teacher(condition: object, vertex: int) -> str:
        asked.append(str(condition))
        return "yes"

    report = run_program(program, BUILDING, RunOptions(record=False), oracle=teacher)
    assert report.status == "terminated", report.reason
    assert len(asked) == 1 and "parcel" in asked[0]
    assert report.kept == {"parcel/Ben": "yes"}
    assert report.said == ["Ben, is the parcel for you?", "Ben says the parcel is his"]
    assert report.asked == ["Ben: Is the parcel for you? → no answer I know of: asked you"]
    assert "kept:\n    parcel/Ben = yes" in report.text()


def test_the_checker_knows_the_worlds_people_and_kinds() -> None:
    program = parse('P(V(1, do Ask("Pryia", "Tea?", ["yes", "no"]) -> "t" then 2), '
                    'V(2, do LookFor("first aid kit") -> "k" then 3)::V(3, end)::nil)')
    found = {d.code: d.message for d in world_check(program, BUILDING)}
    assert "did you mean 'Priya'" in found["world.unknown_person"]
    assert "did you mean 'first-aid kit'" in found["world.unknown_kind"]


def test_the_recording_logs_each_question_its_answer_and_what_was_kept(tmp_path: Path) -> None:
    from rerun.chunk import RrdReader

    text = ('P(V(1, do Navigate("Priya\'s office") then 2), '
            'V(2, do Ask("Priya", "Can you make the 3 o\'clock?", ["yes", "no"]) -> "meeting/Priya" then 3)'
            '::V(3, do Say("Priya said {meeting/Priya}") then 4)::V(4, end)::nil)')
    rrd = tmp_path / "errand.rrd"
    report = run_program(parse(text), BUILDING, RunOptions(rrd=rrd))
    assert report.status == "terminated", report.reason
    answer = report.kept["meeting/Priya"]
    lines: list[str] = []
    reader = RrdReader(rrd)
    for chunk in reader.stream(store=reader.recordings()[0]):
        if chunk.entity_path == "/log":
            batch = chunk.to_record_batch()
            column = next(n for n in batch.schema.names if n.endswith(":text"))
            lines += [v[0] if isinstance(v, list) else v for v in batch.column(column).to_pylist() if v]
    joined = "\n".join(lines)
    assert "robot says: “Priya, can you make the 3 o'clock?”" in joined
    assert f"person says: “Priya: {answer}”" in joined
    assert f"2: kept meeting/Priya = {answer}" in joined
    assert f"robot says: “Priya said {answer}”" in joined
