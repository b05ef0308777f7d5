"""Comments in program text, kept by `igl fmt`: the grammar ignores them, the formatter must not.

A comment belongs to a vertex: a comment on a line of its own to the vertex written after it
(`leading`), a comment after code on the same line to the vertex written on that line
(`trailing`); comments after the last vertex stay at the end (`footer`).  They are keyed by the
vertex's position in the source, so they follow their vertex when `--canonical` renumbers.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from .syntax import AT, SLOTS, SourceMap

# strings first, so a "#" inside a string is not a comment
_TOKENS = re.compile(r'"(?:[^"\\\n]|\\.)*"|#[^\n]*')


@dataclass
class Comments:
    leading: dict[int, list[str]] = field(default_factory=dict)  # source index of the vertex -> comment lines
    trailing: dict[int, list[str]] = field(default_factory=dict)
    footer: list[str] = field(default_factory=list)

    def __bool__(self) -> bool:
        return bool(self.leading or self.trailing or self.footer)

    def reordered(self, order: list[int]) -> Comments:
        """The same comments for the vertices printed in `order` (source indices, new position by position)."""
        where = {old: new for new, old in enumerate(order)}
        return Comments({where[k]: v for k, v in self.leading.items() if k in where},
                        {where[k]: v for k, v in self.trailing.items() if k in where}, list(self.footer))


def comments_of(text: str, source_map: SourceMap) -> Comments:
    starts = [source_map.offsets[i * SLOTS + AT] for i in range(len(source_map))]
    out = Comments()
    for m in _TOKENS.finditer(text):
        if not m.group(0).startswith("#"):
            continue
        comment = m.group(0).rstrip()
        line_start = text.rfind("\n", 0, m.start()) + 1
        alone = not text[line_start:m.start()].strip()
        if alone:
            index = next((i for i, s in enumerate(starts) if s > m.start()), None)
            if index is None:
                out.footer.append(comment)
            else:
                out.leading.setdefault(index, []).append(comment)
        else:
            index = max((i for i, s in enumerate(starts) if 0 <= s < m.start()), default=None)
            if index is None:
                out.leading.setdefault(0, []).append(comment)
            else:
                out.trailing.setdefault(index, []).append(comment)
    return out
