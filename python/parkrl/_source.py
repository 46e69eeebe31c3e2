"""Keyword arguments to the C++ side's SourceOptions: which spec file, which
env configuration, which overrides (docs/python.md, "Options")."""
import json
import os

from . import _core, _paths


def shipped_dir(*parts):
    """A folder of the checkout the package was built from (scenarios, models)."""
    return os.path.join(_paths.SOURCE_DIR, *parts)


def tier_names():
    folder = shipped_dir("scenarios")
    return sorted(f[:-5] for f in os.listdir(folder)
                  if f.endswith(".yaml") and not f.startswith("curriculum") and os.path.isfile(os.path.join(folder, f)))


def resolve_spec(spec):
    """A spec file's path, or a shipped tier's name ("bay_normal")."""
    spec = os.fspath(spec)
    if os.path.isfile(spec):
        return os.path.abspath(spec)
    shipped = shipped_dir("scenarios", spec + ".yaml")
    if os.sep not in spec and os.path.isfile(shipped):
        return shipped
    raise _core.InputError(f"{spec}: no such scenario spec file, and not a shipped tier (one of {', '.join(tier_names())})")


def _mapping_text(value, what):
    if value is None:
        return ""
    if not isinstance(value, dict):
        raise _core.InputError(f"{what} must be a dict of keys to values, found {type(value).__name__}")
    try:
        return json.dumps(value, default=_plain)  # JSON is YAML: the C++ readers take it as it is
    except (TypeError, ValueError) as e:
        raise _core.InputError(f"{what}: {e}") from None


def _plain(v):
    """numpy scalars and arrays as JSON numbers and lists."""
    if hasattr(v, "tolist"):
        return v.tolist()
    raise TypeError(f"a value of type {type(v).__name__} is not a number, string, list or dict")


def source(spec, env=None, run=None, checkpoint=None, occupancy_seed=1, **overrides):
    """SourceOptions: the spec (with scenario keys overridden by keyword),
    env keys from `run` (a run file), `checkpoint` (a run folder) and `env`
    (a dict, applied last)."""
    o = _core.SourceOptions()
    o.spec_path = resolve_spec(spec)
    o.spec_overrides = _mapping_text(overrides, "scenario overrides") if overrides else ""
    o.env_overrides = _mapping_text(env, "env")
    o.run_file = os.fspath(run) if run is not None else ""
    o.checkpoint = os.fspath(checkpoint) if checkpoint is not None else ""
    o.occupancy_seed = _whole(occupancy_seed, "occupancy_seed")
    return o


# What a C int holds: the bound the C++ side checks within it names the value.
_C_INT = (-2**31, 2**31 - 1)


def _whole(v, what, lo=0, hi=2**64 - 1):
    if isinstance(v, bool) or not hasattr(v, "__index__"):
        raise _core.InputError(f"{what} must be an integer, found {v!r}")
    v = int(v)
    if not lo <= v <= hi:
        raise _core.InputError(f"{what} must be in [{lo}, {hi}], found {v}")
    return v


def _number(v, what, lo=0.0, hi=float("inf")):
    if isinstance(v, bool) or not isinstance(v, (int, float)) and not hasattr(v, "__float__"):
        raise _core.InputError(f"{what} must be a number, found {v!r}")
    v = float(v)
    if not lo <= v <= hi:
        raise _core.InputError(f"{what} must be in [{lo:g}, {hi:g}], found {v:g}")
    return v
