# Shared by the kinetic figures (Figs 4-9 of Sasvari, Kertesz, Wolf):
# sourced after reproduce/lib.sh.  The data are eigenvalues of the local
# stability matrix of the JR state at y = 0 (`couette stability`), read
# back through `couette export`, nothing else.  Runs take milliseconds, so
# REPRODUCE_MODE=quick and full are the same.

# The paper's mean area fraction; the scenes' N would give 0.4855.
KIN_AREA_FRACTION=0.486

# kin_stability FIG ARG...: couette stability on reproduce/FIG/scene.ini;
# writes $REPRODUCE_OUT/FIG.h5 and the columns $REPRODUCE_OUT/FIG.dat:
# scan variable (k L/pi, k_y L/pi or alpha/pi), Re 1..4, Im 1..4, in the
# eigenvalue order (ascending real part).
kin_stability () {
  kin_fig=$1; shift
  mkdir -p "$REPRODUCE_OUT"
  "$COUETTE" stability --scene "$srcdir/reproduce/$kin_fig/scene.ini" \
    --area-fraction "$KIN_AREA_FRACTION" "$@" -o "$REPRODUCE_OUT/$kin_fig.h5"
  "$COUETTE" export "$REPRODUCE_OUT/$kin_fig.h5" /stability/param_L_over_pi \
    /stability/re /stability/im > "$REPRODUCE_OUT/$kin_fig.dat"
}

# kin_min FIG LO HI: the smallest least-stable real part with LO <= scan
# variable <= HI, from FIG.dat.
kin_min () {
  awk -v lo="$2" -v hi="$3" '$1 >= lo && $1 <= hi && (!n++ || $2 < m) { m = $2 }
    END { if (!n) exit 1; printf "%.17g\n", m }' "$REPRODUCE_OUT/$1.dat"
}

# kin_max_abs FIG: the largest |Re| in FIG.dat (the scale of round-off).
kin_max_abs () {
  awk '{ for (i = 2; i <= 5; i++) { a = $i < 0 ? -$i : $i; if (a > m) m = a } }
    END { printf "%.17g\n", m }' "$REPRODUCE_OUT/$1.dat"
}

# kin_scalar FIG NAME: a scalar of FIG.h5 (couette info).
kin_scalar () {
  value "$REPRODUCE_OUT/$1.h5" "$2"
}

# kin_upper_zero E ALPHA: the upper zero (in pi/L) at e_n = E along ALPHA.
kin_upper_zero () {
  "$COUETTE" stability --scene "$srcdir/reproduce/fig04/scene.ini" \
    --area-fraction "$KIN_AREA_FRACTION" --e-n "$1" --alpha "$2" --scan k \
    --points 2 --print | awk -F' = ' '$1 == "upper_zero_L_over_pi" { print $2 }'
}
