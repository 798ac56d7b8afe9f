#!/bin/sh
# MPI ranks (a build with MPI; skipped otherwise): `mpirun -np K couette
# simulate` divides an ensemble scene's members over K ranks and merges
# them on rank 0 into one file equal to the last bit to `--jobs 1`, for
# K = 1, 2, 3 (--oversubscribe: this machine has 2 cores); a rank that
# fails ends the job with its message and no output file; `couette
# sweep` under mpirun divides its runs, of a product or of a run list,
# and makes the files of a sweep in one process.
. "$srcdir/tests/testlib.sh"
if [ -z "${MPIRUN:-}" ]; then
  echo "couette is built without MPI (./configure --with-mpi): skipped"
  exit 77
fi
scenes=$(cd "$srcdir/tests/scenes" && pwd)
cd "$work" || exit 1
# OpenMPI refuses root unless told, and needs no network for one machine
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_btl=self,vader OMPI_MCA_plm_rsh_agent=false OMPI_MCA_rmaps_base_oversubscribe=1
mpirun () { "$MPIRUN" --oversubscribe -np "$@"; }

cp "$scenes/ensemble-cell.ini" ens.ini
expect_status 0 "$COUETTE" simulate ens.ini -o S.h5 -j1 -q && ensemble_results S.h5 > S.txt
for k in 1 2 3; do
  if expect_status 0 mpirun $k "$COUETTE" simulate ens.ini -o R$k.h5 -q; then
    ensemble_results R$k.h5 > R$k.txt
    cmp -s S.txt R$k.txt && pass "mpirun -np $k = --jobs 1, to the last bit ($(wc -l < S.txt) lines)" \
      || fail "mpirun -np $k differs: $(diff S.txt R$k.txt | head -n 4)"
  fi
  ls R$k.h5.part.* >/dev/null 2>&1 && fail "-np $k left its parts behind"
done

# a rank that cannot write its part: the job fails, naming it, and writes nothing
mkdir F.h5.part.1
expect_status 1 mpirun 2 "$COUETTE" simulate ens.ini -o F.h5 -q &&
  expect_in "$work/err" 'rank 1 of 2: .*F.h5.part.1' "a failed rank ends the job with its message"
[ ! -f F.h5 ] && pass "no output after a failed rank" || fail "F.h5 written after a failed rank"

# a scene without an ensemble is refused under several ranks
sed 's/^ensemble = 5/ensemble = 1/' ens.ini > one.ini
expect_status 2 mpirun 2 "$COUETTE" simulate one.ini -o O.h5 -q &&
  expect_in "$work/err" 'only an ensemble scene' "a scene without ensemble is refused over ranks"

# a sweep over 2 ranks makes the files of one process's
sed 's/^ensemble = 5/ensemble = 1/; s/^msd = yes/msd = no/; s/^vacf = yes/vacf = no/' ens.ini > sw.ini
expect_status 0 "$COUETTE" sweep sw.ini --vary init.seed=1..3 -o one -j1 -q
expect_status 0 mpirun 2 "$COUETTE" sweep sw.ini --vary init.seed=1..3 -o two -q &&
  [ "$(grep -c '	done	' two/index.tsv)" -eq 3 ] && pass "sweep over 2 ranks: 3 runs, one index" \
  || fail "sweep over ranks: $(cat two/index.tsv 2>/dev/null) $(cat "$work/err")"
for s in 1 2 3; do
  cp "one/seed=$s.h5" A.h5; cp "two/seed=$s.h5" B.h5
  same_run A B "seed=$s: a sweep over ranks and one process"
done
for s in 1 2 3; do echo "sw.ini init.seed=$s -o seed=$s"; done > runs.txt
expect_status 0 mpirun 2 "$COUETTE" sweep --runs runs.txt -o list -q &&
  [ "$(grep -c '	done	' list/index.tsv)" -eq 3 ] && pass "a run list over 2 ranks: 3 runs, one index" \
  || fail "run list over ranks: $(cat list/index.tsv 2>/dev/null) $(cat "$work/err")"
cp one/seed=2.h5 A.h5; cp list/seed=2.h5 B.h5
same_run A B "seed=2: a run list over ranks and a product in one process"
done_testing
