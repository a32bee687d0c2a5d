"""run_case: run one validated scene -> run.nc (+ fields.nc when it asks for snapshots).
SIGTERM (a scheduler, or this job's Snakemake dying) stops it cleanly: partial outputs, a
checkpoint, and the next run of the rule resumes from it."""
import logging
import sys
from pathlib import Path

from sphtank import scenes
from sphtank.reproduction import rules
from sphtank.simulation import InstabilityError, Interrupted, from_scene

rules.start(snakemake, threads=True)
scene = scenes.load(snakemake.input.case)
out = Path(snakemake.output.run).parent
try:
    from_scene(scene, out, checkpoints=True).run(progress=True, signals=True)  # resumes an interrupted run
except InstabilityError as exc:
    # run.nc holds everything up to the stop, with status "failed: <what blew up>"; the
    # analysis and the tables report the case as stopped instead of the study failing
    logging.error(f"{scene.name} stopped: {exc}")
except Interrupted as exc:
    logging.error(f"{scene.name} interrupted: {exc}")
    sys.exit(143)
