# HDF5 output and input helpers.
src_libcouette_a_SOURCES += src/io/h5.c src/io/h5.h \
  src/io/h5group.c src/io/h5group.h
