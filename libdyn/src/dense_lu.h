/* Dense direct linear solver for CVODE's Newton matrix, compiled with the project (dense_lu.c). */
#ifndef DYN_DENSE_LU_H
#define DYN_DENSE_LU_H

#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_nvector.h>

/* A SUNLinearSolver of type DIRECT for an n x n SUNDenseMatrix: LU factorisation with partial
 * pivoting in setup, forward and back substitution in solve. NULL when out of memory. */
SUNLinearSolver dyn_dense_lu_create(N_Vector y, SUNMatrix A, SUNContext ctx);

#endif
