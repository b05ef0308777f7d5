"""The TurtleBot's actions as behaviours, closed-loop on the simulated pose.

Each `update` reads the pose, sets a velocity command (v, w) on the robot and
returns at once; the robot applies its acceleration limits and steps the
physics in `tick`.  Motions fail when the robot is commanded to move and has
not moved for `BLOCKED_AFTER` seconds, naming where and what it is against.
"""

from __future__ import annotations

import contextlib
import math
import shutil
import subprocess
from typing import TYPE_CHECKING

from interpreter.behaviour import Behaviour, Status

from .geometry import centre_of, wrap
from .world import Body, Marker

if TYPE_CHECKING:
    from .robot import SimRobot
    from .world import Place

BLOCKED_AFTER = 2.0  # s without progress while commanded to move
POSITION_TOLERANCE = 0.02  # m
HEADING_TOLERANCE = 0.01  # rad
AIM_TOLERANCE = 0.05  # rad: turn toward the goal first until this close
HOLD_TOLERANCE = 0.05  # rad: a heading this close to the one the move before meant is taken as that one


class _Motion(Behaviour):
    """Shared by every action that drives the wheels: the blocked check and the stop."""

    def __init__(self, name: str, robot: SimRobot) -> None:
        super().__init__(name)
        self.robot = robot

    def initialise(self) -> None:
        self.robot.reset_progress()

    def blocked(self) -> bool:
        if self.robot.time - self.robot.progress_time < BLOCKED_AFTER:
            return False
        x, y, _ = self.robot.pose()
        against = self.robot.contacts()
        what = f"against {', '.join(against)}" if against else "with nothing in contact (wheels slipping?)"
        self.feedback = f"blocked at ({x:.2f}, {y:.2f}) {what}: no progress for {BLOCKED_AFTER:g} s"
        return True

    def terminate(self, new_status: Status) -> None:
        self.robot.command = (0.0, 0.0)
        self.robot.heading_hold = None  # a drive of another kind leaves no heading for a Move to keep

    def turn_speed(self, remaining: float, cap: float) -> float:
        """A yaw rate that reaches `remaining` radians without overshoot under the robot's limits."""
        alpha = self.robot.dims.limits.max_angular_acceleration
        speed = min(cap, math.sqrt(2 * alpha * abs(remaining) * 0.8), 4.0 * abs(remaining) + 0.05)
        return math.copysign(speed, remaining)

    def drive_speed(self, remaining: float, cap: float) -> float:
        a = self.robot.dims.limits.max_acceleration
        return min(cap, math.sqrt(2 * a * max(remaining, 0.0) * 0.8), 2.0 * remaining + 0.03)


