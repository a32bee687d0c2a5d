"""table_sundsdal: validation case 3, SPH against the laboratory -> CSV, Markdown and the RAO figure."""
import contextlib

from sphtank import scenes
from sphtank.analysis.sundsdal import section_of
from sphtank.reproduction import rules
from sphtank.reproduction.table_sundsdal import figure, write

rules.start(snakemake)
with contextlib.ExitStack() as stack:
    bodies = [stack.enter_context(rules.open_dataset(p)) for p in snakemake.input.body]
    empties = [stack.enter_context(rules.open_dataset(p)) for p in snakemake.input.empty]
    pairs = list(zip(snakemake.params.runs, bodies, empties))
    scene = scenes.load(snakemake.input.case)  # the first body run's: depth, section and rig
    section = section_of(scene)
    t = write(pairs, snakemake.params.reference_dir, scene.water.depth, section, snakemake.output.csv,
              snakemake.output.md)
    figure(t, scene.water.depth, section, snakemake.output.figure, bodies[0])
