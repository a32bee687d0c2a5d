# Used by every `snakemake` run in this directory (Snakemake picks up workflow/profiles/default).
cores: 2
rerun-incomplete: true   # an interrupted run_case restarts and resumes from its checkpoint
