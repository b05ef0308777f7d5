"""The instruction graph as rerun graph nodes and edges, laid out in layers.

rerun's graph view draws what it is given: nodes at the positions logged (a node with a label is a box around
its text, one without a small disc), each edge a straight arrow between two nodes of the same entity, all
edges alike (rerun 0.41's GraphEdges carry neither a label nor a colour).  So the layout is made here:

* a Sugiyama layered drawing (grandalf's `SugiyamaLayout`, the algorithm of Graphviz's dot, pure Python):
  layers from the start down, the two branches of an if side by side, crossings reduced layer by layer,
  and every box as large as its label, wrapped (`wrap`), so labels are never cut and never overlap;
* an edge whose kind matters is drawn through a small node labelled with it: an if's "then" and "else",
  a DoUntil's "until" (beside its vertex, a loop onto itself), and an edge back to an earlier vertex
  (a while loop's return, a GoTo back), "back to 8", in a colour of its own.  A back edge is laid out
  reversed (as dot does), so its label node takes a place of its own in the layer between its ends: it is
  never drawn on top of the forward edge it returns along;
* an edge across more than one layer bends through grandalf's dummy points (small nodes, "via:…")
  where the straight line would pass over a box.

Above `LAYERED_NODES` nodes the Sugiyama drawing (superlinear, ~50 ms at 200 vertices) gives way to
breadth-first layers wrapped into columns, linear in the graph: a graph that large is a map of the run,
not something to read box by box.  The layout is made once per program: a run's steps only recolour it.
"""

from __future__ import annotations

import math
import re
import textwrap
from collections import deque
from collections.abc import Sequence
from itertools import pairwise

import numpy as np
from grandalf.graphs import Edge, Graph, Vertex
from grandalf.layouts import DummyVertex, SugiyamaLayout

from interpreter.ast import If, Program
from interpreter.describe import vertex_label
from interpreter.exports import edges

RGB = tuple[int, int, int]

# Graph colours.  Kinds of vertex get calm colours; the active vertex a loud one.
# Not yet reached: calm colours; visited: the same, brighter; now: loud orange and large; failed: red.
VERTEX_COLOURS: dict[str, RGB] = {"do": (60, 95, 150), "do_until": (60, 95, 150), "if": (115, 75, 150),
                                  "goto": (110, 110, 110), "end": (175, 175, 175)}
VISITED_COLOURS: dict[str, RGB] = {"do": (90, 170, 255), "do_until": (90, 170, 255), "if": (190, 130, 255),
                                   "goto": (200, 200, 200), "end": (60, 200, 90)}
ACTIVE: RGB = (255, 140, 0)
DONE: RGB = (40, 200, 80)
FAILED: RGB = (230, 40, 40)
EDGE_COLOURS: dict[str, RGB] = {"then": (46, 125, 50), "else": (198, 40, 40), "until": (21, 101, 192),
                                "back": (0, 150, 140)}
TAKEN_COLOURS: dict[str, RGB] = {"then": (90, 230, 100), "else": (255, 90, 90), "until": (80, 160, 255),
                                 "back": (40, 230, 210)}
VIA_COLOUR: RGB = (140, 140, 140)
VERTEX_RADIUS, ACTIVE_RADIUS, EDGE_LABEL_RADIUS, TAKEN_RADIUS, VIA_RADIUS = 9.0, 22.0, 3.0, 7.0, 1.5

WRAP = 34
"""Characters a line of a vertex label holds; a longer label wraps onto more lines, whole."""
CHAR_W, LINE_H, PAD_W, PAD_H = 7.2, 17.0, 18.0, 10.0
"""A label's box in the graph view's units: per character, per line, and the padding around the text.  Measured on
rerun 0.41's viewer (its proportional font, a little wider than its average glyph, so boxes are never short)."""
X_GAP, Y_GAP = 30.0, 24.0  # space between boxes in a layer, and between layers
MARK = 2  # characters a mark takes in front of a label ("✓ ", "▶ ", "✗ "), kept free in its box
LAYERED_NODES = 300
"""Up to this many nodes (vertices and edge-label nodes) a Sugiyama drawing; above, breadth-first layers."""
_UNIT = re.compile(r"(?<=\d) (?=(?:m|s|cm|m/s|rad|rad/s|°)(?:\W|$))")
_ROWS = 10  # the breadth-first layout: layers in a column before it wraps into the next


