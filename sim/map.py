"""A world as a person reads it: a top-down map picture and a table of what can be named.

Teaching a robot by talking needs the names the robot knows ("the kitchen door", "the red
cone") and where those things are; `igl world show` prints both.  matplotlib is imported inside
`draw_map` and used through its object API (no pyplot, no global backend), so importing this
module stays cheap and drawing works without a display.
"""

from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass
from functools import cached_property, lru_cache
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from sim.world import Body, Marker, Place, Vec2, World

if TYPE_CHECKING:
    from matplotlib.axes import Axes

Box = tuple[float, float, float, float]


def _colour_name(colour: str | tuple[float, float, float]) -> str:
    return colour if isinstance(colour, str) else "rgb({:.2f}, {:.2f}, {:.2f})".format(*colour)


def landmark_table(world: World) -> list[dict[str, Any]]:
    """One row per nameable thing (landmarks, then doorways): name, kind, shape, colour, position, aliases.

    Positions are (x, y) in metres, rounded to centimetres; a place's is its centre, a doorway's
    the middle of its gap.
    """
    rows: list[dict[str, Any]] = []
    for lm in world.landmarks:
        if isinstance(lm, Place):
            shape, position = "area", lm.centre
        else:
            shape, position = lm.shape, (lm.pose.x, lm.pose.y)
        rows.append({"name": lm.name, "kind": lm.kind, "shape": shape, "colour": _colour_name(lm.colour),
                     "position": (round(position[0], 2), round(position[1], 2)), "aliases": list(lm.aliases)})
    for d in world.doorways:
        cx, cy = world.doorway_centre(d)
        rows.append({"name": d.name, "kind": "doorway", "shape": f"{d.width:g} m gap in {d.wall}", "colour": "",
                     "position": (round(cx, 2), round(cy, 2)), "aliases": list(d.aliases)})
    return rows


# -- drawing -----------------------------------------------------------------------
def _corners(centre: Vec2, half: Vec2, heading: float) -> list[Vec2]:
    c, s = math.cos(heading), math.sin(heading)
    return [(centre[0] + u * c - v * s, centre[1] + u * s + v * c)
            for u, v in ((-half[0], -half[1]), (half[0], -half[1]), (half[0], half[1]), (-half[0], half[1]))]


def _darker(rgb: tuple[float, float, float], by: float = 0.6) -> tuple[float, float, float]:
    return (rgb[0] * by, rgb[1] * by, rgb[2] * by)


class _Labels:
    """Places text where it overlaps no earlier label, trying a few spots around its anchor.

    Sizes are estimated from the font size and the figure's scale (metres per point), which is
    close enough to keep "landmark[1]" and "landmark[2]", half a metre apart, from colliding.
    """

    def __init__(self, ax: Axes, metres_per_point: float) -> None:
        self.ax = ax
        self.mpp = metres_per_point
        self.taken: list[Box] = []

    def box(self, x: float, y: float, text: str, size: float, ha: str, va: str) -> Box:
        w = len(text) * size * 0.6 * self.mpp
        h = size * 1.3 * self.mpp
        x0 = x - w / 2 if ha == "center" else (x if ha == "left" else x - w)
        y0 = y - h / 2 if va == "center" else (y if va == "bottom" else y - h)
        return (x0, y0, x0 + w, y0 + h)

    def _free(self, box: Box) -> bool:
        return all(box[2] <= b[0] or box[0] >= b[2] or box[3] <= b[1] or box[1] >= b[3] for b in self.taken)

    def add(self, x: float, y: float, text: str, reach: Vec2, size: float = 7.0, **style: Any) -> None:
        """Label a thing at (x, y) that reaches `reach` = (dx, dy) metres from its centre."""
        gx, gy = reach[0] + 0.08, reach[1] + 0.08
        spots = [(x, y + gy, "center", "bottom"), (x, y - gy, "center", "top"), (x + gx, y, "left", "center"),
                 (x - gx, y, "right", "center"), (x + gx, y + gy, "left", "bottom"), (x - gx, y - gy, "right", "top")]
        chosen = spots[0]
        for spot in spots:
            if self._free(self.box(spot[0], spot[1], text, size, spot[2], spot[3])):
                chosen = spot
                break
        sx, sy, ha, va = chosen
        self.taken.append(self.box(sx, sy, text, size, ha, va))
        self.ax.text(sx, sy, text, fontsize=size, ha=ha, va=va, zorder=6, **style)


