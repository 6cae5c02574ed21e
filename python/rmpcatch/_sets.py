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


def set_args(overrides=None, seed=None, where="seed"):
    """The ``--set`` list for ``overrides`` (dotted key -> value), then the seed as ``--seed`` adds it.

    The seed is checked by the C++ rule of YAML's scenario.seed (_core.seed;
    errors name ``where``): exactly an unsigned 64-bit integer or an error.
    """
    sets = []
    for key, value in (overrides or {}).items():
        if not isinstance(key, str):
            raise TypeError(f"override key {key!r}: expected a dotted key such as 'target.speed_mps'")
        sets.append(f"{key}={yaml_text(value)}")
    if seed is not None:
        from . import _core
        sets.append(f"scenario.seed={_core.seed(seed, where)}")
    return sets
