"""Post-processing of gauge records: harmonic fits, incident/reflected separation and energy fluxes."""
