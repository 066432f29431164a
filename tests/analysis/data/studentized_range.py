#!/usr/bin/python3
# Reference upper-tail probabilities of the studentized range, P(Q > q; k groups, df), at 20
# significant digits with mpmath (tanh-sinh quadrature of the defining double integral), and
# scipy.stats.studentized_range.sf beside them as a second opinion. Regenerate with
#   /usr/bin/python3 tests/analysis/data/studentized_range.py > tests/analysis/data/studentized_range_ref.txt
# (Debian 12: python3-mpmath 1.2.1, python3-scipy 1.10.1; about an hour on 2 cores: pass
# "FIRST:LAST" to compute a slice of the cases, e.g. in parallel).
import mpmath as mp
from scipy.stats import studentized_range

mp.mp.dps = 20

def range_upper(w, k):
    # P(range of k standard normals > w) = k * int phi(z) (Phi(z)^(k-1) - (Phi(z)-Phi(z-w))^(k-1)) dz
    f = lambda z: mp.npdf(z) * (mp.ncdf(z) ** (k - 1) - (mp.ncdf(z) - mp.ncdf(z - w)) ** (k - 1))
    return k * mp.quad(f, [-mp.inf, 0, w / 2, w, mp.inf])

def upper(q, k, df):
    q = mp.mpf(q)
    if df == 'inf':
        return range_upper(q, k)
    nu = mp.mpf(df)
    # density of S = sqrt(chi2_nu / nu)
    logc = nu / 2 * mp.log(nu) - mp.loggamma(nu / 2) - (nu / 2 - 1) * mp.log(2)
    dens = lambda s: mp.exp(logc + (nu - 1) * mp.log(s) - nu * s * s / 2)
    mode = mp.sqrt((nu - 1) / nu)
    width = 1 / mp.sqrt(2 * nu)
    points = [0] + [p for p in (mode - 6 * width, mode - 2 * width, mode, mode + 2 * width, mode + 6 * width) if p > 0] + [mp.inf]
    return mp.quad(lambda s: dens(s) * range_upper(q * s, k), points)

cases = [(3.5, 3, 12), (2.0, 5, 20), (4.0, 4, 10), (6.0, 10, 30), (3.0, 3, 'inf'),
         (10.0, 3, 5), (1.0, 20, 100), (5.5, 6, 1000), (0.5, 2, 7), (8.0, 4, 60),
         (12.0, 3, 40), (3.3, 7, 2), (4.5, 3, 1), (2.5, 50, 200),
         # two Games-Howell pairs of chickwts (casein-horsebean, horsebean-sunflower), where
         # R's ptukey keeps only 5 to 6 digits
         (10.383520488204159, 6, 18.359745096090919), (12.791389738117255, 6, 19.963715769943583),
         # and two Tukey pairs (casein-horsebean, horsebean-sunflower; p near 1e-8)
         (9.8383691751488982, 6, 65), (10.15952373355425, 6, 65)]
import sys
if len(sys.argv) > 1:  # a slice of the cases, "FIRST:LAST", to run them in parallel
    first, last = (int(x) for x in sys.argv[1].split(':'))
    cases = cases[first:last]
if len(sys.argv) == 1:
    print('# q k df upper_tail_mpmath20 scipy_sf')
for q, k, df in cases:
    ref = upper(q, k, df)
    sp = studentized_range.sf(q, k, float('inf') if df == 'inf' else df)
    print(q, k, df, mp.nstr(ref, 18), repr(float(sp)))
