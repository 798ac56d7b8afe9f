#!/bin/sh
# reproduce/dist-files.sh (run by `make dist`) finds a file the
# reproduction scripts read that the tarball lacks, and passes a tree that
# has them all.
. "${srcdir:-.}/tests/testlib.sh"
top=$(cd "$top_srcdir" && pwd)
mkdir "$work/dist"
expect_status 0 sh "$top/reproduce/dist-files.sh" "$top" "$top" \
  && pass "the source tree has every file the scripts read"
( cd "$top" && find reproduce -type f ) | while read -r f; do
  mkdir -p "$work/dist/${f%/*}"; cp "$top/$f" "$work/dist/$f"
done
rm "$work/dist/reproduce/asymmetry/spacing4.ini" "$work/dist/reproduce/fig01/en080.ini"
expect_status 1 sh "$top/reproduce/dist-files.sh" "$top" "$work/dist" \
  && expect_in "$work/err" 'fig02/run reads reproduce/asymmetry/spacing4.ini, which is not in the tarball' \
     "a file named literally is missed" \
  && expect_in "$work/err" 'fig01/run reads reproduce/fig01/en080.ini' \
     "a file named through a variable (en\$en.ini) is missed"
done_testing
