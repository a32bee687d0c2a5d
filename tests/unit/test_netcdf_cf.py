"""Every netCDF file sphtank writes carries the CF global attributes (Conventions, title,
source, references, history), without overwriting what the writer set."""
import numpy as np
import xarray as xr

from sphtank.output.netcdf import write_netcdf


def test_a_written_dataset_carries_the_cf_global_attributes(tmp_path):
    ds = xr.Dataset({"eta": ("time", np.zeros(3), {"units": "m"})}, attrs={"case": "peng2013"})
    path = write_netcdf(ds, tmp_path / "run.nc")
    with xr.open_dataset(path) as back:
        a = back.attrs
    assert a["Conventions"] == "CF-1.8"
    assert a["title"] == "sphtank run of peng2013"
    assert a["source"].startswith("sphtank ") and "Mei & Black" in a["references"]
    assert "run.nc written by sphtank" in a["history"] and len(a["history"].split("\n")) == 1


def test_a_writers_own_title_stays_and_history_grows_by_a_line_per_write(tmp_path):
    ds = xr.Dataset(attrs={"title": "my tank", "history": "2026-01-01: made by hand"})
    write_netcdf(ds, tmp_path / "a.nc")
    with xr.open_dataset(tmp_path / "a.nc") as back:
        assert back.attrs["title"] == "my tank"
        lines = back.attrs["history"].split("\n")
    assert lines[0] == "2026-01-01: made by hand" and "a.nc written by sphtank" in lines[1] and len(lines) == 2
