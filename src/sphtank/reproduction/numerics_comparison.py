"""tables/numerics_comparison: each headline number of a profile's tables with its default
numerics beside the same number with the paper's numerics (the twin profile's tables, where
that run exists) and the paper's, the theory's or the experiment's value.

A profile names its twin in config (profiles.<name>.paper_numerics_profile); the twin's
tables are read where they are present and never built from here, so that the comparison
runs no simulation.  Each row: table, row (the table's key), quantity, reference (whose
value), reference_value, ours (this profile), ours_paper_numerics (the twin's).
"""
from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pandas as pd

from sphtank.output.netcdf import write_text

# (table, key columns, quantities, reference: a column prefix (ending "_"), a column name or
# a number for every row, whose reference it is); a quantity's own column is sph_<q> where
# the table has one, else <q>
COMPARED = (
    ("fixed_box_pressure", ("probe",), ("ratio",), 1.0, "Mei & Black = 1"),
    ("fixed_box_pressure", ("quantity",), ("sph",), "theory", "Mei & Black"),
    ("table4_floating_immersion", ("d1_cm",), ("Hr_cm", "Ht1_cm", "Ht2_cm", "Ct1"), "paper_", "paper"),
    ("table5_energy_flux", ("d1_cm",), ("E_reflected", "E_transmitted", "E_loss"), "paper_", "paper"),
    ("table6_fixed_vs_floating", ("structure", "d1_cm"), ("Hr_cm", "Ht1_cm", "Ht2_cm", "Ct1"), "paper_", "paper"),
    ("table6_fixed_vs_floating", ("structure", "d1_cm"), ("K_R", "K_T"), "theory_", "linear theory"),
    ("table_length_study", ("relative_length",), ("Hr_cm", "Ht1_cm", "Ct1", "E_loss"), None, None),
    ("table_density_study", ("density_kg_m3",), ("Hr_cm", "Ht1_cm", "Ct1"), None, None),
    ("still_water_hydrostatics", ("check",), ("sph",), None, None),
    ("dam_break_front", ("time_s",), ("sph_m",), "reference_m", "Koshizuka & Oka (1996)"),
)
COLUMNS = ["table", "row", "quantity", "reference", "reference_value", "ours", "ours_paper_numerics"]


def _section(tables, keys):
    """The first of a CSV's tables that has every key column, or None."""
    return next((t for t in tables or [] if all(k in t.columns for k in keys)), None)


def _labels(frame, keys):
    """Row labels: the key columns joined; a row's own assumed decay rate left out of its label
    (it differs between numerics sets, the row does not)."""
    labels = frame[list(keys)].astype(str).agg(", ".join, axis=1)
    return [re.sub(r"decay -?[0-9.]+ %/m", "decay", lab) for lab in labels]


def _values(frame, keys, quantity):
    """{row label: value} of a quantity (its sph_ column where there is one)."""
    col = f"sph_{quantity}" if f"sph_{quantity}" in frame.columns else quantity
    if col not in frame.columns:
        return {}
    return dict(zip(_labels(frame, keys), pd.to_numeric(frame[col], errors="coerce")))


def _references(frame, keys, quantity, ref):
    """{row label: reference value} (see COMPARED)."""
    if ref is None:
        return {}
    if isinstance(ref, float):
        return dict.fromkeys(_labels(frame, keys), ref)
    col = f"{ref}{quantity}" if ref.endswith("_") else ref
    if col not in frame.columns:
        return {}
    return dict(zip(_labels(frame, keys), pd.to_numeric(frame[col], errors="coerce")))


def compare(ours_dir: Path, twin_dir: Path | None) -> tuple[pd.DataFrame, dict]:
    """(the long table, {table stem: (our source line, the twin's or None)}) of two profiles'
    tables folders; a table missing in ours is left out, one missing in the twin gives NaN."""
    from sphtank.reproduction.report import read_csv_tables

    rows, sources = [], {}
    for stem, keys, quantities, ref, whose in COMPARED:
        path = Path(ours_dir) / f"{stem}.csv"
        if not path.is_file():
            continue
        comments, tables = read_csv_tables(path)
        ours = _section(tables, keys)
        if ours is None:
            continue
        twin_path = Path(twin_dir) / f"{stem}.csv" if twin_dir is not None else None
        twin_comments, twin = ([], None)
        if twin_path is not None and twin_path.is_file():
            twin_comments, twin_tables = read_csv_tables(twin_path)
            twin = _section(twin_tables, keys)
        sources[stem] = (comments[0] if comments else "", twin_comments[0] if twin_comments else None)
        for q in quantities:
            mine = _values(ours, keys, q)
            theirs = _values(twin, keys, q) if twin is not None else {}
            refs = _references(ours, keys, q, ref)
            for label, value in mine.items():
                rows.append({"table": stem, "row": label, "quantity": q,
                             "reference": whose or "", "reference_value": refs.get(label, np.nan),
                             "ours": value, "ours_paper_numerics": theirs.get(label, np.nan)})
    return pd.DataFrame(rows, columns=COLUMNS), sources


def write(ours_dir, twin_dir, profile, twin_profile, numerics_set, csv_path, md_path) -> pd.DataFrame:
    """tables/numerics_comparison.csv and .md of a profile (see the module's docstring)."""
    twin_dir = Path(twin_dir) if twin_dir is not None and Path(twin_dir).is_dir() else None
    table, sources = compare(Path(ours_dir), twin_dir)
    head = (f"profile {profile} (numerics set {numerics_set}) beside profile {twin_profile} (the paper's "
            f"numerics){'' if twin_dir is not None else ': no tables of it here'}")
    lines = [f"# {head}"]
    for stem, (mine, theirs) in sources.items():
        lines.append(f"# {stem}: ours {mine}")
        lines.append(f"# {stem}: paper numerics {theirs if theirs else 'not run'}")
    write_text("\n".join(lines) + "\n" + table.to_csv(index=False, float_format="%.4g"), csv_path)
    md = ["# Our numbers with the default numerics, with the paper's numerics, and the paper's\n",
          f"_{head}_\n",
          "`ours`: this profile's runs; `ours_paper_numerics`: the same cases at the same resolution with "
          "the paper's numerics (profile " + f"{twin_profile}" + "; `snakemake --cores 2 --config profile="
          + f"{twin_profile}` makes them); `reference`: whose value `reference_value` is (Mei & Black's and linear theory's "
          "for the body this profile's particles represent). Each table's source lines (case, resolution, "
          "commits) are in the CSV's header.\n"]
    for stem in dict.fromkeys(table.table):
        md.append(f"## {stem}\n")
        md.append(table[table.table == stem].drop(columns="table").round(4).to_markdown(index=False) + "\n")
    if twin_dir is None:
        md.append(f"No tables of profile {twin_profile} here: its column is empty.\n")
    write_text("\n".join(md), md_path)
    return table


__all__ = ["COMPARED", "compare", "write"]
