# Defaults of workflow/Snakefile; override any key with `--config KEY=VALUE`.
# Paths are relative to the directory snakemake runs in (the repository root in the README).
meshes: data/hexme                   # a folder of HexMe-style .vtk tet meshes (the small checked-in set)
# Or mesh a HexMe checkout (github.com/cgg-bern/hex-me-if-you-can: meta/*.yaml, original/) with
# gmsh (python3-gmsh; `scripts/install-deps.sh --hexme`) into OUT/meshes/ first: its folder here.
hexme: ""
gmsh_threads: 1                       # gmsh's General.NumThreads (HexMe used 8; HXT varies with it)
select: "*"                           # only the meshes whose name matches this glob, e.g. 'n0*b_*'
# Per mesh and method, a PNG of the singularity graph before and after the repair (with
# `field: aligned` and the check on), linked from summary.md.
pictures: yes
out: results                          # everything the workflow writes goes below this folder
hexable: build/hexable                # the CLI built by CMake
# Field each method starts from: `aligned` runs `hexable smooth` (feature-aligned smooth field,
# as the thesis's [RSL16] fields; thesis 7.6.1), `smooth-random` lets `hexable repair` draw a
# smooth random field with --smooth-random FIELD_SEED (not feature aligned).
field: aligned
field_seed: 1
methods: [full, thesis, llx12, jhw14]
# Check of each written result read back from its file: `auto` runs `hexable check` when the
# binary has it and otherwise takes the repair's own counts (recorded as such), `yes` requires it.
check: auto
# Further options of the check of each method's result, e.g. "--max-hexahedra 12": every node
# typed against a larger vertex-type table too (docs/meshability.md, "Tables with other bounds").
check_args: ""
# The seamless map of each repaired field (`hexable param`, thesis 7.5.1), not attempted where the
# check finds the field not locally meshable at edges; `no` leaves the jobs out. Its CPU-time
# limit per job in seconds (a job beyond it is recorded as `timeout`, counted as no valid map):
# 300 s lets the maps of meshes up to ~16k tetrahedra end with a verdict (2-200 s each on the
# shared meshes); lower it for a quick pass.
param: yes
param_seconds: 300
# Options of `hexable param`: where the map of the repaired mesh is not valid, one red refinement
# of the mesh carrying the same field and a second attempt (thesis 7.4.3 refines the final tet
# mesh before the parametrization; docs/seamless_map.md, "Refinement"), when the refined mesh has
# at most 100,000 tetrahedra (larger ones would pass param_seconds); "" for the mesh as given.
param_args: "--refine 1 --refine-max-tets 100000"
# Per job: CPU-time limit (minutes) and memory limit (MiB); a job beyond them is recorded as
# failed or timed out and the workflow goes on. CPU time, not wall time, so that which jobs time
# out does not depend on what else runs on the machine; a job's wall time may reach wall_factor
# times its limit (a safety net for a job that waits without computing).
wall_factor: 10
limits:
  field: {minutes: 20, mem_mb: 4000}
  repair: {minutes: 20, mem_mb: 4000}
  check: {minutes: 20, mem_mb: 4000}        # with --one-ring: minutes on the largest shared meshes
  mesh: {minutes: 10, mem_mb: 4000}
  gmsh: {minutes: 30, mem_mb: 8000}
  picture: {minutes: 5, mem_mb: 4000}
  param: {mem_mb: 4000}                # its time limit is param_seconds
# The `stress` target: uniform random fields (`hexable repair --random SEED`) on CGAL balls of
# these cell sizes, seeds first .. first + count - 1 (thousands on a cluster).
stress:
  cell_sizes: [0.3, 0.2]
  seed_first: 1
  seed_count: 4
  method: full
