# Fig. 1: steady-state snapshots at e_n = 0.7, 0.8, 0.9 (N = 240, Lx = Ly
# = 40, U = 5), each disk drawn as a circle with a line from its centre
# along its velocity; top row at t = t1 (the paper's run length), bottom
# row at t = t2 (late: the asymmetry of e_n = 0.8 and 0.9 has decayed).
# Given by reproduce/fig01/run: outbase, outdir, couette, f070, f080,
# f090 (run files), snap1, snap2 (snapshot numbers), t1, t2, spacing.
lx = 40.0; ly = 40.0; vscale = 0.25
here = ARG0[1:strstrt(ARG0, "fig01.gp") - 1]
do for [term = 1:2] {
  if (term == 1) {
    set terminal pdfcairo size 10in,7.2in font "Helvetica,10"
    set output outdir . "/" . outbase . ".pdf"
  } else {
    set terminal pngcairo size 1500,1080 font "Helvetica,10"
    set output outdir . "/" . outbase . ".png"
  }
  set multiplot layout 2,3
  snap = snap1
  file = f070; title_text = sprintf("(a) e_n = 0.7, t = %g", t1); load here . "snapshot.gp"
  file = f080; title_text = sprintf("(b) e_n = 0.8, t = %g", t1); load here . "snapshot.gp"
  file = f090; title_text = sprintf("(c) e_n = 0.9, t = %g", t1); load here . "snapshot.gp"
  snap = snap2
  file = f070; title_text = sprintf("(d) e_n = 0.7, t = %g", t2); load here . "snapshot.gp"
  file = f080; title_text = sprintf("(e) e_n = 0.8, t = %g", t2); load here . "snapshot.gp"
  file = f090; title_text = sprintf("(f) e_n = 0.9, t = %g", t2); load here . "snapshot.gp"
  unset multiplot
  unset output
}
