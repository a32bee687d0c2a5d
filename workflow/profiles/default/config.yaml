# Used by every `snakemake` run from the repository root: Snakemake loads profiles/default
# (the top-level `profiles` is a link to workflow/profiles).
cores: 2
rerun-incomplete: true   # a job killed mid-way runs again; an interrupted run_case resumes from its checkpoint
