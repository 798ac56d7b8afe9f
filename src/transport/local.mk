# transport: FFT autocorrelation and MSD, and the fits that give D.
src_libcouette_a_SOURCES += \
  src/transport/corr.c src/transport/corr.h \
  src/transport/msd.c src/transport/msd.h \
  src/transport/fits.c src/transport/fits.h \
  src/transport/diffusion.c src/transport/diffusion.h
