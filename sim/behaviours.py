"""The TurtleBot's actions as behaviours, closed-loop on the simulated pose.

Each `update` reads the pose, sets a velocity command (v, w) on the robot and
returns at once; the robot applies its acceleration limits and steps the
physics in `tick`.  Motions fail when the robot is commanded to move and has
not moved for `BLOCKED_AFTER` seconds, naming where and what it is against.
"""

from __future__ import annotations

import math
import shutil
import subprocess
from typing import TYPE_CHECKING

from interpreter.behaviour import Behaviour, Status

from .geometry import centre_of, wrap

if TYPE_CHECKING:
    from .robot import SimRobot
    from .world import Place

BLOCKED_AFTER = 2.0  # s without progress while commanded to move
POSITION_TOLERANCE = 0.02  # m
HEADING_TOLERANCE = 0.01  # rad
AIM_TOLERANCE = 0.05  # rad: turn toward the goal first until this close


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
        self.reverse = dx < 0 and dy == 0
        self.turn_start = 0.0

    def initialise(self) -> None:
        super().initialise()
        x, y, yaw = self.robot.pose()
        c, s = math.cos(yaw), math.sin(yaw)
        self.goal = (x + self.dx * c - self.dy * s, y + self.dx * s + self.dy * c)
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
        remaining_turn = self.dtheta - (robot.turned - self.turn_start)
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
        if new_status is Status.SUCCESS and self.flows():
            return  # the next repetition takes over the wheels as they are
        super().terminate(new_status)


class Face(Move):
    """Face(heading): the shortest turn to an absolute compass heading."""

    def __init__(self, robot: SimRobot, heading: float) -> None:
        super().__init__(robot, 0.0, 0.0, 0.0, 0.0, 1.5)
        self.name = "Face"
        self.heading = heading

    def initialise(self) -> None:
        self.dtheta = wrap(self.heading - self.robot.pose()[2])
        super().initialise()


class LookAt(Move):
    """LookAt(landmark): the shortest turn in place to face the landmark's centre (a room's, a doorway's)."""

    def __init__(self, robot: SimRobot, landmark: str) -> None:
        super().__init__(robot, 0.0, 0.0, 0.0, 0.0, 1.5)
        self.name = "LookAt"
        self.landmark = landmark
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
    """Navigate(landmark): follow an A* path over the world's occupancy grid, then face the landmark."""

    LOOKAHEAD = 0.35  # m, pure pursuit
    SPEED = 0.5  # m/s
    TURN = 1.5  # rad/s

    def __init__(self, robot: SimRobot, landmark: str) -> None:
        super().__init__("Navigate", robot)
        self.landmark = landmark
        self.path: list[tuple[float, float]] = []
        self.index = 0
        self.facing: Move | None = None

    def initialise(self) -> None:
        from .planner import PlanError, plan_to

        super().initialise()
        self.facing = None
        self.index = 0
        x, y, _ = self.robot.pose()
        try:
            self.path = plan_to(self.robot.world, (x, y), self.landmark)
        except PlanError as err:
            self.feedback = str(err)
            self.path = []

    def update(self) -> Status:
        robot = self.robot
        if not self.path:
            return Status.FAILURE
        if self.facing is not None:
            status = self.facing.update()
            self.feedback = self.facing.feedback
            return status
        x, y, yaw = robot.pose()
        # Advance along the path to the first waypoint farther than the lookahead.
        while self.index < len(self.path) - 1 and math.dist((x, y), self.path[self.index]) < self.LOOKAHEAD:
            self.index += 1
        tx, ty = self.path[self.index]
        last = self.index == len(self.path) - 1
        remaining = math.dist((x, y), self.path[-1])
        if last and remaining < 0.05:
            return self._face_landmark()
        error = wrap(math.atan2(ty - y, tx - x) - yaw)
        if abs(error) > 0.6:
            robot.command = (0.0, self.turn_speed(error, self.TURN))
        else:
            speed = self.drive_speed(remaining, self.SPEED) if last else self.SPEED
            robot.command = (speed * max(0.3, math.cos(error)), max(-self.TURN, min(self.TURN, 2.5 * error)))
        return Status.FAILURE if self.blocked() else Status.RUNNING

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
