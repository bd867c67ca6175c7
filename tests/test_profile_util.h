/* Shared helper of the contact tests: a profile sampled from an analytic function. */
#ifndef TEST_PROFILE_UTIL_H
#define TEST_PROFILE_UTIL_H

#include "dyn/error.h"
#include "dyn/profile.h"

#include <stdio.h>
#include <stdlib.h>

/* kind's profile z = f(y) on [y0, y1] every step mm (NULL on error, message printed) */
static inline dyn_profile *make_analytic_profile(dyn_profile_kind kind, double (*f)(double), double y0, double y1,
                                                 double step)
{
    size_t n = (size_t)((y1 - y0) / step) + 1;
    double *y = malloc(n * sizeof *y), *z = malloc(n * sizeof *z);
    if (!y || !z) {
        free(y), free(z);
        return NULL;
    }
    for (size_t i = 0; i < n; i++) y[i] = y0 + (double)i * step, z[i] = f(y[i]);
    dyn_profile *p = NULL;
    int rc = dyn_profile_create(&p, kind, y, z, n, "analytic");
    if (rc) fprintf(stderr, "%s\n", dyn_error_message());
    free(y), free(z);
    return p;
}

#endif