class Move(_Motion):
    """Move(dx, dy, dtheta, v, w): turn toward (dx, dy), drive there, then turn to the final heading.

    The final heading counts whole turns: Move(0, 0, -12.5, ...) turns almost
    two full times clockwise.  Backing up (dx < 0, dy = 0) drives in reverse
    instead of turning around.
    """

    def __init__(self, robot: SimRobot, dx: float, dy: float, dtheta: float, v: float, w: float) -> None:
        super().__init__("Move", robot)
        self.dx, self.dy, self.dtheta, self.v, self.w = dx, dy, dtheta, v, w
        self.phase = "aim"
        self.goal = (0.0, 0.0)
        self.offset = 0.0
        self.final_heading = 0.0
        self.reverse = dx < 0 and dy == 0
        self.turn_start = 0.0

    holds_heading = True
    """Whether the move is relative to the heading the move before meant to end on (see `SimRobot.heading_hold`)."""

    def initialise(self) -> None:
        super().initialise()
        x, y, yaw = self.robot.pose()
        hold = self.robot.heading_hold
        self.offset = 0.0  # the heading error the move before left, made good by this one
        if self.holds_heading and hold is not None and math.hypot(x - hold[1], y - hold[2]) < 2 * POSITION_TOLERANCE \
                and abs(wrap(hold[0] - yaw)) < HOLD_TOLERANCE:
            self.offset = wrap(hold[0] - yaw)
            x, y = hold[1], hold[2]  # from where the move before meant to end: its shortfall is not carried on
        ref = yaw + self.offset
        c, s = math.cos(ref), math.sin(ref)
        self.goal = (x + self.dx * c - self.dy * s, y + self.dx * s + self.dy * c)
        self.final_heading = ref + self.dtheta
        self.turn_start = self.robot.turned
        self.phase = "aim" if math.hypot(self.dx, self.dy) > POSITION_TOLERANCE else "turn"

    def update(self) -> Status:
        robot = self.robot
        x, y, yaw = robot.pose()
        if self.phase in ("aim", "drive"):
            gx, gy = self.goal
            remaining = math.hypot(gx - x, gy - y)
            bearing = math.atan2(gy - y, gx - x) + (math.pi if self.reverse else 0.0)
            error = wrap(bearing - yaw)
            if self.v <= 0:
                self.feedback = "cannot drive: the speed v is 0"
                return Status.FAILURE
            if self.phase == "aim":
                if abs(error) > AIM_TOLERANCE and remaining > POSITION_TOLERANCE:
                    if self.w <= 0:
                        self.feedback = "cannot turn toward the goal: the turn rate w is 0"
                        return Status.FAILURE
                    robot.command = (0.0, self.turn_speed(error, self.w))
                    return Status.FAILURE if self.blocked() else Status.RUNNING
                self.phase = "drive"
            # Along-track distance left: stop when the goal is reached or passed.
            ahead = (gx - x) * math.cos(yaw) + (gy - y) * math.sin(yaw)
            along = -ahead if self.reverse else ahead
            if remaining > POSITION_TOLERANCE and along > 0.005:
                # a repetition that another follows drives through its end at speed (no slowing to a stop)
                speed = self.v if self.flows() else self.drive_speed(along, self.v)
                w = max(-self.w, min(self.w, 2.0 * error)) if self.w > 0 else 0.0
                robot.command = (-speed if self.reverse else speed, w)
                return Status.FAILURE if self.blocked() else Status.RUNNING
            self.phase = "turn"
        remaining_turn = self.dtheta + self.offset - (robot.turned - self.turn_start)
        if abs(remaining_turn) > HEADING_TOLERANCE:
            if self.w <= 0:
                self.feedback = "cannot turn: the turn rate w is 0"
                return Status.FAILURE
            robot.command = (0.0, self.turn_speed(remaining_turn, self.w))
            return Status.FAILURE if self.blocked() else Status.RUNNING
        if not self.flows():
            robot.command = (0.0, 0.0)
        return Status.SUCCESS

    def flows(self) -> bool:
        """Whether this move hands on to the next repetition moving: a straight drive that repeats (a turn at
        the end, or a turn in place, still comes to rest, to keep its heading exact)."""
        return self.repeats and self.dtheta == 0 and math.hypot(self.dx, self.dy) > POSITION_TOLERANCE

    def terminate(self, new_status: Status) -> None:
        if not (new_status is Status.SUCCESS and self.flows()):  # else the next repetition takes the wheels as they are
            super().terminate(new_status)
        if new_status is Status.SUCCESS:  # a Face or LookAt too: the next Move keeps the heading it turned to
            x, y, _ = self.robot.pose()
            gx, gy = self.goal if math.hypot(self.dx, self.dy) > POSITION_TOLERANCE else (x, y)
            self.robot.heading_hold = (wrap(self.final_heading), gx, gy)


class Face(Move):
    """Face(heading): the shortest turn to an absolute compass heading."""

    def __init__(self, robot: SimRobot, heading: float) -> None:
        super().__init__(robot, 0.0, 0.0, 0.0, 0.0, 1.5)
        self.name = "Face"
        self.heading = heading
        self.holds_heading = False  # a compass heading, not one relative to the move before

    def initialise(self) -> None:
        self.dtheta = wrap(self.heading - self.robot.pose()[2])
        super().initialise()


