"""Plane geometry the robot's conditions need: distances to footprints, angle wrapping."""

from __future__ import annotations

import math

from .world import Body, Doorway, Marker, Place, World


def wrap(angle: float) -> float:
    """An angle in (-pi, pi]."""
    a = math.fmod(angle + math.pi, 2 * math.pi)
    if a <= 0:
        a += 2 * math.pi
    return a - math.pi


def distance_to_box(px: float, py: float, cx: float, cy: float, sx: float, sy: float, yaw: float) -> float:
    """From a point to the nearest point of a rotated rectangle (0 inside)."""
    dx, dy = px - cx, py - cy
    c, s = math.cos(-yaw), math.sin(-yaw)
    lx, ly = dx * c - dy * s, dx * s + dy * c
    ox, oy = max(abs(lx) - sx / 2, 0.0), max(abs(ly) - sy / 2, 0.0)
    return math.hypot(ox, oy)


def distance_to(world: World, item: Body | Marker | Place | Doorway, x: float, y: float) -> float:
    """The distance from (x, y) to the landmark's nearest point on the floor plan.

    Stop(d, X) reads this from the robot's centre: over a floor marker it can
    reach 0; against a solid body it cannot go below the robot's radius.
    """
    if isinstance(item, Place):
        return distance_to_box(x, y, *item.centre, item.max[0] - item.min[0], item.max[1] - item.min[1], 0.0)
    if isinstance(item, Doorway):
        cx, cy = world.doorway_centre(item)
        return math.hypot(x - cx, y - cy)
    sx, sy = item.size[0], item.size[1]
    if item.shape in ("cylinder", "sphere"):
        return max(math.hypot(x - item.pose.x, y - item.pose.y) - sx / 2, 0.0)
    return distance_to_box(x, y, item.pose.x, item.pose.y, sx, sy, item.pose.heading)


def centre_of(world: World, item: Body | Marker | Place | Doorway) -> tuple[float, float]:
    if isinstance(item, Place):
        return item.centre
    if isinstance(item, Doorway):
        return world.doorway_centre(item)
    return item.pose.x, item.pose.y