def draw_map(world: World, path_png: str | Path, path_xy: list[Vec2] | None = None) -> Path:
    """Draw the world from above into a PNG file (and return its path).

    Floor, walls (as built, with their thickness), doorway gaps with their names, landmarks in
    their colours with their names, places as translucent labelled rectangles, and the robot's
    start as an arrow.  `path_xy`, if given (a plan's waypoints, a driven trace), is drawn as a line.
    """
    fig, _, _ = _figure(world, path_xy, bare=False)
    out = Path(path_png)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, format="png")
    return out


@dataclass(frozen=True)
class MapPicture:
    """The floor plan as an image, and where a point of the world falls on it (pixels, y down)."""

    rgb: np.ndarray
    origin: Vec2  # the world point at the image's top-left corner
    pixels_per_metre: float
    taken: tuple[Box, ...]  # what the drawing's labels, walls and things cover (metres)

    def to_px(self, x: float, y: float) -> Vec2:
        return ((x - self.origin[0]) * self.pixels_per_metre, (self.origin[1] - y) * self.pixels_per_metre)

    def label_spot(self, x: float, y: float, text: str, placed: list[Box]) -> Vec2:
        """Where, in pixels, a label for the point (x, y) overlaps none of the drawing's labels nor `placed`
        (pixel boxes of labels placed before, which the chosen one joins)."""
        px, py = self.to_px(x, y)
        w, h = 7.5 * len(text) + 8, 18.0  # the viewer's label font, about 7.5 px a character
        # keep clear of the point itself and of the robot standing on it (about 20 px across)
        boxes = [*self.taken_px, *placed, (px - 16, py - 16, px + 16, py + 16)]
        spots = [(px, py - 34), (px, py + 34), (px + w / 2 + 20, py), (px - w / 2 - 20, py),
                 (px + w / 2 + 16, py - 30), (px - w / 2 - 16, py + 30), (px + w / 2 + 16, py + 30),
                 (px - w / 2 - 16, py - 30), (px, py - 54), (px, py + 54)]
        for sx, sy in spots:
            box = (sx - w / 2, sy - h / 2, sx + w / 2, sy + h / 2)
            if all(box[2] <= b[0] or box[0] >= b[2] or box[3] <= b[1] or box[1] >= b[3] for b in boxes):
                placed.append(box)
                return sx, sy
        placed.append((spots[0][0] - w / 2, spots[0][1] - h / 2, spots[0][0] + w / 2, spots[0][1] + h / 2))
        return spots[0]

    @cached_property
    def taken_px(self) -> tuple[Box, ...]:
        """`taken` in the picture's pixels."""
        return tuple(self._px_box(b) for b in self.taken)

    def _px_box(self, box: Box) -> Box:
        (x0, y0), (x1, y1) = self.to_px(box[0], box[3]), self.to_px(box[2], box[1])
        return (x0, y0, x1, y1)


