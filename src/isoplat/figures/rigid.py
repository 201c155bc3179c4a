r"""Chapter 2 figures: the isolated platform as a rigid body (paper section B, eqs 5-10).

=================================  ===========================================================
function                            figure
=================================  ===========================================================
:func:`fig3`                        Fig. 3, transmissibility of the rigid platform (eq. 5),
                                    with the undamped asymptotes on :math:`K_L` and :math:`K_H`
:func:`fig4`                        Fig. 4, rigid-body motion of the beam (schematic)
:func:`fig5`                        Fig. 5, edge force reduced to the CG (schematic)
:func:`fig6`                        Fig. 6, dynamic compliance of the supported rigid beam
                                    (thin solid) and the free rigid body (dashed), x = 0, L/2, L
:func:`eq10_comparison`             book: derived eq. (10), the printed eq. (10) and the
                                    2x2 solver at x = 0
:func:`isolation_modes`             book: compliance at x = 0 with the paper's isolators and
                                    undamped isolators on K_L and on K_H
=================================  ===========================================================

Compliances are referred to the static compliance 1/k of the platform drawn (``k`` =
``plat.static_stiffness`` = :math:`K_L`), or of ``k_ref`` where a function takes it. Every
curve is a real magnitude. Helpers: :func:`eq10_printed` (eq. 10 exactly as printed, to show
that it is wrong), :func:`coincidence_frequency` (where the supported and free rigid-body lines
meet within a tolerance) and :func:`roots_table`.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import brentq

import isoplat as ip
from isoplat import plotting, schematics, studies
from isoplat.isolator import normalised_stiffness

__all__ = [
    "PAPER_MASS",
    "PAPER_LENGTH",
    "paper_platform",
    "fig3_curves",
    "fig3",
    "platform_isolation_onset",
    "fig4",
    "fig5",
    "fig6_curves",
    "fig6",
    "eq10_printed",
    "eq10_comparison_curves",
    "eq10_comparison",
    "isolation_modes_curves",
    "isolation_modes",
    "coincidence_frequency",
    "roots_table",
    "cubic_isolation_roots",
    "moment_of_inertia_quadrature",
    "local_maxima",
]

#: Mass and length of the paper's platform: arbitrary, every result is non-dimensional.
PAPER_MASS = 300.0
PAPER_LENGTH = 2.4


def paper_platform(mass=PAPER_MASS, length=PAPER_LENGTH):
    """The paper's platform: f0 = 1 Hz, R = 16, tau = 0.02 s, f1 = 200 Hz, eta = 0.01."""
    beam = ip.Beam(mass=mass, length=length, f1=200.0, loss_factor=0.01)
    return ip.Platform(beam, ip.PneumaticIsolator(f0=1.0, R=16.0, tau=0.02))


def _lines(fig, lines):
    fig.isoplat_lines = dict(lines)
    return fig


def _grid(plat, f, f_min=0.1, f_max=1000.0, n=1200):
    if f is not None:
        return np.asarray(f, dtype=float)
    return studies.frequency_grid(plat.rigid(), f_min, f_max, n)


# ----------------------------------------------------------------------------------------
# Fig. 3 - transmissibility of the rigid platform, eq. (5)
# ----------------------------------------------------------------------------------------
def _undamped_transmissibility(plat, f0, f):
    with np.errstate(divide="ignore", invalid="ignore"):  # undamped: infinite at resonance
        return np.abs(_undamped(plat, f0).transmissibility(f, [0.0])[:, 0])


def platform_isolation_onset(plat=None, f_max=None):
    r"""Lowest frequency above the bounce frequency where :math:`|u/u_0| = 1` for the rigid
    platform (``plat.rigid().transmissibility`` at x = 0), Hz.

    Bracketed on a log grid from :math:`1.001 f_0` to ``f_max`` (default :math:`100 f_0`),
    refined with Brent's method.
    """
    plat = paper_platform() if plat is None else plat
    f0 = _eq10_kwargs(plat)["f0"]
    rig = plat.rigid()

    def g(fr):
        return float(np.abs(rig.transmissibility(np.array([fr]), [0.0])[0, 0]) - 1.0)

    grid = np.geomspace(1.001 * f0, 100.0 * f0 if f_max is None else f_max, 400)
    vals = np.abs(rig.transmissibility(grid, [0.0])[:, 0]) - 1.0
    i = int(np.nonzero((vals[:-1] > 0) & (vals[1:] <= 0))[0][0])
    return float(brentq(g, grid[i], grid[i + 1], xtol=1e-14, rtol=1e-14))


