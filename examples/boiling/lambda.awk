# lambda of the 1-D Stefan law delta = 2 lambda sqrt(alpha t): the root of
# lambda exp(lambda^2) erf(lambda) = St/sqrt(pi), by bisection; erf by its Taylor series.
#   awk -v st=0.5 -f lambda.awk
function erf(x,    s, t, n) {
    s = 0; t = x
    for (n = 0; n < 200; n++) { s += t / (2 * n + 1); t *= -x * x / (n + 1) }
    return 2 / sqrt(atan2(0, -1)) * s
}
function g(l) { return l * exp(l * l) * erf(l) - st / sqrt(atan2(0, -1)) }
BEGIN {
    if (!(st > 0 && st < 10)) { print "lambda.awk: St must lie in (0, 10), found " st > "/dev/stderr"; exit 1 }
    lo = 0; hi = 2
    for (n = 0; n < 200; n++) { mid = 0.5 * (lo + hi); if (g(mid) > 0) hi = mid; else lo = mid }
    printf "%.10f\n", 0.5 * (lo + hi)
}
