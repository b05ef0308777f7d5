"""The simulated TurtleBot as the executor's `Robot`: behaviours, sensing and time.

One `tick` is one control period (20 Hz by default): the velocity command
that the running behaviour set is limited by the robot's accelerations, turned
into wheel speeds, and the physics is stepped until the period is over.
Everything that follows a run from outside (the recorder, the live log) hooks
into `tick_listeners` and the executor's events; the robot itself keeps the
facts a report needs: trajectory, distance, speech, photos.
"""

from __future__ import annotations

import math
import time as wallclock
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from interpreter.ast import Call
from interpreter.behaviour import Behaviour
from interpreter.signature import Signature, turtlebot

from . import behaviours
from .geometry import distance_to, wrap
from .scene import MARKER_HEIGHT, Scene, build_scene
from .sensing import HIDDEN_MARGIN, Frame, behind_one_wall, in_line_of_sight, obstacle_within, pixels_of, render
from .turtlebot import RobotDims, turtlebot2
from .world import Body, Doorway, Marker, Place, World

ODOMETER_STEP = 0.02  # metres: moves smaller than this (the wobble of a turn in place) are not counted as driving

TickListener = Callable[["SimRobot"], None]


@dataclass
class Photo:
    time: float
    path: Path | None
    pose: tuple[float, float, float]
    landmarks: dict[str, float] = field(default_factory=dict)  # landmark → share of the frame it fills (0-1)
    image: np.ndarray | None = field(default=None, repr=False, compare=False)  # the picture (for the recording)

    def caption(self) -> str:
        """ "barista (18% of the frame), red cone (2%)": what is in the picture, by the segmentation mask."""
        seen = sorted(self.landmarks.items(), key=lambda kv: -kv[1])
        if not seen:
            return "no landmark in view"
        first, *rest = seen

        def share(s: float) -> str:
            return "under 1%" if s < 0.005 else f"{s:.0%}"

        return ", ".join([f"{first[0]} ({share(first[1])} of the frame)", *(f"{n} ({share(s)})" for n, s in rest)])


