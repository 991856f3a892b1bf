#!/usr/bin/env bash
# The command line: the eval contract (header, one row, exit 0) and bad input
# refused with a non-zero exit, a message naming the key, and nothing on
# stdout.  Usage: cli.sh PATH/TO/capmob
set -u
capmob=$1
pass=0 fail=0
out=$(mktemp) err=$(mktemp)
trap 'rm -f "$out" "$err"' EXIT

ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }

# refuse WORD ARGS...: non-zero exit, WORD in stderr, empty stdout
refuse() {
    local word=$1; shift
    timeout 120 "$capmob" "$@" >"$out" 2>"$err"
    local rc=$?
    if [ $rc -ne 0 ] && [ $rc -ne 124 ] && grep -q -- "$word" "$err" && [ ! -s "$out" ] && ! grep -qi "segmentation\|abort" "$err"; then
        ok
    else
        bad "capmob $* -> rc=$rc, stderr: $(cat "$err"), stdout: $(head -c 200 "$out")"
    fi
}

base="b=1/10 h=1/5"
refuse "'b'" eval self b=1/5 h=1/5 beta=1                 # b >= h
refuse "'b'" eval self b=1/2 h=1/5 beta=1
refuse "'h'" eval self b=1/10 h=0 beta=1                  # h <= 0
refuse "'h'" eval self b=1/10 h=-1 beta=1
refuse "'b'" eval self b=0 h=1/5 beta=1                   # b <= 0
refuse "'b'" eval self b=-0.1 h=1/5 beta=1
refuse "'C'" eval self $base C=-1 beta=1                  # C < 0
# the supported range (docs/definitions.md, "Range"), refused at once: these
# had run for minutes before failing (issue 15)
refuse "outside the supported range \[1e-30, 1e30\]" eval self $base beta=1e999999
refuse "the limit alpha=0 (no shear)" eval self $base beta=1e100
refuse "the limit alpha=inf (the hard sphere)" eval self $base alpha=0,-1e31
refuse "|alphaB| is outside the supported range \[1e-45, 1e300\]" eval self $base alphaB=0,1e-60
refuse "'h': h is beyond the supported range h <= 1e12" eval ur h=1e300 beta=1 theta=1
refuse "'h': h is below the supported range" eval self b=1e-300 h=2e-300 beta=1
# one grammar (issue 18, part): --opt=value, unknown options in any position,
# "did you mean" for keys and options, the fix named in the message
"$capmob" eval self $base beta=1 --digits=12 >"$out" 2>"$err" && [ "$(tail -1 "$out" | cut -d, -f1 | cut -c1-13)" = "-7.0757990980" ] \
    && ok || bad "--digits=12: $(cat "$out" "$err")"
refuse "unknown option '--no-header'" eval self $base beta=1 --no-header
refuse "did you mean '--rel-tol'" eval self $base beta=1 --reltol 1e-5
refuse "did you mean 'beta'" eval self $base bta=1
refuse "use --digits 13 or less with --engine double" eval self $base beta=1 --engine double --digits 20
refuse "use --digits 13 or less with --engine double" sweep self $base --list beta=1,2 --engine double --digits 20
"$capmob" sweep self $base --list beta=1,2 --engine double >"$out" 2>"$err" && [ "$(wc -l <"$out")" -eq 3 ] \
    && ok || bad "sweep --engine double takes 13 digits by default: $(cat "$err")"
"$capmob" eval self $base beta=1 --help >"$out" 2>&1 && grep -q "^usage: capmob eval" "$out" && ok || bad "--help after the keys"
# a direct sum predictably past max_terms is refused at once, with the
# estimate (b = 1e-8 had summed 5e7 terms for minutes); the failed rows of
# --keep-going are nan +- inf, never an uncomputed 0 +- 0
refuse "the direct sum needs about" eval self b=1e-8 h=2e-8 beta=1 --method direct
"$capmob" sweep self b=1e-8 h=2e-8 --list beta=1,2 --method direct --keep-going --digits 20 >"$out" 2>"$err"
[ "$(tail -n +2 "$out" | cut -d, -f11-14 | sort -u)" = "nan,inf,nan,inf" ] && ok || bad "failed rows: $(cat "$out")"
# terms takes --abs-tol like every command (--eps stays), in decimals
"$capmob" terms b=0.1 h=0.2 beta=1 --abs-tol 1e-6 >"$out" 2>"$err" && [ "$(tail -1 "$out")" = "$("$capmob" terms b=1/10 h=1/5 beta=1 --eps 0.000001 | tail -1)" ] \
    && tail -1 "$out" | grep -q '^point,1e-1,2e-1,1e-6,' && ok || bad "terms --abs-tol: $(cat "$out" "$err")"
