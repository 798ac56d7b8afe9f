# Ensemble statistics of the asymmetry over seeds, for the simulation
# checks.  Input: one line per run, "SIGN key=value..." with SIGN =
# sign(v_d) (+1 or -1) and the keys of series.awk.  Output: one line of
# name=value words:
#   runs          runs read
#   absA, absA_err  mean of |A| over the runs and its standard error from
#                 their scatter (the size of the asymmetry whichever wall)
#   alA, alA_err  mean of A sign(v_d) and its standard error
#   decided       runs whose plateau is resolved, |A| > 3 A_err (a block
#                 error from 20 blocks: a symmetric run passes this by
#                 chance with probability ~0.8 %, Student t with 19 dof)
#   follow, follow_err  fraction of the decided runs whose dense side
#                 (sign A) is sign(v_d): the paper's wall rule; binomial
#                 standard error sqrt(f (1 - f) / decided)
#   follow_lo95   one-sided 95 % lower bound on that fraction (exact
#                 binomial, Clopper-Pearson; 0.05^(1/n) when all follow)
#   chi2, chi2_ref, chi2_sd  mean over runs of (A / A_err)^2, and its
#                 expectation and standard error for a symmetric flow
#                 (A = 0): (A / A_err)^2 is then Student t^2 with NB - 1 =
#                 19 dof, mean 19/17 and standard deviation 1.73
#   tau_rise, tau_rise_err  mean rise time over the resolved runs
#   tau_c         mean integrated autocorrelation time of A
#   slope, slope_err  mean of slope sign(A) over the runs (negative: A
#                 decays towards 0) and its standard error
#   resolved      decided runs whose two states are told apart by the
#                 running mean of A (h_noise > 3: a false switch needs a
#                 3 sigma excursion of a mean over 10 tau_c)
#   switches, t_obs  switches seen in the resolved runs, and the plateau
#                 time they were looked for in
#   reversed      mean fraction of plateau time spent on the other side
#   dn, dn_err    mean of dn sign(A) (the particle-number difference
#                 between the dense and the dilute half)
function get(k,   i, p) { for (i = 2; i <= NF; i++) { split($i, p, "="); if (p[1] == k) return p[2] } return "nan" }
{
  sg = $1 + 0; A = get("A") + 0; E = get("A_err") + 0
  if (get("A") == "nan") next
  n++; s = A >= 0 ? 1 : -1
  sa += (A < 0 ? -A : A); saa += A * A
  al = A * sg; sal += al; sal2 += al * al
  if (E > 0) { q = (A / E)^2; chi += q }
  if ((A < 0 ? -A : A) > 3 * E) { dec++; if (s == sg) fol++ }
  r = get("tau_rise"); if (r != "nan") { nr++; sr += r; srr += r * r }
  tc += get("tau_c")
  sl = get("slope") * s; ssl += sl; ssl2 += sl * sl
  if ((A < 0 ? -A : A) > 3 * E && get("h_noise") > 3) { res++; sw += get("switches"); tob += get("t_plateau") }
  rev += get("reversed")
  d = get("dn") * s; sdn += d; sdn2 += d * d
}
function se(s1, s2, k,   v) { if (k < 2) return "nan"; v = (s2 - s1 * s1 / k) / (k - 1); if (v < 0) v = 0; return sqrt(v / k) }
function betainc_lo(k, m,   lo, hi, mid, it) {
  # Clopper-Pearson one-sided 95 % lower bound for k successes in m trials:
  # the p with P(X >= k | p) = 0.05, by bisection on the binomial tail.
  if (k == 0) return 0
  lo = 0; hi = 1
  for (it = 0; it < 60; it++) { mid = (lo + hi) / 2; if (tail(k, m, mid) < 0.05) lo = mid; else hi = mid }
  return (lo + hi) / 2
}
function tail(k, m, p,   j, t, lt) {
  t = 0
  for (j = k; j <= m; j++) { lt = lgam(m + 1) - lgam(j + 1) - lgam(m - j + 1) + j * log(p) + (m - j) * log(1 - p); t += exp(lt) }
  return t
}
function lgam(x,   s) { s = 0; while (x > 1) { x--; s += log(x) } return s }  # log((x-1)!) for whole x
END {
  if (n == 0) { print "runs=0"; exit }
  nu = 19; ref = nu / (nu - 2); var = 3 * nu * nu / ((nu - 2) * (nu - 4)) - ref * ref
  f = dec > 0 ? fol / dec : "nan"
  printf "runs=%d absA=%.4g absA_err=%.3g alA=%.4g alA_err=%.3g decided=%d followed=%d follow=%s follow_err=%s follow_lo95=%.3g chi2=%.4g chi2_ref=%.4g chi2_sd=%.3g tau_rise=%s tau_rise_err=%s tau_c=%.4g slope=%.4g slope_err=%s resolved=%d switches=%d t_obs=%g reversed=%.4f dn=%.4g dn_err=%s\n", \
    n, sa / n, se(sa, saa, n), sal / n, se(sal, sal2, n), dec, fol, \
    (dec > 0 ? sprintf("%.4g", f) : "nan"), (dec > 0 ? sprintf("%.3g", sqrt(f * (1 - f) / dec)) : "nan"), \
    (dec > 0 ? betainc_lo(fol, dec) : 0), chi / n, ref, sqrt(var / n), \
    (nr > 0 ? sprintf("%.4g", sr / nr) : "nan"), (nr > 1 ? sprintf("%.3g", se(sr, srr, nr)) : "nan"), \
    tc / n, ssl / n, se(ssl, ssl2, n), res + 0, sw, tob, rev / n, sdn / n, se(sdn, sdn2, n)
}
