# dem: the time-step soft-sphere engine.
src_libcouette_a_SOURCES += src/dem/dem.h src/dem/state.h \
  src/dem/law.c src/dem/law.h src/dem/cells.c src/dem/contacts.c \
  src/dem/forces.c src/dem/integrate.c src/dem/dem.c src/dem/engine.c
