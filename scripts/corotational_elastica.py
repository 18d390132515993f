#!/usr/bin/python3
"""The elastica of a cantilever under a dead vertical tip load (issue 6 reference solution).

Inextensible Euler-Bernoulli beam, arc length s in [0, L], slope theta(s) (downward positive):
    EI theta'' = -P cos(theta),  theta(0) = 0 (clamped),  theta'(L) = 0 (no tip moment).
With s = L s~ and alpha = P L^2 / EI: theta'' = -alpha cos(theta). Shooting on theta'(0) = k
(bisection on theta'(1; k) = 0, k in (0, alpha]) with classical RK4 (numpy only); the tip
position follows from x' = cos(theta), y' = -sin(theta). Returns the vertical tip deflection
delta / L and the horizontal tip position x / L.

    /usr/bin/python3 scripts/corotational_elastica.py    # prints the table for alpha = 1, 2, 5
"""
import numpy as np


def _integrate(alpha, k, n):
    h = 1.0 / n
    y = np.array([0.0, k, 0.0, 0.0])  # theta, theta', x, deflection

    def f(y):
        return np.array([y[1], -alpha * np.cos(y[0]), np.cos(y[0]), np.sin(y[0])])

    for _ in range(n):
        k1 = f(y)
        k2 = f(y + 0.5 * h * k1)
        k3 = f(y + 0.5 * h * k2)
        k4 = f(y + h * k3)
        y = y + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
    return y


def elastica(alpha, n=2000):
    """(delta/L, x_tip/L, theta_tip) of the cantilever with P L^2 / EI = alpha."""
    lo, hi = 0.0, alpha  # theta'(0) = alpha x_tip / L <= alpha
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        if _integrate(alpha, mid, n)[1] > 0.0:  # tip still curved downward: too much root moment
            hi = mid
        else:
            lo = mid
    y = _integrate(alpha, 0.5 * (lo + hi), n)
    return y[3], y[2], y[0]


if __name__ == "__main__":
    for a in (0.01, 1.0, 2.0, 5.0):
        d, x, t = elastica(a)
        d2, _, _ = elastica(a, 4000)
        print("PL^2/EI = %5.2f: delta/L = %.6f (n=4000: %.6f), x/L = %.6f, tip slope %.4f rad; "
              "linear theory alpha/3 = %.6f" % (a, d, d2, x, t, a / 3))
