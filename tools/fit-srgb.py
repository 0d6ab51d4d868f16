#!/usr/bin/env python3
"""Fits the polynomial of texfilter/srgb.glsl (tf_srgb_to_linear): the sRGB EOTF
((c + 0.055) / 1.055)^2.4 on [0.04045, 1] (IEC 61966-2-1; Khronos Data Format Specification,
"sRGB EOTF"), by a degree-6 minimax fit (iteratively reweighted least squares on 4001 points,
plain Python, no packages). Prints the coefficients (highest power first, for Horner form) and
the largest absolute error on the interval and on the 256 8-bit codes.
    python3 tools/fit-srgb.py
"""

DEGREE = 6
LOW = 0.04045


def eotf(c):
    return c / 12.92 if c <= LOW else ((c + 0.055) / 1.055) ** 2.4


def solve(a, b):
    """Gaussian elimination with partial pivoting: a x = b."""
    n = len(b)
    m = [row[:] + [b[i]] for i, row in enumerate(a)]
    for col in range(n):
        pivot = max(range(col, n), key=lambda r: abs(m[r][col]))
        m[col], m[pivot] = m[pivot], m[col]
        for r in range(col + 1, n):
            f = m[r][col] / m[col][col]
            for k in range(col, n + 1):
                m[r][k] -= f * m[col][k]
    x = [0.0] * n
    for r in range(n - 1, -1, -1):
        x[r] = (m[r][n] - sum(m[r][k] * x[k] for k in range(r + 1, n))) / m[r][r]
    return x


def poly(coeffs, c):  # coeffs lowest power first
    return sum(k * c ** i for i, k in enumerate(coeffs))


def fit(xs, ys):
    weights = [1.0] * len(xs)
    coeffs = None
    for _ in range(100):
        a = [[sum(w * x ** (i + j) for x, w in zip(xs, weights)) for j in range(DEGREE + 1)] for i in range(DEGREE + 1)]
        b = [sum(w * y * x ** i for x, y, w in zip(xs, ys, weights)) for i in range(DEGREE + 1)]
        coeffs = solve(a, b)
        errors = [abs(poly(coeffs, x) - y) for x, y in zip(xs, ys)]
        peak = max(errors)
        weights = [w * (e / peak + 1e-3) for w, e in zip(weights, errors)]
        mean = sum(weights) / len(weights)
        weights = [w / mean for w in weights]
    return coeffs


def main():
    xs = [LOW + (1.0 - LOW) * i / 4000 for i in range(4001)]
    coeffs = fit(xs, [eotf(x) for x in xs])
    interval = max(abs(poly(coeffs, x) - eotf(x)) for x in xs)
    codes = max(abs((poly(coeffs, b / 255) if b / 255 > LOW else b / 255 / 12.92) - eotf(b / 255)) for b in range(256))
    print("coefficients, x^%d first:" % DEGREE)
    for k in reversed(coeffs):
        print("  %.9g" % k)
    print("max abs error: %.3g on [%.5f, 1], %.3g on the 8-bit codes" % (interval, LOW, codes))


if __name__ == "__main__":
    main()
