/* Scene files: a parameter grid, the quantities wanted and the tolerance
   (docs/scenes.md).  Parsed with inih; every error names the file, the line
   and the key. */
#ifndef CAPMOB_SCENE_H
#define CAPMOB_SCENE_H

#include "text/args.h"

#define SCENE_MAX_KEYS 16
#define SCENE_MAX_GRIDS 16
#define SCENE_MAX_COLS 24
/* the longest value a grid may hold (refused beyond, never cut) */
#define SCENE_MAX_VALUE 127
#define SCENE_MAX_VALUE_STR "127"

/* one grid: keys with their value lists, the last key varying fastest */
typedef struct
{
    char name[64];
    int nkeys;
    char key[SCENE_MAX_KEYS][32];
    int line[SCENE_MAX_KEYS];
    int nvals[SCENE_MAX_KEYS];
    char **vals[SCENE_MAX_KEYS];
    int nonly;                  /* the grid's own 'quantities' (0: all of the scene's) */
    char **only;
}
scene_grid_t;

/* the most rows a table may plan (capmob run --max-rows raises it): each
   planned row holds its grid strings, about 3 KB */
#define SCENE_DEFAULT_MAX_ROWS 200000

typedef struct
{
    char path[512];
    size_t max_rows;            /* 0: SCENE_DEFAULT_MAX_ROWS */
    char *text;                 /* the file's bytes, for the manifest */
    int nquantities;
    int quantity[CAPMOB_NUM_QUANTITIES];
    int quantities_line;
    text_opts_t opts;            /* the tolerance */
    char tol_desc[128];         /* as written: "digits = 20" ... */
    int ngrids;
    scene_grid_t grid[SCENE_MAX_GRIDS];
}
scene_t;

/* one row of a quantity's table: the inputs as key=value strings */
typedef struct
{
    int n;
    char key[SCENE_MAX_KEYS + 1][32];
    char val[SCENE_MAX_KEYS + 1][128];
    int line[SCENE_MAX_KEYS + 1];
}
scene_row_t;

int scene_read(scene_t *s, const char *path, char *msg, size_t len);
/* the same from the text itself (a manifest's copy); label names it in messages */
int scene_read_text(scene_t *s, const char *label, const char *text, size_t size, char *msg, size_t len);
void scene_clear(scene_t *s);

/* The rows of a quantity's table, in order, duplicates (keys the quantity
   does not use) removed, and the table's input columns (the union over the
   grids, in order of appearance).  Returns 0, or -1 with a message naming the
   file, line and key of an invalid point. */
int scene_rows(scene_row_t **rows, size_t *nrows, char cols[][32], int *ncols,
               const scene_t *s, int quantity, char *msg, size_t len);

/* the table values of a row for the given columns (h resolved from h_over_b) */
void scene_row_values(char vals[][128], const scene_row_t *r, char cols[][32], int ncols);

/* a point's identity in a table: the exact forms of its input columns and
   its model, malloc'ed (two rows at one point have one key) */
char *scene_point_key(const capmob_point_t p, int quantity);

/* a row's point (with the row's model) */
int scene_row_point(capmob_point_t p, const scene_row_t *r, int quantity, const scene_t *s,
                    char *msg, size_t len);

#endif
