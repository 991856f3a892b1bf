/* libFuzzer target: the scene parser and planner on arbitrary bytes.
   Any input must give a clean error or a valid scene; never a crash, a
   sanitizer report or a hang.  Build and run: tests/fuzz.sh. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "io/scene.h"

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    scene_t s;
    char msg[600];
    int q;
    if (size > 4096)
        return 0;
    if (scene_read_text(&s, "fuzz.ini", (const char *) data, size, msg, sizeof(msg)) == 0)
    {
        for (q = 0; q < s.nquantities; q++)
        {
            scene_row_t *rows = NULL;
            size_t n = 0;
            char cols[SCENE_MAX_COLS][32];
            int nc;
            if (scene_rows(&rows, &n, cols, &nc, &s, s.quantity[q], msg, sizeof(msg)) == 0)
                free(rows);
        }
    }
    if (s.text != NULL)
        scene_clear(&s);
    return 0;
}
