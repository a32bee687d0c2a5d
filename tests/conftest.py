"""Shared fixtures: scenes from config/cases with overrides, and the reference data."""
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
CASES = ROOT / "config" / "cases"
REFERENCE = ROOT / "config" / "reference"


@pytest.fixture
def load_case():
    from sphtank import config

    def _load(name, **overrides):
        return config.load(CASES / f"{name}.yaml", overrides or None)

    return _load
