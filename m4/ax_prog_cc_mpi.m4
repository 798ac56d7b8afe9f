# The MPI C compiler, after the autoconf-archive macro AX_PROG_CC_MPI
# (which Debian does not install by default), in two steps around
# AC_PROG_CC -- one macro would hoist the compiler checks that its link
# test requires above the choice of CC:
#
#   AX_PROG_CC_MPI_CHOOSE([USE-MPI-CONDITION])
#   AC_PROG_CC
#   AX_PROG_CC_MPI_CHECK([ACTION-IF-FOUND], [ACTION-IF-NOT-FOUND])
#
# When the shell condition holds, CC becomes the MPI compiler wrapper
# (mpicc, or $MPICC if set); the check then runs ACTION-IF-FOUND if
# MPI_Init links, else ACTION-IF-NOT-FOUND (CC stays the wrapper only if
# it works).
AC_DEFUN([AX_PROG_CC_MPI_CHOOSE], [
AS_IF([$1],
  [AC_CHECK_PROGS([MPICC], [mpicc mpicc.openmpi mpicc.mpich], [])
   AS_IF([test -n "$MPICC" && test -z "$CC"], [CC=$MPICC])])
])

AC_DEFUN([AX_PROG_CC_MPI_CHECK], [
ax_mpi_found=no
AS_IF([test -n "$MPICC" && test "x$CC" = "x$MPICC"],
  [AC_MSG_CHECKING([whether $CC links MPI_Init])
   AC_LINK_IFELSE([AC_LANG_PROGRAM([[#include <mpi.h>]],
                                   [[MPI_Init (0, 0); MPI_Finalize ();]])],
     [ax_mpi_found=yes])
   AC_MSG_RESULT([$ax_mpi_found])])
AS_IF([test "x$ax_mpi_found" = xyes], [$1], [$2])
])
