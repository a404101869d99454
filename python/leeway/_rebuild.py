"""Pickling of the compiled objects: __reduce__ names these (pure-Python functions pickle by
name, pybind11's do not)."""

from . import _leeway


def snapshot(state):
    return _leeway._snapshot_from_state(state)


def observation(values):
    return _leeway._observation_from_values(values)


def scenario(source, text, overrides):
    return _leeway._scenario_again(source, text, overrides)
