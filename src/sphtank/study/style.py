"""Shared look of the study's figures and the provenance every artefact states."""
from __future__ import annotations

from ..output import git_commit


def source_line(run, what="") -> str:
    """'case fixed_box, dx = 0.02 m, commit abc1234 (dirty)' from a run.nc's attributes."""
    a = run.attrs
    commit = str(a.get("git_commit", "unknown"))[:10] + (" (dirty)" if int(a.get("git_dirty", 0)) else "")
    here, dirty = git_commit()
    line = f"case {a.get('case', '?')}, dx = {a.get('dx_m', '?')} m, run commit {commit}"
    if here[:10] != commit[:10]:
        line += f", figure commit {here[:10]}{' (dirty)' if dirty else ''}"
    return line + (f"; {what}" if what else "")


def footer(fig, text):
    fig.text(0.01, 0.005, text, fontsize=7, color="0.35", ha="left", va="bottom")
