"""write_case: a base scene with the profile's overrides, validated, as one YAML file."""
import logging

from sphtank import config
from sphtank.output import write_text

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)
scene = config.load(snakemake.input.base, snakemake.params.overrides)
write_text(scene.to_yaml(), snakemake.output[0])
logging.info(f"{scene.name}: {scene.hash()}")
