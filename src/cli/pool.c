/* The thread pool (src/cli/pool.h). */
#include <pthread.h>
#include <stdio.h>
#include <unistd.h>
#include "flint/flint.h"
#include "cli/cli.h"
#include "cli/pool.h"

#define POOL_MAX_THREADS 256

typedef struct
{
    size_t n, next, done;
    void (*fn)(void *, size_t);
    void *ctx;
    pthread_mutex_t lock;
}
pool_t;

static void *
_pool_worker(void *arg)
{
    pool_t *P = arg;
    for (;;)
    {
        size_t i;
        pthread_mutex_lock(&P->lock);
        i = P->next++;
        pthread_mutex_unlock(&P->lock);
        if (i >= P->n)
            break;
        P->fn(P->ctx, i);
        pthread_mutex_lock(&P->lock);
        P->done++;
        pthread_mutex_unlock(&P->lock);
    }
    flint_cleanup();
    return NULL;
}

/* the bar, redrawn every 0.2 s until every item is done */
static void
_pool_progress(pool_t *P, const cli_progress_t *pr)
{
    int shown = 0;
    for (;;)
    {
        size_t d;
        usleep(200000);
        pthread_mutex_lock(&P->lock);
        d = P->done;
        pthread_mutex_unlock(&P->lock);
        if (cli_now() - pr->t0 > 1.0)
        {
            char bar[41];
            int w = P->n ? (int) (40 * d / P->n) : 40, c;
            for (c = 0; c < 40; c++)
                bar[c] = c < w ? '#' : '.';
            bar[40] = '\0';
            fprintf(stderr, "\r%s [%s] %zu/%zu %s, %.0f s", pr->label, bar, d, P->n, pr->unit,
                    cli_now() - pr->t0);
            shown = 1;
        }
        if (d >= P->n)
            break;
    }
    if (shown)
        fprintf(stderr, "\n");
}

void
cli_pool_run(size_t n, int nthreads, void (*fn)(void *ctx, size_t i), void *ctx,
             const cli_progress_t *progress)
{
    pthread_t th[POOL_MAX_THREADS];
    pool_t P;
    int t, nt;

    P.n = n;
    P.next = P.done = 0;
    P.fn = fn;
    P.ctx = ctx;
    pthread_mutex_init(&P.lock, NULL);
    nt = (int) FLINT_MIN((size_t) FLINT_MAX(nthreads, 1), FLINT_MAX(n, 1));
    nt = FLINT_MIN(nt, POOL_MAX_THREADS);
    for (t = 0; t < nt; t++)
        if (pthread_create(th + t, NULL, _pool_worker, &P) != 0)
            break;
    if (t == 0)
        _pool_worker(&P);                     /* no thread could be made: do it here */
    else if (progress != NULL && progress->on)
        _pool_progress(&P, progress);
    nt = t;
    for (t = 0; t < nt; t++)
        pthread_join(th[t], NULL);
    pthread_mutex_destroy(&P.lock);
}
