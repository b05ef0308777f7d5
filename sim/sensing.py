"""What the simulated robot perceives: its camera (colour and segmentation) and range rays.

`Visible` is real perception: a landmark is seen when its pixels in the
camera's segmentation mask are enough and it is within range, so a wall
between robot and landmark hides it.  `Obstacle` casts rays in the direction
of travel.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from .quiet import pybullet as p
from .scene import Scene


@dataclass
class Frame:
    time: float
    rgb: NDArray[np.uint8]  # (h, w, 3)
    segmentation: NDArray[np.int32]  # (h, w): body id per pixel, -1 for background


def camera_eye(scene: Scene) -> tuple[list[float], float]:
    """Where the robot's camera is (x, y, z) and which way it faces (yaw), at the robot's current pose."""
    cam = scene.robot.dims.camera
    x, y, yaw = scene.robot.pose()
    return [x + math.cos(yaw) * cam.mount_forward, y + math.sin(yaw) * cam.mount_forward, cam.mount_height], yaw


def render(scene: Scene, width: int | None = None, height: int | None = None, time: float = 0.0) -> Frame:
    """The robot's forward camera at its current pose."""
    cam = scene.robot.dims.camera
    w, h = width or cam.width, height or cam.height
    eye, yaw = camera_eye(scene)
    c, s = math.cos(yaw), math.sin(yaw)
    tilt = math.radians(cam.tilt)
    target = [eye[0] + c * math.cos(tilt), eye[1] + s * math.cos(tilt), eye[2] + math.sin(tilt)]
    client = scene.client
    view = client.computeViewMatrix(eye, target, [0, 0, 1])
    proj = client.computeProjectionMatrixFOV(cam.fov, w / h, cam.near, cam.far)
    _, _, rgba, _, seg = client.getCameraImage(w, h, view, proj, renderer=p.ER_TINY_RENDERER)
    rgb = np.asarray(rgba, dtype=np.uint8).reshape(h, w, 4)[:, :, :3]
    mask = np.asarray(seg, dtype=np.int32).reshape(h, w)
    return Frame(time, np.ascontiguousarray(rgb), mask)


def pixels_of(frame: Frame, body: int) -> int:
    return int(np.count_nonzero(frame.segmentation == body))


def obstacle_within(scene: Scene, distance: float, backwards: bool = False) -> str | None:
    """The name of the nearest thing within `distance` m of the robot's edge in the direction of travel.

    Seven rays fan across the robot's width at two heights; markers on the
    floor are not obstacles.
    """
    robot = scene.robot
    x, y, yaw = robot.pose()
    heading = yaw + (math.pi if backwards else 0.0)
    radius = robot.dims.base.radius
    fx, fy = math.cos(heading), math.sin(heading)
    lx, ly = -fy, fx
    starts, ends = [], []
    for z in (0.06, 0.3):
        for k in (-1.0, -0.66, -0.33, 0.0, 0.33, 0.66, 1.0):
            off = k * radius
            # start each ray on the robot's front arc, so it measures from the robot's edge
            ahead = math.sqrt(max(radius * radius - off * off, 0.0))
            sx, sy = x + lx * off + fx * ahead, y + ly * off + fy * ahead
            starts.append([sx + fx * 0.005, sy + fy * 0.005, z])
            ends.append([sx + fx * distance, sy + fy * distance, z])
    hits = scene.client.rayTestBatch(starts, ends)
    best: tuple[float, str] | None = None
    for hit in hits:
        body, fraction = hit[0], hit[2]
        if body < 0 or body == robot.id or body in scene.marker_ids:
            continue
        name = scene.names.get(body, f"body {body}")
        if best is None or fraction < best[0]:
            best = (fraction, name)
    return best[1] if best else None


def in_line_of_sight(scene: Scene, point: tuple[float, float, float]) -> bool:
    """Nothing solid between the camera and `point` (for doorways, which have no body to see)."""
    eye, _ = camera_eye(scene)
    hit = scene.client.rayTest(eye, list(point))[0]
    return bool(hit[0] < 0 or hit[0] in scene.marker_ids)


HIDDEN_MARGIN = 0.02
"""Metres the landmark's box is grown by before asking whether a wall hides it, so that a landmark the camera
would show by a sliver at a wall's edge is never called hidden."""


def behind_one_wall(scene: Scene, corners: list[list[float]]) -> bool:
    """Whether one wall piece stands between the camera and every corner of a box, so the box is hidden.

    A wall piece is a convex box, and the shadow a convex box casts from a point (the camera) is convex: if
    all eight corners of a box are in one wall's shadow, so is all of the box, and its segmentation pixels
    would all be the wall's.  So `Visible` can answer "no" without rendering, the same answer the render
    gives.  Corners behind different walls prove nothing (the gap between the walls may show it); then
    this says no, and the caller renders.

    The camera does not draw what is nearer than its near plane: with its nose at a wall it sees through
    it.  So each hit must also be deeper than the near plane (by `HIDDEN_MARGIN`), on the part of the wall
    the camera draws, which is convex too.
    """
    eye, yaw = camera_eye(scene)
    cam = scene.robot.dims.camera
    tilt = math.radians(cam.tilt)
    ahead = (math.cos(yaw) * math.cos(tilt), math.sin(yaw) * math.cos(tilt), math.sin(tilt))
    nearest = cam.near + HIDDEN_MARGIN
    hits = scene.client.rayTestBatch([eye] * len(corners), corners)
    first = hits[0][0]
    if first not in scene.wall_ids:
        return False
    for body, _, fraction, at, _ in hits:
        depth = sum((a - e) * d for a, e, d in zip(at, eye, ahead, strict=True))
        if body != first or fraction >= 1.0 or depth <= nearest:
            return False
    return True
