"""Run-to-run spread of the study's numbers (config.yaml spread; `snakemake spread`).

A moored body in SPH particles is a chaotic system at the scale of its jitter: two runs
that differ by a change which leaves the physics as it is (the CFL number 0.5 % off, so
every time step is 0.5 % shorter) end with wave heights and motion ranges a few per cent
apart.  One run a case cannot say whether a difference smaller than that is the physics.
The workflow reruns the cases listed in config.yaml with each replica's change, and this
module tabulates how far each number moved over the case's runs (its own run and the
replicas'): min, max and the relative spread (max - min) / max |value|.  conclusions.md
weighs each margin against the ranges max - min (largest_range).
"""
from __future__ import annotations

import numpy as np
import pandas as pd
import yaml

from sphtank.analysis.study import LINES
from sphtank.provenance import git_commit
from sphtank.output.netcdf import provenance_comment, provenance_details, write_text

CM = 100.0

# column -> (unit, what it is, its value from one analysis.nc); the first four are the numbers
# the conclusions' checks compare (conclusions.Check.quantities names them)
QUANTITIES = {
    "Hi_cm": ("cm", "incident height (three gauges)", lambda a: CM * float(a["incident_height"])),
    "Hr_cm": ("cm", "reflected height (three gauges)", lambda a: CM * float(a["reflected_height"])),
    "Ht1_cm": ("cm", "transmitted first harmonic at W3", lambda a: CM * float(a["transmitted_height_1"])),
    "sway_range_m": ("m", "sway_max - sway_min", lambda a: float(a["sway_max"] - a["sway_min"])),
    "roll_range_rad": ("rad", "roll_max - roll_min", lambda a: float(a["roll_max"] - a["roll_min"])),
    **{f"{var}_{line}_N_m": ("N/m", f"{what}, {line} line", (lambda v, ln: lambda a: float(a[v].sel(line=ln)))(var, line))
       for var, what in (("tension_mean", "mean line tension"), ("tension_amplitude_1", "first harmonic of the tension"),
                         ("tension_peak_mean", "mean of each period's largest tension"),
                         ("tension_max", "largest tension sample"))
       for line in LINES},
}
OWN_RUN = "own_run"  # the label of a case's own run (results/<profile>/cases/<case>/) among its runs
_COLUMNS = ("case", "quantity", "unit", "what", "min", "max", "spread_pct")


def relative_spread(values) -> float:
    """(max - min) / max |value| over a case's runs: the largest relative gap between two of
    them; NaN if a value is NaN or fewer than two."""
    v = np.asarray(values, dtype=float)
    if v.size < 2 or not np.all(np.isfinite(v)):
        return float("nan")
    scale = np.abs(v).max()
    return float((v.max() - v.min()) / scale) if scale > 0 else 0.0


def _has(analysis, column):
    """Whether an analysis holds what a quantity needs (a fixed body has no motions or lines)."""
    try:
        return bool(np.isfinite(QUANTITIES[column][2](analysis)))
    except KeyError:
        return False


def spread_frame(runs: dict) -> pd.DataFrame:
    """runs: {case: {run label: analysis dataset}} -> one row per case and quantity with the
    value of each run (a column per label, in the order given), min, max and spread_pct."""
    labels = list(dict.fromkeys(label for by_run in runs.values() for label in by_run))
    clash = [label for label in labels if label in _COLUMNS]
    if clash:
        raise ValueError(f"run label(s) {clash}: the spread table has columns of these names; "
                         "name the replica otherwise (config spread.replicas)")
    rows = []
    for case, by_run in runs.items():
        if len(by_run) < 2:
            raise ValueError(f"run-to-run spread of {case}: {len(by_run)} run, at least two are needed")
        for column, (unit, what, value) in QUANTITIES.items():
            if not all(_has(a, column) for a in by_run.values()):
                continue
            values = {label: value(a) for label, a in by_run.items()}
            v = np.array(list(values.values()))
            rows.append({"case": case, "quantity": column, "unit": unit, "what": what,
                         **{label: values.get(label, np.nan) for label in labels},
                         "min": v.min(), "max": v.max(), "spread_pct": 100 * relative_spread(v)})
    return pd.DataFrame(rows)


def identical_runs(frame: pd.DataFrame) -> list[str]:
    """'case: a and b' for each pair of a case's runs equal in every number of the table: the
    replica's change did not change that run (a time step held by the mooring lines' limit,
    not by the CFL number, in a coarse scene), so the pair measures no spread."""
    out = []
    labels = run_labels(frame)
    for case, rows in frame.groupby("case", sort=False):
        for i, a in enumerate(labels):
            for b in labels[i + 1:]:
                x, y = rows[a].to_numpy(float), rows[b].to_numpy(float)
                if np.isfinite(x).all() and np.isfinite(y).all() and np.array_equal(x, y):
                    out.append(f"{case}: {a} and {b}")
    return out