class SimRobot:
    """A TurtleBot in a pybullet world, stepping only when the executor ticks it."""

    def __init__(self, world: World, *, dims: RobotDims | None = None, signature: Signature | None = None,
                 control_hz: float = 20.0, physics_hz: float = 120.0, camera_hz: float = 10.0,
                 photo_dir: Path | None = None, speak: bool = False, gui: bool = False,
                 realtime: bool = False) -> None:
        self.world = world
        self.dims = dims or turtlebot2()
        self.signature = signature or turtlebot()
        self.scene: Scene = build_scene(world, dims=self.dims, gui=gui, physics_hz=physics_hz)
        self.substeps = max(1, round(physics_hz / control_hz))
        self._step = self.scene.client.stepSimulation  # bound once: bullet_client makes a partial per lookup
        self.dt = self.substeps / physics_hz
        self.camera_period = 1.0 / camera_hz
        self.photo_dir = photo_dir
        self.speak = speak
        self.realtime = realtime
        self.time = 0.0
        self.ticks = 0
        self.command: tuple[float, float] = (0.0, 0.0)  # wanted (v, w), set by behaviours
        self.applied: tuple[float, float] = (0.0, 0.0)  # after acceleration limits
        self.distance = 0.0  # metres driven
        self.active: Behaviour | None = None
        self.turned = 0.0  # radians turned, unwrapped (counter-clockwise positive)
        # (heading, x, y) a Move meant to end on: the next Move, started from there, keeps that heading and point
        # rather than the measured ones, so moves one after another do not add up their small errors
        self.heading_hold: tuple[float, float, float] | None = None
        x, y, yaw = self.pose()
        self._odometer = (x, y)  # where the distance was last counted from
        self.trajectory: list[tuple[float, float, float, float]] = [(0.0, x, y, yaw)]
        self.said: list[tuple[float, str]] = []
        self.photos: list[Photo] = []
        self.heard: list[tuple[float, str]] = []  # everything told, and every answer heard, for the report
        self.conversations: list[tuple[float, str, str, str | None]] = []  # (time, who, question, answer)
        self._unread: list[str] = []  # told words not yet consumed by a Told condition
        self._scheduled: list[tuple[float, str]] = []
        self._frame: Frame | None = None
        self._offered: Frame | None = None  # a frame someone else rendered at this tick (`offer_frame`)
        self._corner_cache: dict[str, list[list[float]]] = {}
        self.tick_listeners: list[TickListener] = []
        self.progress_time = 0.0
        self._anchor = (x, y, yaw)
        self._wall_start = wallclock.monotonic()

    # -- the Robot protocol ------------------------------------------------------
    def now(self) -> float:
        return self.time

    def behaviour(self, action: Call) -> Behaviour:
        self.active = self._behaviour(action)  # what the wheels are doing now (a recording shows a Navigate's plan)
        return self.active

    def _behaviour(self, action: Call) -> Behaviour:
        a: tuple[Any, ...] = action.args
        name = action.name
        if name == "Move":
            return behaviours.Move(self, *(float(v) for v in a))
        if name == "Face":
            return behaviours.Face(self, float(a[0]))
        if name == "LookAt":
            return behaviours.LookAt(self, str(a[0]))
        if name == "Navigate":
            return behaviours.Navigate(self, str(a[0]))
        if name == "Say":
            return behaviours.Say(self, str(a[0]))
        if name == "Photo":
            return behaviours.Photo(self)
        if name == "Wait":
            return behaviours.Wait(self, float(a[0]))
        if name == "Ask":
            choices = a[2] if isinstance(a[2], tuple) else (str(a[2]),)
            return behaviours.Ask(self, str(a[0]), str(a[1]), choices)
        if name == "LookFor":
            return behaviours.LookFor(self, str(a[0]))
        raise ValueError(f"the TurtleBot has no action {name}")  # the checker prevents this

    def sense(self, condition: Call) -> bool | None:
        name = condition.name
        a: tuple[Any, ...] = condition.args
        if name == "Stop":
            item = self.world.find(str(a[1]))
            x, y, _ = self.pose()
            return item is not None and distance_to(self.world, item, x, y) <= float(a[0])
        if name == "Visible":
            return self.visible(str(a[0]))
        if name == "Obstacle":
            return obstacle_within(self.scene, float(a[0]), backwards=self.applied[0] < -1e-3) is not None
        if name == "Told":
            return self._consume(str(a[0]))
        return None  # Asked: only the person knows; the executor asks its oracle

    def tick(self) -> None:
        self._apply_command()
        step = self._step
        for _ in range(self.substeps):
            step()
        self.ticks += 1
        self.time = round(self.ticks * self.dt, 9)
        x, y, yaw = self.pose()
        pyaw = self.trajectory[-1][3]
        ox, oy = self._odometer
        if math.hypot(x - ox, y - oy) >= ODOMETER_STEP:  # the base's wobble while turning in place is not driving
            self.distance += math.hypot(x - ox, y - oy)
            self._odometer = (x, y)
        self.turned += wrap(yaw - pyaw)
        self.trajectory.append((self.time, x, y, yaw))
        ax, ay, ayaw = self._anchor
        if math.hypot(x - ax, y - ay) > 0.01 or abs(wrap(yaw - ayaw)) > 0.03 or self.command == (0.0, 0.0):
            self.reset_progress()
        while self._scheduled and self._scheduled[0][0] <= self.time + 1e-9:
            self.tell(self._scheduled.pop(0)[1])
        for listener in self.tick_listeners:
            listener(self)
        if self.realtime:
            ahead = self.time - (wallclock.monotonic() - self._wall_start)
            if ahead > 0:
                wallclock.sleep(ahead)

    def halt(self) -> None:
        self.command = (0.0, 0.0)
        self.applied = (0.0, 0.0)
        self.scene.robot.drive(0.0, 0.0)

    # -- state ---------------------------------------------------------------------
    def pose(self) -> tuple[float, float, float]:
        return self.scene.robot.pose()

    def reset_progress(self) -> None:
        self.progress_time = self.time
        self._anchor = self.pose()

    def contacts(self) -> list[str]:
        """Names of what the robot's shell or deck touches (not the floor)."""
        names = []
        for contact in self.scene.client.getContactPoints(bodyA=self.scene.robot.id):
            other = contact[2]
            name = self.scene.names.get(other)
            if name and name != "the floor" and name not in names:
                names.append(name)
        return names

    def _apply_command(self) -> None:
        v, w = self.command
        lim = self.dims.limits
        v = max(-lim.max_speed, min(lim.max_speed, v))
        w = max(-lim.max_angular_speed, min(lim.max_angular_speed, w))
        av, aw = self.applied
        dv, dw = lim.max_acceleration * self.dt, lim.max_angular_acceleration * self.dt
        av += max(-dv, min(dv, v - av))
        aw += max(-dw, min(dw, w - aw))
        self.applied = (av, aw)
        self.scene.robot.drive(av, aw)

    # -- perception ----------------------------------------------------------------
    @property
    def last_frame(self) -> Frame | None:
        """The latest sensing frame, without rendering one."""
        return self._frame

    def frame(self) -> Frame:
        """The camera image, rendered at most `camera_hz` times a simulated second."""
        if self._frame is None or self.time - self._frame.time >= self.camera_period - 1e-9:
            offered = self._offered
            self._frame = offered if offered is not None and offered.time == self.time \
                else render(self.scene, time=self.time)
            self._offered = None
        return self._frame

    def offer_frame(self, frame: Frame) -> None:
        """A camera frame rendered by someone else (the recorder) at this tick, after its physics.

        If the robot needs a new frame before the next tick, it takes this one instead of rendering the same
        picture again: nothing moves between ticks, so it is the very frame it would render.  A frame it does
        not need now is not kept (it would change when the robot next renders, and so what it senses).
        """
        if frame.time == self.time:
            self._offered = frame

    def visible(self, name: str) -> bool:
        item = self.world.find(name)
        x, y, yaw = self.pose()
        cam = self.dims.camera
        if isinstance(item, Body | Marker):
            if distance_to(self.world, item, x, y) > cam.visible_max_range or not self._in_view(item, x, y, yaw):
                return False  # no need to render what the camera cannot have in its field of view
            if behind_one_wall(self.scene, self._corners(item)):
                return False  # nor what a wall hides whole (the render's answer, without the render)
            body = self.scene.landmark_ids[item.name]
            return pixels_of(self.frame(), body) >= cam.visible_min_pixels
        if isinstance(item, Place):
            return distance_to(self.world, item, x, y) == 0.0
        if isinstance(item, Doorway):
            cx, cy = self.world.doorway_centre(item)
            bearing = wrap(math.atan2(cy - y, cx - x) - yaw)
            return (abs(bearing) <= cam.horizontal_fov / 2 and math.hypot(cx - x, cy - y) <= cam.visible_max_range
                    and in_line_of_sight(self.scene, (cx, cy, 0.5)))
        return False

    def _corners(self, item: Body | Marker) -> list[list[float]]:
        """The eight corners of the box around a landmark's shape, grown by `HIDDEN_MARGIN` (landmarks
        do not move, so each is computed once)."""
        corners = self._corner_cache.get(item.name)
        if corners is None:
            m = HIDDEN_MARGIN
            if isinstance(item, Marker):
                sx, sy, top = item.size[0], item.size[1], MARKER_HEIGHT
            else:
                sx, sy, top = item.size[0], item.size[1], item.size[0] if item.shape == "sphere" else item.size[2]
            hx, hy = sx / 2 + m, sy / 2 + m
            c, s = math.cos(item.pose.heading), math.sin(item.pose.heading)
            # 1 mm above the floor: a ray to the floor's plane would hit the floor
            corners = [[item.pose.x + c * dx - s * dy, item.pose.y + s * dx + c * dy, z]
                       for dx in (-hx, hx) for dy in (-hy, hy) for z in (0.001, top + m)]
            self._corner_cache[item.name] = corners
        return corners

    def _in_view(self, item: Body | Marker, x: float, y: float, yaw: float) -> bool:
        """Whether any part of the item's footprint is within the camera's horizontal field of view."""
        cx, cy = item.pose.x, item.pose.y
        reach = math.hypot(item.size[0], item.size[1]) / 2
        distance = math.hypot(cx - x, cy - y)
        if distance <= reach + self.dims.base.radius:
            return True
        half_width = math.asin(min(1.0, reach / distance))
        bearing = abs(wrap(math.atan2(cy - y, cx - x) - yaw))
        return bearing - half_width <= self.dims.camera.horizontal_fov / 2 + 0.05

    def take_photo(self) -> str:
        pose = self.pose()
        path = None
        if self.photo_dir is not None:
            from PIL import Image

            self.photo_dir.mkdir(parents=True, exist_ok=True)
            path = self.photo_dir / f"photo-{len(self.photos) + 1:03d}.png"
            cam = self.dims.camera
            frame = render(self.scene, cam.photo_width, cam.photo_height, self.time)
            Image.fromarray(np.ascontiguousarray(frame.rgb)).save(path)
        else:
            frame = self.frame()
        total = frame.segmentation.size
        seen = {name: pixels_of(frame, body) / total for name, body in self.scene.landmark_ids.items()}
        photo = Photo(self.time, path.absolute() if path else None, pose,
                      {n: round(s, 4) for n, s in seen.items() if s > 0}, np.ascontiguousarray(frame.rgb))
        self.photos.append(photo)
        return f"{'saved ' + str(path) if path else 'taken'}: {photo.caption()}"

    # -- the person ----------------------------------------------------------------
    def tell(self, text: str) -> None:
        """Words the person says while the task runs; each feeds one `Told` condition."""
        self.heard.append((self.time, text))
        self._unread.extend(w for w in _words(text))

    def tell_at(self, at: float, text: str) -> None:
        self._scheduled.append((at, text))
        self._scheduled.sort()

    def _consume(self, word: str) -> bool:
        wanted = _words(word)
        if wanted and all(w in self._unread for w in wanted):
            for w in wanted:
                self._unread.remove(w)
            return True
        return False

    def close(self) -> None:
        self.scene.close()


def _words(text: str) -> list[str]:
    return [w.strip(".,!?;:\"'").lower() for w in text.split() if w.strip(".,!?;:\"'")]
