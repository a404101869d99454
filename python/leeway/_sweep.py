"""leeway.sweep: a scenario over the product of lists of values, on any executor.

The combinations, their order and each row of the table are those of `leeway sweep` (each run
goes through the same C++ code and the same sweep.csv writer), so the result is the CLI's
sweep.csv whatever the executor and however many workers it has: runs are independent and
deterministic from their own seeds, and the rows are put back in grid order.
"""

import concurrent.futures
import csv
import io
import itertools
import os

from . import _leeway

__all__ = ["sweep", "SweepResult"]


def _run_one(scenario, base, keys, values):
    """One combination, in whatever process or thread the executor chose: its sweep.csv line."""
    return _leeway._sweep_row(scenario, list(base), list(keys), list(values))


def _axis_values(key, spec):
    """A vary entry to its TOML value strings, as the CLI's --vary would give them."""
    if isinstance(spec, str):
        # "300,310,320" or "300:320:10": the CLI's own parser, so ranges give the CLI's values
        return _leeway._parse_axis(f"{key}={spec}")[1]
    try:
        values = list(spec)
    except TypeError:
        values = [spec]
    if not values:
        raise ValueError(f"vary[{key!r}]: no values")
    return [_leeway._to_overrides({key: v})[0].split("=", 1)[1] for v in values]


class SweepResult:
    """A sweep's table: sweep.csv's header and rows (grid order, first axis slowest)."""

    def __init__(self, header, rows, keys, combinations):
        self.header = header
        self.rows = rows
        self.keys = keys
        self.combinations = combinations  # one tuple of value strings per row

    def csv_text(self):
        """The table exactly as `leeway sweep` writes sweep.csv."""
        return "".join(line + "\n" for line in [self.header] + self.rows)

    def write_csv(self, path):
        path = os.fspath(path)
        tmp = path + ".tmp"
        with open(tmp, "w", newline="") as f:
            f.write(self.csv_text())
        os.replace(tmp, path)
        return path

    def records(self):
        """The rows as dicts of strings (csv module)."""
        return list(csv.DictReader(io.StringIO(self.csv_text())))

    def to_pandas(self):
        import pandas as pd

        return pd.read_csv(io.StringIO(self.csv_text()), keep_default_na=False, na_values=[""])

    def __len__(self):
        return len(self.rows)

    def __repr__(self):
        return f"SweepResult({len(self.rows)} runs over {', '.join(self.keys)})"


def sweep(scenario, vary, executor=None, overrides=None, max_workers=None):
    """Runs `scenario` over the Cartesian product of `vary` on `executor`; returns a SweepResult.

    scenario:  a built-in name or a scenario file path (or a file-based leeway.Scenario, whose
               overrides join `overrides`).
    vary:      {"dotted.key": values}: a list of values (numbers, bools, strings), or a string as
               the CLI takes it, "v1,v2,..." or "start:stop:step" (stop included within half a step).
               The first key varies slowest, as in `leeway sweep --vary ... --vary ...`.
    executor:  any concurrent.futures.Executor, or a dask.distributed.Client (anything with
               submit() returning futures with result()). None: a local process pool of
               max_workers processes (default: one per core), shut down afterwards.
    overrides: {"dotted.key": value} applied to every run, as the CLI's --set.

    Every combination is loaded (and so validated) here before any run starts: a value the loader
    refuses raises leeway.InputError at once, as the CLI does. A combination that only the boat
    refuses becomes a bad_input row.
    """
    base = list(_leeway._to_overrides(overrides))
    if hasattr(scenario, "_native"):
        if getattr(scenario, "_text", None) is not None:
            raise ValueError("sweep: give a scenario name or file; a scenario parsed from text cannot be re-read by workers")
        base = scenario.override_strings() + base
        scenario = scenario._source
    scenario = os.fspath(scenario)
    if not isinstance(vary, dict) or not vary:
        raise ValueError("sweep: vary must be a non-empty dict {\"dotted.key\": [values]}")
    keys = [str(k) for k in vary]
    axes = [_axis_values(k, vary[k]) for k in keys]
    combinations = list(itertools.product(*axes))
    for combo in combinations:  # fail at once on a value the loader refuses
        _leeway._load(scenario, base + [f"{k}={v}" for k, v in zip(keys, combo)])
    header = _leeway._sweep_header(keys)

    own = executor is None
    if own:
        executor = concurrent.futures.ProcessPoolExecutor(max_workers=max_workers)
    try:
        futures = [executor.submit(_run_one, scenario, base, keys, list(combo)) for combo in combinations]
        rows = [f.result() for f in futures]
    finally:
        if own:
            executor.shutdown(wait=True)
    return SweepResult(header, rows, keys, combinations)
