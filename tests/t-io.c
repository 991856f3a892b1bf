/* Exact input parsing and covering output:
   - decimals are exact ("0.1" is 1/10), exponents and rationals too, and bad
     strings are refused;
   - a printed midpoint plus or minus its printed radius contains the ball;
   - a correctly rounded double is reported only when the ball decides it. */
#include <string.h>
#include "testlib.h"

static int
parses_to(const char *s, slong num, ulong den)
{
    fmpq_t q, r;
    char msg[200];
    int ok;
    fmpq_init(q); fmpq_init(r);
    fmpq_set_si(r, num, den);
    ok = capmob_parse_rational(q, s, msg, sizeof(msg)) == 0 && fmpq_equal(q, r);
    fmpq_clear(q); fmpq_clear(r);
    return ok;
}

static int
refused(const char *s)
{
    fmpq_t q;
    char msg[200];
    int r;
    fmpq_init(q);
    r = capmob_parse_rational(q, s, msg, sizeof(msg)) != 0 && strlen(msg) > 0;
    fmpq_clear(q);
    return r;
}

int
main(void)
{
    static const char *bad[] = { "", "abc", "1..2", "1e", "e5", "--1", "1/0", "nan", "NaN",
                                 "inf", "-inf", "1/2/3", "0x10", "1,5", " 1", "1 ", "1e99999999", ".", "+", "2/-3" };
    flint_rand_t st;
    arb_t x, y;
    fmpq_t q;
    char *mid, *rad, msg[100];
    int i;

    flint_randinit(st);
    arb_init(x); arb_init(y); fmpq_init(q);

    CHECK(parses_to("0.1", 1, 10), "0.1");
    CHECK(parses_to("-2.50", -5, 2), "-2.50");
    CHECK(parses_to("1e-3", 1, 1000), "1e-3");
    CHECK(parses_to("1.5E+2", 150, 1), "1.5E+2");
    CHECK(parses_to(".25", 1, 4), ".25");
    CHECK(parses_to("3.", 3, 1), "3.");
    CHECK(parses_to("2/3", 2, 3), "2/3");
    CHECK(parses_to("-6/4", -3, 2), "-6/4");
    CHECK(parses_to("+7", 7, 1), "+7");
    for (i = 0; i < (int) (sizeof(bad) / sizeof(bad[0])); i++)
        CHECK(refused(bad[i]), "'%s' must be refused", bad[i]);

    for (i = 0; i < test_iterations(2000); i++)
    {
        slong digits = 1 + n_randint(st, 40);
        arb_t back;
        arb_init(back);
        arb_randtest(x, st, 200, 16);
        capmob_format_ball(&mid, &rad, x, digits);
        /* [mid - rad, mid + rad] as exact decimals, at high precision */
        capmob_parse_rational(q, mid, msg, sizeof(msg));
        arb_set_fmpq(back, q, 1000);
        capmob_parse_rational(q, rad, msg, sizeof(msg));
        arb_set_fmpq(y, q, 1000);
        arb_get_lbound_arf(arb_midref(y), y, 1000);   /* a lower bound of the printed radius */
        mag_zero(arb_radref(y));
        arb_add_error(back, y);
        CHECK(arb_contains(back, x), "digits %ld: %s +/- %s does not contain the ball", (long) digits, mid, rad);
        flint_free(mid); flint_free(rad);
        arb_clear(back);
    }

    /* doubles: exact 0.5 decides, a ball across a rounding boundary does not */
    {
        double d;
        arb_set_d(x, 0.5);
        CHECK(capmob_ball_get_double(&d, x) && d == 0.5, "0.5");
        arb_set_d(x, 1.0);
        arb_add_error_2exp_si(x, -60);
        CHECK(capmob_ball_get_double(&d, x) && d == 1.0, "1 +/- 2^-60 rounds to 1");
        arb_set_d(x, 1.0);
        arb_add_error_2exp_si(x, -40);
        CHECK(!capmob_ball_get_double(&d, x), "1 +/- 2^-40 is undetermined");
        arb_set_d(x, 1.0);
        arb_mul_2exp_si(y, x, -53);
        arb_add(x, x, y, 200);                          /* the tie 1 + 2^-53 exactly */
        arb_add_error_2exp_si(x, -80);
        CHECK(!capmob_ball_get_double(&d, x), "a ball around a tie is undetermined");
    }

    arb_clear(x); arb_clear(y); fmpq_clear(q);
    flint_randclear(st);
    return test_finish();
}
