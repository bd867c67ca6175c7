/* The cases of a wear step handed out to threads and ranks (see case_queue.h). */
#include "case_queue.h"

#include "dyn/error.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#ifdef RW_HAVE_MPI
#include <mpi.h>
#endif

struct rw_case_queue {
    int rank, size;
    int n;             /* cases of the current step */
    int64_t base;      /* the step's first ticket */
    int64_t next;      /* without MPI: the next ticket */
    int64_t fetched;   /* with MPI: tickets this rank drew in the step (one past the end per thread) */
    unsigned char *mine; /* [n]: this rank ran the case */
    int *order;          /* [n]: the case of each ticket of the step, dearest first */
    double *cost;        /* [ncost]: each case's cost in the last step (rw_case_queue_set_cost) */
    int ncost;
#ifdef RW_HAVE_MPI
    MPI_Win win;       /* one int64_t counter on rank 0 */
    int64_t *counter;
#endif
};

int rw_case_queue_create(rw_case_queue **q, int mpi_rank, int mpi_size)
{
    *q = calloc(1, sizeof **q);
    if (!*q) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    (*q)->rank = mpi_rank, (*q)->size = mpi_size;
#ifdef RW_HAVE_MPI
    if (mpi_size > 1) {
        MPI_Aint bytes = mpi_rank == 0 ? (MPI_Aint)sizeof(int64_t) : 0;
        MPI_Win_allocate(bytes, (int)sizeof(int64_t), MPI_INFO_NULL, MPI_COMM_WORLD, &(*q)->counter, &(*q)->win);
        if (mpi_rank == 0) {
            /* window memory starts undefined; set it under the lock before anyone draws */
            MPI_Win_lock(MPI_LOCK_EXCLUSIVE, 0, 0, (*q)->win);
            *(*q)->counter = 0;
            MPI_Win_unlock(0, (*q)->win);
        }
        MPI_Barrier(MPI_COMM_WORLD);
        MPI_Win_lock_all(0, (*q)->win); /* one passive-target epoch for the queue's whole life */
    }
#endif
    return 0;
}

int rw_case_queue_begin(rw_case_queue *q, int n_cases)
{
    free(q->mine), free(q->order);
    q->mine = calloc((size_t)n_cases + 1, 1);
    q->order = malloc(((size_t)n_cases + 1) * sizeof *q->order);
    if (!q->mine || !q->order) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    q->n = n_cases;
    /* Dearest first by the last step's costs (case order without them): the step's last case to start
     * is then a cheap one, so the threads and ranks finish it nearly together. Every rank has the same
     * costs (campaign.c sends each case's statistics to all), so all draw in the same order. */
    const int by_cost = q->ncost == n_cases;
    for (int i = 0; i < n_cases; i++) { /* (insertion sort: stable, ties in case order) */
        int j = i;
        for (; by_cost && j > 0 && q->cost[q->order[j - 1]] < q->cost[i]; j--) q->order[j] = q->order[j - 1];
        q->order[j] = i;
    }
    q->fetched = 0;
    if (q->size == 1) q->base = q->next = 0;
    return 0;
}

int rw_case_queue_next(rw_case_queue *q)
{
    int64_t t;
#ifdef RW_HAVE_MPI
    if (q->size > 1) {
        /* one thread of the rank at a time in MPI (MPI_THREAD_SERIALIZED, cmd_campaign.c) */
#pragma omp critical(rw_case_queue_mpi)
        {
            const int64_t one = 1;
            MPI_Fetch_and_op(&one, &t, MPI_INT64_T, 0, 0, MPI_SUM, q->win);
            MPI_Win_flush(0, q->win);
            q->fetched++;
        }
    } else
#endif
    {
#pragma omp atomic capture
        t = q->next++;
    }
    int64_t i = t - q->base;
    if (i < 0 || i >= q->n) return -1;
    int c = q->order[i];
    q->mine[c] = 1; /* each ticket is drawn once: no other thread writes this cell */
    return c;
}

int rw_case_queue_end(rw_case_queue *q, int *owner)
{
    for (int i = 0; i < q->n; i++) owner[i] = q->size == 1 ? 0 : q->mine[i] ? q->rank : -1;
#ifdef RW_HAVE_MPI
    if (q->size > 1) {
        MPI_Allreduce(MPI_IN_PLACE, owner, q->n, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
        /* every rank has stopped drawing for this step (the reduction is collective), so the tickets
         * drawn in all are exactly the step's: the next step starts after them */
        int64_t total = 0;
        MPI_Allreduce(&q->fetched, &total, 1, MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD);
        q->base += total;
    }
#endif
    for (int i = 0; i < q->n; i++)
        if (owner[i] < 0) return dyn_error_set(DYN_EINVAL, NULL, 0, "case %d of the step was run by no rank", i);
    return 0;
}

int rw_case_queue_set_cost(rw_case_queue *q, int n_cases, const double *cost)
{
    double *c = realloc(q->cost, ((size_t)n_cases + 1) * sizeof *c);
    if (!c) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    for (int i = 0; i < n_cases; i++) c[i] = isfinite(cost[i]) ? cost[i] : 0.0;
    q->cost = c, q->ncost = n_cases;
    return 0;
}

void rw_case_queue_free(rw_case_queue *q)
{
    if (!q) return;
#ifdef RW_HAVE_MPI
    if (q->size > 1) {
        MPI_Win_unlock_all(q->win);
        MPI_Win_free(&q->win);
    }
#endif
    free(q->mine), free(q->order), free(q->cost);
    free(q);
}
