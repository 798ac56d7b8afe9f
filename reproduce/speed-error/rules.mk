# reproduce targets of the soft-sphere engine (issue 7), for
# reproduce/local.mk to include:
#   reproduce-speed-error  its cost against its profile error
#   reproduce-dem-band     the dense band with soft spheres beside hard disks
REPRODUCE_FIGS += reproduce-speed-error reproduce-dem-band
reproduce-speed-error: all
	$(REPRODUCE_ENV) $(SHELL) $(srcdir)/reproduce/speed-error/run
reproduce-dem-band: all
	$(REPRODUCE_ENV) $(SHELL) $(srcdir)/reproduce/dem-band/run
EXTRA_DIST += reproduce/speed-error/run reproduce/speed-error/speed-error.gp \
  reproduce/speed-error/measured.dat \
  reproduce/speed-error/rules.mk reproduce/dem-band/run reproduce/dem-band/band.ini \
  reproduce/dem-band/band-smooth.ini
