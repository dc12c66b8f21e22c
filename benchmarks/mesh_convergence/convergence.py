"""Observed order of convergence and Richardson extrapolation from three meshes whose size
ratios need not be equal (issue 16; used by study.py). Standard library only.

With f(h) = f_0 + C h^p on three sizes h1 > h2 > h3 (coarse to fine):

    R = (f1 - f2) / (f2 - f3) = (h1^p - h2^p) / (h2^p - h3^p)
      = r23^p (r12^p - 1) / (r23^p - 1),      r12 = h1 / h2, r23 = h2 / h3,

which grows monotonically with p from 0 (p -> -inf) through ln r12 / ln r23 (p = 0) to
infinity. A positive R therefore gives exactly one p (found by bisection); p < 0 means the
differences grow as the mesh is refined. R <= 0 (the differences change sign) means the
sequence is oscillatory: no order exists. With p > 0 the extrapolated value is

    f_0 = f3 + (f3 - f2) / (r23^p - 1)."""
import math


def _ratio(p, r12, r23):
    """(h1^p - h2^p) / (h2^p - h3^p) as a function of p, with its limit at p = 0."""
    if abs(p) < 1e-12:
        return math.log(r12) / math.log(r23)
    return r23 ** p * math.expm1(p * math.log(r12)) / math.expm1(p * math.log(r23))


def observed_order(h, f, p_range=(-20.0, 20.0)):
    """h, f: three sizes and values, any order of h. Returns a dict with
    kind: 'monotone' (p, f0 set; f0 only for p > 0), 'diverging' (p < 0), 'oscillatory' (the
    differences change sign: no p, no f0), 'equal' (a difference is exactly zero),
    'out of range' (|p| beyond p_range), 'incomplete' (a value is missing);
    R: (f1 - f2) / (f2 - f3) coarse to fine."""
    pairs = sorted(zip(h, f), key=lambda x: -x[0])
    (h1, f1), (h2, f2), (h3, f3) = pairs
    out = {"h": (h1, h2, h3), "f": (f1, f2, f3), "R": float("nan"), "p": float("nan"),
           "f0": float("nan")}
    if any(x is None or not math.isfinite(x) for x in (f1, f2, f3)):
        return dict(out, kind="incomplete")
    d12, d23 = f1 - f2, f2 - f3
    if d12 == 0 or d23 == 0:
        return dict(out, kind="equal")
    R = d12 / d23
    out["R"] = R
    if R <= 0:
        return dict(out, kind="oscillatory")
    r12, r23 = h1 / h2, h2 / h3
    lo, hi = p_range
    if not (_ratio(lo, r12, r23) < R < _ratio(hi, r12, r23)):
        return dict(out, kind="out of range")
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if _ratio(mid, r12, r23) < R:
            lo = mid
        else:
            hi = mid
    p = 0.5 * (lo + hi)
    out["p"] = p
    if p <= 0:
        return dict(out, kind="diverging")
    out["f0"] = f3 + (f3 - f2) / (r23 ** p - 1)
    return dict(out, kind="monotone")


def mean_sd(values):
    """Mean and sample standard deviation (nan for fewer than two values) of the finite values."""
    v = [x for x in values if x is not None and math.isfinite(x)]
    if not v:
        return float("nan"), float("nan"), 0
    m = sum(v) / len(v)
    sd = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1)) if len(v) > 1 else float("nan")
    return m, sd, len(v)


def _self_test():
    # exact data of order 2 on sizes with unequal ratios
    h = (25.0, 17.5, 12.5)
    f = [3.0 + 0.01 * x ** 2 for x in h]
    r = observed_order(h, f)
    assert r["kind"] == "monotone" and abs(r["p"] - 2) < 1e-9 and abs(r["f0"] - 3) < 1e-9, r
    f = [3.0 + 0.5 * x ** 0.7 for x in h]
    r = observed_order(h, f)
    assert abs(r["p"] - 0.7) < 1e-9 and abs(r["f0"] - 3) < 1e-9, r
    assert observed_order(h, (16.31, 16.34, 15.87))["kind"] == "oscillatory"
    assert observed_order(h, (1.0, 2.0, 4.0))["kind"] == "diverging"


if __name__ == "__main__":
    _self_test()
    print("convergence.py: self-test passed")
