# reproduce targets of the soft-sphere engine (issue 7), for
# reproduce/local.mk to include:
#   reproduce-speed-error  its cost against its profile error
#   reproduce-dem-band     the dense band with soft spheres beside hard disks
REPRODUCE_RUNS += speed-error dem-band
EXTRA_DIST += reproduce/speed-error/run reproduce/speed-error/speed-error.gp \
  reproduce/speed-error/measured.dat \
  reproduce/speed-error/rules.mk reproduce/dem-band/run reproduce/dem-band/band.ini \
  reproduce/dem-band/band-smooth.ini
