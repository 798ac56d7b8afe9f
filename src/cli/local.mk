# The program's subcommands.
src_couette_SOURCES += src/cli/couette.c src/cli/commands.h src/cli/cli.c \
  src/cli/cmd_info.c src/cli/cmd_export.c src/cli/cmd_bench.c \
  src/cli/cmd_simulate.c src/cli/bench_edmd.c src/cli/bench_memory.c \
  src/cli/cmd_jr.c src/cli/jr_modes.h src/cli/jr_steady.c \
  src/cli/jr_continue.c src/cli/jr_local.c \
  src/cli/cmd_stability.c src/cli/stability_modes.h \
  src/cli/stability_global.c src/cli/bench_kinetic.c \
  src/cli/cmd_diffusion.c src/cli/bench.h src/cli/bench_cell.c \
  src/cli/bench_dem.c src/cli/bench_speed_error.c \
  src/cli/cmd_stats.c src/cli/stats_modes.h src/cli/stats_runs.c \
  src/cli/stats_tables.c src/cli/stats_numbers.c \
  src/cli/stats_profiles.c src/cli/stats_profiles.h
src_couette_SOURCES += src/cli/cmd_ls.c
src_couette_SOURCES += src/cli/stats_lifetime.c src/cli/stats_lifetime.h
src_couette_SOURCES += src/cli/run_control.c src/cli/run_control.h
src_couette_SOURCES += src/cli/cmd_merge.c
src_couette_SOURCES += src/cli/cmd_sweep.c
src_couette_SOURCES += src/cli/ranks.c src/cli/ranks.h
src_couette_SOURCES += src/cli/simulate_ranks.c src/cli/simulate_ranks.h
src_couette_SOURCES += src/cli/bench_ensemble.c
