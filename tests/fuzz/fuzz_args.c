/* libFuzzer target: the eval argument parser (key=value pairs and options) on
   arbitrary words, split at spaces; the first word picks the quantity.  Any
   input must be accepted or refused with a message; never a crash.  The point
   is only parsed, not computed (that is what the other tests do). */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "text/args.h"

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *buf, *argv[32], *tok, *save = NULL, msg[400];
    int argc = 0, i, quantity;
    text_kv_t kv;
    text_opts_t o;
    capmob_point_t p;
    if (size > 2048)
        return 0;
    buf = malloc(size + 1);
    memcpy(buf, data, size);
    buf[size] = '\0';
    for (tok = strtok_r(buf, " \n\t", &save); tok != NULL && argc < 32; tok = strtok_r(NULL, " \n\t", &save))
        argv[argc++] = tok;
    if (argc == 0)
    {
        free(buf);
        return 0;
    }
    memset(&kv, 0, sizeof(kv));
    text_opts_init(&o);
    capmob_point_init(p);
    quantity = text_quantity(argv[0], msg, sizeof(msg));
    if (quantity >= 0)
    {
        int bad = 0;
        for (i = 1; i < argc && !bad; i++)
        {
            int r = text_opts_parse_argv(&o, argc, argv, &i, msg, sizeof(msg));
            if (r < 0 || (r == 1 && text_kv_add(&kv, argv[i], msg, sizeof(msg)) != 0))
                bad = 1;
        }
        if (!bad)
            text_point_from_kv(p, &kv, quantity, msg, sizeof(msg));
    }
    capmob_point_clear(p);
    text_opts_clear(&o);
    free(buf);
    return 0;
}