refuse "did you mean '--abs-tol'" terms b=0.1 h=0.2 beta=1 --abstol 1e-6
# planar-study --h-over-b and --model (issue 18)
"$capmob" planar-study --b-min 1e-3 --digits 10 --h-over-b 3 --model bending >"$out" 2>"$err" \
    && [ "$(tail -n +2 "$out" | cut -d, -f5 | sort -u)" = "bending" ] && tail -n +2 "$out" | head -1 | grep -q '^1e-1,3e-1,' \
    && ok || bad "planar-study --h-over-b 3 --model bending: $(head -3 "$out") $(cat "$err")"
# sweep over a product of keys, on threads, and --keep-going (issue 18)
"$capmob" sweep self b=1/10 --list h=0.2,0.3 --list beta=1,2,3 --digits 10 >"$out" 2>"$err" \
    && [ "$(tail -n +2 "$out" | cut -d, -f2,4 | tr '\n' ' ')" = "2e-1,1e0 2e-1,2e0 2e-1,3e0 3e-1,1e0 3e-1,2e0 3e-1,3e0 " ] \
    && ok || bad "sweep over h x beta: $(cat "$out" "$err")"
"$capmob" sweep self b=1/10 --list h=0.2,0.3 --list beta=1,2,3 --digits 10 -j 2 >"$out.j2" 2>"$err" && cmp -s "$out" "$out.j2" \
    && ok || bad "sweep -j 2 wrote other bytes: $(cat "$err")"
"$capmob" sweep self b=1/10 h=1/5 --list beta=1,2 --digits 20 --max-terms 3 >"$out" 2>"$err"; rc=$?
[ $rc -eq 1 ] && [ ! -s "$out" ] && grep -q "at beta=1:" "$err" && ok || bad "a failed point without --keep-going: rc=$rc $(cat "$out" "$err")"
"$capmob" sweep self b=1/10 h=1/5 --list beta=1,2 --digits 20 --max-terms 3 --keep-going >"$out" 2>"$err"; rc=$?
[ $rc -eq 1 ] && head -1 "$out" | grep -q ',status,reason$' && [ "$(grep -c ',failed,' "$out")" -eq 2 ] \
    && ok || bad "--keep-going: rc=$rc $(cat "$out" "$err")"
"$capmob" sweep self b=1/10 h=1/5 --list beta=1,2 --list beta=3 >"$out" 2>"$err" && bad "a key swept twice" \
    || { grep -q "swept twice" "$err" && ok || bad "a key swept twice: $(cat "$err")"; }
# plots in the format of their extension, checked by their magic bytes; an
# unknown extension or an unwritable path exits non-zero (--png x.svg had
# written PNG bytes, and a failed plot had exited 0) (issue 18)
pd=$(mktemp -d)
for ext in png svg pdf; do
    "$capmob" planar-study --b-min 1e-4 --digits 10 --plot "$pd/p.$ext" >/dev/null 2>"$err" || bad "planar-study --plot p.$ext: $(cat "$err")"
done
[ "$(head -c 4 "$pd/p.png" | od -An -tx1 | tr -d ' \n')" = "89504e47" ] && grep -q "<svg" "$pd/p.svg" && [ "$(head -c 4 "$pd/p.pdf")" = "%PDF" ] \
    && ok || bad "the plots' formats: $(file "$pd"/p.* 2>/dev/null)"
refuse "the plot's format comes from its extension" planar-study --plot "$pd/p.jpg"
"$capmob" planar-study --b-min 1e-4 --digits 10 --plot /nonexistent/dir/p.png >"$out" 2>"$err" && bad "a plot into a missing directory exited 0" \
    || { grep -q "cannot write the plot here" "$err" && [ ! -s "$out" ] && ok || bad "an unwritable plot, refused before computing: $(cat "$err")"; }
