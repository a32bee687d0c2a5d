"""The paper's tables as printed (package data: reproduction/paper/*.csv, each from the
paper's text): Table 1 (the pressure probes of case 1), 2 (RMSE of case 2), 3 (the bodies),
4 (floating immersion), 5 (energy flux), 6 (fixed against floating)."""
from __future__ import annotations

from importlib import resources

import pandas as pd

NAMES = ("table1_pressure_probes", "table2_rmse_validation", "table3_bodies", "table4_floating_immersion",
         "table5_energy_flux", "table6_fixed_vs_floating")


def path(name: str):
    """The package file of a paper table (a Traversable; str() gives its path)."""
    if name not in NAMES:
        raise ValueError(f"paper table {name!r}: must be one of {', '.join(NAMES)}")
    return resources.files("sphtank.reproduction").joinpath("paper", f"{name}.csv")


def read(name: str) -> pd.DataFrame:
    """A paper table as a DataFrame ('#' lines are comments)."""
    with resources.as_file(path(name)) as p:
        return pd.read_csv(p, comment="#")
