"""Where the repository's data lives, so tests run from any working directory."""

from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PROGRAMS = ROOT / "corpus" / "programs"
COFFEE = (PROGRAMS / "getcoffee.ig").read_text()