def wrap(text: str, width: int = WRAP) -> str:
    """`text` on lines of at most `width` characters, broken at spaces (a longer word alone on its lines): whole."""
    if len(text) <= width and "\n" not in text:
        return text  # most labels: one line as they are
    glued = _UNIT.sub("\u00a0", text)  # "0.5 m" stays on one line (textwrap breaks at ASCII spaces only)
    lines = textwrap.wrap(glued, width, break_on_hyphens=False, replace_whitespace=False) or [""]
    return "\n".join(lines).replace("\u00a0", " ")


def box(label: str, extra: int = 0) -> tuple[float, float]:
    """The size of a node's box drawn around `label` (`extra` characters kept free on its first line)."""
    lines = label.split("\n")
    chars = max(len(lines[0]) + extra, *(len(line) for line in lines))
    return chars * CHAR_W + PAD_W, len(lines) * LINE_H + PAD_H


def marked(label: str, mark: str, why: str = "") -> str:
    """A vertex label with a mark in front ("✓ 3: Photo"), and, wrapped below it, why (a failure's reason)."""
    out = f"{mark} {label}"
    return f"{out}:\n{wrap(why)}" if why else out


def back_edges(ids: Sequence[int], succ: dict[int, list[int]], start: int) -> set[tuple[int, int]]:
    """The edges that go back to a vertex on the way to them (depth first from the start, then-branches first):
    the edges that close loops.  Without them the graph is acyclic; they are laid out reversed."""
    state: dict[int, int] = {}  # 1: on the current path, 2: done
    back: set[tuple[int, int]] = set()
    for root in (start, *ids):
        if root in state or root not in succ:
            continue
        state[root] = 1
        stack = [(root, iter(succ[root]))]
        while stack:
            n, rest = stack[-1]
            m = next(rest, None)
            if m is None:
                state[n] = 2
                stack.pop()
            elif m not in state:
                state[m] = 1
                stack.append((m, iter(succ[m])))
            elif state[m] == 1:
                back.add((n, m))
    return back


class _Box:
    """What grandalf's layout reads of a vertex (its size) and writes (its centre)."""

    def __init__(self, w: float, h: float) -> None:
        self.w, self.h = w, h
        self.xy = (0.0, 0.0)


