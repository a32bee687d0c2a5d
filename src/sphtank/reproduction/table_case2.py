"""Validation case 2 (Peng et al. 2013, moored submerged box): the paper's Table 2 (RMSE
of SPH against the experiment) beside ours, as CSV and Markdown, each stating where its
numbers came from."""
from __future__ import annotations

from sphtank.analysis.case2 import NO_REFERENCE, rmse_table
from sphtank.reproduction import paper_tables
from sphtank.output.netcdf import provenance_comment, provenance_details, write_text
from sphtank.reproduction.style import source_line


def write(run, scene, reference, window, csv_path, md_path):
    """Write the Table 2 form for this run (analysis.case2.rmse_table) to csv_path and
    md_path; returns (table, sph).  reference: an analysis.case2.Reference or None."""
    table, sph = rmse_table(run, scene, reference, window, paper_tables.read("table2_rmse_validation"))
    w = table.attrs["window"]
    src = source_line(run, f"window {w[0]:g}-{w[1]:g} s; H = {table.attrs['wave_height_m']:g} m, "
                      f"T = {table.attrs['period_s']:g} s; {table.attrs['reference']}")
    csv = f"# {src}\n" + provenance_comment(run.attrs) + \
        table.to_csv(index=False, float_format="%.4g", na_rep="NaN") + "\n" + \
        sph.to_csv(index=False, float_format="%.5g", na_rep="NaN")
    write_text(csv, csv_path)
    if reference is None:
        status = ("The experimental time series of Peng et al. (2013) are not public and "
                  "`config/reference/peng2013/series.csv` is absent, so the RMSE of this run "
                  f"cannot be computed: the sph_rmse column is NaN ({NO_REFERENCE}).")
    else:
        status = (f"RMSE over the experiment's samples in the window, SPH linearly interpolated "
                  f"onto their times ({reference.describe()}).")
    md = (f"# Validation case 2: moored submerged box (Peng et al. 2013), RMSE against the experiment\n\n"
          f"_{src}_\n\n"
          "paper_rmse is Table 2 as printed. Elevations, sway and heave are RMSE / H (m/m, H the "
          "target wave height), roll in rad, tensions in N per metre width. " + status + "\n\n"
          + table.to_markdown(index=False, floatfmt=".4g") + "\n\n"
          "What SPH gives over the window without the experiment: mean, range, first and second "
          "harmonic amplitude (least squares over whole periods) in the series' unit, "
          "height_1_over_H = 2 amplitude_1 / H, and for the lines the pretension, the mean less "
          "the pretension and the fraction of samples with a slack line; wave_fraction is the share "
          "of the series' variance at the wave's first three harmonics (in the lines the rest is "
          "mostly broadband noise above 4 Hz of the body's particle load, which kt = 1e6 N/m "
          "turns into hundreds of N/m: read the tension by its mean and amplitude_1).\n\n"
          + sph.to_markdown(index=False, floatfmt=".4g") + "\n")
    md += provenance_details(provenance_comment(run.attrs, prefix="").splitlines(), code=True)
    write_text(md, md_path)
    return table, sph


__all__ = ["write"]
