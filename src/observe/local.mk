# observe: the observables of a run, one concept per file.
src_libcouette_a_SOURCES += \
  src/observe/observe.h src/observe/observe.c src/observe/type.h \
  src/observe/schedule.c src/observe/schedule.h \
  src/observe/blocks.c src/observe/blocks.h \
  src/observe/checkpoint.c src/observe/checkpoint.h \
  src/observe/profiles.c src/observe/profiles.h \
  src/observe/timeseries.c src/observe/timeseries.h \
  src/observe/snapshots.c \
  src/observe/pressure.c src/observe/pressure.h \
  src/observe/walls.c \
  src/observe/transport.c src/observe/transport.h \
  src/observe/stress.c src/observe/stripes.h
