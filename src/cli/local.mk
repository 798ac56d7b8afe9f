# The program's subcommands.
src_couette_SOURCES += src/cli/couette.c src/cli/commands.h src/cli/cli.c \
  src/cli/cmd_info.c src/cli/cmd_export.c src/cli/cmd_bench.c \
  src/cli/cmd_simulate.c src/cli/bench_edmd.c src/cli/bench_memory.c \
  src/cli/cmd_jr.c src/cli/cmd_stability.c src/cli/bench_kinetic.c \
  src/cli/cmd_diffusion.c src/cli/bench_dem.c \
  src/cli/cmd_stats.c
