"""Python overrides -> the ``--set KEY=VALUE`` text ``rmpcatch run`` accepts.

Only formatting lives here: which keys exist, their types and ranges are checked
by the C++ loader (the one configuration loader), which raises ConfigError.
"""

import math
import numbers


def yaml_text(value):
    """A Python value as the YAML text of a ``--set`` value."""
    if isinstance(value, str):
        return value  # as on the command line: parsed as YAML by the loader
    if value is None:
        return "null"
    if isinstance(value, bool) or type(value).__name__ == "bool_":
        return "true" if value else "false"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        x = float(value)
        if math.isnan(x):
            return ".nan"
        if math.isinf(x):
            return ".inf" if x > 0 else "-.inf"
        return repr(x)  # round-trips
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k}: {yaml_text(v)}" for k, v in value.items()) + "}"
    if hasattr(value, "tolist"):  # numpy arrays
        return yaml_text(value.tolist())
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(yaml_text(v) for v in value) + "]"
    raise TypeError(f"override value {value!r}: expected a number, bool, str, None, list or dict")


def set_args(overrides=None, seed=None):
    """The ``--set`` list for ``overrides`` (dotted key -> value), then the seed as ``--seed`` adds it."""
    sets = []
    for key, value in (overrides or {}).items():
        if not isinstance(key, str):
            raise TypeError(f"override key {key!r}: expected a dotted key such as 'target.speed_mps'")
        sets.append(f"{key}={yaml_text(value)}")
    if seed is not None:
        if isinstance(seed, bool) or not isinstance(seed, numbers.Integral) or seed < 0:
            raise ValueError(f"seed: expected a non-negative integer, got {seed!r}")
        sets.append(f"scenario.seed={int(seed)}")
    return sets
