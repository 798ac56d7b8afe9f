#!/bin/sh
# A run file read as a colleague reads it, with h5py and no manual: every
# dataset says its units and what it is, profiles are plotted against y,
# time series and snapshots against t and correlations against the lag
# through HDF5 dimension scales, snapshots are compressed [S, N] datasets
# that can grow, strings come back as str, the pressure tensor is 2 x 2,
# scalar results are 0-D datasets with units and descriptions, and the
# root carries format_version.  Skipped (77) without python3-h5py.
. "$srcdir/tests/testlib.sh"
# the Debian package python3-h5py serves the system's python3, which
# another python3 earlier on PATH may hide
python=
for p in python3 /usr/bin/python3; do
  "$p" -c 'import h5py' 2>/dev/null && { python=$p; break; }
done
[ -n "$python" ] || { echo "SKIP: python3-h5py not installed"; exit 77; }
top=$(cd "$top_srcdir" && pwd)
cd "$work" || exit 1
expect_status 0 "$COUETTE" simulate "$top/tests/scenes/observed.ini" -o run.h5 -q || done_testing
"$python" - run.h5 > check.txt 2>&1 <<'PY'
import sys, h5py
f = h5py.File(sys.argv[1], "r")
def check(ok, what):
    print(("ok: " if ok else "FAIL: ") + what)
def scale(path, dim):
    d = f[path].dims[dim]
    return d[0].name if len(d) else None
tx = f["/profiles/T_x"]
check(tx.attrs.get("units") == "M L^2 T^-2", "/profiles/T_x units: %r" % tx.attrs.get("units"))
check("T_x" in tx.attrs.get("description", "") or "v_x" in tx.attrs.get("description", ""),
      "/profiles/T_x description: %r" % tx.attrs.get("description"))
check(scale("/profiles/T_x", 0) == "/profiles/y", "/profiles/T_x against %s" % scale("/profiles/T_x", 0))
check(scale("/profiles/T_x_err", 0) == "/profiles/y", "errors against y too")
check(f["/profiles/T_x_err"].attrs.get("units") == "M L^2 T^-2", "an error has its value's units")
check(scale("/timeseries/mean_y", 0) == "/timeseries/t", "/timeseries/mean_y against %s" % scale("/timeseries/mean_y", 0))
check(scale("/transport/vacf_x", 0) == "/transport/t", "/transport/vacf_x against the lag")
check(scale("/transport/vacf_x_stripe", 0) == "/transport/stripe_y"
      and scale("/transport/vacf_x_stripe", 1) == "/transport/t", "per-stripe VACF: stripe by lag")
x = f["/snapshots/x"]
check(x.shape == (3, 40) and scale("/snapshots/x", 0) == "/snapshots/t",
      "/snapshots/x: %s, against %s" % (x.shape, scale("/snapshots/x", 0)))
check(x.compression == "gzip" and x.shuffle and x.maxshape[0] is None,
      "snapshots chunked, shuffled, deflated, extendible: %s %s %s" % (x.compression, x.shuffle, x.maxshape))
check(f["/timeseries/t"].maxshape == (None,), "time series extendible")
check(f["/pressure/tensor"].shape == (2, 2), "/pressure/tensor shape %s" % (f["/pressure/tensor"].shape,))
check(f.attrs.get("format_version") == 3, "format_version %r" % f.attrs.get("format_version"))
tg = f["/results/granular_temperature"]
check(tg.shape == () and 0 < tg[()] < 10, "/results/granular_temperature a 0-D dataset: %s %r"
      % (tg.shape, tg[()]))
check(tg.attrs.get("units") == "M L^2 T^-2" and "T_x" in tg.attrs.get("description", ""),
      "granular_temperature: units %r, description %r"
      % (tg.attrs.get("units"), tg.attrs.get("description")))
te = f["/results/granular_temperature_err"]
check(te.attrs.get("units") == "M L^2 T^-2" and "standard error" in te.attrs.get("description", ""),
      "its error: units %r, description %r" % (te.attrs.get("units"), te.attrs.get("description")))
check(f["/collisions"][()] > 0 and f["/collisions"].attrs.get("units") == "1",
      "/collisions: %r, units %r" % (f["/collisions"][()], f["/collisions"].attrs.get("units")))
numbers = [k for k, v in f["/results"].attrs.items() if not isinstance(v, str)]
check(not numbers, "no scalar result left an attribute of /results: %s" % numbers)
cl = f.attrs.get("command_line")
check(isinstance(cl, str) and cl.startswith("couette simulate "), "command_line a str: %r" % cl)
missing = []
f.visititems(lambda n, o: missing.append(n) if isinstance(o, h5py.Dataset)
             and "units" not in o.attrs else None)
check(not missing, "every dataset has units (missing: %s)" % missing)
PY
cat check.txt
grep -q '^FAIL' check.txt && fail "h5py checks" || { grep -q '^ok' check.txt && pass "h5py reads units and scales" || fail "python: $(tail -3 check.txt)"; }
done_testing
