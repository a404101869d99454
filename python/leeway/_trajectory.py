"""leeway.Trajectory: a run's recording as {column: NumPy array}, trajectory.csv's names and units."""

__all__ = ["Trajectory"]


class Trajectory(dict):
    """{column: float64 array}, one entry per trajectory.csv column (t_s, north_m, heading_deg, ...).

    The names carry the units (degrees where they say _deg, _dps). Values are not rounded as the
    CSV's are. to_pandas() (or DataFrame()) gives a pandas DataFrame when pandas is installed.
    """

    @property
    def columns(self):
        return list(self.keys())

    @property
    def n_rows(self):
        return len(self["t_s"]) if "t_s" in self else 0

    def to_pandas(self):
        try:
            import pandas as pd
        except ImportError as e:  # pragma: no cover - pandas is installed here
            raise ImportError("Trajectory.to_pandas() needs pandas (Debian: python3-pandas)") from e
        return pd.DataFrame({k: v for k, v in self.items()})

    DataFrame = to_pandas

    def __repr__(self):
        return f"Trajectory({self.n_rows} rows: {', '.join(self.columns)})"
