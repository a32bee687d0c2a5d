# For users who outgrow one machine: every job becomes a SLURM job.
#   pip install snakemake-executor-plugin-slurm
#   snakemake --workflow-profile workflow/profiles/slurm --config profile=paper
# Set slurm_account / slurm_partition for your cluster (here as placeholders).
executor: slurm
jobs: 40                  # SLURM jobs in flight at once
rerun-incomplete: true
latency-wait: 60          # shared file systems are slow to show new files
default-resources:
  slurm_account: "your_account"
  slurm_partition: "your_partition"
  runtime: 120            # minutes per job (a dx = 0.01 case takes about 20 min on 2 cores)
  mem_mb: 4000
set-resources:
  run_case:
    runtime: 240
    cpus_per_task: 2
  calibrate_waves:
    runtime: 240
    cpus_per_task: 2
