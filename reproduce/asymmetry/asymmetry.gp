# The simulation's bifurcation diagram: (a) the asymmetry A = <y>/(Ly/2)
# of every run averaged over the late window late0 <= t <= late1 (open
# points) against e_n, with the ensemble mean of |A| and its standard
# error in the late window (solid) and in the early one, early0 <= t <=
# early1 (dashed, a run of the paper's length); (b) A(t) sign(v_d) of
# every run of the rough series, coloured by e_n.
# Given by reproduce/asymmetry/run: outbase, outdir, couette, early0,
# early1, late0, late1, and
# lists of "E_N:SIGN:FILE" words: rough (touching wall disks), sp4 (wall
# spacing 4 with the backstop), smooth, elastic (elastic wall
# collisions); an empty list draws nothing.  Data only through
# `couette export`.
series(f) = sprintf("< %s export %s /timeseries/t /timeseries/asymmetry", couette, f)
field(tok, k) = word(system(sprintf("echo '%s' | tr ':' ' '", tok)), k)
array series_names[4] = ["rough", "sp4", "smooth", "elastic"]
array series_lists[4] = [rough, sp4, smooth, elastic]
array series_titles[4] = ["rough, d = 2", "rough, d = 4 + backstop", "smooth, d = 2", "rough, elastic walls"]
array series_pt[4] = [7, 5, 9, 13]       # means: filled
array series_open[4] = [6, 4, 8, 12]    # single runs: open
array series_lc[4] = ["#1f4e9c", "#2e8b57", "#b22222", "#8b008b"]
# Window means: $runs1..4 (late) and $eruns1..4 (early), columns e_n, A,
# sign(v_d).
do for [s = 1:4] {
  do for [w = 1:2] {
    eval sprintf("set print $%sruns%d", (w == 1 ? "" : "e"), s)
    print "# e_n A sign(v_d)"
    list = series_lists[s]
    t0 = (w == 1 ? late0 : early0); t1 = (w == 1 ? late1 : early1)
    do for [i = 1:words(list)] {
      tok = word(list, i)
      stats series(field(tok, 3)) using (($1 >= t0 && $1 <= t1) ? $2 : 1/0) nooutput
      print sprintf("%s %g %s", field(tok, 1), STATS_mean, field(tok, 2))
    }
    unset print
  }
}
# Ensemble mean of |A| and its standard error per e_n: $mean1..4 (late),
# $emean1..4 (early).
do for [s = 1:4] {
  do for [w = 1:2] {
    pre = (w == 1 ? "" : "e")
    eval sprintf("set print $%smean%d", pre, s)
    print "# e_n mean|A| error runs"
    list = series_lists[s]
    done = ""
    do for [i = 1:words(list)] {
      en = field(word(list, i), 1)
      if (strstrt(done, " " . en . " ") == 0) {
        done = done . " " . en . " "
        eval sprintf("stats $%sruns%d using ($1 == %s ? abs($2) : 1/0) nooutput", pre, s, en)
        print sprintf("%s %g %g %d", en, STATS_mean, (STATS_records > 1 ? STATS_ssd / sqrt(STATS_records - 1) : 0), STATS_records)
      }
    }
    unset print
  }
}
# The rough series' words split once (field() runs a shell).
nrough = words(rough)
array rough_file[nrough > 0 ? nrough : 1]
array rough_sign[nrough > 0 ? nrough : 1]
array rough_en[nrough > 0 ? nrough : 1]
do for [i = 1:nrough] {
  rough_file[i] = field(word(rough, i), 3)
  rough_sign[i] = real(field(word(rough, i), 2))
  rough_en[i] = real(field(word(rough, i), 1))
}
do for [term = 1:2] {
  if (term == 1) {
    set terminal pdfcairo size 9in,3.8in font "Helvetica,10"
    set output outdir . "/" . outbase . ".pdf"
  } else {
    set terminal pngcairo size 1350,570 font "Helvetica,10"
    set output outdir . "/" . outbase . ".png"
  }
  set multiplot layout 1,2
  set title sprintf("(a) A, t in [%g, %g]: runs (open), mean |A| (solid); mean |A|, t in [%g, %g] (dashed)", late0, late1, early0, early1) font ",9"
  set xlabel "e_n"
  set ylabel "A = <y>/(L_y/2)"
  set xrange [0.58:1.01]
  set yrange [-0.3:0.3]
  set key bottom left font ",8"
  set xtics 0.05
  plot for [s = 1:4] sprintf("$runs%d", s) using ($1 + 0.003 * (s - 2.5)):2 with points pt series_open[s] ps 0.6 lc rgb series_lc[s] notitle, \
       for [s = 1:4] sprintf("$mean%d", s) using 1:2:3 with yerrorlines pt series_pt[s] ps 0.8 lc rgb series_lc[s] title series_titles[s], \
       for [s = 1:4] sprintf("$emean%d", s) using 1:2:3 with yerrorlines pt series_pt[s] ps 0.6 dt 2 lc rgb series_lc[s] notitle, \
       0 with lines lc rgb "black" dt 2 notitle
  set title "(b) A(t) sign(v_d), every run of the rough series" font ",10"
  set xlabel "t"
  set ylabel "A sign(v_d)"
  set autoscale x
  set xtics autofreq
  set yrange [-0.1:0.3]
  set cbrange [0.6:1]
  set cblabel "e_n"
  set palette defined (0.6 "#08306b", 0.8 "#6baed6", 0.9 "#fd8d3c", 1 "#7f0000")
  unset key
  plot for [i = 1:nrough] series(rough_file[i]) every 20 using 1:($2 * rough_sign[i]):(rough_en[i]) with lines lw 0.6 lc palette, \
       0 with lines lc rgb "black" dt 2
  unset multiplot
  unset output
}
