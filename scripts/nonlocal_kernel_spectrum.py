#!/usr/bin/python3
"""Eigenvalues of the normalized nonlocal weight matrix W (alpha*_IJ, seed eq. 4.42) on the
quadrature points of prm/wave_bar.prm's row (400 cells of h = 2.5 mm, 2 Gauss points each),
R = 5 mm, for the bell kernel of eq. 4.41 and the Gaussian of 'Kernel = gaussian'
(l = R / 3, cut at R), and the bell kernel's 1D Fourier transform minimum. A negative
eigenvalue of W gives the averaged strain W eps a negative-stiffness mode (the reason for the
Gaussian default of include/fracas/material/nonlocal_strain_increment.h).
Run: /usr/bin/python3 scripts/nonlocal_kernel_spectrum.py"""
import numpy as np

h, R, cells = 2.5e-3, 5e-3, 400
g = h / 2 * (1 - 1 / np.sqrt(3))
x = np.array([c * h + o for c in range(cells) for o in (g, h - g)])
d = np.abs(x[:, None] - x[None, :])


def normalized(a):
    return a / a.sum(axis=1, keepdims=True)


kernels = {
    "bell (eq. 4.41)": np.where(d < R, (1 - d ** 2 / R ** 2) ** 2, 0.0),
    "gaussian, l = R/3, cut at R": np.where(d < R, np.exp(-(d / (R / 3)) ** 2), 0.0),
}
for name, a in kernels.items():
    ev = np.linalg.eigvals(normalized(a))
    print("%-30s smallest eigenvalue of W: %+.4f (largest |imaginary part| %.1e)"
          % (name, ev.real.min(), np.abs(ev.imag).max()))
r = np.linspace(-R, R, 4001)
f = (1 - r ** 2 / R ** 2) ** 2
k = np.linspace(0, 12 * np.pi / R, 4000)
F = np.array([np.trapz(f * np.cos(kk * r), r) for kk in k])
print("bell kernel, 1D Fourier transform: minimum %.4f of its value at k = 0" % (F.min() / F[0]))
