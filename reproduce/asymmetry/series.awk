# What a run's asymmetry series does on its plateau, given its statistics
# from couette stats (reproduce/lib.sh asym_stats).
# Input: lines "t A" (couette export FILE /timeseries/t
# /timeseries/asymmetry), rows evenly spaced in t.
# Variables: tskip, tmax (the plateau is tskip <= t <= tmax; tmax empty:
# to the end); A, A_err (the plateau mean and its blocking error), tau_c
# (tau_int of A on the plateau, time units).
# Output, one line of name=value words:
#   tau_rise      first time the running mean of A (window +-10 rows) has
#                 covered 1 - 1/e of the way from A(0) to the plateau; nan
#                 when the plateau is not resolved (|A| < 3 A_err)
#   switches      changes of sign of the running mean of A (window 10
#                 tau_c) between the bands A > h and A < -h, h = |A|/2, on
#                 the plateau
#   h_noise       h over the noise of that running mean: a switch means a
#                 change of state only when this is well above 1
#   reversed      fraction of plateau rows with A sign(A_plateau) < 0
#   t_plateau     length of the plateau
tmax == "" || $1 <= tmax + 0 { t[n] = $1; a[n] = $2; n++ }
END {
  dt = t[1] - t[0]
  i0 = 0; while (i0 < n && t[i0] < tskip) i0++
  m = n - i0
  ma = A + 0; ea = A_err + 0; tc = tau_c + 0
  c0 = 0; for (i = i0; i < n; i++) c0 += (a[i] - ma)^2; c0 /= m
  # running mean over a window of W rows, W = 10 tau_c (at least 20
  # rows): a state is its running mean, whose noise is then about
  # sqrt(2 tau_c / (W dt)) = 0.45 of the standard deviation of A
  W = int(10 * tc / dt); if (W < 20) W = 20
  w = int(W / 2); cs[0] = 0
  for (i = 0; i < n; i++) cs[i + 1] = cs[i] + a[i]
  for (i = 0; i < n; i++) {
    lo = i - w; hi = i + w; if (lo < 0) lo = 0; if (hi > n - 1) hi = n - 1
    r[i] = (cs[hi + 1] - cs[lo]) / (hi - lo + 1)
  }
  rnoise = sqrt(c0 * 2 * tc / (W * dt))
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
  printf "tau_rise=%s switches=%d h_noise=%.3g reversed=%.4f t_plateau=%g\n", \
    rise, sw, (rnoise > 0 ? h / rnoise : 0), rev / m, t[n - 1] - t[i0]
}
