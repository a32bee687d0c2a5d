# Shared helpers of the workflow rules.
import hashlib
from pathlib import Path

PROFILE = config["profile"]
if PROFILE not in config["profiles"]:
    raise ValueError(f"config profile = {PROFILE!r}: must be one of {', '.join(config['profiles'])}")


def solver_hash():
    """Content hash of the solver sources: an edit of the solver reruns the cases
    (Snakemake does not track modules that a script imports; see stack-notes.md)."""
    h = hashlib.sha256()
    root = Path(workflow.basedir) / "src" / "sphtank"
    for p in sorted(root.rglob("*.py")) + sorted(root.rglob("*.yaml")):
        if "study" in p.parts or "analysis" in p.parts:
            continue  # tables and figures do not change a run
        h.update(p.read_bytes())
    return h.hexdigest()[:16]


SOLVER_HASH = solver_hash()