class LookAt(Move):
    """LookAt(landmark): the shortest turn in place to face the landmark's centre (a room's, a doorway's)."""

    def __init__(self, robot: SimRobot, landmark: str) -> None:
        super().__init__(robot, 0.0, 0.0, 0.0, 0.0, 1.5)
        self.name = "LookAt"
        self.landmark = landmark
        self.holds_heading = False  # a bearing to the landmark, not one relative to the move before
        self.missing = False

    def initialise(self) -> None:
        item = self.robot.world.find(self.landmark)
        self.missing = item is None
        if item is not None:
            x, y, yaw = self.robot.pose()
            cx, cy = centre_of(self.robot.world, item)
            self.dtheta = wrap(math.atan2(cy - y, cx - x) - yaw) if math.dist((x, y), (cx, cy)) > 1e-6 else 0.0
        super().initialise()

    def update(self) -> Status:
        if self.missing:
            self.feedback = f"there is no {self.landmark!r} in the world {self.robot.world.name!r}"
            return Status.FAILURE
        return super().update()


class Navigate(_Motion):
    """Navigate(landmark): follow an A* path over the world's occupancy grid, then face the landmark.

    The follower tracks the plan's line, leg by leg: the carrot is a point a little ahead on the current
    leg, never beyond its end, so the robot goes round a door frame where the plan does, not across it;
    at a sharp corner it stops and turns in place.  When it is blocked anyway (a body it brushed, a
    person in the way) it backs off and plans again from where it is, `RETRIES` times, before failing
    with where it is and what it is against.
    """

    LOOKAHEAD = 0.3  # m ahead on the current leg
    SWITCH = 0.12  # m from a leg's end: go on with the next leg
    SHARP = 0.5  # rad: a turn onto the next leg sharper than this is made in place
    SPEED = 0.5  # m/s
    TURN = 1.5  # rad/s
    RETRIES = 2  # back off and plan again this many times before failing
    BACK_OFF = 0.25  # m

    def __init__(self, robot: SimRobot, landmark: str) -> None:
        super().__init__("Navigate", robot)
        self.landmark = landmark
        self.path: list[tuple[float, float]] = []
        self.index = 0  # the current leg runs from path[index] to path[index + 1]
        self.facing: Move | None = None
        self.backing: Move | None = None
        self.retries = 0
        self.why = ""  # what blocked it, for the failure after the last retry

    def initialise(self) -> None:
        super().initialise()
        self.facing = None
        self.backing = None
        self.retries = 0
        self.why = ""
        self._plan()

    def _plan(self) -> bool:
        from .planner import PlanError, plan_to, why_unreachable

        self.index = 0
        x, y, _ = self.robot.pose()
        try:
            self.path = plan_to(self.robot.world, (x, y), self.landmark)
        except PlanError as err:
            reason = str(err)
            with contextlib.suppress(PlanError):
                why = why_unreachable(self.robot.world, self.landmark)
                if why and not self.why:  # the world says why ("the storeroom is locked …")
                    reason = f"I can't get to {self.landmark!r}: {why}"
            self.feedback = f"{self.why}; then {reason}" if self.why else reason
            self.path = []
            return False
        return True

    def update(self) -> Status:
        robot = self.robot
        if not self.path:
            return Status.FAILURE
        if self.facing is not None:
            status = self.facing.update()
            self.feedback = self.facing.feedback
            return status
        if self.backing is not None:
            return self._back_off()
        x, y, yaw = robot.pose()
        # Onto the next leg once this one's end is near or passed.
        while self.index < len(self.path) - 2:
            a, b = self.path[self.index], self.path[self.index + 1]
            if math.dist((x, y), b) > self.SWITCH and _along(a, b, (x, y)) < 1.0:
                break
            self.index += 1
        a, b = self.path[self.index], self.path[self.index + 1] if len(self.path) > 1 else self.path[0]
        last = self.index >= len(self.path) - 2
        remaining = math.dist((x, y), self.path[-1])
        if last and remaining < 0.05:
            return self._face_landmark()
        tx, ty = _carrot(a, b, (x, y), self.LOOKAHEAD)
        error = wrap(math.atan2(ty - y, tx - x) - yaw)
        if abs(error) > self.SHARP:
            robot.command = (0.0, self.turn_speed(error, self.TURN))
        else:
            to_corner = math.dist((x, y), b)
            slow = remaining if last else (to_corner if self._sharp_after(self.index) else math.inf)
            speed = min(self.SPEED, self.drive_speed(slow, self.SPEED)) if math.isfinite(slow) else self.SPEED
            robot.command = (speed * max(0.3, math.cos(error)), max(-self.TURN, min(self.TURN, 2.5 * error)))
        if self.blocked():
            return self._recover()
        return Status.RUNNING

    def _sharp_after(self, index: int) -> bool:
        """Whether the turn from leg `index` onto the next is made in place (so the robot slows for it)."""
        if index + 2 >= len(self.path):
            return False
        (ax, ay), (bx, by), (cx, cy) = self.path[index:index + 3]
        return abs(wrap(math.atan2(cy - by, cx - bx) - math.atan2(by - ay, bx - ax))) > self.SHARP

    def _recover(self) -> Status:
        """Blocked: back off a little and plan again, or fail saying where and against what."""
        if self.retries >= self.RETRIES:
            self.feedback += f"; backed off and planned again {self.RETRIES} times"
            return Status.FAILURE
        self.retries += 1
        self.why = self.feedback
        self.backing = Move(self.robot, -self.BACK_OFF, 0.0, 0.0, 0.3, self.TURN)
        self.backing.initialise()
        return self._back_off()

    def _back_off(self) -> Status:
        assert self.backing is not None
        status = self.backing.update()
        if status is Status.RUNNING:
            return status
        self.backing.terminate(status)
        self.backing = None
        self.robot.reset_progress()
        # Backed off, or could not (something behind too): either way, plan again from here.
        return Status.RUNNING if self._plan() else Status.FAILURE

    def _face_landmark(self) -> Status:
        from .world import Body, Place

        item = self.robot.world.find(self.landmark)
        x, y, yaw = self.robot.pose()
        if isinstance(item, Place):
            heading = self._into(item, x, y)
            if heading is None:
                self.robot.command = (0.0, 0.0)
                return Status.SUCCESS
        elif isinstance(item, Body):
            cx, cy = centre_of(self.robot.world, item)
            heading = math.atan2(cy - y, cx - x)
        else:
            self.robot.command = (0.0, 0.0)
            return Status.SUCCESS
        self.facing = Move(self.robot, 0.0, 0.0, wrap(heading - yaw), 0.0, self.TURN)
        self.facing.initialise()
        return self.facing.update()


    def _into(self, room: Place, x: float, y: float) -> float | None:
        """The heading that looks into `room` from where the robot stopped: toward its centre when that is
        still some way off, else on along the way it came in; None when it never left the room."""
        cx, cy = room.centre
        if math.hypot(cx - x, cy - y) > 0.4:
            return math.atan2(cy - y, cx - x)

        def inside(p: tuple[float, float]) -> bool:
            return room.min[0] <= p[0] <= room.max[0] and room.min[1] <= p[1] <= room.max[1]

        entry = next((p for p in self.path if inside(p)), None)
        if entry is None or inside(self.path[0]) or math.dist(entry, (x, y)) < 0.2:
            return None
        return math.atan2(y - entry[1], x - entry[0])


