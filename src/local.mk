# The internal library and the program.  Each module adds its sources to
# src_libcouette_a_SOURCES from its own fragment.
noinst_LIBRARIES += src/libcouette.a
src_libcouette_a_SOURCES = src/status.c src/status.h src/clock.h src/field.c src/field.h \
  src/frame.h src/tally.c src/tally.h src/transfer.h

include src/io/local.mk
src_libcouette_a_SOURCES += src/scene.c src/scene.h \
  src/scene_override.c src/scene_override.h src/ini_text.c src/ini_text.h \
  src/init.c src/init.h src/init_lattice.c src/init_lattice.h src/engine.c src/engine.h \
  src/measure.c src/measure.h src/memstore.c src/memstore.h \
  src/pool.c src/pool.h src/seeds.c src/seeds.h \
  src/ensemble.c src/ensemble.h src/simulate.c src/simulate.h
src_libcouette_a_SOURCES += src/cpus.c src/cpus.h src/progress.c src/progress.h \
  src/sweep.c src/sweep.h src/run_list.c src/run_list.h
include src/edmd/local.mk
include src/dem/local.mk
include src/observe/local.mk
include src/kinetic/local.mk
include src/diffusion/local.mk
include src/stats/local.mk

bin_PROGRAMS += src/couette
src_couette_SOURCES =
include src/cli/local.mk
src_couette_LDADD = src/libcouette.a $(COUETTE_LIBS)
