/* Versions of the libraries capmob runs on, for provenance. */
#include <stdio.h>
#include <gmp.h>
#include <mpfr.h>
#include <mpc.h>
#include "core/core.h"

const char *
capmob_library_versions(void)
{
    static char buf[256];
#if __FLINT_RELEASE >= 30000
    snprintf(buf, sizeof(buf), "flint %s (with arb)\nmpfr %s\nmpc %s\ngmp %s\n",
             flint_version, mpfr_get_version(), mpc_get_version(), gmp_version);
#else
    snprintf(buf, sizeof(buf), "flint %s\narb %s\nmpfr %s\nmpc %s\ngmp %s\n",
             flint_version, arb_version, mpfr_get_version(), mpc_get_version(), gmp_version);
#endif
    return buf;
}
