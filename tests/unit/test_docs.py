"""The documentation: the generated scene-key reference is current, the mkdocs site builds
in strict mode, and no tracked text file names a machine path or an internal note.

- docs/scene-keys.md must equal sphtank.scenes.reference.markdown(), the table generated
  from the scene schema (regenerate: python -m sphtank.scenes.reference > docs/scene-keys.md).
- `mkdocs build --strict` must pass (every page in the nav, every link resolving); skipped
  where mkdocs is not installed.
- The tracked text files (results/ only for its Markdown) must not name paths of the
  machine the project was developed on, the notes that stayed outside the repository, or
  the development sessions that made them.
"""
from __future__ import annotations

import importlib.util
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from sphtank.scenes import reference

ROOT = Path(__file__).resolve().parents[2]

# Written so that none of them matches its own source line.
FORBIDDEN = (
    (re.compile(r"\.\./shar[e]d"), "a path outside the repository"),
    (re.compile(r"/wor[k]/"), "a machine path"),
    (re.compile(r"/chec[k]/"), "a machine path"),
    (re.compile(r"/tm[p]/"), "a machine path"),
    (re.compile(r"NOTE[S]\.md"), "a note outside the repository"),
    (re.compile(r"stack-note[s]"), "a note outside the repository"),
    (re.compile(r"\bsession[s]? \d+", re.IGNORECASE), "a development session"),
)
SKIPPED_SUFFIXES = (".nc", ".png", ".npz")


def test_scene_key_reference_is_current():
    page = ROOT / "docs" / "scene-keys.md"
    assert page.is_file(), f"docs/scene-keys.md is missing: generate it with `{reference.COMMAND}`"
    assert page.read_text() == reference.markdown(), (
        f"docs/scene-keys.md does not match the scene schema: regenerate it with `{reference.COMMAND}`")


def test_every_schema_key_has_a_row():
    keys = [row[0] for row in reference.rows()]
    assert len(keys) == len(set(keys))
    for key in ("tank.length", "numerics.dx", "wavemaker.absorption.bandwidth", "bodies[].mass",
                "moorings[].pretension", "gauges[].x"):
        assert key in keys


@pytest.mark.parametrize("description, unit", [
    ("inner length of the tank, m", "m"),
    ("g, m/s2 (acts along -y)", "m/s2"),
    ("rho0, kg/m3", "kg/m3"),
    ("s of damped settling of the fluid before t = 0", "s"),
    ("kt, N/m per m width", "N/m per m width"),
    ("moment of inertia about the centre of gravity per unit width, kg m2/m (with mass)", "kg m2/m"),
    ("smoothstep ramp length in periods (8.6)", "periods"),
    ("Courant number C_CFL (method.md 7.8)", ""),
    ("c0 = coefficient * sqrt(g * depth) (method.md 2.3)", ""),
])
def test_unit_from_description(description, unit):
    assert reference.unit(description) == unit


def test_mkdocs_builds_strict(tmp_path):
    if importlib.util.find_spec("mkdocs") is None:
        pytest.skip("mkdocs is not installed (pip install -r environment.txt installs it)")
    done = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "--quiet",
                           "--config-file", str(ROOT / "mkdocs.yml"), "--site-dir", str(tmp_path / "site")],
                          cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, f"mkdocs build --strict failed:\n{done.stdout}\n{done.stderr}"
    assert (tmp_path / "site" / "index.html").is_file()


def _tracked_text_files():
    if shutil.which("git") is None or not (ROOT / ".git").exists():
        pytest.skip("not a git checkout: no list of tracked files")
    names = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True, check=True).stdout
    own = Path(__file__).resolve()
    for name in names.decode().split("\0"):
        if not name or name.endswith(SKIPPED_SUFFIXES):
            continue
        if name.startswith("results/") and not name.endswith(".md"):
            continue
        path = ROOT / name
        if os.path.islink(path) or not path.is_file() or path.resolve() == own:
            continue
        data = path.read_bytes()
        if b"\0" in data[:8192]:
            continue  # binary
        yield name, data.decode("utf-8", errors="replace")


def test_no_machine_paths_or_internal_notes_in_tracked_files():
    hits = []
    for name, text in _tracked_text_files():
        for number, line in enumerate(text.splitlines(), start=1):
            for pattern, what in FORBIDDEN:
                found = pattern.search(line)
                if found:
                    hits.append(f"{name}:{number}: {found.group(0)!r} ({what}): {line.strip()[:120]}")
    assert not hits, ("tracked files name what the repository must not (write the fact itself, or point "
                      "to docs/):\n" + "\n".join(hits))
