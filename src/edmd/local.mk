# edmd: the event-driven engine for hard disks and its row of the engine
# types.
src_libcouette_a_SOURCES += \
  src/edmd/hot.c src/edmd/hot.h \
  src/edmd/state.c src/edmd/state.h \
  src/edmd/cells.c src/edmd/cells.h \
  src/edmd/queue.c src/edmd/queue.h \
  src/edmd/predict.h \
  src/edmd/collide.c src/edmd/collide.h \
  src/edmd/walls.c src/edmd/walls.h \
  src/edmd/edmd.c src/edmd/edmd.h \
  src/edmd/engine.c
