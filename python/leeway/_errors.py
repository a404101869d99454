"""leeway.InputError: bad input, as the scenario loader and the CLI report it."""

import re

__all__ = ["InputError"]

# "FILE:LINE:COL: rest" or "--set key=value: rest" or "FILE: rest"
_WHERE = re.compile(r"^(?P<file>.+?):(?P<line>\d+):(?P<col>\d+): (?P<rest>.*)$", re.S)
_SET = re.compile(r"^(?P<file>--set [^:]*?): (?P<rest>.*)$", re.S)
_FILE = re.compile(r"^(?P<file>[^\s:][^:]*?): (?P<rest>.*)$", re.S)
# "dotted.key = value <why>"
_KEY_VALUE = re.compile(r"^(?P<key>[A-Za-z_][\w.]*) = (?P<value>\"[^\"]*\"|\S+) (?P<why>.*)$", re.S)
_KEY_MISSING = re.compile(r"^(?P<key>[A-Za-z_][\w.]*) is missing(?P<why>.*)$", re.S)
_UNKNOWN = re.compile(r"unknown key '(?P<key>[^']*)'(?: \(known keys here: (?P<known>[^)]*)\))?")
_RANGE = re.compile(r"\[(?P<lo>[^\],]+), (?P<hi>[^\]]+)\](?: (?P<unit>[\w/^.-]+))?")
_CHOICES = re.compile(r"(one of .*|a string)$")


class InputError(ValueError):
    """Bad input (a scenario value, a file, an override), with where it is and what is allowed.

    Attributes (None where the message does not say):
      file:   the scenario file, "built-in:NAME", or "--set key=value" for an override
      line:   1-based line in the file (int)
      column: 1-based column (int)
      key:    the dotted key, e.g. "wind.from_deg"
      value:  the value given, as written (str)
      range:  what is allowed: "[-360, 360] deg", the choices, or the known keys
    """

    def __init__(self, message, file=None, line=None, column=None, key=None, value=None, range=None):
        super().__init__(message)
        self.message = message
        self.file = file
        self.line = line
        self.column = column
        self.key = key
        self.value = value
        self.range = range

    @classmethod
    def from_message(cls, message):
        file = line = column = key = value = rng = None
        rest = message
        m = _WHERE.match(message)
        if m:
            file, line, column, rest = m["file"], int(m["line"]), int(m["col"]), m["rest"]
        else:
            m = _SET.match(message) or _FILE.match(message)
            if m:
                file, rest = m["file"], m["rest"]
        kv = _KEY_VALUE.match(rest) or _KEY_MISSING.match(rest)
        if kv:
            key = kv["key"]
            value = kv.groupdict().get("value")
            if value is not None and value.startswith('"') and value.endswith('"'):
                value = value[1:-1]
            why = kv["why"]
            r = _RANGE.search(why)
            if r:
                rng = f"[{r['lo']}, {r['hi']}]" + (f" {r['unit']}" if r["unit"] else "")
            elif "give " in why:
                rng = why.split("give ", 1)[1].strip()
        u = _UNKNOWN.search(rest)
        if u:
            key = u["key"]
            rng = u["known"]
        if file and file.startswith("--set ") and "=" in file:
            k, v = file[len("--set "):].split("=", 1)
            key = key or k
            value = value or v
        return cls(message, file=file, line=line, column=column, key=key, value=value, range=rng)

    def __reduce__(self):
        return (_rebuild, (self.message, self.file, self.line, self.column, self.key, self.value, self.range))


def _rebuild(*args):
    return InputError(*args)
