"""fig03_fixed_box_pressure: the nine probe series, SPH and Mei & Black -> PNG."""


from sphtank import scenes
from sphtank.reproduction.figures.fig03_fixed_box_pressure import make
from sphtank.reproduction import rules

rules.start(snakemake)
with rules.open_dataset(snakemake.input.run) as run:
    make(run, scenes.load(snakemake.input.case), tuple(snakemake.params.window), snakemake.output[0],
         face_gauges=tuple(snakemake.params.face_gauges), face_decay=snakemake.params.face_decay)
