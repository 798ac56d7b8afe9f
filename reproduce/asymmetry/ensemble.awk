# Ensemble statistics of the asymmetry over seeds, for the simulation
# checks.  Input: one line per run, "SIGN key=value..." with SIGN =
# sign(v_d) (+1 or -1) and the keys of series.awk.  Output: one line of
# name=value words:
#   runs          runs read
#   absA, absA_err  mean of |A| over the runs and its standard error from
#                 their scatter (the size of the asymmetry whichever wall)
#   alA, alA_err  mean of A sign(v_d) and its standard error
#   decided       runs whose plateau is resolved, |A| > 3 A_err (a
#                 blocking error from at least 8 blocks: a symmetric run
#                 passes this by chance with probability <= 2.0 %, Student
#                 t with >= 7 dof)
#   unconverged   runs whose blocking error did not reach a plateau (their
#                 A_err is a lower bound: the window is too short for tau_c)
#   follow, follow_err  fraction of the decided runs whose dense side
#                 (sign A) is sign(v_d): the paper's wall rule; binomial
#                 standard error sqrt(f (1 - f) / decided)
#   chi2, chi2_ref, chi2_sd  mean over runs of (A / A_err)^2, and its
#                 expectation and standard error for a symmetric flow
#                 (A = 0): (A / A_err)^2 is then Student t^2 with nu =
#                 blocks - 1 dof, mean nu/(nu - 2) and variance
#                 2 nu^2 (nu - 1) / ((nu - 2)^2 (nu - 4))
# (follow_lo95, the Clopper-Pearson bound, is added by lib.sh
# ensemble_stats.)
#   tau_rise, tau_rise_err  mean rise time over the resolved runs
#   tau_c         mean integrated autocorrelation time of A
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
  nu = get("blocks") - 1
  ref += nu / (nu - 2); var += 2 * nu * nu * (nu - 1) / ((nu - 2)^2 * (nu - 4))
  if (get("A_conv") != 1) unconv++
  if ((A < 0 ? -A : A) > 3 * E) { dec++; if (s == sg) fol++ }
  r = get("tau_rise"); if (r != "nan") { nr++; sr += r; srr += r * r }
  tc += get("tau_c")
  if ((A < 0 ? -A : A) > 3 * E && get("h_noise") > 3) { res++; sw += get("switches"); tob += get("t_plateau") }
  rev += get("reversed")
  d = get("dn") * s; sdn += d; sdn2 += d * d
}
function se(s1, s2, k,   v) { if (k < 2) return "nan"; v = (s2 - s1 * s1 / k) / (k - 1); if (v < 0) v = 0; return sqrt(v / k) }
END {
  if (n == 0) { print "runs=0"; exit }
  f = dec > 0 ? fol / dec : "nan"
  printf "runs=%d absA=%.4g absA_err=%.3g alA=%.4g alA_err=%.3g decided=%d unconverged=%d followed=%d follow=%s follow_err=%s chi2=%.4g chi2_ref=%.4g chi2_sd=%.3g tau_rise=%s tau_rise_err=%s tau_c=%.4g resolved=%d switches=%d t_obs=%g reversed=%.4f dn=%.4g dn_err=%s\n", \
    n, sa / n, se(sa, saa, n), sal / n, se(sal, sal2, n), dec + 0, unconv + 0, fol + 0, \
    (dec > 0 ? sprintf("%.4g", f) : "nan"), (dec > 0 ? sprintf("%.3g", sqrt(f * (1 - f) / dec)) : "nan"), \
    chi / n, ref / n, sqrt(var) / n, \
    (nr > 0 ? sprintf("%.4g", sr / nr) : "nan"), (nr > 1 ? sprintf("%.3g", se(sr, srr, nr)) : "nan"), \
    tc / n, res + 0, sw, tob, rev / n, sdn / n, se(sdn, sdn2, n)
}