class GraphLayout:
    """The instruction graph as rerun graph nodes and edges, with positions (see the module's docstring).

    Nodes are, in order: one per vertex (its id, "3"), then one per labelled edge ("then:2->3", "else:2->4",
    "until:1->1", "back:9->8"), then the bends of long edges ("via:6->7:1").  Positions are computed here rather
    than left to the viewer's force layout: the viewer recomputes a force layout whenever the data it shows
    changes, and the node colours change every time the active vertex does, so an unpositioned graph would jump
    around while the run plays back.
    """

    def __init__(self, program: Program, *, layered_nodes: int = LAYERED_NODES) -> None:
        seen: dict[int, int] = {}
        self.vertex_ids: list[int] = []
        self.node_ids: list[str] = []
        self.labels: list[str] = []
        self.base_colours: list[RGB] = []
        self.base_radii: list[float] = []
        self.visited_colours: list[RGB] = []
        self.kinds: list[str] = []  # per node: "vertex", an edge kind, or "via"
        self.edge_kinds: list[str] = []  # per edge-label node
        self.edge_label: dict[tuple[int, int, str], int] = {}  # (src, dst, kind) -> index of its label node
        for v in program.vertices:
            if v.id in seen:
                continue  # the executor uses the first vertex with an id; so does the picture
            seen[v.id] = len(self.node_ids)
            self.vertex_ids.append(v.id)
            self._node(str(v.id), wrap(vertex_label(v)), "vertex", VERTEX_COLOURS.get(v.content.kind, (120, 120, 120)),
                       VISITED_COLOURS.get(v.content.kind, (200, 200, 200)), VERTEX_RADIUS)
        self.index = seen
        contents = {v.id: v.content for v in reversed(program.vertices)}
        branching = {n for n, c in contents.items() if isinstance(c, If)}
        succ: dict[int, list[int]] = {n: [] for n in self.vertex_ids}
        unique: dict[tuple[int, int, str], None] = {}  # the edges once each, in order
        for src, dst, kind in edges(program):
            if src in seen and dst in seen and (src, dst, kind) not in unique:
                unique[(src, dst, kind)] = None
                if src != dst and dst not in succ[src]:
                    succ[src].append(dst)
        start = program.start.id
        self.back = back_edges(self.vertex_ids, succ, start)
        # the drawn edges, each a chain of node ids: direct, or through its label node
        chains: list[tuple[list[str], bool]] = []  # (node ids from source to target, laid out reversed)
        self.until: dict[int, int] = {}  # vertex index -> its until label node's index
        for src, dst, kind in unique:
            back = (src, dst) in self.back
            if src == dst:
                label, shown = "until", "until"
            elif src in branching:
                label, shown = kind, f"{kind}, back to {dst}" if back else kind
            elif back:
                label, shown = "back", f"back to {dst}"
            else:
                chains.append(([str(src), str(dst)], False))
                continue
            node = f"{label}:{src}->{dst}"
            self.edge_label[(src, dst, kind)] = len(self.node_ids)
            if src == dst:
                self.until[seen[src]] = len(self.node_ids)
            self._node(node, shown, label, EDGE_COLOURS.get(label, (120, 120, 120)),
                       TAKEN_COLOURS.get(label, (200, 200, 200)), EDGE_LABEL_RADIUS)
            self.edge_kinds.append(label)
            chains.append(([str(src), node, str(dst)], back))
        self.layered = len(self.node_ids) <= layered_nodes
        if self.layered:
            self.positions, self.edges = self._sugiyama(chains, start)
        else:
            self.positions = _breadth_first(self, succ)
            self.edges = [(a, b) for chain, _ in chains for a, b in pairwise(chain)]

    def _node(self, node_id: str, label: str, kind: str, colour: RGB, visited: RGB, radius: float) -> None:
        self.node_ids.append(node_id)
        self.labels.append(label)
        self.kinds.append(kind)
        self.base_colours.append(colour)
        self.visited_colours.append(visited)
        self.base_radii.append(radius)

    def size(self, i: int) -> tuple[float, float]:
        """Node i's box (a vertex's with room for its mark); a bend is a point."""
        if self.kinds[i] == "via":
            return 0.0, 0.0
        return box(self.labels[i], MARK if self.kinds[i] == "vertex" else 0)

    def _sugiyama(self, chains: list[tuple[list[str], bool]],
                  start: int) -> tuple[list[tuple[float, float]], list[tuple[str, str]]]:
        """grandalf's layered drawing of the graph, loops laid out reversed; each connected part in its own
        columns, side by side."""
        at = {node: i for i, node in enumerate(self.node_ids)}
        boxes: dict[int, _Box] = {}
        vertices: dict[int, Vertex] = {}
        for i in range(len(self.node_ids)):
            if self.kinds[i] == "until":
                continue  # beside its vertex, in room the vertex's box keeps for it
            w, h = self.size(i)
            if i in self.until:  # the until node on the right, and as much room on the left: the label stays centred
                uw, uh = self.size(self.until[i])
                w, h = w + 2 * (uw + X_GAP / 2), max(h, uh)
            boxes[i] = _Box(w, h)
            vertices[i] = Vertex(i)
            vertices[i].view = boxes[i]
        laid: list[tuple[int, int]] = []
        for chain, back in chains:
            ids = [at[n] for n in chain]
            if ids[0] == ids[-1]:
                continue  # an until loop: drawn beside, not laid out
            steps = list(pairwise(ids))
            laid += [(b, a) for a, b in reversed(steps)] if back else steps
        graph = Graph(list(vertices.values()), [Edge(vertices[a], vertices[b]) for a, b in laid])
        layouts: list[SugiyamaLayout] = []
        left = 0.0
        for part in graph.C:
            layout = SugiyamaLayout(part)
            layout.xspace, layout.yspace = X_GAP, Y_GAP
            layout.dw, layout.dh = 2.0, 2.0  # the dummy points of long edges: bends, not boxes
            first = vertices[self.index[start]] if start in self.index else None
            roots = [first] if first is not None and first in part.sV else \
                [v for v in part.sV if not v.e_in()][:1] or [next(iter(part.sV))]
            layout.init_all(roots=roots, inverted_edges=[])
            layout.draw(3)
            # each part beside the ones before, its top at 0
            xs = [v.view.xy[0] - v.view.w / 2 for v in part.sV]
            x0, y0 = min(xs), min(v.view.xy[1] - v.view.h / 2 for v in part.sV)
            shift = (left - x0, -y0)
            for v in part.sV:
                v.view.xy = (v.view.xy[0] + shift[0], v.view.xy[1] + shift[1])
            for ctrl in layout.ctrls.values():
                for d in ctrl.values():
                    if isinstance(d, DummyVertex):
                        d.view.xy = (d.view.xy[0] + shift[0], d.view.xy[1] + shift[1])
            left = max(v.view.xy[0] + v.view.w / 2 for v in part.sV) + 3 * X_GAP
            layouts.append(layout)
        positions: list[tuple[float, float]] = [(0.0, 0.0)] * len(self.node_ids)
        for i, b in boxes.items():
            positions[i] = (float(b.xy[0]), float(b.xy[1]))
        for i, u in self.until.items():  # the until node in the room on its vertex's right
            (x, y), uw = positions[i], self.size(u)[0]
            positions[u] = (x + boxes[i].w / 2 - uw / 2, y - LINE_H / 2)
        # the bends of long edges, where the straight line would cross a box
        bends: dict[tuple[int, int], list[tuple[float, float]]] = {}
        for layout in layouts:
            for e, ctrl in layout.ctrls.items():
                a, b = e.v[0].data, e.v[1].data
                ranks = sorted(ctrl)
                bends[(a, b)] = [(float(ctrl[r].view.xy[0]), float(ctrl[r].view.xy[1])) for r in ranks[1:-1]]
        rects = [self._rect(i, positions) for i in range(len(self.node_ids))]
        drawn: list[tuple[str, str]] = []
        for chain, back in chains:
            for first, second in pairwise(chain):
                i, j = at[first], at[second]
                via = bends.get((j, i), [])[::-1] if back else bends.get((i, j), [])
                if via and not _blocked(positions[i], positions[j], rects, (i, j)):
                    via = []
                via = _bends(positions[i], via, positions[j])
                names = [first]
                for k, point in enumerate(via, 1):
                    name = f"via:{first}->{second}:{k}"
                    self._node(name, "", "via", VIA_COLOUR, VIA_COLOUR, VIA_RADIUS)
                    positions.append(point)
                    names.append(name)
                names.append(second)
                drawn += list(pairwise(names))
        return positions, drawn

    def _rect(self, i: int, positions: Sequence[tuple[float, float]]) -> tuple[float, float, float, float]:
        (x, y), (w, h) = positions[i], self.size(i)
        return x - w / 2, y - h / 2, x + w / 2, y + h / 2

    def edge_pairs(self) -> np.ndarray:
        """The edges as a two-column array of node ids: rerun converts it whole, not an edge at a time."""
        return np.asarray(self.edges, dtype=str).reshape(-1, 2)

    def highlight(self, vertex: int | None, colour: RGB = ACTIVE, visited: set[int] | None = None,
                  taken: set[tuple[int, int, str]] | None = None) -> tuple[list[RGB], list[float]]:
        """Colours and radii that tell the run so far: the vertices it went through and the branches it took
        brighter, `vertex` (if any) loud and large."""
        colours, radii = list(self.base_colours), list(self.base_radii)
        for n in visited or ():
            if n in self.index:
                colours[self.index[n]] = self.visited_colours[self.index[n]]
        for edge in taken or ():
            if edge in self.edge_label:
                i = self.edge_label[edge]
                colours[i], radii[i] = self.visited_colours[i], TAKEN_RADIUS
        if vertex is not None and vertex in self.index:
            i = self.index[vertex]
            colours[i], radii[i] = colour, ACTIVE_RADIUS
        return colours, radii


