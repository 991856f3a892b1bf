/* The text API (capmob_eval_text) for other languages: a row whose ball holds
   the paper's hardSphere closed form (an independent value), bad keys and
   options refused with the key named, a tolerance not met with the reason. */
#include <string.h>
#include "testlib.h"

/* the n-th comma-separated field of s into out */
static void
_field(char *out, size_t len, const char *s, int n)
{
    const char *p = s;
    size_t k;
    while (n-- > 0 && (p = strchr(p, ',')) != NULL)
        p++;
    k = p ? strcspn(p, ",") : 0;
    if (k >= len)
        k = len - 1;
    memcpy(out, p ? p : "", k);
    out[k] = '\0';
}

int
main(void)
{
    char *header, *row, *error, re[128], rad[128], msg[64];
    arb_t x, t, u, hs, ball;
    fmpq_t q;
    int s;

    /* alpha = inf at b = 1/10, h = 1/5: hardSphere, -x^3 (15 - 7x^2 + x^4)/(4 (1 - x^2)) b/R, x = 1/R */
    s = capmob_eval_text(&header, &row, &error, "self", "b=1/10 h=1/5 alpha=inf", "--digits 25");
    CHECK(s == CAPMOB_OK && header != NULL && row != NULL && error == NULL, "status %d: %s", s, error ? error : "");
    if (s == CAPMOB_OK)
    {
        CHECK(strncmp(header, "re,re_rad,im,im_rad,terms,", 26) == 0, "header '%s'", header);
        CHECK(strchr(row, '\n') == NULL, "a newline in the row");
        arb_init(x); arb_init(t); arb_init(u); arb_init(hs); arb_init(ball); fmpq_init(q);
        arb_set_ui(x, 5);
        arb_div_ui(x, x, 6, 128);                              /* x = 1/R = 5/6 */
        arb_sqr(t, x, 128);
        arb_mul_si(u, t, -7, 128);
        arb_add_ui(u, u, 15, 128);
        arb_addmul(u, t, t, 128);                              /* 15 - 7x^2 + x^4 */
        arb_pow_ui(hs, x, 3, 128);
        arb_mul(hs, hs, u, 128);
        arb_sub_ui(u, t, 1, 128);
        arb_neg(u, u);
        arb_mul_2exp_si(u, u, 2);
        arb_div(hs, hs, u, 128);
        arb_neg(hs, hs);
        arb_mul(hs, hs, x, 128);                               /* b/R = x/10 */
        arb_div_ui(hs, hs, 10, 128);
        _field(re, sizeof(re), row, 0);
        _field(rad, sizeof(rad), row, 1);
        CHECK(capmob_parse_rational(q, re, msg, sizeof(msg)) == 0, "re '%s'", re);
        arb_set_fmpq(ball, q, 256);
        CHECK(capmob_parse_rational(q, rad, msg, sizeof(msg)) == 0, "re_rad '%s'", rad);
        arb_set_fmpq(t, q, 256);
        arb_add_error(ball, t);
        CHECK(arb_overlaps(ball, hs), "row %s against hardSphere %s", row, arb_get_str(hs, 30, 0));
        arb_clear(x); arb_clear(t); arb_clear(u); arb_clear(hs); arb_clear(ball); fmpq_clear(q);
    }
    capmob_free(header); capmob_free(row); capmob_free(error);

    /* a key the quantity does not use, a typo, an unknown option, no options */
    s = capmob_eval_text(&header, &row, &error, "self", "b=1/10 h=1/5 beta=1 theta=1", NULL);
    CHECK(s == CAPMOB_ERR_INPUT && error != NULL && strstr(error, "theta") && row == NULL, "theta: %d %s", s, error);
    capmob_free(error);
    s = capmob_eval_text(&header, &row, &error, "self", "b=1/10 h=1/5 bta=1", NULL);
    CHECK(s == CAPMOB_ERR_INPUT && error != NULL && strstr(error, "bta"), "bta: %d %s", s, error);
    capmob_free(error);
    s = capmob_eval_text(&header, &row, &error, "self", "b=1/10 h=1/5 beta=1", "--digits");
    CHECK(s == CAPMOB_ERR_INPUT && error != NULL && strstr(error, "--digits"), "--digits: %d %s", s, error);
    capmob_free(error);
    s = capmob_eval_text(&header, &row, &error, "selff", "b=1/10 h=1/5 beta=1", "");
    CHECK(s == CAPMOB_ERR_INPUT && error != NULL && strstr(error, "selff"), "selff: %d %s", s, error);
    capmob_free(error);
    /* the tolerance cannot be met within the term limit: the reason, no row */
    s = capmob_eval_text(&header, &row, &error, "self", "b=1/2000 h=1/1000 beta=1",
                         "--method direct --max-terms 100");
    CHECK(s == CAPMOB_ERR_TOLERANCE && row == NULL && error != NULL && strstr(error, "max-terms"),
          "max-terms: %d %s", s, error);
    capmob_free(error);
    return test_finish();
}
