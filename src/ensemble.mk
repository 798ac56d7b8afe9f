# The ensemble protocol of Sec. IV (src/ensemble.h) and the merging of
# observers that ran different members (src/observe/merge.c).
src_libcouette_a_SOURCES += src/ensemble.c src/ensemble.h \
  src/observe/merge.c src/observe/merge.h
