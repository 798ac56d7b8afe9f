# Fig. 1: steady-state snapshots at e_n = 0.7, 0.8, 0.9 (N = 240, Lx = Ly
# = 40, U = 5), each disk drawn as a circle with a line from its centre
# along its velocity.  Given by reproduce/fig01/run: outbase, outdir,
# couette, f070, f080, f090 (run files), snap (snapshot group), spacing.
lx = 40.0; ly = 40.0; vscale = 0.25
here = ARG0[1:strstrt(ARG0, "fig01.gp") - 1]
do for [term = 1:2] {
  if (term == 1) {
    set terminal pdfcairo size 10in,3.8in font "Helvetica,10"
    set output outdir . "/" . outbase . ".pdf"
  } else {
    set terminal pngcairo size 1500,570 font "Helvetica,10"
    set output outdir . "/" . outbase . ".png"
  }
  set multiplot layout 1,3
  file = f070; title_text = "(a) e_n = 0.7"; load here . "snapshot.gp"
  file = f080; title_text = "(b) e_n = 0.8"; load here . "snapshot.gp"
  file = f090; title_text = "(c) e_n = 0.9"; load here . "snapshot.gp"
  unset multiplot
  unset output
}
