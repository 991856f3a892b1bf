/* A quantity's table, format 1 (docs/table-format.md): the fixed input
   columns of the quantity (text/inputs.c), the value and what it cost, the
   correctly rounded doubles with their flags, the quantity's extra numbers,
   then the text columns (hex doubles, model, method, unit) and last the
   exact forms of the inputs that are not finite decimals.  Written by
   capmob run and capmob sweep; read by verify, check and merge. */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "text/text.h"

static const char *
_extra_names(int quantity, int certified)
{
    switch (quantity)
    {
        case CAPMOB_PAIR:
            return ",debye_tau";
        case CAPMOB_UR: case CAPMOB_UTHETA:
            return certified ? ",u_re,u_re_rad,u_im,u_im_rad,u_t,u_t_rad"
                             : ",u_re,u_re_err_est,u_im,u_im_err_est,u_t,u_t_err_est";
        default:
            return "";
    }
}

/* appends s to the growing string *buf of capacity *cap */
static void
_cat(char **buf, size_t *len, size_t *cap, const char *s)
{
    size_t l = strlen(s);
    if (*len + l + 1 > *cap)
    {
        *cap = 2 * (*len + l + 1);
        *buf = flint_realloc(*buf, *cap);
    }
    memcpy(*buf + *len, s, l + 1);
    *len += l;
}

char *
text_table_header(int quantity, int physical, int certified, int timing, const int *need_exact)
{
    const char **cols = text_input_columns(quantity, physical);
    size_t len = 0, cap = 256;
    char *buf = flint_malloc(cap);
    int k;
    buf[0] = '\0';
    for (k = 0; cols[k] != NULL; k++)
    {
        _cat(&buf, &len, &cap, cols[k]);
        _cat(&buf, &len, &cap, ",");
    }
    _cat(&buf, &len, &cap, certified ? "re,re_rad,im,im_rad" : "re,re_err_est,im,im_err_est");
    _cat(&buf, &len, &cap, ",terms,prec,tail_bound,re_double,im_double,re_double_ok,im_double_ok,certified");
    _cat(&buf, &len, &cap, _extra_names(quantity, certified));
    if (timing)
        _cat(&buf, &len, &cap, ",seconds");
    _cat(&buf, &len, &cap, ",re_hex,im_hex,model,method");
    if (physical)
        _cat(&buf, &len, &cap, ",unit");
    for (k = 0; cols[k] != NULL; k++)
        if (need_exact != NULL && need_exact[k])
        {
            _cat(&buf, &len, &cap, ",");
            _cat(&buf, &len, &cap, cols[k]);
            _cat(&buf, &len, &cap, "_exact");
        }
    return buf;
}

void
text_table_inputs_init(text_table_inputs_t *in, const capmob_point_t p, int quantity)
{
    in->n = text_input_count(quantity, p->phys);
    in->val = flint_malloc(in->n * sizeof(char *));
    in->exact = flint_malloc(in->n * sizeof(char *));
    in->is_decimal = flint_malloc(in->n * sizeof(int));
    text_input_values(in->val, in->exact, in->is_decimal, p, quantity);
    in->model = text_point_model(p);
}

void
text_table_inputs_clear(text_table_inputs_t *in)
{
    int k;
    for (k = 0; k < in->n; k++)
    {
        flint_free(in->val[k]);
        flint_free(in->exact[k]);
    }
    flint_free(in->val);
    flint_free(in->exact);
    flint_free(in->is_decimal);
}

