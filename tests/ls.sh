#!/bin/sh
# `couette ls FILE`: every group, dataset and scalar of a file, with
# shapes and units; a missing or foreign file is refused with exit 2.
. "$srcdir/tests/testlib.sh"
cd "$work" || exit 1
expect_status 0 "$COUETTE" jr --e-n 0.9 --area-fraction 0.4 --points 33 -o jr.h5 || done_testing
expect_status 0 "$COUETTE" ls jr.h5 && pass "ls jr.h5: exit 0"
cp "$work/out" ls.txt
expect_in ls.txt '^/$' "ls lists the root"
expect_in ls.txt '^/jr/$' "ls lists /jr as a group"
grep -Eq '^/jr/T +\[33\]  M L\^2 T\^-2$' ls.txt && pass "ls: /jr/T, its shape and units" \
  || fail "ls: no '/jr/T [33] M L^2 T^-2' line in: $(cat ls.txt)"
[ "$(grep -c '^/jr/.* \[[0-9]' ls.txt)" -eq 7 ] && pass "ls: the 7 datasets of /jr" \
  || fail "ls: $(grep -c '^/jr/.* \[[0-9]' ls.txt) datasets under /jr"
grep -Eq '^/jr/T_center +\[\]  M L\^2 T\^-2$' ls.txt && pass "ls: a scalar, shape [] and its units" \
  || fail "ls: no '/jr/T_center [] M L^2 T^-2' line in: $(cat ls.txt)"
expect_status 2 "$COUETTE" export jr.h5 /jr/T_center \
  && expect_in "$work/err" "/jr/T_center is a scalar" "export of a scalar: exit 2, pointing to info"
expect_status 2 "$COUETTE" ls missing.h5 && expect_in "$work/err" "missing.h5" "ls of a missing file: exit 2 naming it"
echo "not hdf5" > text.h5
expect_status 2 "$COUETTE" ls text.h5 && expect_in "$work/err" "not an HDF5" "ls of a text file: exit 2"
expect_status 2 "$COUETTE" ls && pass "ls without FILE: exit 2"
expect_status 0 "$COUETTE" ls --help && expect_in "$work/out" "Usage: couette ls" "ls --help"
done_testing
