#!/bin/sh
# The manual's file layout (doc/layout.texi, between "@c layout begin"
# and "@c layout end") is what the layout tables that the files are
# written from say (tests/print_layout prints them): a dataset added,
# renamed or given other units in one and not the other fails here.
# To update the manual: tests/print_layout, pasted between the markers.
. "$srcdir/tests/testlib.sh"
manual="$top_srcdir/doc/layout.texi"
sed -n '/^@c layout begin$/,/^@c layout end$/p' "$manual" | sed '1d;$d' > "$work/manual.txt"
"$top_builddir_tests/print_layout" > "$work/tables.txt" || fail "print_layout failed"
if [ -s "$work/tables.txt" ] && diff -u "$work/manual.txt" "$work/tables.txt" > "$work/diff"; then
  pass "doc/layout.texi matches the layout tables"
else
  fail "doc/layout.texi differs from the layout tables: $(head -40 "$work/diff")"
fi
done_testing