rm -rf "$pd"
# |alpha| = 8e19 by the closed form (the direct sum had run for 6 minutes):
# within 1e-15 of the hard sphere, as O(1/|alpha|) says
v1=$(timeout 60 "$capmob" eval self $base beta=1e-20 --digits 20 | tail -1 | cut -d, -f1)
v2=$("$capmob" eval self $base alpha=inf --digits 20 | tail -1 | cut -d, -f1)
[ -n "$v1" ] && [ "$(echo "scale = 40; d = ($v1) - ($v2); if (d < 0) d = -d; m = $v2; if (m < 0) m = -m; d < 10^-15 * m" \
    | sed 's/\([0-9]\)e\([-+]*[0-9]*\)/\1*10^(\2)/g' | bc -l)" = 1 ] \
    && ok || bad "beta = 1e-20 against the hard sphere: '$v1' vs '$v2'"
refuse "'beta'" eval self $base beta=0                    # beta <= 0
refuse "'beta'" eval self $base beta=-2
refuse "'EB'" eval self $base beta=1 EB=-1                # EB < 0
refuse "'betaB'" eval self $base betaB=0
refuse "'b'" eval self b=nan h=1/5 beta=1                 # NaN
refuse "'beta'" eval self $base beta=NaN
refuse "'h'" eval self b=1/10 h=inf beta=1                # inf where finite only
refuse "'beta'" eval self $base beta=inf
refuse "'C'" eval self $base C=inf beta=1
refuse "'b'" eval self b=abc h=1/5 beta=1                 # does not parse
refuse "'beta'" eval self $base beta=1.2.3
refuse "'alpha'" eval self $base alpha=1,x
refuse "'x'" eval self $base beta=1 x=2                   # unknown key
refuse "'alpha'" eval self $base alpha=1 beta=1           # same quantity twice
refuse "'alphaB'" eval self $base beta=1 alphaB=1 EB=1
refuse "'EB'" eval self $base beta=1 EB=1 betaB=1
refuse "'b'" eval self $base b=1/20 beta=1                # a key twice
refuse "'b'" eval self h=1/5 beta=1                       # missing key
refuse "'h'" eval self b=1/10 beta=1
refuse "beta" eval self $base                             # no membrane at all
refuse "'EB'" eval self $base EB=1                        # EB without beta
refuse "'theta'" eval self $base beta=1 theta=1           # a key self does not use
refuse "'nonsense'" eval nonsense $base beta=1            # unknown quantity
refuse "'--digits'" eval self $base beta=1 --digits 0      # nonsensical digits
refuse "'--digits'" eval self $base beta=1 --digits abc
refuse "'--digits'" eval self $base beta=1 --digits 2.5
refuse "'--digits'" eval self $base beta=1 --digits -3
refuse "'--digits'" eval self $base beta=1 --digits
refuse "'--rel-tol'" eval self $base beta=1 --rel-tol 0
refuse "'--rel-tol'" eval self $base beta=1 --rel-tol 2
refuse "'--abs-tol'" eval self $base beta=1 --abs-tol -1
refuse "'--engine'" eval self $base beta=1 --engine quantum
refuse "'--bogus'" eval self $base beta=1 --bogus 1
refuse "alpha" eval self $base alpha=inf alphaB=inf        # ambiguous double limit
refuse "unknown command" frobnicate
refuse "max-terms" eval self b=1/2000 h=1/1000 beta=1 --method direct --max-terms 100   # cannot be met: says why
refuse "method" eval self b=1/10 h=1/5 beta=1 --method closed   # unknown method: names the option

# the other quantities' keys
refuse "'b'" eval pair b=1/10 h=1/5 beta=1                   # pair does not use b
refuse "'theta'" eval ur h=1/5 beta=1                         # missing theta
refuse "'theta'" eval utheta h=1/5 beta=1 theta=4             # theta > pi
refuse "'theta'" eval utheta h=1/5 beta=1 theta=-0.1          # theta < 0
refuse "'theta'" eval ur h=1/5 beta=1 theta=2pi
refuse "'theta'" eval ur h=1/5 beta=1 theta=pi/0
refuse "'theta'" eval ur h=1/5 beta=1 theta=pie
refuse "'phase'" eval self b=1/10 h=1/5 beta=1 phase=1       # self does not use phase
refuse "'alpha'" eval planar-self b=1/10 h=1/5 alpha=1       # the plane takes beta/betaB
refuse "'b'" eval planar-self h=1/5 beta=1
for q in "pair h=1/5 beta=1" "ur h=1/5 beta=1 theta=pi/3 phase=pi/2" "utheta h=1/5 beta=1 EB=1 theta=0.5" \
         "planar-self b=1/10 h=1/5 beta=1 EB=2/3"; do
    "$capmob" eval $q >"$out" 2>"$err" && [ "$(wc -l <"$out")" -eq 2 ] \
        && [ "$(tail -1 "$out" | awk -F, '{print NF}')" -eq "$(head -1 "$out" | awk -F, '{print NF}')" ] \
        && ok || bad "eval $q: $(cat "$out" "$err")"
