/* capmob: the command-line tool. */

#include <stdio.h>
#include <string.h>
#include "cli/cli.h"

static void
_usage(FILE *f)
{
    fprintf(f,
        "capmob %s: certified hydrodynamic mobility of a particle near a spherical elastic capsule\n"
        "\n"
        "usage: capmob COMMAND ...\n"
        "  eval QUANTITY key=value ...   one certified point, as CSV (see 'capmob eval --help')\n"
        "  sweep QUANTITY key=value ...  a certified table over swept keys ('capmob sweep --help')\n"
        "  run SCENE -o DIR              certified tables and a manifest for a scene file\n"
        "  merge DIR... -o OUT           join the shards of a run (run --shard K/N)\n"
        "  check DIR [--every K]         check a run's tables: checksums, recomputed rows\n"
        "  stability SCENE               a Markdown report: precision, bits lost, time per point\n"
        "  planar-study [--b-min B]      convergence towards the planar membrane (term counts, differences)\n"
        "  terms key=value ... | --paper term counts: the paper's estimate, the proved bound, the truth\n"
        "  peaks key=value ... | --table certified maxima of Im dmu/mu0 over beta (Fig. 3)\n"
        "  verify REFERENCE CANDIDATE    check another implementation against a certified table\n"
        "  bench [--quick|--near-plane]  median compute time per point; a sample near the plane\n"
        "  report [--plot FILE]          error against run time: engines, methods, b = 1e-1..1e-6\n"
        "  version                       versions of capmob and of the libraries it uses\n"
        "\n"
        "Quantities: self (dmu/mu0), pair (6 pi eta a mu12), ur, utheta (membrane velocity),\n"
        "            planar-self (the planar-membrane reference); in time (docs/time-domain.md):\n"
        "            self-kernel, self-step, self-msd, self-msd-exponent, self-spectrum, planar-step, ...\n"
        "Conventions: docs/definitions.md; method and proofs: docs/.\n", CAPMOB_VERSION);
}

static const char *const commands[] = {
    "eval", "sweep", "run", "merge", "check", "stability", "planar-study", "verify", "terms", "peaks",
    "bench", "report", "version", NULL
};

static int
_dispatch(int argc, char **argv);

int
main(int argc, char **argv)
{
    int ret, n = argc;
    char **args;
    if (argc >= 2 && (!strcmp(argv[1], "run") || !strcmp(argv[1], "merge") || !strcmp(argv[1], "check")
                      || !strcmp(argv[1], "verify")))
    {
        args = cli_normalize_args(&n, argv);
        ret = _dispatch(n, args);
        cli_free_args(n, args);
        return ret;
    }
    return _dispatch(argc, argv);
}

static int
_dispatch(int argc, char **argv)
{
    int ret;
    if (argc < 2)
    {
        _usage(stderr);
        return 2;
    }
    if (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h") || !strcmp(argv[1], "help"))
    {
        _usage(stdout);
        return 0;
    }
    if (!strcmp(argv[1], "version") || !strcmp(argv[1], "--version") || !strcmp(argv[1], "-V"))
    {
        printf("capmob %s\n%s", CAPMOB_VERSION, capmob_library_versions());
        return 0;
    }
    if (!strcmp(argv[1], "eval"))
        ret = cmd_eval(argc, argv);
    else if (!strcmp(argv[1], "sweep"))
        ret = cmd_sweep(argc, argv);
    else if (!strcmp(argv[1], "run"))
        ret = cmd_run(argc, argv);
    else if (!strcmp(argv[1], "planar-study"))
        ret = cmd_planar_study(argc, argv);
    else if (!strcmp(argv[1], "stability"))
        ret = cmd_stability(argc, argv);
    else if (!strcmp(argv[1], "check"))
        ret = cmd_check(argc, argv);
    else if (!strcmp(argv[1], "merge"))
        ret = cmd_merge(argc, argv);
    else if (!strcmp(argv[1], "verify"))
        ret = cmd_verify(argc, argv);
    else if (!strcmp(argv[1], "peaks"))
        ret = cmd_peaks(argc, argv);
    else if (!strcmp(argv[1], "terms"))
        ret = cmd_terms(argc, argv);
    else if (!strcmp(argv[1], "bench"))
        ret = cmd_bench(argc, argv);
    else if (!strcmp(argv[1], "report"))
        ret = cmd_report(argc, argv);
    else
    {
        const char *near = text_suggest(argv[1], commands);
        fprintf(stderr, "capmob: error: unknown command '%s'%s%s%s (eval, sweep, run, merge, check, stability, "
                "planar-study, verify, terms, peaks, bench, report, version; --help)\n", argv[1],
                near ? ": did you mean '" : "", near ? near : "", near ? "'?" : "");
        ret = 2;
    }
    flint_cleanup();
    return ret;
}
