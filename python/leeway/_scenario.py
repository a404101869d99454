"""leeway.Scenario: a loaded scenario whose parameters read and write as Python attributes.

    sc = leeway.load_scenario("course_control", {"wind.from_deg": 300})
    sc.wind.from_deg           # 300
    sc.wind.speed_10m_mps = 7  # reloads with the override: the loader's checks and messages
    sc["controller.K_p"]       # 300000.0

Every change is applied by loading the scenario again with the new override, so a value the CLI
would refuse raises the same leeway.InputError here and leaves the scenario as it was.
"""

import copy
import tomllib

from . import _leeway

__all__ = ["Scenario", "load_scenario", "parse_scenario"]


def _parse_value(text):
    """An override's TOML value text to a Python value (bare words are strings, as the loader has it)."""
    try:
        return tomllib.loads("v = " + text)["v"]
    except tomllib.TOMLDecodeError:
        return text


class _Section:
    """A table of a scenario, its keys as attributes (nested tables as further sections)."""

    __slots__ = ("_scenario", "_prefix")

    def __init__(self, scenario, prefix):
        object.__setattr__(self, "_scenario", scenario)
        object.__setattr__(self, "_prefix", prefix)

    def __getattr__(self, name):
        if name.startswith("__"):
            raise AttributeError(name)
        return self._scenario[self._prefix + name]

    def __setattr__(self, name, value):
        self._scenario[self._prefix + name] = value

    def __getitem__(self, name):
        return self._scenario[self._prefix + name]

    def __setitem__(self, name, value):
        self._scenario[self._prefix + name] = value

    def __dir__(self):
        return list(self._scenario._table(self._prefix.rstrip(".")).keys())

    def to_dict(self):
        return copy.deepcopy(self._scenario._table(self._prefix.rstrip(".")))

    def __repr__(self):
        return f"<scenario section [{self._prefix.rstrip('.')}] {self.to_dict()!r}>"


class Scenario:
    """A validated scenario (a built-in name or a TOML file) and the overrides applied to it.

    Sections are attributes (sc.wind, sc.run, sc.boat, sc.controller, sc.initial) whose keys are
    attributes too, in the file's own names and units (from_deg, speed_10m_mps, duration_s):
    reading gives the value written in the file or set since, setting re-validates. Keys of a boat
    preset that the file does not write are not listed but can be set.
    """

    def __init__(self, source="course_control", overrides=None, *, text=None):
        object.__setattr__(self, "_source", str(source))
        object.__setattr__(self, "_text", text)
        object.__setattr__(self, "_overrides", {})
        for o in _leeway._to_overrides(overrides):
            k, _, v = o.partition("=")
            self._overrides[k.strip()] = v.strip()
        object.__setattr__(self, "_native", self._load(self._overrides))

    def _load(self, overrides):
        strings = [f"{k}={v}" for k, v in overrides.items()]
        if self._text is not None:
            return _leeway._parse(self._text, self._source, strings)
        return _leeway._load(self._source, strings)

    # --- values -----------------------------------------------------------------------------
    def _values(self):
        table = tomllib.loads(self._native.text)
        for k, v in self._overrides.items():
            parts = k.split(".")
            t = table
            for p in parts[:-1]:
                t = t.setdefault(p, {})
            t[parts[-1]] = _parse_value(v)
        return table

    def _table(self, dotted):
        t = self._values()
        for p in filter(None, dotted.split(".")):
            t = t.get(p, {})
        return t

    def __getitem__(self, key):
        t = self._values()
        for p in key.split("."):
            if not isinstance(t, dict) or p not in t:
                raise KeyError(f"{key}: not in the scenario (set it to give it a value)")
            t = t[p]
        return _Section(self, key + ".") if isinstance(t, dict) else t

    def __setitem__(self, key, value):
        self.update({key: value})

    def update(self, overrides):
        """Sets several keys at once ({"wind.from_deg": 300, ...}); all or none are applied."""
        new = dict(self._overrides)
        for o in _leeway._to_overrides(overrides):
            k, _, v = o.partition("=")
            new[k.strip()] = v.strip()
        native = self._load(new)  # raises InputError, leaving self as it was
        object.__setattr__(self, "_overrides", new)
        object.__setattr__(self, "_native", native)
        return self

    def set(self, **top_level):
        return self.update(top_level)

    def __getattr__(self, name):
        if name.startswith("_"):
            raise AttributeError(name)
        values = self._values()
        if name in values:
            return self[name]
        raise AttributeError(f"the scenario has no section or key '{name}' (it has: {', '.join(values)})")

    def __setattr__(self, name, value):
        if isinstance(value, (dict, _Section)):
            raise TypeError("set a section's keys one by one: sc.wind.from_deg = 300")
        self.update({name: value})

    def __dir__(self):
        return list(self._values().keys()) + ["overrides", "to_dict", "update", "name", "source"]

    # --- what it is ----------------------------------------------------------------------------
    @property
    def overrides(self):
        """The overrides applied on top of the file, as {key: TOML value text}."""
        return dict(self._overrides)

    @property
    def name(self):
        return self._native.name

    @property
    def source(self):
        return self._native.source

    @property
    def text(self):
        return self._native.text

    @property
    def boat_kind(self):
        return self._native.boat_kind

    @property
    def controller_kind(self):
        return self._native.controller_kind

    @property
    def seed(self):
        return self._native.seed

    def to_dict(self):
        """The scenario's tables as written, overrides applied."""
        return self._values()

    def override_strings(self):
        """The overrides as the CLI's --set key=value strings."""
        return [f"{k}={v}" for k, v in self._overrides.items()]

    def __reduce__(self):
        return (_rebuild, (self._source, self.override_strings(), self._text))

    def __repr__(self):
        return (f"Scenario({self._source!r}, boat={self.boat_kind!r}, controller={self.controller_kind!r}, "
                f"overrides={self._overrides!r})")


def _rebuild(source, overrides, text):
    return Scenario(source, overrides, text=text)


def load_scenario(name_or_path="course_control", overrides=None):
    """Loads a built-in scenario by name or a TOML file, with {"dotted.key": value} overrides.

    Raises leeway.InputError (a ValueError) naming the file, line, key, value and allowed range.
    """
    return Scenario(name_or_path, overrides)


def parse_scenario(text, overrides=None, source="<python>"):
    """A scenario from TOML text (as a file would hold it)."""
    return Scenario(source, overrides, text=text)
