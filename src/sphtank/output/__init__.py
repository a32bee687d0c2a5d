"""What a run writes: netCDF datasets written atomically (and partial until the run ends),
text tables, and their provenance lines."""
