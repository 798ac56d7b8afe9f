# Two-line ("hinge") fit of D(e_n): D = a + s max(0, e_c - e_n), the
# plateau a above e_c and a straight rise of slope s below it, weighted
# by 1/err^2.  Input lines: e_n D D_err.  For each e_c on a grid of 0.001
# over the range of the data the model is linear in (a, s); e_c is the
# grid point of least chi^2 and its error the half-width of the region
# chi^2 <= chi^2_min + 1 (chi^2 scaled by chi^2_min/dof when that exceeds
# 1, i.e. the scatter says the errors are too small).  Prints one line of
# name=value words: e_c, e_c_err, e_c_lo, e_c_hi, slope, slope_err (at
# e_c), plateau, plateau_err, chi2, dof, points.  slope > 0 means D
# grows as e_n falls below e_c (the paper's transition).
# With -v side=above the mirror model D = a - s max(0, e_n - e_c) is
# fitted instead: a plateau below e_c and a fall (s > 0) above it.
{ e[n] = $1; d[n] = $2; w[n] = ($3 > 0) ? 1 / ($3 * $3) : 0; n++ }
function arg(ec, ee) {
  if (side == "above") return (ee > ec) ? -(ee - ec) : 0
  return (ec > ee) ? ec - ee : 0
}
function fit(ec,   i, x, S, Sx, Sxx, Sy, Sxy, det, chi) {
  S = Sx = Sxx = Sy = Sxy = 0
  for (i = 0; i < n; i++) {
    x = arg(ec, e[i])
    S += w[i]; Sx += w[i] * x; Sxx += w[i] * x * x
    Sy += w[i] * d[i]; Sxy += w[i] * x * d[i]
  }
  det = S * Sxx - Sx * Sx
  if (det <= 0) return -1
  fa = (Sxx * Sy - Sx * Sxy) / det; fs = (S * Sxy - Sx * Sy) / det
  fa_err = sqrt(Sxx / det); fs_err = sqrt(S / det)
  chi = 0
  for (i = 0; i < n; i++) {
    x = arg(ec, e[i])
    chi += w[i] * (d[i] - fa - fs * x) ^ 2
  }
  return chi
}
END {
  lo = 1e9; hi = -1e9
  for (i = 0; i < n; i++) { if (e[i] < lo) lo = e[i]; if (e[i] > hi) hi = e[i] }
  best = -1; bestchi = 1e300; m = 0
  # at least two points below e_c define the rise and at least two above
  # it the plateau
  for (k = 0; lo + 0.001 * k <= hi + 1e-12; k++) {
    ec = lo + 0.001 * k; c = fit(ec)
    if (c < 0) continue
    below = above = 0
    for (i = 0; i < n; i++) { if (e[i] < ec) below++; if (e[i] > ec) above++ }
    if (below < 2 || above < 2) continue
    g[m] = ec; chi[m] = c; m++
    if (c < bestchi) { bestchi = c; best = ec }
  }
  if (best < 0) { print "e_c=nan e_c_err=nan slope=nan slope_err=nan points=" n; exit }
  dof = n - 3; scale = (dof > 0 && bestchi / dof > 1) ? bestchi / dof : 1
  elo = best; ehi = best
  for (j = 0; j < m; j++)
    if (chi[j] <= bestchi + scale) { if (g[j] < elo) elo = g[j]; if (g[j] > ehi) ehi = g[j] }
  fit(best)
  printf "e_c=%.4f e_c_err=%.4f e_c_lo=%.4f e_c_hi=%.4f slope=%.6g slope_err=%.6g plateau=%.6g plateau_err=%.6g chi2=%.4g dof=%d points=%d\n", \
    best, (ehi - elo) / 2, elo, ehi, fs, fs_err * sqrt(scale), fa, fa_err * sqrt(scale), bestchi, dof, n
}
