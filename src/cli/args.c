/* The option spellings every command accepts (issue 18): GNU --opt=value,
   and the usual short forms, rewritten to the long forms the commands
   parse, before they parse. */

#include <stdlib.h>
#include <string.h>
#include "io/alloc.h"
#include "cli/cli.h"

static const char *const short_forms[][2] = {
    { "-j", "--jobs" }, { "-q", "--no-progress" }, { "--quiet", "--no-progress" },
    { "--output", "-o" }, { "-V", "--version" }, { NULL, NULL }
};

/* the long form of a spelling (itself when it has none) */
static const char *
_long_form(const char *a)
{
    int k;
    for (k = 0; short_forms[k][0] != NULL; k++)
        if (!strcmp(a, short_forms[k][0]))
            return short_forms[k][1];
    return a;
}

char **
cli_normalize_args(int *argc, char **argv)
{
    char **out = io_calloc(2 * (size_t) *argc + 1, sizeof(char *));
    int i, n = 0;
    for (i = 0; i < *argc; i++)
    {
        const char *a = argv[i], *eq = strchr(a, '=');
        char name[64];
        if (i >= 2 && a[0] == '-' && a[1] == '-' && eq != NULL && (size_t) (eq - a) < sizeof(name))
        {
            memcpy(name, a, eq - a);
            name[eq - a] = '\0';
            out[n++] = io_strdup(_long_form(name));   /* --opt=value: two words */
            out[n++] = io_strdup(eq + 1);
            continue;
        }
        out[n++] = io_strdup(i < 2 ? a : _long_form(a));
    }
    out[n] = NULL;
    *argc = n;
    return out;
}

void
cli_free_args(int argc, char **argv)
{
    int i;
    for (i = 0; i < argc; i++)
        free(argv[i]);
    free(argv);
}