def fig3_curves(plat=None, f=None):
    r"""Curves of Fig. 3: the transmissibility :math:`|u/u_0|` of the rigid platform, eq. (5).

    Keys: ``"platform"`` the rigid platform on its isolators (``plat.rigid().transmissibility``
    at x = 0; every point of the rigid beam moves alike); ``"low"`` the same platform on
    undamped springs :math:`K_L` (resonance at :math:`f_0`: both chambers act as one);
    ``"high"`` on undamped springs :math:`K_H = RK_L` (resonance at :math:`\sqrt R f_0`: the
    upper chamber alone); ``"peak"`` the maximum of ``"platform"``
    (:func:`isoplat.studies.resonance_peak`) and ``"onset"`` where it crosses 1
    (:func:`platform_isolation_onset`), one point each.
    """
    plat = paper_platform() if plat is None else plat
    f = np.geomspace(0.1, 100.0, 1400) if f is None else np.asarray(f, dtype=float)
    f0 = _eq10_kwargs(plat)["f0"]
    R = plat.isolator.R
    rig = plat.rigid()

    def T(fr):
        return np.abs(rig.transmissibility(np.atleast_1d(fr), [0.0])[:, 0])

    fp, tp = studies.resonance_peak(T, f0 / 20, f0 * math.sqrt(2))
    return {
        "platform": (f, T(f)),
        "low": (f, _undamped_transmissibility(plat, f0, f)),
        "high": (f, _undamped_transmissibility(plat, f0 * math.sqrt(R), f)),
        "peak": (np.array([fp]), np.array([tp])),
        "onset": (np.array([platform_isolation_onset(plat)]), np.array([1.0])),
    }


def fig3(plat=None, f=None):
    """Fig. 3: transmissibility of the rigid platform (solid), the undamped asymptotes on K_L
    and K_H (thin dashed), the shallow peak and the isolation onset."""
    from isoplat.figures.isolator import draw_transmissibility

    plat = paper_platform() if plat is None else plat
    c = fig3_curves(plat, f)
    iso = plat.isolator
    fig, lines = draw_transmissibility(
        c, "platform", rf"rigid platform, eqs (4)-(5): $R$ = {iso.R:g}, $\tau$ = {iso.tau:g} s",
        iso.R, _eq10_kwargs(plat)["f0"])
    return _lines(fig, lines)


# ----------------------------------------------------------------------------------------
# Figs 4 and 5 - schematics
# ----------------------------------------------------------------------------------------
def fig4():
    """Fig. 4: motion of the beam as a rigid body, u(x) = u_c + (x - L/2) theta."""
    return _lines(schematics.fig4_rigid_motion(), {})


def fig5():
    """Fig. 5: the edge force equals a force through the CG plus the moment -FL/2."""
    return _lines(schematics.fig5_force_reduction(), {})


# ----------------------------------------------------------------------------------------
# Fig. 6 - dynamic compliance of the rigid platform and the free rigid body
# ----------------------------------------------------------------------------------------
_POSITIONS = (("0", 0.0), ("mid", 0.5), ("L", 1.0))


def fig6_curves(plat=None, f=None):
    r"""Curves of Fig. 6: :math:`k|u(x)/F|`, force at x = 0.

    Keys ``"supported_0"``, ``"supported_mid"``, ``"supported_L"``: the rigid beam on the
    isolators (``plat.rigid().compliance``) at x = 0, L/2, L; ``"free_0"``, ``"free_mid"``,
    ``"free_L"``: the free rigid body (:func:`isoplat.free_body_compliance`), the paper's
    "rigid body line".
    """
    plat = paper_platform() if plat is None else plat
    f = _grid(plat, f)
    L = plat.beam.length
    k = plat.static_stiffness
    x = np.array([s * L for _, s in _POSITIONS])
    sup = k * np.abs(plat.rigid().compliance(f, x, at=0.0))
    free = k * np.abs(ip.free_body_compliance(plat.beam, f, x, at=0.0))
    out = {}
    for j, (name, _) in enumerate(_POSITIONS):
        out[f"supported_{name}"] = (f, sup[:, j])
        out[f"free_{name}"] = (f, free[:, j])
    return out


