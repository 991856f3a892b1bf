/* The text API (include/capmob.h, capmob_eval_text): the point query of
   capmob eval for other languages -- text in, text out, owned memory. */
#include <stdlib.h>
#include <string.h>
#include "text/text.h"

#define TEXT_MAX_ARGS 64

static char *
_dup(const char *s)
{
    size_t n = strlen(s) + 1;
    char *r = malloc(n);
    if (r != NULL)
        memcpy(r, s, n);
    return r;
}

/* splits s (a copy) at blanks into at most max words; -1 when there are more */
static int
_words(char **w, int max, char *s)
{
    int n = 0;
    char *save = NULL, *t;
    for (t = strtok_r(s, " \t\r\n", &save); t != NULL; t = strtok_r(NULL, " \t\r\n", &save))
    {
        if (n >= max)
            return -1;
        w[n++] = t;
    }
    return n;
}

/* the keys and the options into a point and options; 0, or -1 with msg */
static int
_parse(capmob_point_t p, text_opts_t *o, int quantity, char *keys, char *options, char *msg, size_t len)
{
    char *kw[TEXT_MAX_ARGS], *ow[TEXT_MAX_ARGS];
    text_kv_t kv;
    int nk, no, i;
    memset(&kv, 0, sizeof(kv));
    if ((nk = _words(kw, TEXT_MAX_ARGS, keys)) < 0 || (no = _words(ow, TEXT_MAX_ARGS, options)) < 0)
        return snprintf(msg, len, "more than %d keys or options", TEXT_MAX_ARGS), -1;
    for (i = 0; i < no; i++)
    {
        int r = text_opts_parse_argv(o, no, ow, &i, msg, len);
        if (r == 1)
            return snprintf(msg, len, "'%s' is not an option (keys go in the keys text)", ow[i]), -1;
        if (r < 0)
            return -1;
    }
    for (i = 0; i < nk; i++)
        if (text_kv_add(&kv, kw[i], msg, len) != 0)
            return -1;
    if (text_point_from_kv(p, &kv, quantity, msg, len) != 0)
        return -1;
    if (o->engine == CAPMOB_ENGINE_DOUBLE && !o->tol_given)
    {
        capmob_tol_set_digits(o->tol, 13);    /* what the double engine aims at, as in capmob eval */
        o->digits = 13;
    }
    return 0;
}

int
capmob_eval_text(char **header, char **row, char **error, const char *quantity, const char *keys,
                 const char *options)
{
    capmob_point_t p;
    text_opts_t o;
    text_row_t r;
    char msg[400], *kc, *oc;
    int q, status;

    *header = *row = *error = NULL;
    kc = _dup(keys != NULL ? keys : "");
    oc = _dup(options != NULL ? options : "");
    capmob_point_init(p);
    text_opts_init(&o);
    if (kc == NULL || oc == NULL)
    {
        snprintf(msg, sizeof(msg), "out of memory");
        status = CAPMOB_ERR_INPUT;
    }
    else if ((q = text_quantity(quantity != NULL ? quantity : "", msg, sizeof(msg))) < 0
             || _parse(p, &o, q, kc, oc, msg, sizeof(msg)) != 0)
        status = CAPMOB_ERR_INPUT;
    else
    {
        status = text_eval_point(&r, q, p, &o);
        if (status == CAPMOB_OK)
        {
            *header = _dup(text_row_header(q, p->phys));
            *row = text_row_format(&r);
        }
        else
            snprintf(msg, sizeof(msg), "tolerance not met: %s", r.reason);
        text_row_clear(&r);
    }
    if (status != CAPMOB_OK)
        *error = _dup(msg);
    free(kc); free(oc);
    capmob_point_clear(p);
    text_opts_clear(&o);
    return status;
}

void
capmob_free(void *ptr)
{
    free(ptr);
}
