/* Dense LU solver for CVODE's Newton matrix I - gamma J, and that matrix's element-wise operations
 * (see dense_lu.h).
 *
 * Why not SUNLinSol_Dense: Debian's libsundials is built without optimisation (every local is
 * kept on the stack), and its dense factorisation and substitution took 28 % of the instructions
 * of bench_sim (66 states, one factorisation every few steps, one substitution per Newton
 * iteration); its matrix copy and I - gamma J another 4 %. This is the same textbook algorithm
 * (Golub & Van Loan, Matrix Computations, 3.4: Gaussian elimination with partial pivoting, the
 * first largest |pivot| chosen, the multipliers stored below the diagonal) in the same order of
 * operations, so the solutions are the same to the bit; only the compiler's work differs. */
#include "dense_lu.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sunmatrix/sunmatrix_dense.h>

typedef struct {
    sunindextype n;
    sunindextype *pivot; /* row swapped with row k at step k */
    sunindextype last_flag;
} dense_lu;

#define LU(S) ((dense_lu *)(S)->content)

static int lu_flag(dense_lu *c, int flag)
{
    c->last_flag = flag;
    return flag;
}

static SUNLinearSolver_Type lu_type(SUNLinearSolver S)
{
    (void)S;
    return SUNLINEARSOLVER_DIRECT;
}

static SUNLinearSolver_ID lu_id(SUNLinearSolver S)
{
    (void)S;
    return SUNLINEARSOLVER_CUSTOM;
}

static int lu_initialize(SUNLinearSolver S)
{
    LU(S)->last_flag = SUNLS_SUCCESS;
    return SUNLS_SUCCESS;
}

/* Factor A in place (columns a[j][i] = A(i, j)): L below the diagonal (unit diagonal implied), U on
 * and above it. A zero pivot is a recoverable failure: CVODE then retries with a smaller step. */
static int lu_setup(SUNLinearSolver S, SUNMatrix A)
{
    dense_lu *c = LU(S);
    if (!A || SUNMatGetID(A) != SUNMATRIX_DENSE || SM_COLUMNS_D(A) != c->n || SM_ROWS_D(A) != c->n)
        return lu_flag(c, SUNLS_ILL_INPUT);
    sunrealtype **a = SM_COLS_D(A);
    const sunindextype n = c->n;
    for (sunindextype k = 0; k < n; k++) {
        sunrealtype *ck = a[k];
        sunindextype piv = k;
        for (sunindextype i = k + 1; i < n; i++)
            if (fabs(ck[i]) > fabs(ck[piv])) piv = i;
        c->pivot[k] = piv;
        if (ck[piv] == 0.0) return lu_flag(c, SUNLS_LUFACT_FAIL);
        if (piv != k)
            for (sunindextype j = 0; j < n; j++) {
                sunrealtype t = a[j][k];
                a[j][k] = a[j][piv], a[j][piv] = t;
            }
        const sunrealtype inv = 1.0 / ck[k];
        for (sunindextype i = k + 1; i < n; i++) ck[i] *= inv;
        for (sunindextype j = k + 1; j < n; j++) {
            sunrealtype *cj = a[j];
            const sunrealtype akj = cj[k];
            if (akj == 0.0) continue;
            for (sunindextype i = k + 1; i < n; i++) cj[i] -= akj * ck[i];
        }
    }
    return lu_flag(c, SUNLS_SUCCESS);
}

/* x = A^-1 b with the factors of lu_setup: permute, L y = b forward, U x = y backward. */
static int lu_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, sunrealtype tol)
{
    (void)tol;
    dense_lu *c = LU(S);
    if (!A || !x || !b) return lu_flag(c, SUNLS_MEM_NULL);
    sunrealtype **a = SM_COLS_D(A), *v = N_VGetArrayPointer(x);
    const sunindextype n = c->n;
    N_VScale(1.0, b, x);
    for (sunindextype k = 0; k < n; k++) {
        sunindextype p = c->pivot[k];
        if (p != k) {
            sunrealtype t = v[k];
            v[k] = v[p], v[p] = t;
        }
    }
    for (sunindextype k = 0; k + 1 < n; k++) {
        const sunrealtype *ck = a[k], vk = v[k];
        for (sunindextype i = k + 1; i < n; i++) v[i] -= ck[i] * vk;
    }
    for (sunindextype k = n - 1; k > 0; k--) {
        const sunrealtype *ck = a[k];
        v[k] /= ck[k];
        const sunrealtype vk = v[k];
        for (sunindextype i = 0; i < k; i++) v[i] -= ck[i] * vk;
    }
    v[0] /= a[0][0];
    return lu_flag(c, SUNLS_SUCCESS);
}