done
"$capmob" eval pair h=1/5 C=1 beta=1 >"$out" && head -1 "$out" | grep -q ',debye_tau$' \
    && tail -1 "$out" | grep -q ',2.5e0$' && ok || bad "pair reports the Debye time 15/(2(1+2C)) = 5/2"
"$capmob" eval utheta h=1/5 beta=1 theta=pi >"$out" && tail -1 "$out" | grep -q '^0,0,0,0,' \
    && ok || bad "U_theta(pi) is an exact 0: $(cat "$out")"

# physical inputs
phys="a=1e-6 b=1e-7 h=2e-7 eta=1e-3 kS=5e-6"
refuse "'omega'" eval self $phys                              # no frequency
refuse "'omega'" eval self $phys omega=1 f=1                  # both
refuse "'a'" eval self b=1e-7 h=2e-7 eta=1e-3 kS=5e-6 omega=1  # no capsule radius
refuse "'eta'" eval self $phys omega=1 eta=0
refuse "'eta'" eval self a=1e-6 b=1e-7 h=2e-7 eta=-1 kS=5e-6 omega=1
refuse "'kS'" eval self a=1e-6 b=1e-7 h=2e-7 eta=1e-3 kS=-1 omega=1
refuse "'f'" eval self $phys f=0
refuse "'beta'" eval self $phys omega=1 beta=1               # mixed reduced and physical
refuse "'kS'" eval self a=1e-6 b=1e-7 h=2e-7 eta=1e-3 omega=1  # no membrane
"$capmob" eval self $phys omega=10 >"$out" && head -1 "$out" | grep -q ',unit$' \
    && tail -1 "$out" | grep -q ',s/kg$' && ok || bad "physical self in s/kg: $(cat "$out")"
"$capmob" eval ur a=1e-6 h=2e-7 eta=1e-3 kS=5e-6 kB=1e-18 f=100 theta=pi/4 >"$out" \
    && tail -1 "$out" | grep -q ',m/N$' && ok || bad "physical ur in m/N: $(cat "$out")"

# the contract: header + one row, the columns in order, exit 0
"$capmob" eval self $base C=1 beta=1 >"$out" 2>"$err"
rc=$?
if [ $rc -eq 0 ] && [ "$(wc -l <"$out")" -eq 2 ] \
   && head -1 "$out" | grep -q '^re,re_rad,im,im_rad,terms,seconds,' \
   && [ "$(tail -1 "$out" | awk -F, '{print NF}')" -eq "$(head -1 "$out" | awk -F, '{print NF}')" ]; then
    ok
else
    bad "eval self: rc=$rc $(cat "$out" "$err")"
fi
# the radii meet the tolerance: re_rad <= 1e-30 |z| (checked with bc, independently of the tool)
row=$(tail -1 "$out")
IFS=, read -r re rr im ir _ <<<"$row"
tobc() { echo "$1" | sed -E 's/[eE]\+?(-?[0-9]+)/*10^(\1)/'; }
chk=$(echo "scale=80; re=$(tobc "$re"); im=$(tobc "$im"); z=sqrt(re^2+im^2); ($(tobc "$rr") <= z*10^(-30)) && ($(tobc "$ir") <= z*10^(-30))" | bc -l)
[ "$chk" = 1 ] && ok || bad "radii $rr, $ir not within 1e-30 |z| for $re, $im"

# --help exits 0 and says how to call
"$capmob" --help >"$out" 2>&1 && grep -q "eval" "$out" && ok || bad "--help"
"$capmob" eval --help >"$out" 2>&1 && grep -q "key" "$out" && ok || bad "eval --help"

# sweep: all points or none
"$capmob" sweep self $base C=1 --log beta=1e-2:1e2:5 --digits 10 >"$out" 2>"$err" \
    && [ "$(wc -l <"$out")" -eq 6 ] && ok || bad "sweep: $(cat "$err")"
refuse "'beta'" sweep self $base --list beta=1,-1,2

