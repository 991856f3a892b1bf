"""python3 -m capmob verify REFERENCE.csv CANDIDATE.csv [--rel-tol X] [--abs-tol X] [--max-ulps U]
python3 -m capmob eval QUANTITY key=value ... [--digits D] [--engine E] ..."""
import sys

import capmob


def _verify(args):
    opts = {"--rel-tol": "1e-12", "--abs-tol": "0", "--max-ulps": None}
    files = []
    i = 0
    while i < len(args):
        if args[i] in opts and i + 1 < len(args):
            opts[args[i]] = args[i + 1]
            i += 2
        elif args[i].startswith("-"):
            print("capmob: error: unknown option '%s'" % args[i], file=sys.stderr)
            return 2
        else:
            files.append(args[i])
            i += 1
    if len(files) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        capmob.assert_matches(files[0], files[1], rel_tol=opts["--rel-tol"], abs_tol=opts["--abs-tol"],
                              max_ulps=opts["--max-ulps"])
    except AssertionError as e:
        print(e)
        print("result: FAIL")
        return 1
    except (OSError, ValueError) as e:
        print("capmob: error: %s" % e, file=sys.stderr)
        return 2
    print("result: PASS")
    return 0


def _eval(args):
    if not args:
        print(__doc__, file=sys.stderr)
        return 2
    keys, opts, i = {}, {}, 1
    names = {"--digits": "digits", "--rel-tol": "rel_tol", "--abs-tol": "abs_tol", "--engine": "engine",
             "--method": "method", "--max-terms": "max_terms"}
    while i < len(args):
        a = args[i]
        if a in names and i + 1 < len(args):
            opts[names[a]] = args[i + 1]
            i += 2
        elif "=" in a:
            k, v = a.split("=", 1)
            keys[k] = v
            i += 1
        else:
            print("capmob: error: '%s' is neither key=value nor an option" % a, file=sys.stderr)
            return 2
    try:
        r = capmob.eval(args[0], **opts, **keys)
    except capmob.CapmobError as e:
        print("capmob: %s" % e, file=sys.stderr)
        return 2 if e.status == 2 else 1
    print(",".join(r.columns))
    print(",".join(r.columns.values()))
    return 0


def main(argv):
    if len(argv) >= 1 and argv[0] == "verify":
        return _verify(argv[1:])
    if len(argv) >= 1 and argv[0] == "eval":
        return _eval(argv[1:])
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
