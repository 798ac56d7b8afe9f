# Statistics of one run's asymmetry time series, for the simulation checks.
# Input: lines "t A dn" (couette export FILE /timeseries/t
# /timeseries/asymmetry /timeseries/dn), rows evenly spaced in t.
# Variables: tskip, tmax (the plateau is tskip <= t <= tmax; tmax empty:
# to the end).
# Output, one line of name=value words:
#   A, A_err      plateau mean of A and its standard error from NB
#                 contiguous blocks (independent when a block is much
#                 longer than tau_c, which the script prints to check)
#   dn, dn_err    the same for the half-number difference N(y>0) - N(y<0)
#   tau_c         integrated autocorrelation time of A on the plateau
#                 (sum of the normalised autocorrelation up to its first
#                 zero), in time units; tau_c_cut = 1: a lower bound
#   tau_rise      first time the running mean of A (window +-10 rows) has
#                 covered 1 - 1/e of the way from A(0) to the plateau; nan
#                 when the plateau is not resolved (|A| < 3 A_err)
#   slope, slope_err  least-squares slope of the block means against time
#                 (a decaying asymmetry has slope * sign(A) < 0)
#   switches      changes of sign of the running mean of A (window 10
#                 tau_c) between the bands A > h and A < -h, h = |A|/2, on
#                 the plateau
#   h_noise       h over the noise of that running mean: a switch means a
#                 change of state only when this is well above 1
#   reversed      fraction of plateau rows with A sign(A_plateau) < 0
#   t_plateau     length of the plateau
BEGIN { NB = 20 }
tmax == "" || $1 <= tmax + 0 { t[n] = $1; a[n] = $2; d[n] = $3; n++ }
END {
  if (n < 2) { print "A=nan A_err=nan"; exit 0 }
  # a run that stopped early (inelastic collapse) does not cover a window
  # that ends after its last row: no window mean from it
  if (tmax != "" && t[n - 1] < tmax - 1) { print "A=nan A_err=nan note=window_not_reached"; exit 0 }
  dt = t[1] - t[0]
  i0 = 0; while (i0 < n && t[i0] < tskip) i0++
  m = n - i0
  if (m < 2 * NB) { printf "A=nan A_err=nan note=plateau_too_short\n"; exit 0 }
  # plateau means and block errors
  for (b = 0; b < NB; b++) { sa[b] = sd[b] = st[b] = c[b] = 0 }
  for (i = i0; i < n; i++) {
    b = int((i - i0) * NB / m); sa[b] += a[i]; sd[b] += d[i]; st[b] += t[i]; c[b]++
    ma += a[i]; md += d[i]
  }
  ma /= m; md /= m
  for (b = 0; b < NB; b++) { sa[b] /= c[b]; sd[b] /= c[b]; st[b] /= c[b] }
  va = vd = 0
  for (b = 0; b < NB; b++) { va += (sa[b] - ma)^2; vd += (sd[b] - md)^2 }
  ea = sqrt(va / (NB - 1) / NB); ed = sqrt(vd / (NB - 1) / NB)
  # slope of the block means
  tm = 0; for (b = 0; b < NB; b++) tm += st[b]; tm /= NB
  sxx = sxy = 0
  for (b = 0; b < NB; b++) { sxx += (st[b] - tm)^2; sxy += (st[b] - tm) * (sa[b] - ma) }
  slope = sxy / sxx; rss = 0
  for (b = 0; b < NB; b++) rss += (sa[b] - ma - slope * (st[b] - tm))^2
  slope_err = sqrt(rss / (NB - 2) / sxx)
  # integrated autocorrelation time on the plateau
  # (from the last 10000 rows at most, lags up to 500 rows: the cost stays
  # bounded in long runs; a sum cut at 500 lags gives a lower bound, and
  # tau_c_cut = 1 says so)
  c0 = 0; for (i = i0; i < n; i++) c0 += (a[i] - ma)^2; c0 /= m
  tau = 0.5
  j0 = n - 10000; if (j0 < i0) j0 = i0
  kmax = int((n - j0) / 4); if (kmax > 500) kmax = 500; cut = 1
  for (k = 1; k < kmax; k++) {
    ck = 0; for (i = j0; i + k < n; i++) ck += (a[i] - ma) * (a[i + k] - ma)
    ck /= (n - j0 - k)
    if (c0 <= 0 || ck <= 0) { cut = 0; break }
    tau += ck / c0
  }
  tau_c = tau * dt
  # running mean over a window of W rows, W = 10 tau_c (at least 20
  # rows): a state is its running mean, whose noise is then about
  # sqrt(2 tau_c / (W dt)) = 0.45 of the standard deviation of A
  W = int(10 * tau_c / dt); if (W < 20) W = 20
  w = int(W / 2); cs[0] = 0
  for (i = 0; i < n; i++) cs[i + 1] = cs[i] + a[i]
  for (i = 0; i < n; i++) {
    lo = i - w; hi = i + w; if (lo < 0) lo = 0; if (hi > n - 1) hi = n - 1
    r[i] = (cs[hi + 1] - cs[lo]) / (hi - lo + 1)
  }
  rnoise = sqrt(c0 * 2 * tau_c / (W * dt))
  # the rise time from a short running mean (+-10 rows): its resolution
  for (i = 0; i < n; i++) {
    lo = i - 10; hi = i + 10; if (lo < 0) lo = 0; if (hi > n - 1) hi = n - 1
    q[i] = (cs[hi + 1] - cs[lo]) / (hi - lo + 1)
  }
  sg = ma >= 0 ? 1 : -1
  rise = "nan"
  if (ma * sg > 3 * ea) {
    target = q[0] + (1 - exp(-1)) * (ma - q[0])
    for (i = 0; i < n; i++) if ((q[i] - target) * sg >= 0) { rise = t[i] - t[0]; break }
  }
  h = ma * sg / 2; state = 0; sw = 0; rev = 0
  for (i = i0; i < n; i++) {
    if (a[i] * sg < 0) rev++
    if (r[i] > h) st2 = 1; else if (r[i] < -h) st2 = -1; else st2 = state
    if (state != 0 && st2 != state) sw++
    state = st2
  }
  printf "A=%.6g A_err=%.3g dn=%.5g dn_err=%.3g tau_c=%.4g tau_rise=%s slope=%.4g slope_err=%.3g tau_c_cut=%d switches=%d h_noise=%.3g reversed=%.4f t_plateau=%g\n", \
    ma, ea, md, ed, tau_c, rise, slope, slope_err, cut, sw, (rnoise > 0 ? h / rnoise : 0), rev / m, t[n - 1] - t[i0]
}