def fig6(plat=None, f=None):
    """Fig. 6: compliance of the supported rigid beam (thin) and the free rigid body (dashed).

    Three panels stacked (x = 0, L/2, L) on a shared frequency axis.
    """
    c = fig6_curves(plat, f)
    fig, axes = plotting.new_figure(3, 1, height=7.2, sharex=True)
    titles = {"0": r"(a) $x = 0$ (drive point)", "mid": r"(b) $x = L/2$ (centre of gravity)",
              "L": r"(c) $x = L$ (far end)"}
    lines = {}
    for ax, (name, _) in zip(axes, _POSITIONS):
        lines[f"supported_{name}"] = plotting.plot_rigid(
            ax, *c[f"supported_{name}"], label="rigid beam on isolators"
        )
        lines[f"free_{name}"] = plotting.plot_reference(
            ax, *c[f"free_{name}"], color=plotting.COLORS[1], label="free rigid body"
        )
        f_all = c[f"supported_{name}"][0]
        plotting.loglog_axes(ax, xlim=(f_all[0], f_all[-1]), ylim=(1e-6, 1e2),
                             ylabel=r"$k\,|u(x)/F|$")
        plotting.panel_label(ax, titles[name], loc="upper right")
    for ax in axes[:-1]:
        ax.set_xlabel("")
    plotting.legend(axes[0], loc="lower left", fontsize=8.0)
    return _lines(fig, lines)


# ----------------------------------------------------------------------------------------
# Eq. (10): derived vs printed
# ----------------------------------------------------------------------------------------
def eq10_printed(f, x, *, f0, R, tau, length, static_stiffness):
    r"""Eq. (10) exactly as printed, m/N, with x read as x/L where it stands alone.

    .. math:: \frac{u}{F} = \frac{1}{k}\left[\frac{1}{2(\hat K - \Omega^2)}
              + 3\left(\frac{1-\xi}{2} - \xi\right)\frac{1}{3(\hat K - \Omega^2)}\right],
              \quad \xi = x/L,\ \Omega = \omega/\omega_0.

    The printed "(1 - x)/2 - x/L" mixes a length with a pure number; reading the lone x as
    x/L is the only way to evaluate it. The form is wrong: see :func:`isoplat.end_force_compliance`
    for the derived one. Provided only to show what the misprint does.
    """
    f = np.asarray(f, dtype=float)
    xi = np.atleast_1d(np.asarray(x, dtype=float))[None, :] / length
    kh = normalised_stiffness(f, R, tau)[:, None]
    w2 = ((f / f0) ** 2)[:, None]
    return (1.0 / (2.0 * (kh - w2)) + 3.0 * ((1.0 - xi) / 2.0 - xi) / (3.0 * (kh - w2))) / (
        static_stiffness
    )


def _eq10_kwargs(plat):
    (K_L, R, tau) = plat.isolator_parameters[0]
    f0 = plat.isolator.natural_frequency(plat.isolator_loads[0])
    return {"f0": f0, "R": R, "tau": tau, "length": plat.beam.length, "static_stiffness": K_L}


def eq10_comparison_curves(plat=None, f=None, x=0.0, n_solver=25):
    r"""Curves of the eq. (10) comparison, :math:`k|u(x)/F|` at one position ``x`` (m).

    Keys: ``"derived"`` (:func:`isoplat.end_force_compliance`), ``"printed"``
    (:func:`eq10_printed`), ``"free"`` (the free rigid body), and ``"solver"``: the general
    2x2 solver ``plat.rigid().compliance`` at ``n_solver`` log-spaced frequencies (markers).
    """
    plat = paper_platform() if plat is None else plat
    f = _grid(plat, f)
    k = plat.static_stiffness
    kw = _eq10_kwargs(plat)
    fs = np.geomspace(f[0], f[-1], n_solver)
    return {
        "derived": (f, k * np.abs(ip.end_force_compliance(f, [x], **kw)[:, 0])),
        "printed": (f, k * np.abs(eq10_printed(f, [x], **kw)[:, 0])),
        "free": (f, k * np.abs(ip.free_body_compliance(plat.beam, f, [x], at=0.0)[:, 0])),
        "solver": (fs, k * np.abs(plat.rigid().compliance(fs, [x], at=0.0)[:, 0])),
    }