def _along(a: tuple[float, float], b: tuple[float, float], p: tuple[float, float]) -> float:
    """Where p projects onto the leg a-b: 0 at a, 1 at b."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    length2 = dx * dx + dy * dy
    return 1.0 if length2 < 1e-12 else ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / length2


def _carrot(a: tuple[float, float], b: tuple[float, float], p: tuple[float, float],
            lookahead: float) -> tuple[float, float]:
    """The point `lookahead` metres past p's projection on the leg a-b, but never beyond b."""
    length = math.dist(a, b)
    if length < 1e-9:
        return b
    t = max(0.0, _along(a, b, p)) * length + lookahead
    if t >= length:
        return b
    return (a[0] + (b[0] - a[0]) * t / length, a[1] + (b[1] - a[1]) * t / length)


class Hold(Behaviour):
    """Stand still for a time: the shape of Wait, Say and Photo."""

    def __init__(self, name: str, robot: SimRobot, seconds: float) -> None:
        super().__init__(name)
        self.robot = robot
        self.seconds = seconds
        self.until = 0.0

    def initialise(self) -> None:
        self.robot.command = (0.0, 0.0)
        self.until = self.robot.time + self.seconds

    def update(self) -> Status:
        self.robot.command = (0.0, 0.0)
        return Status.SUCCESS if self.robot.time >= self.until - 1e-9 else Status.RUNNING


