"""A TOML writer for the fuzz: any nested dict/list of TOML values, one top-level key a line.

Tables become inline tables, so the output is valid TOML whatever the mutation did to the
shape (a table where a number was, a list of tables, keys with dots or spaces). tomllib is the
reader of the round trip; comments are lost, which no mutation needs.
"""

from __future__ import annotations

import json
import math
import re

_BARE_KEY = re.compile(r"^[A-Za-z0-9_-]+$")


def dumps(data: dict) -> str:
    """TOML text of a dict (one top-level key a line)."""
    return "".join(f"{key(k)} = {value(v)}\n" for k, v in data.items())


def key(k: str) -> str:
    """A key, quoted when it is not bare (dots, spaces, empty)."""
    return k if _BARE_KEY.match(k) else json.dumps(k)


def value(v) -> str:
    """One TOML value (inline)."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v)  # a JSON string is a TOML basic string
    if isinstance(v, list | tuple):
        return "[" + ", ".join(value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{key(k)} = {value(x)}" for k, x in v.items()) + "}"
    raise TypeError(f"no TOML form for {type(v).__name__}")
