"""Shared look of the study's figures and the provenance every artefact states."""
from __future__ import annotations

from sphtank.provenance import git_commit


def source_line(run, what="") -> str:
    """'case fixed_box, dx = 0.02 m, commit abc1234 (dirty)' from a run.nc's attributes."""
    a = run.attrs
    commit = str(a.get("git_commit", "unknown"))[:10] + (" (dirty)" if int(a.get("git_dirty", 0)) else "")
    here, dirty = git_commit()
    line = f"case {a.get('case', '?')}, dx = {a.get('dx_m', '?')} m, run commit {commit}"
    if here[:10] != commit[:10]:
        line += f", figure commit {here[:10]}{' (dirty)' if dirty else ''}"
    status = str(a.get("status", "completed"))
    if status != "completed":  # a run the guards stopped: its numbers end there
        line += f"; RUN STOPPED at t = {float(a.get('simulated_time_s', float('nan'))):.3f} s ({status[:160]})"
    return line + (f"; {what}" if what else "")


def footer(fig, text):
    fig.text(0.01, 0.005, text, fontsize=7, color="0.35", ha="left", va="bottom")


def save_png(fig, path, dpi=120):
    """Write a figure through a temporary name and rename it when complete."""
    import os
    from pathlib import Path

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        fig.savefig(tmp, dpi=dpi, format="png")
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()
    return path


def finish(fig, run, what, path):
    """Provenance footer (wrapped when long), layout, atomic PNG, close."""
    import textwrap

    import matplotlib.pyplot as plt

    text = textwrap.fill(source_line(run, what), 170)
    footer(fig, text)
    fig.tight_layout(rect=(0, 0.02 + 0.018 * text.count("\n"), 1, 0.97))
    save_png(fig, path)
    plt.close(fig)
