/* Every listed column of a CSV is read whole by C's strtod (the reader of
   C, C++ and Fortran codes): strtod CSV COL... exits 0, or 1 naming the
   first cell it does not consume.  A test helper of table_readers.py. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int
main(int argc, char **argv)
{
    FILE *f;
    char line[1 << 16];
    long row = 0;
    if (argc < 2 || (f = fopen(argv[1], "r")) == NULL)
        return fprintf(stderr, "usage: strtod-cells CSV COL...\n"), 2;
    while (fgets(line, sizeof(line), f) != NULL)
    {
        char *cell[256], *p = line, *end;
        int n = 0, k;
        if (strchr(line, '\n') == NULL)
            return printf("line %ld longer than the buffer\n", row + 1), 1;
        line[strcspn(line, "\r\n")] = '\0';
        for (cell[n++] = p; (p = strchr(p, ',')) != NULL && n < 256; cell[n++] = ++p)
            *p = '\0';
        if (row++ == 0)
            continue;
        for (k = 2; k < argc; k++)
        {
            int c = atoi(argv[k]);
            if (c >= n)
                return printf("line %ld has no column %d\n", row, c + 1), 1;
            strtod(cell[c], &end);
            if (*cell[c] == '\0' || *end != '\0')
                return printf("line %ld, column %d: strtod reads '%s' only up to '%s'\n", row, c + 1, cell[c], end), 1;
        }
    }
    fclose(f);
    return 0;
}