def eq10_comparison(plat=None, f=None, x=0.0):
    """Book figure: the derived eq. (10), the printed eq. (10) and the 2x2 solver at x."""
    plat = paper_platform() if plat is None else plat
    c = eq10_comparison_curves(plat, f, x)
    fig, ax = plotting.new_figure(height=3.4)
    lines = {
        "derived": plotting.plot_rigid(ax, *c["derived"], label="eq. (10), derived here"),
        "printed": plotting.plot_rigid(
            ax, *c["printed"], color=plotting.COLORS[3], ls=(0, (5, 2)),
            label="eq. (10) as printed (wrong)",
        ),
        "free": plotting.plot_reference(ax, *c["free"], color=plotting.COLORS[1],
                                        label="free rigid body"),
    }
    (lines["solver"],) = ax.plot(*c["solver"], "o", mfc="none", mec=plotting.COLORS[0], ms=5,
                                 mew=1.0, label="general 2x2 solver", zorder=5)
    f_all = c["derived"][0]
    where = "0" if x == 0 else f"{x / plat.beam.length:g}\\,L"
    plotting.loglog_axes(ax, xlim=(f_all[0], f_all[-1]), ylim=(1e-6, 1e2),
                         ylabel=rf"$k\,|u(x)/F|$ at $x = {where}$")
    plotting.legend(ax, loc="lower left", fontsize=8.0)
    return _lines(fig, lines)


# ----------------------------------------------------------------------------------------
# Isolation modes: the paper's damped isolators vs undamped ones
# ----------------------------------------------------------------------------------------
def _undamped(plat, f0):
    iso = ip.PneumaticIsolator(f0=f0, R=plat.isolator.R, tau=0.0)
    return ip.Platform(plat.beam, iso, isolator_positions=plat.isolator_positions).rigid()


def isolation_modes_curves(plat=None, f=None, x=0.0):
    r"""Curves of the isolation-mode figure: :math:`k|u(x)/F|`, k = the paper's :math:`K_L`.

    Keys: ``"paper"`` the rigid platform on the isolators of eq. (4); ``"undamped_low"`` the
    same on undamped springs :math:`K_L` (resonances at f0 and sqrt(3) f0);
    ``"undamped_high"`` on undamped springs :math:`K_H = R K_L` (resonances at sqrt(R) f0 and
    sqrt(3R) f0). All referred to the same 1/k.
    """
    plat = paper_platform() if plat is None else plat
    f0 = plat.isolator.f0
    R = plat.isolator.R
    if f is None:  # resolve the undamped resonances, so that every spike leaves the axes
        res = f0 * np.sqrt(np.array([1.0, 3.0, R, 3.0 * R]))
        f = np.unique(np.concatenate([_grid(plat, None, 0.1, 100.0, 2000),
                                      np.outer(res, 1.0 + np.array([-1e-4, 1e-4])).ravel()]))
    k = plat.static_stiffness
    low = _undamped(plat, f0)
    high = _undamped(plat, f0 * math.sqrt(R))
    return {
        "paper": (f, k * np.abs(plat.rigid().compliance(f, [x])[:, 0])),
        "undamped_low": (f, k * np.abs(low.compliance(f, [x])[:, 0])),
        "undamped_high": (f, k * np.abs(high.compliance(f, [x])[:, 0])),
    }


def isolation_modes(plat=None, f=None, x=0.0):
    """Book figure: drive-point compliance, paper isolators vs undamped K_L and K_H springs.

    Every curve is the rigid platform, so all are thin (:data:`isoplat.plotting.LW_RIGID`):
    the paper's isolators solid, the undamped springs dashed and dash-dotted.
    """
    plat = paper_platform() if plat is None else plat
    c = isolation_modes_curves(plat, f, x)
    R = plat.isolator.R
    fig, ax = plotting.new_figure(height=3.4)
    lines = {
        "paper": plotting.plot_rigid(
            ax, *c["paper"], color=plotting.COLORS[0],
            label=rf"eq. (4): $R$ = {R:g}, $\tau$ = {plat.isolator.tau:g} s",
        ),
        "undamped_low": plotting.plot_reference(
            ax, *c["undamped_low"], color=plotting.COLORS[2],
            label=r"undamped $K_L$",
        ),
        "undamped_high": plotting.plot_reference(
            ax, *c["undamped_high"], color=plotting.COLORS[1], ls="-.",
            label=r"undamped $K_H = RK_L$",
        ),
    }
    f_all = c["paper"][0]
    plotting.loglog_axes(ax, xlim=(f_all[0], f_all[-1]), ylim=(1e-3, 1e2),
                         ylabel=r"$k\,|u(0)/F|$ ($k = K_L$)")
    # upper right is empty (the curves fall as 1/f^2 there); the antiresonance dips are below
    plotting.legend(ax, loc="upper right", fontsize=8.0)
    return _lines(fig, lines)


