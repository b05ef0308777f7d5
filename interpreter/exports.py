"""A program as a picture or as data: Graphviz DOT, Mermaid, and JSON.

Edges are labelled by kind (then, else, until) so the three are told apart
in every format; the start vertex is marked.
"""

from __future__ import annotations

import json

from .ast import DoUntil, End, If, Program
from .describe import vertex_label

EdgeKind = str


def edges(program: Program) -> list[tuple[int, int, EdgeKind]]:
    """Every edge (source, target, kind); a DoUntil's implicit self-loop is kind 'until'."""
    out: list[tuple[int, int, EdgeKind]] = []
    for v in program.vertices:
        c = v.content
        if isinstance(c, If):
            out += [(v.id, c.then, "then"), (v.id, c.orelse, "else")]
        elif isinstance(c, DoUntil):
            out += [(v.id, v.id, "until"), (v.id, c.then, "then")]
        elif not isinstance(c, End):
            out += [(v.id, t, "then") for t in c.targets()]
    return out


def _branching(program: Program) -> set[int]:
    """Ids of If vertices, whose then-edges are labelled to tell them from else-edges."""
    return {v.id for v in program.vertices if isinstance(v.content, If)}


def _dot_string(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'


def to_dot(program: Program, name: str = "program") -> str:
    lines = [f"digraph {_dot_string(name)} {{", "  rankdir=TB;",
             '  node [shape=box, style=rounded, fontname="Helvetica"];']
    start = program.start.id
    branching = _branching(program)
    for v in program.vertices:
        attrs = [f"label={_dot_string(vertex_label(v))}"]
        if isinstance(v.content, If):
            attrs.append("shape=diamond")
        elif isinstance(v.content, End):
            attrs.append("shape=doublecircle")
        if v.id == start:
            attrs.append("penwidth=2")
        lines.append(f"  v{v.id} [{', '.join(attrs)}];")
    style = {"then": "", "else": "style=dashed", "until": "style=dotted"}
    for src, dst, kind in edges(program):
        label = "" if kind == "then" and src not in branching else f"label={kind}"
        edge_attrs = ", ".join(a for a in (label, style[kind]) if a)
        lines.append(f"  v{src} -> v{dst}" + (f" [{edge_attrs}]" if edge_attrs else "") + ";")
    lines.append("}")
    return "\n".join(lines) + "\n"


def _mermaid_text(text: str) -> str:
    return '"' + text.replace('"', "#quot;") + '"'


def to_mermaid(program: Program) -> str:
    lines = ["flowchart TD"]
    branching = _branching(program)
    for v in program.vertices:
        label = _mermaid_text(vertex_label(v))
        if isinstance(v.content, If):
            lines.append(f"  v{v.id}{{{label}}}")
        elif isinstance(v.content, End):
            lines.append(f"  v{v.id}(({label}))")
        else:
            lines.append(f"  v{v.id}[{label}]")
    arrows = {"then": "-->", "else": "-.->", "until": "-.->"}
    for src, dst, kind in edges(program):
        shown = kind != "then" or src in branching
        lines.append(f"  v{src} {arrows[kind]}" + (f"|{kind}|" if shown else "") + f" v{dst}")
    lines.append(f"  style v{program.start.id} stroke-width:3px")
    return "\n".join(lines) + "\n"


def to_json_graph(program: Program) -> str:
    """Nodes and edges with labels, plus the program itself (which reads back with Program.from_json)."""
    data = {
        "start": program.start.id,
        "nodes": [{"id": v.id, "kind": v.content.kind, "label": vertex_label(v)} for v in program.vertices],
        "edges": [{"source": s, "target": t, "kind": k} for s, t, k in edges(program)],
        "program": program.model_dump(mode="json", exclude_none=True),
    }
    return json.dumps(data, indent=2, ensure_ascii=False) + "\n"