def _bends(p: tuple[float, float], via: list[tuple[float, float]], q: tuple[float, float]) -> list[tuple[float, float]]:
    """The points of the path p, *via, q where it turns: a point on the line between its neighbours is dropped."""
    out: list[tuple[float, float]] = []
    for k, point in enumerate(via):
        a, b = out[-1] if out else p, via[k + 1] if k + 1 < len(via) else q
        if abs((point[0] - a[0]) * (b[1] - a[1]) - (point[1] - a[1]) * (b[0] - a[0])) > 1e-6 * (1 + math.dist(a, b)):
            out.append(point)
    return out


def _blocked(p: tuple[float, float], q: tuple[float, float], rects: Sequence[tuple[float, float, float, float]],
             ends: tuple[int, int]) -> bool:
    """Whether the segment p-q passes over a box other than those of its ends."""
    return any(k not in ends and _segment_meets_rect(p, q, r) for k, r in enumerate(rects) if r[2] > r[0])


def _segment_meets_rect(p: tuple[float, float], q: tuple[float, float],
                        r: tuple[float, float, float, float]) -> bool:
    """Liang-Barsky: whether the segment p-q meets the rectangle r = (x0, y0, x1, y1)."""
    (x, y), dx, dy = p, q[0] - p[0], q[1] - p[1]
    lo, hi = 0.0, 1.0
    for d, a, b in ((dx, r[0] - x, r[2] - x), (dy, r[1] - y, r[3] - y)):
        if abs(d) < 1e-12:
            if a > 0 or b < 0:
                return False
            continue
        t0, t1 = sorted((a / d, b / d))
        lo, hi = max(lo, t0), min(hi, t1)
        if lo > hi:
            return False
    return True


