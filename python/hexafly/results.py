"""What a run or a study wrote, read back: the summary as a dict, the CSV files as pandas
DataFrames (pandas is imported when a table is first asked for)."""
import json
import os
import pathlib

# Column-name suffixes and the unit they name (docs/FORMATS.md: every measured column says its unit).
_SUFFIX_UNITS = [("_bl_s", "BL/s"), ("_mm_s", "mm/s"), ("_deg_s", "deg/s"), ("_deg", "deg"), ("_mm", "mm"),
                 ("_nN", "nN"), ("_s", "s"), ("_hz", "Hz")]


def column_unit(name):
    """The unit a column's name ends with ("speed_bl_s": "BL/s"), or "" for none."""
    for suffix, unit in _SUFFIX_UNITS:
        if name.endswith(suffix) or (suffix + ".") in name:
            return unit
    return ""


def read_table(path):
    """A CSV hexafly wrote as a DataFrame; attrs["units"] = {column: unit} and attrs["file"]."""
    import pandas as pd
    df = pd.read_csv(path)
    df.attrs["units"] = {c: column_unit(c) for c in df.columns}
    df.attrs["file"] = str(path)
    return df


class _Tables(dict):
    """{name: DataFrame} of a folder's CSV files (name: the file name without .csv), read when
    first asked for."""

    def __init__(self, folder):
        super().__init__()
        self._files = {p.stem: p for p in sorted(pathlib.Path(folder).glob("*.csv"))}

    def __missing__(self, name):
        if name not in self._files:
            raise KeyError(f"{name}: no {name}.csv in the folder (it has {', '.join(self._files) or 'none'})")
        self[name] = read_table(self._files[name])
        return self[name]

    def keys(self):
        return self._files.keys()

    def __iter__(self):
        return iter(self._files)

    def __len__(self):
        return len(self._files)

    def __contains__(self, name):
        return name in self._files


class _Folder:
    """A folder hexafly wrote, with its summary.json read when first asked for."""

    def __init__(self, folder):
        self.folder = pathlib.Path(folder)
        self._summary = None

    @property
    def summary(self):
        if self._summary is None:
            with open(self.folder / "summary.json") as f:
                self._summary = json.load(f)
        return self._summary


class Result(_Folder):
    """One run's folder: .folder (a Path), .status ("ok" or "blew_up"), .summary (summary.json
    as a dict), .settings (the settings it ran with), .tables ({name: DataFrame} of its CSVs)."""

    def __init__(self, folder, status="ok", message=""):
        super().__init__(folder)
        self.status = status
        self.message = message
        self.tables = _Tables(self.folder)

    @property
    def settings(self):
        return self.summary.get("settings", {})

    def __repr__(self):
        return f"hexafly.Result({str(self.folder)!r}, status={self.status!r})"


class StudyResult(_Folder):
    """A study's folder: .table (study.csv), .summary (summary.json), .runs (each run's Result,
    in study.csv's order)."""

    def __init__(self, folder):
        super().__init__(folder)
        self._table = None

    @property
    def table(self):
        if self._table is None:
            self._table = read_table(self.folder / "study.csv")
        return self._table

    @property
    def runs(self):
        out = []
        for d, _, files in sorted(os.walk(self.folder / "runs")):
            if "summary.json" in files:
                out.append(Result(d))
        return out

    def __repr__(self):
        return f"hexafly.StudyResult({str(self.folder)!r})"
