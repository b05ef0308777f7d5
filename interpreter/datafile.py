"""Reading the project's YAML data files (signatures, worlds, corpus cases) with one kind of message.

Each kind of file validates with its own pydantic model and names its own
fields; what they share is reading the text and parsing the YAML, and saying
which file failed and why.
"""

from __future__ import annotations

from pathlib import Path

import yaml


def read_yaml(path: Path, error: type[Exception], what: str = "file") -> object:
    """The parsed YAML of `path`; `error` naming the file when it cannot be read or is not YAML."""
    try:
        return yaml.safe_load(path.read_text(encoding="utf-8"))
    except OSError as err:
        raise error(f"{path}: cannot read the {what}: {err.strerror or err}") from None
    except yaml.YAMLError as err:
        raise error(f"{path}: not valid YAML: {err}") from None
