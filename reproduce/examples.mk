# The scenes, installed as examples in $(docdir)/examples (the manual's
# "Tutorial" says where), one folder per figure as under reproduce/:
# reproduce/DIR/NAME.ini goes to $(examplesdir)/DIR.
examplesdir = $(docdir)/examples
EXAMPLES = reproduce/scenes/paper-cell.ini reproduce/scenes/tutorial.ini \
  reproduce/asymmetry/base.ini reproduce/asymmetry/elastic-walls.ini \
  reproduce/asymmetry/smooth.ini reproduce/asymmetry/spacing4.ini \
  reproduce/dem-band/band.ini reproduce/dem-band/band-smooth.ini \
  reproduce/fig01/en070.ini reproduce/fig01/en080.ini reproduce/fig01/en090.ini \
  reproduce/fig02/vdneg.ini reproduce/fig02/vdpos.ini \
  reproduce/fig03/en090.ini reproduce/fig04/scene.ini reproduce/fig05/scene.ini \
  reproduce/fig06/scene.ini reproduce/fig07/scene.ini reproduce/fig08/scene.ini \
  reproduce/fig09/scene.ini reproduce/fig10/cell.ini reproduce/fig10/long.ini \
  reproduce/fig11/cell.ini
EXTRA_DIST += $(EXAMPLES)

install-data-local: install-examples
uninstall-local: uninstall-examples
install-examples:
	@for f in $(EXAMPLES); do \
	  d="$(DESTDIR)$(examplesdir)/`dirname "$${f#reproduce/}"`"; \
	  echo " $(INSTALL_DATA) $$f '$$d'"; \
	  $(MKDIR_P) "$$d" && $(INSTALL_DATA) "$(srcdir)/$$f" "$$d" || exit 1; \
	done
uninstall-examples:
	@for f in $(EXAMPLES); do \
	  echo " rm -f '$(DESTDIR)$(examplesdir)/$${f#reproduce/}'"; \
	  rm -f "$(DESTDIR)$(examplesdir)/$${f#reproduce/}"; \
	done
.PHONY: install-examples uninstall-examples
