"""Design of experiments for a parameter study: the swept parameters and the cases they give.

A parameter is a key path with either a range or a list of values:

    model.torsion_bar.stiffness=15e3:20e3:3          start:stop:n (n evenly spaced values)
    model.dampers.damping=2 kN*m*s/rad:4 kN*m*s/rad  a range to sample (lhs, sobol)
    solver.step=5ms,10ms                             a list of values

Numbers and quantities become SI floats (the unit converted once); other words stay text
(`solver.integrator=generalized_alpha,index2`). Designs: 'full' (every combination), 'lhs'
(Latin hypercube) and 'sobol' (scrambled Sobol' points), the sampled ones seeded so that the
same command gives the same cases.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..config import COMMAND_LINE, _parse_value
from ..errors import InputError
from ..units import parse_quantity

DESIGNS = ("full", "lhs", "sobol")


@dataclass(frozen=True)
class Parameter:
    """A swept parameter: its key path and either its values or its range.

    Attributes:
        key: dotted key path ('model.' prefix for the vehicle)
        values: the values of a list or of start:stop:n (SI floats, ints or text), or None
        bounds: (low, high) [SI] of a range, or None for a list
    """

    key: str
    values: tuple[Any, ...] | None
    bounds: tuple[float, float] | None = None


def parse_parameter(text: str, source: str = COMMAND_LINE) -> Parameter:
    """A Parameter from 'key.path=start:stop[:n]' or 'key.path=v1,v2,...'."""
    key, sep, spec = text.partition("=")
    key = key.strip()
    if not sep or not key or not spec.strip():
        raise InputError(f"expected key.path=start:stop:n or key.path=v1,v2,..., got {text!r}",
                         source=source, key="--param")
    if ":" in spec:
        return _range(key, spec, source)
    values = tuple(_value(v, key, source) for v in spec.split(","))
    return Parameter(key, values)


def _range(key: str, spec: str, source: str) -> Parameter:
    parts = [p.strip() for p in spec.split(":")]
    if len(parts) not in (2, 3):
        raise InputError(f"expected start:stop or start:stop:n, got {spec!r}", source=source,
                         key=key)
    start, stop = (_number(p, key, source) for p in parts[:2])
    if not start < stop:
        raise InputError(f"the range {spec!r} must rise (start below stop)", source=source,
                         key=key)
    if len(parts) == 2:
        return Parameter(key, None, (start, stop))
    n = _value(parts[2], key, source)
    if not isinstance(n, int) or isinstance(n, bool) or n < 2:
        raise InputError(f"the number of values must be a whole number >= 2, got {parts[2]!r}",
                         source=source, key=key)
    values = np.linspace(start, stop, n)
    whole = all(_is_int_text(p) for p in parts[:2]) and np.all(values == np.round(values))
    return Parameter(key, tuple(int(v) if whole else float(v) for v in values), (start, stop))


def _is_int_text(text: str) -> bool:
    return isinstance(_parse_value(text), int)


def _value(text: str, key: str, source: str) -> Any:
    """One value: a TOML literal (number, boolean, quoted text), a quantity in SI, or text."""
    text = text.strip()
    if not text:
        raise InputError("an empty value in the list", source=source, key=key)
    value = _parse_value(text)
    if isinstance(value, str):
        try:
            return _si(parse_quantity(value))
        except ValueError:
            return value
    if isinstance(value, float) and not math.isfinite(value):
        raise InputError(f"{text!r} is not a finite number", source=source, key=key)
    return value


def _number(text: str, key: str, source: str) -> float:
    value = _value(text, key, source)
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise InputError(f"{text!r} is not a number or a quantity (range ends)", source=source,
                         key=key)
    return float(value)


def _si(quantity: Any) -> float:
    """The SI magnitude of a pint quantity (or the number itself)."""
    if hasattr(quantity, "to_base_units"):
        value = float(quantity.to_base_units().magnitude)
    else:
        value = float(quantity)
    if not math.isfinite(value):
        raise ValueError("not finite")
    return value


def cases(parameters: list[Parameter], design: str = "full", samples: int | None = None,
          seed: int = 0) -> list[dict[str, Any]]:
    """The cases of a design, each a dict key -> value (SI), in a reproducible order.

    Args:
        parameters: the swept parameters (distinct keys)
        design: 'full' (every combination of the values), 'lhs' or 'sobol' (samples points
            in the ranges' box)
        samples: number of cases of 'lhs' and 'sobol'
        seed: seed of the sampled designs
    """
    keys = [p.key for p in parameters]
    if len(set(keys)) != len(keys):
        raise InputError(f"a parameter is given twice ({keys})", source=COMMAND_LINE,
                         key="--param")
    if not parameters:
        raise InputError("no parameter to sweep (give --param key.path=...)",
                         source=COMMAND_LINE, key="--param")
    if design == "full":
        return _full(parameters)
    if design not in DESIGNS:
        raise InputError(f"unknown design {design!r} (expected {', '.join(DESIGNS)})",
                         source=COMMAND_LINE, key="--design")
    if samples is None or samples < 1:
        raise InputError(f"the {design} design needs a number of cases >= 1 ('{design} N')",
                         source=COMMAND_LINE, key="--design")
    lists = [p.key for p in parameters if p.bounds is None]
    if lists:
        raise InputError(f"{lists[0]}: a list of values cannot be sampled; give a range "
                         "start:stop", source=COMMAND_LINE, key="--param")
    unit = _unit_points(len(parameters), design, samples, seed)
    low = np.array([p.bounds[0] for p in parameters])
    high = np.array([p.bounds[1] for p in parameters])
    points = low + unit * (high - low)
    return [dict(zip(keys, map(float, row), strict=True)) for row in points]


def _full(parameters: list[Parameter]) -> list[dict[str, Any]]:
    missing = [p.key for p in parameters if p.values is None]
    if missing:
        raise InputError(f"{missing[0]}: a full design needs the values: start:stop:n or a "
                         "list", source=COMMAND_LINE, key="--param")
    keys = [p.key for p in parameters]
    return [dict(zip(keys, combo, strict=True))
            for combo in itertools.product(*(p.values for p in parameters))]


def _unit_points(dimensions: int, design: str, samples: int, seed: int) -> np.ndarray:
    """samples points (samples, dimensions) in the unit box [0, 1)."""
    from scipy.stats import qmc

    if design == "lhs":
        return qmc.LatinHypercube(d=dimensions, seed=seed).random(samples)
    return qmc.Sobol(d=dimensions, scramble=True, seed=seed).random(samples)


def design_option(text: str) -> tuple[str, int | None]:
    """('full', None), ('lhs', N) or ('sobol', N) from the --design text ('lhs 20')."""
    words = text.split()
    if not words or words[0] not in DESIGNS:
        raise InputError(f"unknown design {text!r} (expected full, 'lhs N' or 'sobol N')",
                         source=COMMAND_LINE, key="--design")
    if words[0] == "full":
        if len(words) > 1:
            raise InputError("the full design takes no number of cases", source=COMMAND_LINE,
                             key="--design")
        return "full", None
    if len(words) != 2 or not words[1].isdigit() or int(words[1]) < 1:
        raise InputError(f"expected '{words[0]} N' with N >= 1 cases, got {text!r}",
                         source=COMMAND_LINE, key="--design")
    return words[0], int(words[1])
