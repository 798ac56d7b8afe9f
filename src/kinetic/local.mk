# kinetic: the JR steady state, the hydrodynamic right-hand side, the local
# stability matrix and its eigenvalues.
src_libcouette_a_SOURCES += src/kinetic/jr.c src/kinetic/jr.h \
  src/kinetic/hydro.c src/kinetic/hydro.h \
  src/kinetic/constitutive.c src/kinetic/constitutive.h \
  src/kinetic/rough.c src/kinetic/rough.h \
  src/kinetic/cheb.c src/kinetic/cheb.h \
  src/kinetic/wall.c src/kinetic/wall.h src/kinetic/wall_contact.h \
  src/kinetic/steady.c src/kinetic/steady.h \
  src/kinetic/global.c src/kinetic/global.h \
  src/kinetic/global_scan.c src/kinetic/global_scan.h \
  src/kinetic/branch.c src/kinetic/branch.h \
  src/kinetic/stability.c src/kinetic/stability.h \
  src/kinetic/eigen.c src/kinetic/eigen.h \
  src/kinetic/scan.c src/kinetic/scan.h \
  src/kinetic/input.c src/kinetic/input.h
