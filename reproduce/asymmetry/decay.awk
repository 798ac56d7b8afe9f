# The decay of an ensemble-averaged quantity X(t) (the asymmetry A or the
# mean velocity v_d, each run's values multiplied by its sign(v_d)).
# Input: lines "RUN t X".  Variables: tskip (fit from here), bin (width
# of the time bins).  Each run is averaged over each bin; the bin's
# ensemble mean m and its standard error e come from the scatter over the
# runs (runs are independent, so e is honest whatever the correlation
# time inside a run).  Fit: ln m = c - t / tau_d by least squares over
# the bins t >= tskip with m > 3 e, weighted by (m / e)^2 (the variance of
# ln m is (e / m)^2); the rate 1/tau_d gets its error from those weights
# (and is scaled up by sqrt(chi^2 / dof) where that exceeds 1).
# Output: one line of name=value words
#   rate, rate_err  1/tau_d and its standard error (may be < 0: growth)
#   tau_d           1/rate where the rate is 2 sigma above 0, else "inf"
#   tau_lo95        lower bound on tau_d: 1/(rate + 2 rate_err)
#   first, first_err, last, last_err  m of the first fitted and the last bin
#   bins            bins fitted; and, with -v table=FILE, every bin as
#                   "t_centre m e runs" in FILE
{ r = $1; b = int($2 / bin); key = r SUBSEP b
  s[key] += $3; c[key]++; runs[r] = 1; if (b > bmax) bmax = b }
END {
  for (b = 0; b <= bmax; b++) {
    n = 0; sm = 0; ss = 0
    for (r in runs) { key = r SUBSEP b; if (c[key] > 0) { v = s[key] / c[key]; n++; sm += v; ss += v * v } }
    if (n < 2) continue
    m = sm / n; var = (ss - n * m * m) / (n - 1); if (var < 0) var = 0
    e = sqrt(var / n); tc = (b + 0.5) * bin
    if (table != "") print tc, m, e, n > table
    if (tc >= tskip && m > 3 * e && m > 0) {
      k++; X[k] = tc; Y[k] = log(m); W[k] = (e > 0 ? (m / e)^2 : 1e12); M[k] = m; E[k] = e
    }
  }
  # at least 3 bins: a decay faster than two bins is not resolved (nan)
  if (k < 3) { printf "rate=nan rate_err=nan tau_d=nan tau_lo95=nan bins=%d\n", k + 0; exit }
  for (i = 1; i <= k; i++) { sw += W[i]; sx += W[i] * X[i]; sy += W[i] * Y[i] }
  xm = sx / sw; ym = sy / sw
  for (i = 1; i <= k; i++) { sxx += W[i] * (X[i] - xm)^2; sxy += W[i] * (X[i] - xm) * (Y[i] - ym) }
  slope = sxy / sxx; err = sqrt(1 / sxx)
  for (i = 1; i <= k; i++) chi += W[i] * (Y[i] - ym - slope * (X[i] - xm))^2
  if (k > 2 && chi / (k - 2) > 1) err *= sqrt(chi / (k - 2))
  rate = -slope
  tau = rate > 2 * err ? sprintf("%.4g", 1 / rate) : "inf"
  lo = rate + 2 * err; lo = lo > 0 ? sprintf("%.4g", 1 / lo) : "inf"
  printf "rate=%.4g rate_err=%.3g tau_d=%s tau_lo95=%s first=%.4g first_err=%.3g last=%.4g last_err=%.3g bins=%d\n", \
    rate, err, tau, lo, M[1], E[1], M[k], E[k], k
}
