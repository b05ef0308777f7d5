"""A world file made into pybullet bodies: floor, wall pieces, landmarks, and the robot.

Each landmark's body id is kept by name so that sensing (segmentation masks,
ray tests, contacts) can say which landmark it saw or hit.  Markers have no
collision shape: the robot drives over them and the camera still sees them.
"""

from __future__ import annotations

import contextlib
from dataclasses import dataclass, field
from typing import Any

from .quiet import bullet_client, silenced_stdout
from .quiet import pybullet as p
from .turtlebot import RobotDims, TurtleBotBody, turtlebot2
from .world import Body, Marker, Place, World

MARKER_HEIGHT = 0.004  # m: flat enough to drive over


@dataclass
class Scene:
    world: World
    client: Any
    robot: TurtleBotBody
    dt: float
    names: dict[int, str] = field(default_factory=dict)  # body id -> landmark or wall name
    landmark_ids: dict[str, int] = field(default_factory=dict)  # landmark name -> body id
    wall_ids: set[int] = field(default_factory=set)
    marker_ids: set[int] = field(default_factory=set)

    def close(self) -> None:
        with contextlib.suppress(p.error):  # already gone
            self.client.disconnect()


STATIC = True
"""Floor, walls and landmarks are built as plain static rigid bodies (`useMaximalCoordinates`), not as
one-link multibodies: bullet steps every multibody each physics step, fixed or not, which cost the
building world's 120 bodies 90 us a step (half its physics); a static rigid body costs nothing a step."""

SOLVER_ITERATIONS = 20
"""Constraint-solver iterations per physics step."""


def build_scene(world: World, *, dims: RobotDims | None = None, gui: bool = False,
                physics_hz: float = 120.0) -> Scene:
    """A fresh physics client holding `world` and a TurtleBot at the world's start pose."""
    mode = p.GUI if gui else p.DIRECT
    with silenced_stdout():
        client = bullet_client.BulletClient(connection_mode=mode)
    client.resetSimulation()
    client.setGravity(0, 0, -9.81)
    client.setTimeStep(1.0 / physics_hz)
    # 20 solver iterations, not bullet's 50: a two-wheeled base on a flat floor settles in far fewer, and
    # the physics step is most of a bare run's time (issue 16: 0.53 s of the 60 s turn at 50, 0.31 s at 20).
    client.setPhysicsEngineParameter(deterministicOverlappingPairs=1, numSolverIterations=SOLVER_ITERATIONS)
    if gui:
        client.configureDebugVisualizer(p.COV_ENABLE_GUI, 0)
    floor_col = client.createCollisionShape(p.GEOM_PLANE)
    (x0, y0), (x1, y1) = world.floor.min, world.floor.max
    floor_vis = client.createVisualShape(p.GEOM_BOX, halfExtents=[(x1 - x0) / 2, (y1 - y0) / 2, 0.0005],
                                         rgbaColor=[0.82, 0.8, 0.76, 1])
    floor = client.createMultiBody(0, floor_col, floor_vis, basePosition=[(x0 + x1) / 2, (y0 + y1) / 2, -0.0005],
                                   useMaximalCoordinates=STATIC)
    client.changeDynamics(floor, -1, lateralFriction=1.0)
    robot = TurtleBotBody(client, dims or turtlebot2(), world.start.x, world.start.y, world.start.heading)
    scene = Scene(world, client, robot, 1.0 / physics_hz, names={floor: "the floor"})
    for piece in world.wall_pieces():  # the planner's pieces too: one geometry
        wall = piece.wall
        half = [*piece.half_extents, wall.height / 2]
        col = client.createCollisionShape(p.GEOM_BOX, halfExtents=half)
        vis = client.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=[0.93, 0.92, 0.88, 1])
        wid = client.createMultiBody(0, col, vis, basePosition=[*piece.centre, wall.height / 2],
                                     baseOrientation=client.getQuaternionFromEuler([0, 0, piece.heading]),
                                     useMaximalCoordinates=STATIC)
        scene.names[wid] = f"the wall {wall.name!r}"
        scene.wall_ids.add(wid)
    for lm in world.landmarks:
        if isinstance(lm, Place):
            continue
        bid = _landmark_body(client, lm)
        scene.names[bid] = lm.name
        scene.landmark_ids[lm.name] = bid
        if isinstance(lm, Marker):
            scene.marker_ids.add(bid)
    return scene


def _landmark_body(client: Any, lm: Body | Marker) -> int:
    rgba = [*lm.rgb, 1.0]
    orientation = client.getQuaternionFromEuler([0, 0, lm.pose.heading])
    if isinstance(lm, Marker):
        sx, sy = lm.size
        if lm.shape == "cylinder":
            vis = client.createVisualShape(p.GEOM_CYLINDER, radius=sx / 2, length=MARKER_HEIGHT, rgbaColor=rgba)
        else:
            vis = client.createVisualShape(p.GEOM_BOX, halfExtents=[sx / 2, sy / 2, MARKER_HEIGHT / 2],
                                           rgbaColor=rgba)
        return int(client.createMultiBody(0, -1, vis, basePosition=[lm.pose.x, lm.pose.y, MARKER_HEIGHT / 2],
                                          baseOrientation=orientation, useMaximalCoordinates=STATIC))
    sx, sy, sz = lm.size
    if lm.shape == "box":
        col = client.createCollisionShape(p.GEOM_BOX, halfExtents=[sx / 2, sy / 2, sz / 2])
        vis = client.createVisualShape(p.GEOM_BOX, halfExtents=[sx / 2, sy / 2, sz / 2], rgbaColor=rgba)
        z = sz / 2
    elif lm.shape == "cylinder":
        col = client.createCollisionShape(p.GEOM_CYLINDER, radius=sx / 2, height=sz)
        vis = client.createVisualShape(p.GEOM_CYLINDER, radius=sx / 2, length=sz, rgbaColor=rgba)
        z = sz / 2
    else:
        col = client.createCollisionShape(p.GEOM_SPHERE, radius=sx / 2)
        vis = client.createVisualShape(p.GEOM_SPHERE, radius=sx / 2, rgbaColor=rgba)
        z = sx / 2
    return int(client.createMultiBody(0, col, vis, basePosition=[lm.pose.x, lm.pose.y, z],
                                      baseOrientation=orientation, useMaximalCoordinates=STATIC))
