# The manual (texinfo), the man page (help2man) and the errata.
AM_DISTCHECK_DVI_TARGET = html
info_TEXINFOS = doc/couette.texi
doc_couette_TEXINFOS = doc/tutorial.texi doc/scene.texi doc/simulate.texi doc/kinetic.texi \
  doc/observe.texi doc/dem.texi doc/reproduce.texi doc/stats.texi
doc_couette_TEXINFOS += doc/layout.texi
doc_couette_TEXINFOS += doc/cluster.texi
dist_doc_DATA += doc/errata.md README.md HACKING.md

if HAVE_HELP2MAN
man_MANS += doc/couette.1
CLEANFILES += doc/couette.1 doc/subcommands.h2m
# The man page holds the program's --help and, in a section of its own,
# every subcommand's --help (roff-escaped: a leading '.' or "'" and
# backslashes would otherwise be read as requests).
COUETTE_SUBCOMMANDS = simulate jr stability diffusion info export stats bench sweep merge
COUETTE_SUBCOMMANDS += ls
doc/subcommands.h2m: src/couette$(EXEEXT)
	$(AM_V_GEN)$(MKDIR_P) doc && { \
	  echo '[SUBCOMMANDS]'; \
	  for sub in $(COUETTE_SUBCOMMANDS); do \
	    echo '.SS "couette '"$$sub"'"'; echo '.nf'; \
	    src/couette$(EXEEXT) $$sub --help | $(SED) -e 's/\\/\\e/g' -e "s/^\([.']\)/\\\\\&\1/"; \
	    echo '.fi'; \
	  done; } > $@-t && mv $@-t $@
doc/couette.1: src/couette$(EXEEXT) doc/couette.h2m doc/subcommands.h2m
	$(AM_V_GEN)$(MKDIR_P) doc && $(HELP2MAN) --no-info \
	  --include=$(srcdir)/doc/couette.h2m --include=doc/subcommands.h2m \
	  --name='granular Couette flow: simulation, kinetic theory, transport' \
	  --output=$@ src/couette$(EXEEXT)
endif
EXTRA_DIST += doc/couette.h2m
