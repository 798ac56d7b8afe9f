# diffusion: FFT autocorrelation and MSD, and the fits that give D.
src_libcouette_a_SOURCES += \
  src/diffusion/corr.c src/diffusion/corr.h \
  src/diffusion/msd.c src/diffusion/msd.h \
  src/diffusion/fits.c src/diffusion/fits.h \
  src/diffusion/diffusion.c src/diffusion/diffusion.h
