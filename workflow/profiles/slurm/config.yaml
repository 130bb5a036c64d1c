# Snakemake 7.21 profile for a Slurm cluster (workflow/README.md, "On a Slurm cluster"). Jobs go
# through Snakemake's own Slurm executor: `runtime` (minutes) and `mem_mb` of each rule become
# sbatch --time and --mem. Give the account and partition on the command line:
#   --default-resources slurm_account=ACCOUNT slurm_partition=PARTITION
slurm: true
jobs: 200
keep-going: true
rerun-incomplete: true
latency-wait: 60
max-jobs-per-second: 5
printshellcmds: true