char *
text_table_row(const text_table_inputs_t *in, const text_row_t *row, int timing)
{
    size_t len = 0, cap = 512;
    char *buf = flint_malloc(cap), num[64];
    int k;
    buf[0] = '\0';
    for (k = 0; k < in->n; k++)
    {
        _cat(&buf, &len, &cap, in->val[k]);
        _cat(&buf, &len, &cap, ",");
    }
    _cat(&buf, &len, &cap, row->re);
    _cat(&buf, &len, &cap, ",");
    _cat(&buf, &len, &cap, row->re_rad);
    _cat(&buf, &len, &cap, ",");
    _cat(&buf, &len, &cap, row->im);
    _cat(&buf, &len, &cap, ",");
    _cat(&buf, &len, &cap, row->im_rad);
    snprintf(num, sizeof(num), ",%ld,%ld,", (long) row->terms, (long) row->prec);
    _cat(&buf, &len, &cap, num);
    _cat(&buf, &len, &cap, row->tail);
    _cat(&buf, &len, &cap, ",");
    _cat(&buf, &len, &cap, row->re_double);
    _cat(&buf, &len, &cap, ",");
    _cat(&buf, &len, &cap, row->im_double);
    snprintf(num, sizeof(num), ",%d,%d,%d", row->re_ok, row->im_ok, row->certified);
    _cat(&buf, &len, &cap, num);
    _cat(&buf, &len, &cap, row->extra ? row->extra : "");
    if (timing)
    {
        snprintf(num, sizeof(num), ",%.6e", row->seconds);
        _cat(&buf, &len, &cap, num);
    }
    _cat(&buf, &len, &cap, ",");
    _cat(&buf, &len, &cap, row->re_hex);
    _cat(&buf, &len, &cap, ",");
    _cat(&buf, &len, &cap, row->im_hex);
    _cat(&buf, &len, &cap, ",");
    _cat(&buf, &len, &cap, in->model);
    _cat(&buf, &len, &cap, ",");
    _cat(&buf, &len, &cap, row->method);
    if (row->unit != NULL)
    {
        _cat(&buf, &len, &cap, ",");
        _cat(&buf, &len, &cap, row->unit);
    }
    return buf;
}

char *
text_table_exact_cells(const text_table_inputs_t *in, const int *need_exact)
{
    size_t len = 0, cap = 64;
    char *buf = flint_malloc(cap);
    int k;
    buf[0] = '\0';
    for (k = 0; k < in->n; k++)
        if (need_exact[k])
        {
            _cat(&buf, &len, &cap, ",");
            _cat(&buf, &len, &cap, in->exact[k]);
        }
    return buf;
}

/* ---- the column dictionary of the manifest (docs/table-format.md) */
typedef struct
{
    const char *name, *meaning, *unit, *type;
}
column_info_t;

