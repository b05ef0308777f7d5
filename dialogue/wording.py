"""The task in plain English: each step as the robot says it back, and the nested read-back.

A step is described the way a person would say it ("go to the kitchen", "turn 90° left",
"move forward until I see the crate"); a step still missing something says so ("move
forward — how far?") instead of showing the default the graph holds meanwhile.  The
read-back follows `interpreter.outline`: branches and loop bodies indented under the step
they belong to, numbered in reading order, which are the numbers a teacher refers to.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable

from interpreter.ast import Call, Content, Do, DoUntil, End, GoTo, If, as_float
from interpreter.outline import Item, Outline
from interpreter.printer import format_number

COMPASS = {0: "east", 45: "north-east", 90: "north", 135: "north-west", 180: "west", -180: "west",
           -135: "south-west", -90: "south", -45: "south-east"}
MISSING = {"distance": "how far?", "direction": "which way?", "text": "what should I say?", "seconds": "how long?",
           "heading": "which way?", "condition": "until what?", "else": "what should I do otherwise?",
           "landmark": "which place is that?", "verb": "I can't do that"}


def _num(x: float) -> str:
    return format_number(round(x, 2))


def _place(name: str) -> str:
    if name == "home":
        return "you"  # "go to you": where the teacher is
    if name.lower().startswith(("the ", "a ", "an ")) or re.match(r"^[A-Z]|^(office|meeting room|store cupboard|"
                                                                  r"desk|plant|printer|whiteboard) \d", name):
        return name  # "Priya's office", "office 1": names, not a kind of thing
    return f"the {name}"


def action(call: Call, until: bool = False) -> str:
    """An action in the robot's words, lower case."""
    a = call.args
    if call.name == "Move" and len(a) == 5 and all(isinstance(x, int | float) for x in a):
        dx, dy, dtheta = as_float(a[0]), as_float(a[1]), as_float(a[2])
        parts = []
        if until and (dx or dy) and not dtheta:  # the step of a repeated move: "move forward until …"
            return "move " + ("forward" if dx > 0 else "back" if dx < 0 else "left" if dy > 0 else "right")
        if until and dtheta and not (dx or dy):  # "turn left until …"
            return f"turn {'left' if dtheta > 0 else 'right'}"
        if dx and not dy:
            parts.append(f"move {'forward' if dx > 0 else 'back'} {_num(abs(dx))} m")
        elif dy and not dx:
            parts.append(f"move {'left' if dy > 0 else 'right'} {_num(abs(dy))} m")
        elif dx or dy:
            parts.append(f"move to ({_num(dx)}, {_num(dy)}) m")
        if dtheta:
            parts.append(f"turn {_num(math.degrees(abs(dtheta)))}° {'left' if dtheta > 0 else 'right'}"
                         + (" (turn around)" if abs(abs(dtheta) - math.pi) < 0.01 and not (dx or dy) else ""))
        return " and ".join(parts) or "stay where I am"
    if call.name == "Say" and len(a) == 1:
        return f'say "{a[0]}"'
    if call.name == "Photo":
        return "take a photo"
    if call.name == "Navigate" and len(a) == 1 and a[0] == "home":
        return "come back to you"
    if call.name == "Navigate" and len(a) == 1:
        return f"go to {_place(str(a[0]))}"
    if call.name == "Face" and len(a) == 1 and isinstance(a[0], int | float):
        degrees = round(math.degrees(float(a[0])))
        return f"face {COMPASS.get(degrees, f'{degrees}°')}"
    if call.name == "Wait" and len(a) == 1 and isinstance(a[0], int | float):
        return f"wait {_num(float(a[0]))} s"
    if call.name == "LookAt" and len(a) == 1:
        return f"turn to face {_place(str(a[0]))}"
    if call.name == "Ask" and len(a) == 3 and isinstance(a[1], str):
        who = str(a[0]) or "whoever is there"
        offered = a[2] if isinstance(a[2], tuple) else ()
        choices = "" if tuple(offered) == ("yes", "no") else f" ({' / '.join(str(x) for x in offered)})"
        return f'ask {who} "{a[1]}"{choices}'
    if call.name == "LookFor" and len(a) == 1:
        return "look round for someone" if a[0] == "person" else f"look round for {_place(str(a[0]))}"
    return f"{call.name}({', '.join(str(x) for x in a)})"


def condition(call: Call, holds: bool = True) -> str:
    """A condition as a clause about the robot or the teacher: "I see the crate", "you say "stop"."""
    a = call.args
    if call.name == "Visible" and a:
        return f"I {'see' if holds else 'don’t see'} {_place(str(a[0]))}".replace("’", "'")
    if call.name == "Stop" and len(a) == 2:
        return f"I am {'' if holds else 'not '}within {_num(as_float(a[0]))} m of {_place(str(a[1]))}"
    if call.name == "Obstacle" and a:
        return f"{'something' if holds else 'nothing'} is within {_num(as_float(a[0]))} m"
    if call.name == "Told" and a:
        return f"you {'say' if holds else 'don' + chr(39) + 't say'} \"{a[0]}\""
    if call.name == "Is" and len(a) == 2:
        return _kept(str(a[0]), str(a[1]), holds)
    if call.name == "Asked" and a:
        return f"you answer {'yes' if holds else 'no'} to \"{a[0]}\""
    return f"{call.name}({', '.join(str(x) for x in a)}){'' if holds else ' is false'}"


