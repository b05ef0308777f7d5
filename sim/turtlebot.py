"""The TurtleBot 2 (Kobuki base), built in pybullet from primitive shapes.

pybullet_data ships no TurtleBot, so the robot is a multibody made here: a
cylindrical shell on two velocity-controlled wheels with a front and a rear
ball caster (frictionless, so they only carry weight), a deck, and a forward
camera.  Every dimension comes from `robots/turtlebot2.yaml`.
"""

from __future__ import annotations

import math
from functools import cache
from pathlib import Path
from typing import Any

import yaml
from pydantic import BaseModel, ConfigDict, Field

ROBOTS = Path(__file__).with_name("robots")


class _Model(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")


class BaseDims(_Model):
    radius: float = Field(gt=0)
    height: float = Field(gt=0)
    mass: float = Field(gt=0)
    clearance: float = Field(ge=0)


class WheelDims(_Model):
    radius: float = Field(gt=0)
    separation: float = Field(gt=0)
    width: float = Field(gt=0)
    mass: float = Field(gt=0)


class CasterDims(_Model):
    radius: float = Field(gt=0)
    offset: float = Field(gt=0)


class DeckDims(_Model):
    height: float = Field(gt=0)
    radius: float = Field(gt=0)
    mass: float = Field(gt=0)


class Limits(_Model):
    max_speed: float = Field(gt=0)
    max_angular_speed: float = Field(gt=0)
    max_acceleration: float = Field(gt=0)
    max_angular_acceleration: float = Field(gt=0)


class CameraDims(_Model):
    fov: float = Field(gt=0, lt=180, description="vertical field of view, degrees")
    width: int = Field(gt=0)
    height: int = Field(gt=0)
    photo_width: int = Field(gt=0)
    photo_height: int = Field(gt=0)
    mount_height: float
    mount_forward: float
    tilt: float
    near: float = Field(gt=0)
    far: float = Field(gt=0)
    visible_min_pixels: int = Field(gt=0)
    visible_max_range: float = Field(gt=0)

    @property
    def horizontal_fov(self) -> float:
        """Radians: what the image's aspect ratio makes of the vertical field of view."""
        half = math.radians(self.fov) / 2
        return 2 * math.atan(math.tan(half) * self.width / self.height)


class RobotDims(_Model):
    name: str
    base: BaseDims
    wheels: WheelDims
    casters: CasterDims
    deck: DeckDims
    limits: Limits
    camera: CameraDims


@cache
def turtlebot2() -> RobotDims:
    return RobotDims.model_validate(yaml.safe_load((ROBOTS / "turtlebot2.yaml").read_text()))


class TurtleBotBody:
    """The robot's pybullet multibody: ids of the body and its wheel joints."""

    LEFT, RIGHT = 0, 1  # link (and joint) indices of the wheels

    def __init__(self, client: Any, dims: RobotDims, x: float, y: float, heading: float) -> None:
        p = client
        self.client = client
        self.dims = dims
        b, w, c, d = dims.base, dims.wheels, dims.casters, dims.deck
        axle = w.radius  # the base frame sits at the wheel axle, so wheels touch the floor
        shell_z = b.clearance + b.height / 2 - axle
        deck_len = d.height - (b.clearance + b.height)
        deck_z = b.clearance + b.height + deck_len / 2 - axle
        shell = p.createCollisionShape(p.GEOM_CYLINDER, radius=b.radius, height=b.height,
                                       collisionFramePosition=[0, 0, shell_z])
        shell_vis = p.createVisualShape(p.GEOM_CYLINDER, radius=b.radius, length=b.height,
                                        visualFramePosition=[0, 0, shell_z], rgbaColor=[0.15, 0.15, 0.15, 1])
        deck = p.createCollisionShape(p.GEOM_CYLINDER, radius=d.radius, height=deck_len)
        deck_vis = p.createVisualShape(p.GEOM_CYLINDER, radius=d.radius, length=deck_len,
                                       rgbaColor=[0.75, 0.75, 0.78, 1])
        sideways = p.getQuaternionFromEuler([math.pi / 2, 0, 0])
        wheel = p.createCollisionShape(p.GEOM_CYLINDER, radius=w.radius, height=w.width,
                                       collisionFrameOrientation=sideways)
        wheel_vis = p.createVisualShape(p.GEOM_CYLINDER, radius=w.radius, length=w.width,
                                        visualFrameOrientation=sideways, rgbaColor=[0.05, 0.05, 0.05, 1])
        caster = p.createCollisionShape(p.GEOM_SPHERE, radius=c.radius)
        # Casters float 3 mm above the floor: the weight rests on the wheels (the Kobuki's wheels are
        # sprung), and the base only tips onto a caster when it pitches.
        caster_z = c.radius + 0.003 - axle
        half = w.separation / 2
        links = [  # (mass, collision, visual, position, joint type)
            (w.mass, wheel, wheel_vis, [0, half, 0], p.JOINT_REVOLUTE),
            (w.mass, wheel, wheel_vis, [0, -half, 0], p.JOINT_REVOLUTE),
            (0.05, caster, -1, [c.offset, 0, caster_z], p.JOINT_FIXED),
            (0.05, caster, -1, [-c.offset, 0, caster_z], p.JOINT_FIXED),
            (d.mass, deck, deck_vis, [0, 0, deck_z], p.JOINT_FIXED),
        ]
        self.id: int = p.createMultiBody(
            baseMass=b.mass, baseCollisionShapeIndex=shell, baseVisualShapeIndex=shell_vis,
            basePosition=[x, y, axle], baseOrientation=p.getQuaternionFromEuler([0, 0, heading]),
            linkMasses=[m for m, *_ in links],
            linkCollisionShapeIndices=[col for _, col, *_ in links],
            linkVisualShapeIndices=[vis for _, _, vis, *_ in links],
            linkPositions=[pos for *_, pos, _ in links],
            linkOrientations=[[0, 0, 0, 1]] * len(links),
            linkInertialFramePositions=[[0, 0, 0]] * len(links),
            linkInertialFrameOrientations=[[0, 0, 0, 1]] * len(links),
            linkParentIndices=[0] * len(links),
            linkJointTypes=[t for *_, t in links],
            linkJointAxis=[[0, 1, 0], [0, 1, 0], [0, 0, 1], [0, 0, 1], [0, 0, 1]],
        )
        for link in (2, 3):
            p.changeDynamics(self.id, link, lateralFriction=0.0, rollingFriction=0.0, spinningFriction=0.0)
        for link in (self.LEFT, self.RIGHT):
            p.changeDynamics(self.id, link, lateralFriction=1.2, rollingFriction=0.0, spinningFriction=0.0)
        # The shell and deck slide along walls rather than climbing them.
        p.changeDynamics(self.id, -1, lateralFriction=0.2)
        p.changeDynamics(self.id, 4, lateralFriction=0.2)
        # The calls made every tick, bound once: bullet_client's __getattr__ builds a partial on every call,
        # a tenth of a bare run's time when pose is read several times a tick.
        self._base_pose = client.getBasePositionAndOrientation
        self._motors = client.setJointMotorControlArray
        self._velocity_control = client.VELOCITY_CONTROL
        self.set_wheel_speeds(0.0, 0.0)

    def set_wheel_speeds(self, left: float, right: float, max_force: float = 5.0) -> None:
        """Wheel angular velocities, rad/s, under pybullet's velocity control."""
        self._motors(self.id, [self.LEFT, self.RIGHT], self._velocity_control,
                     targetVelocities=[left, right], forces=[max_force, max_force])

    def drive(self, v: float, w: float) -> None:
        """The unicycle command (m/s, rad/s) as wheel speeds of the differential drive."""
        r, half = self.dims.wheels.radius, self.dims.wheels.separation / 2
        self.set_wheel_speeds((v - w * half) / r, (v + w * half) / r)

    def pose(self) -> tuple[float, float, float]:
        (x, y, _), (qx, qy, qz, qw) = self._base_pose(self.id)
        yaw = math.atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz))  # the quaternion's yaw
        return x, y, yaw

    def velocity(self) -> tuple[float, float]:
        """Forward speed and yaw rate, in the robot's frame."""
        (vx, vy, _), (_, _, wz) = self.client.getBaseVelocity(self.id)
        yaw = self.pose()[2]
        return vx * math.cos(yaw) + vy * math.sin(yaw), wz
