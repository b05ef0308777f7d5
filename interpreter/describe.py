"""Short readable labels for calls and vertices ("3: Move 5 m"), for graphs and logs.

These know the TurtleBot signature's calls by name; any other call is shown
as written, so a program for another robot still gets honest labels.
"""

from __future__ import annotations

import math
from typing import Any

from .ast import Call, Do, DoUntil, End, GoTo, If, Vertex
from .printer import format_call, format_number
from .syntax import visible

COMPASS = {0: "east", 45: "north-east", 90: "north", 135: "north-west", 180: "west",
           -180: "west", -135: "south-west", -90: "south", -45: "south-east"}


def _num(x: float, digits: int = 2) -> str:
    return format_number(round(x, digits))


def _deg(rad: float) -> str:
    return f"{_num(math.degrees(rad), 0)}°"


def _action_label(call: Call) -> str:
    a: tuple[Any, ...] = call.args
    nums = all(isinstance(x, float | int) for x in a)
    if call.name == "Move" and len(a) == 5 and nums:
        dx, dy, dtheta = float(a[0]), float(a[1]), float(a[2])
        parts = []
        if dx or dy:
            dist = math.hypot(dx, dy)
            if dy == 0:
                parts.append(f"Move {_num(dist)} m" + (" back" if dx < 0 else ""))
            elif dx == 0:
                parts.append(f"Move {_num(dist)} m {'left' if dy > 0 else 'right'}")
            else:
                parts.append(f"Move to ({_num(dx)}, {_num(dy)}) m")
        if dtheta:
            parts.append(f"turn {_deg(abs(dtheta))} {'left' if dtheta > 0 else 'right'}")
        if not parts:
            return "Stay"
        text = ", then ".join(parts)
        return text[0].upper() + text[1:]
    if call.name == "Say" and len(a) == 1 and isinstance(a[0], str):
        return f'Say "{_short(a[0])}"'
    if call.name == "Photo" and not a:
        return "Photo"
    if call.name == "Navigate" and len(a) == 1 and isinstance(a[0], str):
        return f"Go to {a[0]}"
    if call.name == "Face" and len(a) == 1 and nums:
        deg = round(math.degrees(float(a[0])))
        return f"Face {COMPASS.get(deg, _deg(float(a[0])))}"
    if call.name == "Wait" and len(a) == 1 and nums:
        return f"Wait {_num(float(a[0]))} s"
    if call.name == "Ask" and len(a) == 3 and isinstance(a[0], str) and isinstance(a[1], str):
        return f'Ask {a[0] or "whoever is here"} "{_short(a[1])}"'
    if call.name == "LookFor" and len(a) == 1 and isinstance(a[0], str):
        return f"Look for {a[0]}"
    return format_call(call)


def _condition_label(call: Call) -> str:
    a: tuple[Any, ...] = call.args
    if call.name == "Stop" and len(a) == 2 and isinstance(a[1], str) and not isinstance(a[0], str):
        return f"within {_num(float(a[0]))} m of {a[1]}"
    if call.name == "Visible" and len(a) == 1 and isinstance(a[0], str):
        return f"see {a[0]}"
    if call.name == "Obstacle" and len(a) == 1 and not isinstance(a[0], str):
        return f"obstacle within {_num(float(a[0]))} m"
    if call.name == "Told" and len(a) == 1 and isinstance(a[0], str):
        return f'told "{_short(a[0])}"'
    if call.name == "Asked" and len(a) == 1 and isinstance(a[0], str):
        return f'answer yes to "{_short(a[0])}"'
    if call.name == "Is" and len(a) == 2 and isinstance(a[0], str) and isinstance(a[1], str):
        return f"{a[0]} is {a[1]}"
    return format_call(call)


def action_label(call: Call) -> str:
    """A person's words for an action; characters a terminal would act on are shown as escapes."""
    return visible(_action_label(call))


def condition_label(call: Call) -> str:
    return visible(_condition_label(call))


def _short(text: str, limit: int = 40) -> str:
    text = " ".join(text.split())
    return text if len(text) <= limit else text[: limit - 1] + "…"


def content_label(content: Do | DoUntil | If | GoTo | End) -> str:
    if isinstance(content, Do):
        kept = f" → {visible(content.keep)}" if content.keep is not None else ""
        return action_label(content.action) + kept
    if isinstance(content, DoUntil):
        return f"{action_label(content.action)} until {condition_label(content.until)}"
    if isinstance(content, If):
        return f"if {condition_label(content.condition)}"
    if isinstance(content, GoTo):
        return f"goto {content.target}"
    return "end"


def vertex_label(vertex: Vertex) -> str:
    return f"{vertex.id}: {content_label(vertex.content)}"


def event_line(event: object) -> str | None:
    """One line for a live log of a run ("  3.25 s  step 2: Turn 90° right"), or None to skip."""
    from .executor import ActionFinished, ActionStarted, ConditionChanged, Kept, RunFinished, VertexEntered, Waiting

    if isinstance(event, VertexEntered):
        return f"{event.time:8.2f} s  step {event.vertex}: {content_label(event.content)}"
    if isinstance(event, ActionStarted):
        return f"{event.time:8.2f} s    start {action_label(event.action)}"
    if isinstance(event, ActionFinished):
        how = {"success": "done", "failure": "FAILED", "invalid": "stopped"}[event.status.value]
        extra = f" ({event.feedback})" if event.feedback else ""
        return f"{event.time:8.2f} s    {how}: {action_label(event.action)}{extra}"
    if isinstance(event, ConditionChanged):
        state = {True: "yes", False: "no", None: "unknown"}[event.value]
        return f"{event.time:8.2f} s    {condition_label(event.condition)}? {state}"
    if isinstance(event, Waiting):
        what = action_label(event.condition) if event.condition.name == "Ask" else condition_label(event.condition)
        return f"{event.time:8.2f} s    waiting: {what}?"
    if isinstance(event, Kept):
        return f"{event.time:8.2f} s    kept {visible(event.key)} = {visible(event.value)}"
    if isinstance(event, RunFinished):
        return f"{event.time:8.2f} s  {event.result.summary()}"
    return None