def content(c: Content | None, missing: str | None = None) -> str:
    """One vertex in words; `missing` names what it still lacks (a hole's parameter)."""
    if isinstance(c, DoUntil):
        text = f"{action(c.action, until=True)} until {condition(c.until)}"
    elif isinstance(c, Do):
        text = action(c.action)
        if missing in ("distance", "condition") and c.action.name == "Move":
            text = action(c.action, until=True)
        elif missing == "direction":
            text = "turn" + (f" {_num(math.degrees(abs(as_float(c.action.args[2]))))}°"
                             if c.action.args and abs(as_float(c.action.args[2])) not in (0.0, 1.5708) else "")
        elif missing == "text":
            text = "say something"
        elif missing == "seconds":
            text = "wait"
        elif missing == "heading":
            text = "face"
    elif isinstance(c, If):
        text = f"if {condition(c.condition)}"
    elif isinstance(c, GoTo):
        text = "go back"
    elif isinstance(c, End):
        text = "stop: the task ends here"
    else:
        text = "?"
    if missing in MISSING and missing != "else":
        text += f" — {MISSING[missing]}"
    return text


def item_line(item: Item, numbers: dict[int, int], missing: Callable[[int], str | None]) -> str:
    """An outline item's own words (without its branches), lower case."""
    if item.kind == "jump":
        if missing(item.vertex) == "step":
            return "go back — to which step?"
        return f"go back to step {numbers.get(item.target or 0, '?')}"
    if item.kind == "loop":
        assert isinstance(item.content, If)
        return f"as long as {condition(item.content.condition, item.body_holds)}"
    if item.kind == "if":
        assert isinstance(item.content, If)
        holds = bool(item.then) or not item.orelse
        return f"if {condition(item.content.condition, holds)}"
    return content(item.content, missing(item.vertex))


def read_back(outline: Outline, missing: Callable[[int], str | None], else_open: Callable[[int], bool]) -> str:
    """The numbered, nested read-back: one step a line, branches indented under their if."""
    lines: list[str] = []

    def walk(items: list[Item], depth: int) -> None:
        pad = "   " * depth
        for item in items:
            words = item_line(item, outline.numbers, missing)
            number = f"{item.number}. " if item.number else ""
            if item.kind in ("if", "loop"):
                lines.append(f"{pad}{number}{_cap(words)}:")
                first, second = (item.then, item.orelse) if item.then or not item.orelse else (item.orelse, [])
                walk(first, depth + 1)
                if item.kind == "if" and (second or else_open(item.vertex)):
                    lines.append(f"{pad}   Otherwise:" + (" — what should I do? (not decided yet)"
                                                          if else_open(item.vertex) and not second else ""))
                    walk(second, depth + 1)
                if item.kind == "if" and not first and not second and not else_open(item.vertex):
                    lines.append(f"{pad}   (nothing)")
            else:
                lines.append(f"{pad}{number}{_cap(words)}{'' if words.endswith('?') else '.'}")

    walk(outline.items, 0)
    return "\n".join(lines) if lines else "There are no steps yet."


def summary(items: list[Item], numbers: dict[int, int], missing: Callable[[int], str | None]) -> str:
    """Steps on one line ("go to the kitchen; if I see the crate: say "hi"; otherwise: turn 90° left")."""
    parts: list[str] = []
    for item in items:
        words = item_line(item, numbers, missing)
        if item.kind in ("if", "loop"):
            first, second = (item.then, item.orelse) if item.then or not item.orelse else (item.orelse, [])
            inner = summary(first, numbers, missing)
            words += f": {inner}" if inner else ""
            if item.kind == "if" and second:
                words += f"; otherwise: {summary(second, numbers, missing)}"
        parts.append(words)
    return "; ".join(parts)


def _cap(text: str) -> str:
    return text[:1].upper() + text[1:]


_ROOM = re.compile(r"^(?:office|meeting room|store cupboard) \d+$|(?:lab|kitchen|lobby|room|corridor|cupboard|"
                   r"boardroom|reception|studio)$")


def _kept(key: str, value: str, holds: bool) -> str:
    """A branch on a kept answer, in words: "there is no toolbox in the robotics lab", "Marco says “yes”".

    A key is `topic/who` as the errand reader makes it: a look in a room ("toolbox/robotics lab",
    "person/office 13") or a person's answer ("coffee/Marco"); another key is named as it is."""
    topic, _, who = key.partition("/")
    topic = re.sub(r"\d+$", "", topic)
    if who and _ROOM.search(who) and value in ("yes", "no"):
        found = (value == "yes") == holds
        place = who if re.match(r"^(?:office|meeting room|store cupboard) \d", who) else f"the {who}"
        if topic == "person":
            return f"{'someone' if found else 'nobody'} is in {place}"
        return f"there is {'a' if found else 'no'} {topic} in {place}"
    if who:
        return f"{who} {'says' if holds else 'does not say'} “{value}”"
    return f"the answer kept as {key} is {'' if holds else 'not '}“{value}”"