@lru_cache(maxsize=8)
def map_picture(world: World, width_px: int = 880) -> MapPicture:
    """The plan a recording shows under the robot: the map's drawing with no title or axes, `width_px` wide,
    so that its text is at the size a map panel shows it.  Drawn once per world in a process."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    fig, (xlim, ylim), taken = _figure(world, None, bare=True, width_px=width_px)
    canvas = fig.canvas
    assert isinstance(canvas, FigureCanvasAgg)
    canvas.draw()  # type: ignore[no-untyped-call]
    rgba = np.asarray(canvas.buffer_rgba())  # type: ignore[no-untyped-call]
    return MapPicture(rgba[:, :, :3].copy(), (xlim[0], ylim[1]), rgba.shape[1] / (xlim[1] - xlim[0]), tuple(taken))


def _figure(world: World, path_xy: list[Vec2] | None, *, bare: bool,
            width_px: int = 880) -> tuple[Any, Any, list[Box]]:
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from matplotlib.patches import Circle, FancyArrow, Polygon, Rectangle

    (x0, y0), (x1, y1) = world.floor.min, world.floor.max
    width, height = x1 - x0, y1 - y0
    pad = 0.3
    if bare:  # the axes are the whole figure, so a pixel maps straight to a point of the floor
        dpi = 100.0
        inches = width_px / dpi / (width + 2 * pad)
        fig = Figure(figsize=((width + 2 * pad) * inches, (height + 2 * pad) * inches), dpi=dpi)
        FigureCanvasAgg(fig)
        ax = fig.add_axes((0.0, 0.0, 1.0, 1.0))
        ax.set_axis_off()
        grow = 1.45  # text at the size a person reads on screen, not on paper
    else:
        inches = 11.0 / max(width, height)  # inches per metre: the long side 11 inches across
        fig = Figure(figsize=(width * inches + 1.2, height * inches + 1.0), dpi=110)
        FigureCanvasAgg(fig)
        ax = fig.add_axes((0.6 / (width * inches + 1.2), 0.5 / (height * inches + 1.0),
                           width * inches / (width * inches + 1.2), height * inches / (height * inches + 1.0)))
        grow = 1.0
    labels = _Labels(ax, 1 / (inches * 72))
    ax.set_xlim(x0 - pad, x1 + pad)
    ax.set_ylim(y0 - pad, y1 + pad)
    ax.set_aspect("equal")
    ax.set_facecolor("white")
    ax.add_patch(Rectangle((x0, y0), width, height, facecolor="#f4f1ea", edgecolor="none", zorder=0))
    ax.grid(True, color="#dddddd", linewidth=0.5, zorder=0.5)
    ax.set_axisbelow(True)
    if not bare:
        ax.set_xlabel("x (m), east")
        ax.set_ylabel("y (m), north")
        title = world.name + (f": {world.description}" if world.description else "")
        ax.set_title(title, fontsize=10)

    places = [lm for lm in world.landmarks if isinstance(lm, Place)]
    away: list[tuple[Vec2, str]] = []
    crowd = Counter(lm.category for lm in world.landmarks if lm.category is not None)
    for room in places:
        w, h = room.max[0] - room.min[0], room.max[1] - room.min[1]
        ax.add_patch(Rectangle(room.min, w, h, facecolor=(*room.rgb, 0.12), edgecolor=(*room.rgb, 0.5),
                               linewidth=0.8, linestyle="--", zorder=1))
    for room in places:  # room names in the corner, in italics, kept clear of the other labels
        size = 9.0 * grow
        # what kind of room it is, when its name does not say ("office 3 · office" says nothing more)
        kind = room.category if room.category and room.category.lower() not in room.name.lower() \
            and room.category != "home" else None
        name = f"{room.name} · {kind}" if kind else room.name
        ax.text(room.min[0] + 0.15, room.max[1] - 0.15, name, fontsize=size, style="italic", ha="left",
                va="top", color=_darker(room.rgb, 0.5), zorder=5)
        labels.taken.append(labels.box(room.min[0] + 0.15, room.max[1] - 0.15, name, size, "left", "top"))
    for person in world.people:  # who works where: present ones are bodies below; the away ones said here
        office = world.find(person.room)
        if person.present or not isinstance(office, Place):
            continue
        cx, cy = office.centre
        ax.add_patch(Circle((cx, cy), 0.25, facecolor="none", edgecolor="#888888", linewidth=1.0,
                            linestyle=":", zorder=4))
        labels.taken.append((cx - 0.25, cy - 0.25, cx + 0.25, cy + 0.25))
        away.append(((cx, cy), f"{person.name} (away)"))

    for piece in world.wall_pieces():
        corners = _corners(piece.centre, piece.half_extents, piece.heading)
        ax.add_patch(Polygon(corners, closed=True, facecolor="#3b3b3b", edgecolor="#3b3b3b", linewidth=0.5,
                             zorder=3))
        xs, ys = [c[0] for c in corners], [c[1] for c in corners]
        labels.taken.append((min(xs), min(ys), max(xs), max(ys)))  # no label over a wall

    for d in world.doorways:
        wall = next(w for w in world.walls if w.name == d.wall)
        ux, uy = ((wall.end[0] - wall.start[0]) / wall.length, (wall.end[1] - wall.start[1]) / wall.length)
        cx, cy = world.doorway_centre(d)
        a = (cx - ux * d.width / 2, cy - uy * d.width / 2)
        b = (cx + ux * d.width / 2, cy + uy * d.width / 2)
        ax.plot([a[0], b[0]], [a[1], b[1]], color="#2a9d8f", linewidth=2.5, linestyle=(0, (2, 1.5)), zorder=3.5)
        # The name beside the gap (on the wall's left), so the gap itself stays visible.
        lx, ly = cx - uy * (wall.thickness / 2 + 0.22), cy + ux * (wall.thickness / 2 + 0.22)
        size = 6.5 * grow
        ax.text(lx, ly, d.name, fontsize=size, ha="center", va="center", color="#1d6f65", zorder=6,
                bbox={"boxstyle": "round,pad=0.2", "facecolor": "white", "edgecolor": "#2a9d8f", "linewidth": 0.6})
        labels.taken.append(labels.box(lx, ly, d.name, size, "center", "center"))

    s = world.start
    robot = 0.176
    labels.taken.append((s.x - robot, s.y - robot, s.x + robot, s.y + robot))
    pending: list[tuple[Vec2, str, Vec2, str]] = [(c, t, (0.25, 0.25), "#777777") for c, t in away]
    for lm in world.landmarks:
        if isinstance(lm, Place):
            continue
        centre = (lm.pose.x, lm.pose.y)
        marker = isinstance(lm, Marker)
        style: dict[str, Any] = {"facecolor": (*lm.rgb, 0.55 if marker else 1.0), "edgecolor": _darker(lm.rgb),
                                 "linewidth": 1.0, "zorder": 2 if marker else 4}
        if marker:
            style["linestyle"] = "--"
        if lm.shape == "box":
            corners = _corners(centre, (lm.size[0] / 2, lm.size[1] / 2), lm.pose.heading)
            ax.add_patch(Polygon(corners, closed=True, **style))
            reach = (max(abs(c[0] - centre[0]) for c in corners), max(abs(c[1] - centre[1]) for c in corners))
        else:
            radius = max(lm.size[0], lm.size[1]) / 2
            ax.add_patch(Circle(centre, radius, **style))
            reach = (radius, radius)
        if max(reach) < 0.08:  # a bottle is a dot at this scale: ring it so it can be found
            ax.add_patch(Circle(centre, 0.12, facecolor="none", edgecolor=_darker(lm.rgb), linewidth=0.8, zorder=4))
            reach = (0.12, 0.12)
        labels.taken.append((centre[0] - reach[0], centre[1] - reach[1], centre[0] + reach[0], centre[1] + reach[1]))
        # "landmark[3]" says little on a map: add what a person would call it.
        text = f"{lm.name}: {lm.aliases[0]}" if "[" in lm.name and lm.aliases else lm.name
        text += " (marker)" if marker else ""
        if bare and lm.category not in (None, "person") and crowd.get(lm.category, 0) > 6:
            continue  # the recording's small map: fourteen "desk N" labels hide the rooms; the shapes stay
        pending.append((centre, text, reach, "#222222" if isinstance(lm, Body) else "#444444"))
    for centre, text, reach, colour in pending:
        labels.add(centre[0], centre[1], text, reach, size=7.0 * grow, color=colour)

    if path_xy:
        ax.plot([q[0] for q in path_xy], [q[1] for q in path_xy], color="#e76f51", linewidth=1.8, marker="o",
                markersize=3, zorder=7)

    if bare:  # the recording draws the robot itself, where it is
        return fig, (ax.get_xlim(), ax.get_ylim()), labels.taken
    length = 0.6
    ax.add_patch(FancyArrow(s.x, s.y, length * math.cos(s.heading), length * math.sin(s.heading),
                            width=0.08, head_width=0.3, head_length=0.22, length_includes_head=True,
                            facecolor="#e63946", edgecolor="#7a1d24", zorder=8))
    ax.add_patch(Circle((s.x, s.y), robot, facecolor="none", edgecolor="#e63946", linewidth=1.2, zorder=8))
    labels.add(s.x, s.y, f"start ({s.x:g}, {s.y:g})", (0.2, 0.2), size=7.0, color="#a4161a")
    return fig, (ax.get_xlim(), ax.get_ylim()), labels.taken

