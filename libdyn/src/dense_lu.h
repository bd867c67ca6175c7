/* Dense direct linear solver for CVODE's Newton matrix, compiled with the project (dense_lu.c). */
#ifndef DYN_DENSE_LU_H
#define DYN_DENSE_LU_H

#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>

/* An n x n SUNDenseMatrix whose copy, zero, clone and A = c A + I are compiled with the project
 * (the same arithmetic as SUNDIALS' own, which Debian builds without optimisation). */
SUNMatrix dyn_dense_matrix_create(sunindextype n, SUNContext ctx);

/* A SUNLinearSolver of type DIRECT for an n x n SUNDenseMatrix: LU factorisation with partial
 * pivoting in setup, forward and back substitution in solve. NULL when out of memory. */
SUNLinearSolver dyn_dense_lu_create(N_Vector y, SUNMatrix A, SUNContext ctx);

#endif