# the closed form at b = 1e-6, its method column, and the direct sum refused
# there for its term count; the report runs and certifies its arb rows
"$capmob" eval self b=1/1000000 h=2/1000000 beta=1 >"$out" 2>"$err" \
    && tail -1 "$out" | grep -q ",fraction$" && ok || bad "eval at b = 1e-6: $(cat "$err")"
refuse "max-terms" eval self b=1/1000000 h=2/1000000 beta=1 --method direct --max-terms 100000
"$capmob" report --quick >"$out" 2>"$err" && grep -q "^arb,fraction,1e-6,30,.*,certified$" "$out" \
    && ! grep -q "failed" "$out" && ok || bad "report --quick: $(cat "$err")"
refuse "'--b-min'" planar-study --b-min -1

# issue 12: the term limit is the proved integer range, 2^40, and says so
refuse "1099511627776" eval self $base beta=1 --max-terms 1099511627777
refuse "1099511627776" eval self $base beta=1 --max-terms 1e18
# auto's fallback to the direct sum runs with its own term limit: a closed
# form that cannot be certified (a real pole near n = 2e5) and a direct sum
# the double estimate puts at 7.7e5 terms while it needs 6e6; this printed a
# certified -1.0423e-2 (truth -0.01052811218083) when the terms overflowed
refuse "method direct" eval self b=1e-7 h=3e-6 alpha=-1/100003 --rel-tol 1e-2
# a relative tolerance below the double range prints its digits (a cast of
# -log10(0) had made it 1 digit and refused the value)
"$capmob" eval self $base beta=1 --rel-tol 1e-400 >"$out" 2>"$err" \
    && [ "$(tail -1 "$out" | cut -d, -f1 | tr -d -- '-.' | sed 's/e.*//' | wc -c)" -ge 400 ] && ok \
    || bad "--rel-tol 1e-400: $(cat "$err")"

# the time domain (docs/time-domain.md): the step response ends at the zero
# frequency, which eval computes by the other route (alpha = inf, alphaB =
# inf): the same correctly rounded doubles; exact ends; bad keys named
dcol() { tail -1 "$out" | cut -d, -f9; }
"$capmob" eval self-step $base tau=inf >"$out" 2>"$err" && s1=$(dcol) \
    && "$capmob" eval self $base alpha=inf >"$out" 2>"$err" && [ "$(dcol)" = "$s1" ] && ok \
    || bad "self-step at tau=inf is not the hard sphere: $s1 against $(dcol) $(cat "$err")"
"$capmob" eval self-step $base model=bending tau=inf --digits 25 >"$out" 2>"$err" && s1=$(dcol) \
    && "$capmob" eval self $base alphaB=inf --digits 25 >"$out" 2>"$err" && [ "$(dcol)" = "$s1" ] && ok \
    || bad "bending self-step at tau=inf is not the bending limit: $s1 against $(dcol) $(cat "$err")"
"$capmob" eval self-msd $base EB=2/3 tau=0 >"$out" 2>"$err" && [ "$(tail -1 "$out" | cut -d, -f2-4,9)" = "0,0,0,1" ] \
    && head -1 "$out" | grep -q ",certified,method$" && ok || bad "self-msd at tau=0: $(cat "$out" "$err")"
"$capmob" eval self-kernel $base tau=inf >"$out" 2>"$err" && [ "$(tail -1 "$out" | cut -d, -f2,9)" = "0,0" ] && ok \
    || bad "self-kernel at tau=inf: $(cat "$out" "$err")"
refuse "'tau': the time must be >= 0" eval self-step $base tau=-1
refuse "self-step needs keys b, h and tau" eval self-step $base
refuse "key 'beta' is not used by self-msd" eval self-msd $base tau=1 beta=1
refuse "did you mean 'tau'" eval self-step $base tua=1
refuse "model=both needs EB" eval self-step $base tau=1 model=both
refuse "key 'model': 'elastic' is not shear, bending or both" eval self-step $base tau=1 model=elastic
refuse "the time domain has the arb engine only" eval self-step $base tau=1 --engine mpfr
refuse "more than 1000 modes (max_terms)" eval self-step b=1e-4 h=2e-4 tau=1 --max-terms 1000 --method direct
# near the plane max_terms does not bind the Euler-Maclaurin sum (docs/time-domain.md)
"$capmob" eval self-step b=1e-6 h=2e-6 tau=1 --max-terms 1000 >"$out" 2>"$err" \
    && [ "$(tail -1 "$out" | cut -d, -f12)" = "euler-maclaurin" ] && ok \
    || bad "self-step b=1e-6: $(cat "$err") $(tail -1 "$out")"