def largest_range(frame: pd.DataFrame | None, quantity: str, cases) -> tuple[float, str]:
    """The largest run-to-run range, max - min in the quantity's unit, of one quantity over
    those of `cases` that were rerun, and the case it is at; (NaN, '') when none of them was.
    A conclusion's margin is a gap between two numbers, so what can close it is how far a
    number moves between runs, in the same unit (not relative to that case's own value: Ht1
    near zero moves by 70 % of itself and by far less than the gap to the next case's)."""
    if frame is None or frame.empty:
        return float("nan"), ""
    sub = frame[(frame.quantity == quantity) & frame.case.isin(list(cases))]
    ranges = (sub["max"] - sub["min"]).to_numpy(float)
    if not np.isfinite(ranges).any():
        return float("nan"), ""
    i = int(np.nanargmax(ranges))
    return float(ranges[i]), str(sub.case.iloc[i])


def _overrides_text(overrides, prefix="") -> str:
    """{'numerics': {'cfl': 0.199}} -> 'numerics.cfl = 0.199' (a scene's nested keys)."""
    items = []
    for key, value in overrides.items():
        if isinstance(value, dict):
            items.append(_overrides_text(value, f"{prefix}{key}."))
        else:
            items.append(f"{prefix}{key} = {value}")
    return ", ".join(items)


def _provenance(runs):
    """'run <case> / <label>: cfl 0.199, provenance: ...' for every run (output.provenance_comment)."""
    lines = []
    for case, by_run in runs.items():
        for label, a in by_run.items():
            scene = yaml.safe_load(str(a.attrs.get("scene_yaml", ""))) or {}
            cfl = scene.get("numerics", {}).get("cfl", "?")
            lines.append(f"run {case} / {label}: cfl {cfl}, "
                         + provenance_comment(a.attrs, yaml=False, prefix="").strip())
    return lines


def table_spread(runs: dict, replicas: dict, profile: str, csv_path, md_path) -> pd.DataFrame:
    """Write tables/run_to_run_spread.{csv,md} from {case: {run label: analysis}}; replicas
    is config.yaml spread.replicas (label -> scene overrides), named in the text."""
    df = spread_frame(runs)
    dx = next(iter(next(iter(runs.values())).values())).attrs.get("dx_m", "?")
    src = (f"run-to-run spread, profile {profile}, dx = {dx} m; cases {', '.join(runs)}; runs: {OWN_RUN} "
           f"(the case's own run in cases/) and " + ", ".join(f"{k} ({_overrides_text(v)})" for k, v in replicas.items())
           + " (in spread/<case>/<replica>/)")
    here, dirty = git_commit()
    src += f"; table commit {here[:10]}{' (dirty)' if dirty else ''}"
    prov = _provenance(runs)
    same = identical_runs(df)
    note = ("runs equal in every number, which measure no spread (the replica's change did not change "
            "the run; a time step held by the mooring lines' limit, not by the CFL number): "
            + "; ".join(same)) if same else ""
    notes = [f"note: {note}"] if note else []
    text = ("Each case listed in config.yaml spread is rerun with each replica's change of the scene, a "
            "numerical change that leaves the physics as it is, and analysed as the study analyses it "
            "(analysis.nc, the same steady window). One column per run; spread_pct = (max - min) / "
            "max |value| over the case's runs in %. conclusions.md weighs each margin, a gap between two "
            "numbers, against the largest range max - min of those numbers here: a gap within it is not "
            "settled by one run a case. Heights are "
            "the three-gauge ones, Ht1 at W3; the line tensions per metre width (mean, first harmonic, "
            "mean of the period peaks, largest sample). The runs may come from different commits of the "
            "solver (see the provenance), which moves a run at round-off, as the replica's change does.")
    csv = f"# {src}\n" + "".join(f"# {line}\n" for line in notes + prov) + df.to_csv(index=False, float_format="%.6g")
    write_text(csv, csv_path)
    if note:
        text += f" **Note: {note}.**"
    md = (f"# Run-to-run spread of the study's numbers\n\n_{src}_\n\n{text}\n\n"
          + df.drop(columns="what").to_markdown(index=False, floatfmt=".4g") + "\n" + provenance_details(prov))
    write_text(md, md_path)
    return df


def run_labels(frame: pd.DataFrame) -> list:
    """The run labels (columns) of a spread frame, in order."""
    return [c for c in frame.columns if c not in _COLUMNS]


def read_spread(csv_path) -> pd.DataFrame:
    """tables/run_to_run_spread.csv back as the frame table_spread wrote."""
    return pd.read_csv(csv_path, comment="#")
