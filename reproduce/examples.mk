# The scenes, installed as examples in $(docdir)/examples (the manual's
# "Tutorial" says where), one folder per figure as under reproduce/.
examplesdir = $(docdir)/examples
examples_scenesdir = $(examplesdir)/scenes
dist_examples_scenes_DATA = reproduce/scenes/paper-cell.ini reproduce/scenes/tutorial.ini
examples_asymmetrydir = $(examplesdir)/asymmetry
examples_asymmetry_DATA = reproduce/asymmetry/base.ini \
  reproduce/asymmetry/elastic-walls.ini reproduce/asymmetry/smooth.ini \
  reproduce/asymmetry/spacing4.ini
examples_dembanddir = $(examplesdir)/dem-band
examples_demband_DATA = reproduce/dem-band/band.ini reproduce/dem-band/band-smooth.ini
examples_fig01dir = $(examplesdir)/fig01
examples_fig01_DATA = reproduce/fig01/en070.ini reproduce/fig01/en080.ini \
  reproduce/fig01/en090.ini
examples_fig02dir = $(examplesdir)/fig02
examples_fig02_DATA = reproduce/fig02/vdneg.ini reproduce/fig02/vdpos.ini
examples_fig03dir = $(examplesdir)/fig03
examples_fig03_DATA = reproduce/fig03/en090.ini
examples_fig04dir = $(examplesdir)/fig04
examples_fig04_DATA = reproduce/fig04/scene.ini
examples_fig05dir = $(examplesdir)/fig05
examples_fig05_DATA = reproduce/fig05/scene.ini
examples_fig06dir = $(examplesdir)/fig06
examples_fig06_DATA = reproduce/fig06/scene.ini
examples_fig07dir = $(examplesdir)/fig07
examples_fig07_DATA = reproduce/fig07/scene.ini
examples_fig08dir = $(examplesdir)/fig08
examples_fig08_DATA = reproduce/fig08/scene.ini
examples_fig09dir = $(examplesdir)/fig09
examples_fig09_DATA = reproduce/fig09/scene.ini
examples_fig10dir = $(examplesdir)/fig10
examples_fig10_DATA = reproduce/fig10/cell.ini reproduce/fig10/long.ini
examples_fig11dir = $(examplesdir)/fig11
examples_fig11_DATA = reproduce/fig11/cell.ini