static sunindextype lu_last_flag(SUNLinearSolver S) { return LU(S)->last_flag; }

static int lu_free(SUNLinearSolver S)
{
    if (!S) return SUNLS_SUCCESS;
    if (S->content) free(LU(S)->pivot), free(S->content), S->content = NULL;
    SUNLinSolFreeEmpty(S);
    return SUNLS_SUCCESS;
}

/* ---- the matrix: SUNDenseMatrix storage, project-compiled copy / zero / scale-add-identity ---- */
static int same_shape(SUNMatrix A, SUNMatrix B)
{
    return A && B && SUNMatGetID(A) == SUNMATRIX_DENSE && SUNMatGetID(B) == SUNMATRIX_DENSE &&
           SM_ROWS_D(A) == SM_ROWS_D(B) && SM_COLUMNS_D(A) == SM_COLUMNS_D(B);
}

static int mat_zero(SUNMatrix A)
{
    memset(SM_DATA_D(A), 0, (size_t)SM_LDATA_D(A) * sizeof(sunrealtype));
    return SUNMAT_SUCCESS;
}

static int mat_copy(SUNMatrix A, SUNMatrix B)
{
    if (!same_shape(A, B)) return SUNMAT_ILL_INPUT;
    memcpy(SM_DATA_D(B), SM_DATA_D(A), (size_t)SM_LDATA_D(A) * sizeof(sunrealtype));
    return SUNMAT_SUCCESS;
}

/* A = c A + I */
static int mat_scale_add_identity(sunrealtype c, SUNMatrix A)
{
    sunrealtype **a = SM_COLS_D(A);
    const sunindextype m = SM_ROWS_D(A), n = SM_COLUMNS_D(A);
    for (sunindextype j = 0; j < n; j++) {
        sunrealtype *cj = a[j];
        for (sunindextype i = 0; i < m; i++) cj[i] *= c;
        if (j < m) cj[j] += 1.0;
    }
    return SUNMAT_SUCCESS;
}

static SUNMatrix mat_clone(SUNMatrix A) { return dyn_dense_matrix_create(SM_ROWS_D(A), A->sunctx); }

SUNMatrix dyn_dense_matrix_create(sunindextype n, SUNContext ctx)
{
    SUNMatrix A = SUNDenseMatrix(n, n, ctx);
    if (!A) return NULL;
    /* (CVODE clones A for its saved Jacobian: the clone gets these operations too) */
    A->ops->clone = mat_clone;
    A->ops->zero = mat_zero;
    A->ops->copy = mat_copy;
    A->ops->scaleaddi = mat_scale_add_identity;
    return A;
}

/* ---- the solver ---- */
SUNLinearSolver dyn_dense_lu_create(N_Vector y, SUNMatrix A, SUNContext ctx)
{
    if (!y || !A || SUNMatGetID(A) != SUNMATRIX_DENSE || SM_ROWS_D(A) != SM_COLUMNS_D(A) ||
        N_VGetLength(y) != SM_ROWS_D(A))
        return NULL;
    SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
    if (!S) return NULL;
    dense_lu *c = calloc(1, sizeof *c);
    sunindextype n = SM_ROWS_D(A);
    if (c) c->pivot = malloc((size_t)(n > 0 ? n : 1) * sizeof *c->pivot);
    if (!c || !c->pivot) {
        if (c) free(c);
        SUNLinSolFreeEmpty(S);
        return NULL;
    }
    c->n = n;
    S->content = c;
    S->ops->gettype = lu_type;
    S->ops->getid = lu_id;
    S->ops->initialize = lu_initialize;
    S->ops->setup = lu_setup;
    S->ops->solve = lu_solve;
    S->ops->lastflag = lu_last_flag;
    S->ops->free = lu_free;
    return S;
}