# ----------------------------------------------------------------------------------------
# Numbers for the text and the checks table
# ----------------------------------------------------------------------------------------
def coincidence_frequency(plat=None, x=0.0, tolerance=0.01, f_min=0.1, f_max=1e4, n=4000,
                          compliance=None, criterion="complex"):
    r"""Frequency above which the supported compliance stays within ``tolerance`` of the free
    rigid-body line at ``x``, Hz: the highest root of :math:`|u/u_{free} - 1| = \mathrm{tol}`.

    ``compliance(f)`` (vectorised, complex, m/N at ``x``) defaults to the 2x2 solver
    ``plat.rigid().compliance``; pass another (e.g. the derived eq. 10) to cross-check.
    ``criterion="complex"`` compares the complex ratio (amplitude and phase);
    ``"magnitude"`` compares magnitudes only, :math:`||u|/|u_{free}| - 1|`.
    """
    if criterion not in ("complex", "magnitude"):
        raise ValueError(f"criterion must be 'complex' or 'magnitude', got {criterion!r}")
    plat = paper_platform() if plat is None else plat
    if compliance is None:
        def compliance(fr):
            return plat.rigid().compliance(fr, [x])[:, 0]

    def dev(fr):
        fr = np.atleast_1d(np.asarray(fr, dtype=float))
        free = ip.free_body_compliance(plat.beam, fr, [x], at=0.0)[:, 0]
        ratio = compliance(fr) / free
        if criterion == "magnitude":
            ratio = np.abs(ratio)
        return np.abs(ratio - 1.0) - tolerance

    grid = np.geomspace(f_min, f_max, n)
    d = dev(grid)
    above = np.nonzero(d >= 0)[0]
    if above.size == 0:
        return float(f_min)
    i = int(above[-1])
    if i == grid.size - 1:
        return math.nan
    return float(brentq(lambda fr: dev(fr)[0], grid[i], grid[i + 1], xtol=1e-12, rtol=1e-12))


def roots_table(plat=None):
    """Markdown table of the isolation roots (``plat.rigid().rigid_body_frequencies()``).

    One row per root: the mode it belongs to, the complex root (Hz), and what it is (real decay
    rate, or an oscillation with its natural frequency and damping ratio).
    """
    plat = paper_platform() if plat is None else plat
    roots = plat.rigid().rigid_body_frequencies()
    nominal = plat.nominal_rigid_body_frequencies()
    names = ("bounce", "rocking")
    rows = [
        "| mode (undamped on $K_L$) | root $f_r$, Hz | kind |",
        "| --- | --- | --- |",
    ]
    for j, name in enumerate(names):
        for r in roots[j]:
            mag = abs(r)
            if abs(r.real) <= 1e-9 * mag:
                kind = (f"no oscillation: decays as $e^{{-2\\pi\\,{r.imag:.3f}\\,t}}$ "
                        f"(time constant {1 / (2 * math.pi * r.imag) * 1e3:.0f} ms)")
                txt = f"{r.imag:.4f} i"
            else:
                zeta = r.imag / mag
                kind = (f"damped oscillation: natural frequency {mag:.3f} Hz, damping ratio "
                        f"$\\zeta$ = {zeta:.3f}")
                txt = f"{r.real:+.4f} + {r.imag:.4f} i"
            rows.append(f"| {name} ({nominal[j]:.3f} Hz) | {txt} | {kind} |")
    return "\n".join(rows)


def cubic_isolation_roots(f_nominal, R, tau):
    r"""Roots of one isolation mode from the real cubic, complex Hz (Im > 0 decays).

    A mode of undamped circular frequency :math:`\omega_j` on :math:`K_L` obeys
    :math:`\hat K(\omega) = \omega^2/\omega_j^2`; with :math:`\omega = i s` this is the real cubic
    :math:`\tau s^3 - s^2 + R\tau\omega_j^2 s - \omega_j^2 = 0`. Independent of the library's
    refinement on the characteristic determinant. Sorted by (real part, imaginary part).
    """
    w2 = (2 * math.pi * f_nominal) ** 2
    s = np.roots([tau, -1.0, R * tau * w2, -w2])
    f = 1j * s / (2 * math.pi)
    return np.array(sorted(f, key=lambda z: (round(z.real, 9), z.imag)))


def moment_of_inertia_quadrature(beam):
    r""":math:`J = \int_0^L \rho A\,(x - L/2)^2\,dx` by Gauss quadrature, kg m^2 (eq. 9 check)."""
    from scipy.integrate import quad

    L = beam.length
    return float(quad(lambda x: beam.mass_per_length * (x - L / 2) ** 2, 0.0, L)[0])


def local_maxima(f, y):
    """Frequencies of the interior local maxima of a sampled curve ``y(f)``."""
    from .beam import local_maxima as maxima  # one implementation (beam also returns values)

    return maxima(f, y)[0]
