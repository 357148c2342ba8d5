# beta of the 2-D equal-density Scriven law: the root of beta^2 exp(beta^2) E1(beta^2) = Ja
# (0 < Ja < 1), by bisection; E1 by its series below 1 and its continued fraction above.
#   awk -v ja=0.5 -f beta.awk
function e1(x,    s, t, k, b, c, d, f, a, del, i) {
    if (x <= 1) {
        s = 0; t = 1
        for (k = 1; k < 60; k++) { t *= -x / k; s -= t / k }
        return -0.5772156649015329 - log(x) + s
    }
    b = x + 1; c = 1e300; d = 1 / b; f = d
    for (i = 1; i < 300; i++) {
        a = -i * i; b += 2; d = 1 / (a * d + b); c = b + a / c; del = c * d; f *= del
        if (del - 1 < 1e-16 && 1 - del < 1e-16) break
    }
    return f * exp(-x)
}
function g(b) { return b * b * exp(b * b) * e1(b * b) - ja }
BEGIN {
    if (!(ja > 0 && ja < 1)) { print "beta.awk: Ja must lie in (0, 1), found " ja > "/dev/stderr"; exit 1 }
    lo = 1e-8; hi = 1
    while (g(hi) < 0) hi *= 2
    for (n = 0; n < 200; n++) { mid = 0.5 * (lo + hi); if (g(mid) > 0) hi = mid; else lo = mid }
    printf "%.10f\n", 0.5 * (lo + hi)
}