# the planar membrane's step ends at -(3/16) b/h; the spectrum's rates are
# positive and its poles proved real (the last column)
"$capmob" eval planar-step $base tau=inf --digits 20 >"$out" 2>"$err" && [ "$(tail -1 "$out" | cut -d, -f9)" = "-0.09375" ] && ok \
    || bad "planar-step at tau=inf: $(cat "$out" "$err")"
# the bending plane ends at -(15/16)(b/h) (docs/time-domain.md, "The planar limit")
"$capmob" eval planar-step $base tau=inf model=bending --digits 20 >"$out" 2>"$err" \
    && [ "$(tail -1 "$out" | cut -d, -f9)" = "-0.46875" ] && ok || bad "bending planar-step at tau=inf: $(cat "$out" "$err")"
"$capmob" eval self-spectrum $base EB=2/3 --modes 5 >"$out" 2>"$err" && [ "$(wc -l <"$out")" -eq 10 ] \
    && awk -F, 'NR > 1 && ($3 <= 0 || $11 != 1) { exit 1 }' "$out" && ok || bad "self-spectrum: $(cat "$out" "$err")"
refuse "key 'tau' is not used by self-spectrum" eval self-spectrum $base tau=1
# physical inputs in time: SI units in the unit column; T_K for the MSD only
phys_t="a=5e-6 b=5e-7 h=1e-6 eta=1e-3 kS=5e-6 kB=2e-19 t=1e-3"
"$capmob" eval self-msd $phys_t T_K=300 >"$out" 2>"$err" && [ "$(tail -1 "$out" | awk -F, '{ print $NF }')" = "m^2" ] && ok \
    || bad "physical self-msd: $(cat "$out" "$err")"
"$capmob" eval self-kernel $phys_t >"$out" 2>"$err" && [ "$(tail -1 "$out" | awk -F, '{ print $NF }')" = "kg^-1" ] && ok \
    || bad "physical self-kernel: $(cat "$out" "$err")"
refuse "missing key 'T_K'" eval self-msd $phys_t
refuse "key 'T_K' is not used by self-step" eval self-step $phys_t T_K=300
refuse "key 'tau' is a reduced input" eval self-step $phys_t tau=1
refuse "missing key 't'" eval self-step a=5e-6 b=5e-7 h=1e-6 eta=1e-3 kS=5e-6
# capmob bench --near-plane: the sample's table (each quantity and "all" at
# 30 and 100 digits; the points are drawn from a fixed seed, so the same
# command lines come back) and the slowest points as eval commands that run
"$capmob" bench --near-plane --points 4 --seed 3 >"$out" 2>"$err" \
    && grep -q '^near the plane, seed 3, 4 points' "$out" && grep -q '^all,30,4,' "$out" && grep -q '^all,100,4,' "$out" \
    && ok || bad "bench --near-plane: $(cat "$out" "$err")"
first=$(grep -m1 ',capmob eval ' "$out" | cut -d, -f3)
"$capmob" bench --near-plane --points 4 --seed 3 2>/dev/null | grep -q -F -- "$first" && ok \
    || bad "bench --near-plane is not reproducible: $first"
set -f                                       # theta=k/1000*pi is no glob
# shellcheck disable=SC2086
set -- ${first#capmob }
set +f
"$capmob" "$@" >"$out" 2>"$err" && [ "$(wc -l <"$out")" -eq 2 ] && ok || bad "the slowest point does not run: $first: $(cat "$err")"
refuse "--points takes a count" bench --near-plane --points 0
refuse "--points takes a count" bench --near-plane --points
refuse "go with --near-plane" bench --points 5
refuse "go with --near-plane" bench --worst 5
refuse "--worst takes a count" bench --near-plane --worst 0
# --worst K lists K evaluations (4 points: 8 evaluations, all listed at 8)
[ "$("$capmob" bench --near-plane --points 4 --seed 3 --worst 8 2>/dev/null | grep -c ',capmob eval ')" -eq 8 ] && ok \
    || bad "bench --near-plane --worst 8 does not list the 8 evaluations"
refuse "unknown option '--near'" bench --near

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
