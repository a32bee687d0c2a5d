"""Shared fixtures: scenes from config/cases with overrides, and the reference data."""
import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
CASES = ROOT / "config" / "cases"
REFERENCE = ROOT / "config" / "reference"


def default_numerics():
    """The workflow's default numerics set (config/config.yaml numerics_sets.default)."""
    import yaml

    return yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["numerics_sets"]["default"]


def csv_blocks(path):
    """The tables of a CSV file written by sphtank.reproduction: blocks separated by blank lines,
    '#' lines dropped."""
    import io

    import pandas as pd

    text = "\n".join(line for line in Path(path).read_text().splitlines() if not line.startswith("#"))
    return [pd.read_csv(io.StringIO(b)) for b in text.split("\n\n") if b.strip()]


def assert_figure(path, min_ink=0.02, min_colours=4):
    """A PNG that holds a drawing: it decodes, at least min_ink of its pixels differ from
    the background (white) and it uses at least min_colours colours (axes, text and curves,
    not an empty canvas or a single block)."""
    import matplotlib.image as mpimg
    import numpy as np

    img = mpimg.imread(str(path))[..., :3]
    assert img.ndim == 3 and min(img.shape[:2]) >= 200, f"{path}: {img.shape}"
    ink = np.mean(np.any(img < 0.95, axis=-1))
    colours = len(np.unique((img * 15).round().reshape(-1, 3), axis=0))
    assert ink >= min_ink, f"{path}: only {100 * ink:.2f} % of the pixels are drawn"
    assert colours >= min_colours, f"{path}: {colours} colours"


@pytest.fixture
def load_case():
    from sphtank import scenes

    def _load(name, **overrides):
        return scenes.load(CASES / f"{name}.yaml", overrides or None)

    return _load


# Tests marked slow check a Done-when criterion at a cost the 15-minute CI budget cannot
# carry; they are skipped unless pytest is given --slow (docs/testing.md).
def pytest_addoption(parser):
    parser.addoption("--slow", action="store_true", default=False,
                     help="also run the tests marked slow (minutes each)")


def pytest_configure(config):
    config.addinivalue_line("markers", "slow: a costly check, run with --slow")
    # Under pytest-xdist (the README's `-n 2`) each worker is one process on one of the two
    # cores: its kernels run on one numba thread, so that two workers never put more busy
    # threads on the cores than there are (the OpenMP layer spins, and oversubscribed runs
    # crawl).  The runs the tests start in subprocesses (the smoke workflow, whose profile
    # has run_threads 1; the checkpoint runs) ask for one thread themselves.  Do not set
    # NUMBA_NUM_THREADS here: numba rereads it at each compile and refuses a change once
    # its threads are up; the thread-count test still sets two for its own runs.
    if os.environ.get("PYTEST_XDIST_WORKER"):
        import numba

        numba.set_num_threads(1)


# files whose tests take the longest, measured (the smoke workflow's set-up alone is about
# 370 s): collected first, so that with -n 2 --dist loadfile one worker starts on them
# while the other takes the rest, instead of one of them finishing alone on the workflow
FIRST = ("tests/workflow/test_workflow.py", "tests/physics/test_wave_tank.py", "tests/physics/test_still_water.py")


def pytest_collection_modifyitems(config, items):
    rank = {name: k for k, name in enumerate(FIRST)}
    items.sort(key=lambda item: rank.get(item.nodeid.split("::")[0], len(FIRST)))  # stable: the rest keep their order
    if config.getoption("--slow"):
        return
    skip = pytest.mark.skip(reason="slow: run with --slow")
    for item in items:
        if "slow" in item.keywords:
            item.add_marker(skip)