class Wait(Hold):
    def __init__(self, robot: SimRobot, seconds: float) -> None:
        super().__init__("Wait", robot, seconds)


class Say(Hold):
    """Say(text): logged and shown at once; spoken with espeak-ng when that is installed and asked for."""

    def __init__(self, robot: SimRobot, text: str) -> None:
        words = len(text.split())
        super().__init__("Say", robot, max(0.5, words / 2.5))  # about 150 words a minute
        self.text = text

    def initialise(self) -> None:
        super().initialise()
        self.robot.said.append((self.robot.time, self.text))
        if self.robot.speak and shutil.which("espeak-ng"):
            subprocess.Popen(["espeak-ng", "--", self.text], stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL)


class Photo(Hold):
    """Photo(): render the camera at full resolution and keep the picture with the run."""

    def __init__(self, robot: SimRobot) -> None:
        super().__init__("Photo", robot, 0.5)

    def initialise(self) -> None:
        super().initialise()
        self.feedback = self.robot.take_photo()


class Ask(Behaviour):
    """Ask(person, question, choices): face the person, ask, and hear their answer (its `result`).

    The person is the world's simulated one: present or away today, answering from their `answers`.
    "" is whoever is in the room with the robot.  Nobody there: the result is "not here".  A question
    they have no answer for among the choices leaves the result None, and the executor asks the
    teacher.  A person who is in today but in another room is not shouted to: the action fails,
    saying where they are (the task should have gone there first).
    """

    THINK = 1.0  # s the person takes to answer

    def __init__(self, robot: SimRobot, person: str, question: str, choices: tuple[str, ...]) -> None:
        super().__init__("Ask")
        self.robot = robot
        self.person = person
        self.question = question
        self.choices = choices
        self.facing: Move | None = None
        self.until = 0.0
        self.who: str | None = None
        self.failure = ""

    def initialise(self) -> None:
        from interpreter.memory import NOT_HERE

        robot, world = self.robot, self.robot.world
        self.result = None
        self.facing = None
        self.failure = ""
        x, y, yaw = robot.pose()
        here = world.room_of(x, y)
        body: Body | None = None
        if self.person.strip():
            person = world.person(self.person)
            if person is None:
                self.failure = f"there is no one called {self.person!r} in the {world.name} world"
                return
            self.who = person.name
            found = world.find(person.name) if person.present else None
            body = found if isinstance(found, Body) else None
            if body is not None and here is not None and world.room_of(body.pose.x, body.pose.y) is not here \
                    and math.dist((x, y), (body.pose.x, body.pose.y)) > 2.5:
                room = world.room_of(body.pose.x, body.pose.y)
                self.failure = (f"{person.name} is in the {room.name if room else 'building'}, not here: "
                                f"go to {person.name} first")
                return
        else:
            near = [b for b in world.landmarks if isinstance(b, Body) and b.category == "person"
                    and (here is None or world.room_of(b.pose.x, b.pose.y) is here)]
            body = min(near, key=lambda b: math.dist((x, y), (b.pose.x, b.pose.y)), default=None)
            self.who = body.name if body is not None else None
        if body is None:
            self.result = NOT_HERE
            whom = self.who or "anyone"
            robot.conversations.append((robot.time, self.who or "", self.question, NOT_HERE))
            robot.heard.append((robot.time, f"(no answer: {whom} is not here)"))
            self.until = robot.time + 0.5
            return
        bx, by = body.pose.x, body.pose.y
        self.facing = Move(robot, 0.0, 0.0, wrap(math.atan2(by - y, bx - x) - yaw), 0.0, 1.5)
        self.facing.initialise()

    def update(self) -> Status:
        robot = self.robot
        if self.failure:
            self.feedback = self.failure
            return Status.FAILURE
        if self.facing is not None:
            status = self.facing.update()
            if status is Status.RUNNING:
                return status
            self.facing = None
            if status is Status.FAILURE:
                self.feedback = self.facing_feedback()
                return Status.FAILURE
            question = self.question
            if self.who and question[:1].isupper() and not question.startswith(("I ", "I'")):
                question = question[0].lower() + question[1:]  # "Priya, can you …?"
            words = f"{self.who}, {question}" if self.who else question
            robot.said.append((robot.time, words))
            self.until = robot.time + max(0.5, len(words.split()) / 2.5) + self.THINK
            return Status.RUNNING
        robot.command = (0.0, 0.0)
        if robot.time < self.until - 1e-9:
            return Status.RUNNING
        if self.result is None and self.who is not None:
            person = robot.world.person(self.who)
            answer = person.answer(self.question) if person is not None else None
            chosen = next((c for c in self.choices if answer is not None and c.lower() == answer.lower()), None)
            self.result = chosen
            robot.conversations.append((robot.time, self.who, self.question, chosen))
            if chosen is not None:
                robot.heard.append((robot.time, f"{self.who}: {chosen}"))
                self.feedback = f"{self.who} said {chosen}"
            else:
                self.feedback = f"{self.who} has no answer I know of: asking the teacher"
        return Status.SUCCESS

    def facing_feedback(self) -> str:
        return f"could not turn to {self.who}"

    def terminate(self, new_status: Status) -> None:
        self.robot.command = (0.0, 0.0)
        self.robot.heading_hold = None  # a drive of another kind leaves no heading for a Move to keep


