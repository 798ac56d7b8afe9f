# HDF5 output and input helpers.
src_libcouette_a_SOURCES += src/io/h5.c src/io/h5.h src/io/file.h \
  src/io/state.c src/io/state.h src/io/read.c src/io/read.h \
  src/io/h5group.c src/io/h5group.h \
  src/io/layout.c src/io/layout.h src/io/layout_tables.c \
  src/io/stream.c src/io/stream.h
