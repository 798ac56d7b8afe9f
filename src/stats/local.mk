# stats: the statistics every verdict rests on (GSL).
src_libcouette_a_SOURCES += \
  src/stats/mean.h \
  src/stats/blocking.c src/stats/blocking.h \
  src/stats/tau.c src/stats/tau.h \
  src/stats/fit.c src/stats/fit.h \
  src/stats/hinge.c src/stats/hinge.h \
  src/stats/binomial.c src/stats/binomial.h \
  src/stats/jackknife.c src/stats/jackknife.h \
  src/stats/decay.c src/stats/decay.h \
  src/stats/welch.c src/stats/welch.h \
  src/stats/seeds.c src/stats/seeds.h \
  src/stats/compare.c src/stats/compare.h \
  src/stats/plateau.c src/stats/plateau.h \
  src/stats/onset.c src/stats/onset.h \
  src/stats/lifetime.c src/stats/lifetime.h \
  src/stats/channel.c src/stats/channel.h \
  src/stats/profile.c src/stats/profile.h
