"""table_fixed_box_pressure: case 1 probes and K_R, K_T against Mei & Black -> CSV + Markdown."""


from sphtank import scenes
from sphtank.reproduction.tables import fixed_box_pressure
from sphtank.reproduction import rules

rules.start(snakemake)
with rules.open_dataset(snakemake.input.run) as run:
    fixed_box_pressure(run, scenes.load(snakemake.input.case), tuple(snakemake.params.window),
                       snakemake.output.csv, snakemake.output.md,
                       face_gauges=tuple(snakemake.params.face_gauges), face_decay=snakemake.params.face_decay)
