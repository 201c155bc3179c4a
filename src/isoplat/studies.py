r"""Parameter studies: resolved resonance peaks, the rigid-body band, section C metrics.

Resonance peaks with a loss factor of 0.01 are ~2 Hz wide at 200 Hz: a plotting grid misses
their height. Every peak here is located on a grid and then refined with a bounded scalar
optimiser on the exact response, so peak values and reduction factors are not grid artefacts.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from . import _checks

__all__ = [
    "frequency_grid",
    "resonance_peak",
    "rigid_band_limit",
    "isolation_onset",
    "PlatformMetrics",
    "platform_metrics",
]


def frequency_grid(plat, f_min=0.1, f_max=2000.0, n=1500, modes=None, per_peak=161):
    """Log-spaced frequencies plus dense clusters at the flexural resonances of ``plat``.

    A lightly damped peak (half-power width ``eta f_n``, ~2 Hz at 200 Hz) falls between the
    points of any reasonable log grid; each cluster spans +-6 half-power widths around every
    natural frequency in the band, so plotted peak heights are right to ~1e-3.

    Parameters
    ----------
    plat : Platform
        Its flexural roots (and, through ``modes``, how many) place the clusters. A rigid
        platform gets the plain log grid.
    f_min, f_max : float
        Band, Hz.
    n : int
        Points of the log grid.
    modes : int, optional
        Number of flexural modes to resolve; default: all below ``f_max`` (free-free estimate).
    per_peak : int
        Points in each cluster.
    """
    f_min = _checks.positive("f_min (Hz)", f_min)
    f_max = _checks.greater_than("f_max (Hz)", f_max, f_min)
    grid = [np.geomspace(f_min, f_max, int(n))]
    if hasattr(plat, "_roots"):
        if modes is None:
            modes = int(np.sum(plat.beam.free_free_frequencies(40) < 1.2 * f_max))
        if modes:
            for r in plat.natural_frequencies(modes):
                width = max(abs(r.imag), 1e-6 * abs(r.real))
                c = np.linspace(r.real - 6 * width, r.real + 6 * width, per_peak)
                grid.append(c[(c > f_min) & (c < f_max)])
    return np.unique(np.concatenate(grid))


def resonance_peak(fun, f_lo, f_hi, n_grid=400, zoom=4, n_zoom=21):
    """Maximum of a real, positive, vectorised function of frequency on [f_lo, f_hi].

    Parameters
    ----------
    fun : callable
        ``fun(f)`` for a 1-D array of frequencies (Hz), returning a 1-D array.
    f_lo, f_hi : float
        Search band, Hz.
    n_grid : int
        Log-spaced starting grid.
    zoom, n_zoom : int
        The bracket around the best point is re-sampled ``zoom`` times with ``n_zoom`` points
        (each pass shrinks it ~10x), then a parabola through the three best points gives the
        peak: vectorised calls only, so an expensive ``fun`` (relative motion) stays cheap.

    Returns
    -------
    f_peak, value : float
    """
    f_lo = _checks.positive("f_lo (Hz)", f_lo)
    f_hi = _checks.greater_than("f_hi (Hz)", f_hi, f_lo)
    grid = np.geomspace(f_lo, f_hi, n_grid)
    vals = np.asarray(fun(grid), dtype=float)
    for _ in range(zoom):
        i = int(np.argmax(vals))
        lo, hi = grid[max(i - 1, 0)], grid[min(i + 1, grid.size - 1)]
        grid = np.linspace(lo, hi, n_zoom)
        vals = np.asarray(fun(grid), dtype=float)
    i = int(np.clip(np.argmax(vals), 1, grid.size - 2))
    f3, v3 = grid[i - 1 : i + 2], vals[i - 1 : i + 2]
    best_f, best_v = float(grid[np.argmax(vals)]), float(np.max(vals))
    # parabola through three equally spaced points: vertex and its value
    den = v3[0] - 2 * v3[1] + v3[2]
    if den < 0:
        h = f3[1] - f3[0]
        t = 0.5 * (v3[0] - v3[2]) / den
        if abs(t) <= 1:
            fp = f3[1] + t * h
            vp = float(fun(np.array([fp]))[0])
            if vp >= best_v:
                return float(fp), vp
    return best_f, best_v


def rigid_band_limit(flexible, rigid, f_max, tolerance=0.1, f_min=0.1, n_grid=800, *,
                     decibels=None):
    """Lowest frequency at which a flexible response departs from the rigid one.

    By default the criterion is the complex relative deviation, ``|flexible/rigid - 1| =
    tolerance``. With ``decibels`` it is the level difference instead, ``|20 log10
    |flexible/rigid|| = decibels`` (``tolerance`` is then ignored): below the first flexural
    resonance the ratio is real and below 1 at the drive point, so a 3 dB departure is a ratio
    of 0.708, not the ``|ratio - 1| = sqrt(2) - 1`` (ratio 0.586, 4.6 dB) of the default
    criterion. Searched upwards from ``f_min`` on a log grid and refined by Brent's method.
    ``flexible`` and ``rigid`` are vectorised complex functions of f. Returns ``nan`` if the
    responses stay within the criterion up to ``f_max``.
    """
    if decibels is None:
        tolerance = _checks.positive("tolerance", tolerance)

        def dev(f):
            f = np.atleast_1d(f)
            return np.abs(flexible(f) / rigid(f) - 1.0) - tolerance
    else:
        decibels = _checks.positive("decibels", decibels)

        def dev(f):
            f = np.atleast_1d(f)
            return np.abs(20.0 * np.log10(np.abs(flexible(f) / rigid(f)))) - decibels

    grid = np.geomspace(f_min, f_max, n_grid)
    d = dev(grid)
    above = np.nonzero(d >= 0)[0]
    if above.size == 0:
        return math.nan
    i = int(above[0])
    if i == 0:
        return float(grid[0])
    return float(brentq(lambda f: dev(f)[0], grid[i - 1], grid[i], xtol=1e-12, rtol=1e-12))


def isolation_onset(isolator):
    """Frequency above which a rigid mass on ``isolator`` is isolated, ``|T| = 1``, Hz.

    The undamped single-degree-of-freedom value is sqrt(2) f0; the paper quotes ~1.4 f0.
    """
    f0 = isolator.f0

    def g(f):
        return abs(isolator.transmissibility([f])[0]) - 1.0

    return float(brentq(g, 1.001 * f0, 100.0 * f0, xtol=1e-13, rtol=1e-13))


@dataclass(frozen=True)
class PlatformMetrics:
    """Numbers that summarise a platform for the comparisons of section C.

    Attributes
    ----------
    first_flexural : float
        Damped natural frequency of the first flexural mode, Hz.
    resonances_below : int
        Flexural natural frequencies below the study's ``f_max``.
    rigid_band : float
        Upper end of the rigid-body band: the drive-point compliance at x = 0 departs from the
        rigid platform's by ``tolerance``, Hz.
    quasi_static_floor : float
        Maximum relative displacement per unit floor motion at ``f_quasi_static`` (Fig. 15b).
    quasi_static_force : float
        Maximum relative flexural displacement per unit force at ``f_quasi_static``, times the
        reference stiffness ``k_ref`` (Fig. 15d).
    peak_transmissibility : float
        Peak ``|u(0)/u0|`` at the first flexural resonance.
    peak_compliance : float
        Peak ``k_ref |u(0)/F|`` at the first flexural resonance.
    peak_relative_floor, peak_relative_force : float
        Peaks of the relative displacement at the first flexural resonance (floor; force x k_ref).
    rigid_line : float
        ``k_ref |u(0)/F|`` of the rigid platform at ``f_quasi_static``: the "rigid body line".
    """

    first_flexural: float
    resonances_below: int
    rigid_band: float
    quasi_static_floor: float
    quasi_static_force: float
    peak_transmissibility: float
    peak_compliance: float
    peak_relative_floor: float
    peak_relative_force: float
    rigid_line: float


def platform_metrics(plat, k_ref, f_quasi_static=20.0, f_max=2000.0, tolerance=0.1):
    """Section C metrics of a platform, force and response at x = 0.

    Parameters
    ----------
    plat : Platform
    k_ref : float
        Reference static stiffness (the base case's k), N/m: the paper refers compliances to
        the *base case's* 1/k in Figs 15-18.
    f_quasi_static : float
        A frequency inside the rigid-body band where quasi-static bending is read, Hz.
    f_max : float
        Upper end of the frequency range of the figures, Hz.
    tolerance : float
        Relative departure that ends the rigid-body band.
    """
    fq = np.array([f_quasi_static])
    rig = plat.rigid()
    f1 = float(plat.natural_frequencies(1)[0].real)
    n_below = int(np.sum(plat.beam.free_free_frequencies(40) < f_max))
    lo, hi = 0.8 * f1, 1.2 * f1

    def transmissibility(f):
        return np.abs(plat.transmissibility(f, [0.0])[:, 0])

    def compliance(f):
        return k_ref * np.abs(plat.compliance(f, [0.0], at=0.0)[:, 0])

    def rel_floor(f):
        return plat.floor_response(f).relative_displacement()

    def rel_force(f):
        return k_ref * plat.force_response(f, 0.0).relative_displacement()

    return PlatformMetrics(
        first_flexural=f1,
        resonances_below=n_below,
        rigid_band=rigid_band_limit(
            lambda f: plat.compliance(f, [0.0])[:, 0],
            lambda f: rig.compliance(f, [0.0])[:, 0],
            f_max=f1,
            tolerance=tolerance,
        ),
        quasi_static_floor=float(rel_floor(fq)[0]),
        quasi_static_force=float(rel_force(fq)[0]),
        peak_transmissibility=resonance_peak(transmissibility, lo, hi)[1],
        peak_compliance=resonance_peak(compliance, lo, hi)[1],
        peak_relative_floor=resonance_peak(rel_floor, lo, hi, n_grid=60)[1],
        peak_relative_force=resonance_peak(rel_force, lo, hi, n_grid=60)[1],
        rigid_line=float(k_ref * np.abs(rig.compliance(fq, [0.0])[0, 0])),
    )