class LookFor(Behaviour):
    """LookFor(kind): turn round once where it stands, watching the camera for a thing of that kind in
    this room; the result is "yes" or "no".  What the camera saw is real (the segmentation mask): a kit
    hidden behind a desk is not found."""

    def __init__(self, robot: SimRobot, kind: str) -> None:
        super().__init__("LookFor")
        self.robot = robot
        self.kind = kind
        self.turn: Move | None = None
        self.targets: dict[int, str] = {}
        self.seen: list[str] = []

    def initialise(self) -> None:
        robot, world = self.robot, self.robot.world
        x, y, _ = robot.pose()
        here = world.room_of(x, y)
        self.seen = []
        self.result = None
        self.targets = {robot.scene.landmark_ids[lm.name]: lm.name for lm in world.of_kind(self.kind)
                        if isinstance(lm, Body | Marker) and lm.name in robot.scene.landmark_ids
                        and (here is None or world.room_of(lm.pose.x, lm.pose.y) is here)}
        self.turn = Move(robot, 0.0, 0.0, 2 * math.pi, 0.0, 1.2)
        self.turn.initialise()

    def update(self) -> Status:
        from .sensing import pixels_of

        assert self.turn is not None
        if self.targets:
            frame = self.robot.frame()
            for body, name in self.targets.items():
                if name not in self.seen and pixels_of(frame, body) >= self.robot.dims.camera.visible_min_pixels:
                    self.seen.append(name)
        status = self.turn.update()
        if status is Status.RUNNING and not self.seen:
            return status
        if status is Status.FAILURE:
            self.feedback = self.turn.feedback
            return status
        self.result = "yes" if self.seen else "no"
        self.feedback = f"saw {', '.join(self.seen)}" if self.seen else f"no {self.kind} here"
        return Status.SUCCESS

    def terminate(self, new_status: Status) -> None:
        self.robot.command = (0.0, 0.0)
        self.robot.heading_hold = None  # a drive of another kind leaves no heading for a Move to keep
