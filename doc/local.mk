# The manual (texinfo), the man page (help2man) and the errata.
AM_DISTCHECK_DVI_TARGET = html
info_TEXINFOS = doc/couette.texi
doc_couette_TEXINFOS = doc/scene.texi doc/simulate.texi doc/kinetic.texi \
  doc/observe.texi doc/dem.texi doc/reproduce.texi
dist_doc_DATA += doc/errata.md README.md HACKING.md

if HAVE_HELP2MAN
man_MANS += doc/couette.1
CLEANFILES += doc/couette.1
doc/couette.1: src/couette$(EXEEXT) doc/couette.h2m
	$(AM_V_GEN)$(MKDIR_P) doc && $(HELP2MAN) --no-info \
	  --include=$(srcdir)/doc/couette.h2m \
	  --name='granular Couette flow: simulation, kinetic theory, transport' \
	  --output=$@ src/couette$(EXEEXT)
endif
EXTRA_DIST += doc/couette.h2m
