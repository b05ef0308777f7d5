"""The machine the numbers were measured on."""

from __future__ import annotations

import datetime
import os
import platform
import sys
from pathlib import Path


def _proc_fields(path: str) -> dict[str, str]:
    """The first `key: value` of each key in a /proc file ({} where there is none)."""
    fields: dict[str, str] = {}
    try:
        text = Path(path).read_text()
    except OSError:
        return fields
    for line in text.splitlines():
        key, sep, value = line.partition(":")
        if sep:
            fields.setdefault(key.strip(), value.strip())
    return fields


def cpu() -> str:
    info = _proc_fields("/proc/cpuinfo")
    model = info.get("model name") or platform.processor() or "unknown"
    details = [f"family {info['cpu family']}, model {info['model']}"] if "cpu family" in info and "model" in info \
        else []
    if "cpu MHz" in info:
        details.append(f"{float(info['cpu MHz']):.0f} MHz")
    if "hypervisor" in info.get("flags", "").split():
        details.append("virtual machine")
    return f"{model} ({', '.join(details)})" if details else model


def memory() -> str:
    total = _proc_fields("/proc/meminfo").get("MemTotal", "")
    return f"{int(total.split()[0]) / 1024**2:.1f} GiB" if total else "unknown"


def describe() -> list[tuple[str, str]]:
    return [
        ("date", datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%d %H:%M UTC")),
        ("cores (nproc)", str(len(os.sched_getaffinity(0)))),
        ("CPU", cpu()),
        ("memory", memory()),
        ("Python", f"{platform.python_implementation()} {sys.version.split()[0]}"),
        ("OS", f"{platform.system()} {platform.release()}"),
    ]