def _breadth_first(g: GraphLayout, succ: dict[int, list[int]]) -> list[tuple[float, float]]:
    """A large graph's positions, linear in its size: a layer per breadth-first depth from the start
    (unreachable vertices below), wrapped into columns of `_ROWS` layers; edge labels beside their edges."""
    ids = g.vertex_ids
    depth: dict[int, int] = {}
    order: list[int] = []
    for root in ids:  # the start first; then whatever it cannot reach, each as a new root
        if root in depth:
            continue
        depth[root] = (max(depth.values()) + 1) if depth else 0
        queue = deque([root])
        while queue:
            n = queue.popleft()
            order.append(n)
            for m in succ[n]:
                if m not in depth:
                    depth[m] = depth[n] + 1
                    queue.append(m)
    rows: dict[int, list[int]] = {}
    for n in order:
        rows.setdefault(depth[n], []).append(n)
    sizes = [g.size(i) for i in range(len(ids))]
    dx = max(w for w, _ in sizes) + 2 * X_GAP
    dy = max(h for _, h in sizes) + 2 * Y_GAP
    width = max((len(row) - 1) * dx for row in rows.values()) + 2 * dx
    out: dict[int, tuple[float, float]] = {}
    for d, row in rows.items():
        column, layer = divmod(d, _ROWS)
        for i, n in enumerate(row):
            out[n] = (column * width + (i - (len(row) - 1) / 2) * dx, layer * dy)
    positions = [out[n] for n in ids]
    used = {(round(x), round(y)) for x, y in positions}
    for (src, dst, _), _i in sorted(g.edge_label.items(), key=lambda item: item[1]):
        (x0, y0), (x1, y1) = out[src], out[dst]
        if src == dst:
            x, y = x0 + sizes[g.index[src]][0] / 2 + 40.0, y0 - dy * 0.3
        else:
            x, y = (x0 + x1) / 2, (y0 + y1) / 2
            if y1 <= y0:  # an edge back up (a loop) or sideways: keep its label off the forward edges
                x += dx * 0.4
        while (round(x), round(y)) in used:
            y += 20.0
        used.add((round(x), round(y)))
        positions.append((x, y))
    return positions


def crossings(positions: dict[str, tuple[float, float]], pairs: Sequence[tuple[str, str]]) -> int:
    """How many pairs of edges (straight segments between node centres) cross, not counting edges that share a
    node.  What a person sees as crossing lines."""
    segments = [(positions[a], positions[b], {a, b}) for a, b in pairs]
    count = 0
    for k, (p, q, ends) in enumerate(segments):
        for r, s, other in segments[k + 1:]:
            if not ends & other and _segments_cross(p, q, r, s):
                count += 1
    return count


def _segments_cross(p: tuple[float, float], q: tuple[float, float], r: tuple[float, float],
                    s: tuple[float, float]) -> bool:
    def side(a: tuple[float, float], b: tuple[float, float], c: tuple[float, float]) -> float:
        return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])

    d1, d2, d3, d4 = side(r, s, p), side(r, s, q), side(p, q, r), side(p, q, s)
    return d1 * d2 < 0 and d3 * d4 < 0


__all__ = ["ACTIVE", "DONE", "FAILED", "LAYERED_NODES", "WRAP", "GraphLayout", "back_edges", "box", "crossings",
           "marked", "wrap"]
