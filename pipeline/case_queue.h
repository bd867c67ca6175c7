/* railwear pipeline — the cases of a wear step handed out to the threads of every rank (issue 6).
 *
 * Each case index of a step goes once to whichever thread asks next, on any rank, the dearest of the
 * last step first. The cases of a step
 * differ in cost by 10x and more (a worn flange in one curve hand), and which case is dear moves from
 * step to step, so a fixed split (rank r runs i = r mod size) leaves a rank idle for a third of the
 * step. Who ran a case never changes its result (a case's numbers depend on its inputs only), so the
 * campaign's history stays byte-identical whatever the layout.
 *
 * With MPI the next index is a fetch-and-add on a counter in rank 0's memory (an MPI-3 window,
 * passive target): no rank serves the others, and a rank that is ahead (rank 0 writes the step's
 * outputs) starts on the next step's cases at once. The counter is never reset: a step owns the
 * tickets from its base on, and rw_case_queue_end, which every rank calls before the next step's
 * first request, moves the base past all the tickets the step handed out. */
#ifndef RW_CASE_QUEUE_H
#define RW_CASE_QUEUE_H

typedef struct rw_case_queue rw_case_queue;

/* Creates the queue; collective over MPI_COMM_WORLD when mpi_size > 1 (an MPI build). */
int rw_case_queue_create(rw_case_queue **q, int mpi_rank, int mpi_size);

/* Starts a step of n_cases cases (every rank, before its first request of the step). */
int rw_case_queue_begin(rw_case_queue *q, int n_cases);

/* Records each case's cost in the step just run (its wall time, s), on every rank alike: the next
 * step of as many cases hands them out dearest first. Without it (the first step, or after a resume)
 * they go in case order. Whatever the order, the results are the same. */
int rw_case_queue_set_cost(rw_case_queue *q, int n_cases, const double *cost);

/* The next case index for the calling thread, or -1 when the step has none left. Thread-safe. */
int rw_case_queue_next(rw_case_queue *q);

/* Ends the step; collective when mpi_size > 1: owner[i] becomes the rank that ran case i, on every
 * rank (0 for every case without MPI). */
int rw_case_queue_end(rw_case_queue *q, int *owner);

/* Frees the queue; collective when mpi_size > 1. */
void rw_case_queue_free(rw_case_queue *q);

#endif