static const column_info_t column_info[] = {
    { "b", "particle radius (b~/a reduced; metres with physical inputs)", "1 or m", "number" },
    { "h", "distance from the particle centre to the membrane (h~/a reduced; metres with physical inputs)", "1 or m", "number" },
    { "C", "Skalak ratio kappaA/kappaS", "1", "number" },
    { "beta", "reduced shear frequency 6 B eta omega h~/kappaS, B = 2/(1+C); 0: not given", "1", "number" },
    { "EB", "reduced bending modulus kappaB/(kappaS h~^2), with beta; 0: not given or no bending", "1", "number" },
    { "betaB", "reduced bending frequency 2 h~ (4 eta omega/kappaB)^(1/3); 0: not given", "1", "number" },
    { "alpha_re", "real part of the shear parameter alpha the value is computed from (0: no shear; inf: the hard-sphere limit)", "1", "number" },
    { "alpha_im", "imaginary part of alpha", "1", "number" },
    { "alphaB_re", "real part of the bending parameter alphaB the value is computed from (0: no bending; inf: infinite bending stiffness)", "1", "number" },
    { "alphaB_im", "imaginary part of alphaB", "1", "number" },
    { "theta", "polar angle of the membrane point", "rad", "number" },
    { "phase", "phase omega t of the time-domain displacement; nan: not given", "rad", "number" },
    { "tau", "reduced time t/T (docs/time-domain.md); inf: the limit", "1", "number" },
    { "a", "capsule radius", "m", "number" },
    { "eta", "fluid viscosity", "Pa s", "number" },
    { "kS", "shear modulus kappaS; 0: no shear", "N/m", "number" },
    { "kB", "bending modulus kappaB; 0: no bending", "J", "number" },
    { "omega", "angular frequency; 0: given as f", "rad/s", "number" },
    { "f", "frequency, omega = 2 pi f; 0: given as omega", "Hz", "number" },
    { "re", "real part of the value: decimal midpoint", "of the quantity", "number" },
    { "re_rad", "radius: the exact real part lies in [re - re_rad, re + re_rad] (proved)", "of the quantity", "number" },
    { "im", "imaginary part of the value: decimal midpoint", "of the quantity", "number" },
    { "im_rad", "radius of the imaginary part (proved)", "of the quantity", "number" },
    { "re_err_est", "error estimate of re (an estimating engine: not proved)", "of the quantity", "number" },
    { "im_err_est", "error estimate of im (not proved)", "of the quantity", "number" },
    { "terms", "series terms summed explicitly (0 for a closed form)", "1", "integer" },
    { "prec", "working precision of the final pass", "bit", "integer" },
    { "tail_bound", "bound on the truncated tail of the series (0: none)", "of the quantity", "number" },
    { "re_double", "the correctly rounded double of the exact real part; nan when the ball does not decide it", "of the quantity", "number" },
    { "im_double", "the correctly rounded double of the exact imaginary part; nan when undecided", "of the quantity", "number" },
    { "re_double_ok", "1 when re_double is decided, else 0", "1", "integer" },
    { "im_double_ok", "1 when im_double is decided, else 0", "1", "integer" },
    { "certified", "1: the radii are proved (engine arb); 0: estimates", "1", "integer" },
    { "debye_tau", "Debye relaxation time 15/(2(1+2C)) of the pair mobility (eta a/kappaS; seconds with physical inputs)", "eta a/kappaS or s", "number" },
    { "u_re", "real part of the scaled membrane displacement (docs/deformation.md)", "1 or m/N", "number" },
    { "u_re_rad", "radius of u_re", "1 or m/N", "number" },
    { "u_im", "imaginary part of the scaled membrane displacement", "1 or m/N", "number" },
    { "u_im_rad", "radius of u_im", "1 or m/N", "number" },
    { "u_t", "the displacement at the given phase; nan without a phase", "1 or m/N", "number" },
    { "u_t_rad", "radius of u_t", "1 or m/N", "number" },
    { "u_re_err_est", "error estimate of u_re", "1 or m/N", "number" },
    { "u_im_err_est", "error estimate of u_im", "1 or m/N", "number" },
    { "u_t_err_est", "error estimate of u_t", "1 or m/N", "number" },
    { "seconds", "wall time of the computation of the row (sweep --timing)", "s", "number" },
    { "re_hex", "re_double as a C99 hexadecimal float, or nan", "of the quantity", "text" },
    { "im_hex", "im_double as a C99 hexadecimal float, or nan", "of the quantity", "text" },
    { "model", "membrane parts present: shear, bending, both or none", "", "text" },
    { "method", "how the value was summed: direct, fraction or closed-form", "", "text" },
    { "unit", "unit of the value with physical inputs", "", "text" },
    { NULL, NULL, NULL, NULL }
};

int
text_column_describe(const char **meaning, const char **unit, const char **type, const char *name)
{
    int k;
    size_t l = strlen(name);
    for (k = 0; column_info[k].name != NULL; k++)
        if (!strcmp(column_info[k].name, name))
        {
            *meaning = column_info[k].meaning;
            *unit = column_info[k].unit;
            *type = column_info[k].type;
            return 1;
        }
    if (l > 6 && !strcmp(name + l - 6, "_exact"))
    {
        *meaning = "the exact value of the input column of that name: the decimal itself, or, when a "
                   "row's number is not a finite decimal, a fraction or multiple of pi in brackets ([2/3], "
                   "[1/2*pi]) so that no reader takes it for a number";
        *unit = "";
        *type = "text";
        return 1;
    }
    return 0;
}
