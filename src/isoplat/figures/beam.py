r"""Chapter 3, the flexible beam on isolators: paper Figs 8-10 and 12-14, and the chapter's numbers.

Figures follow the contract of :mod:`isoplat.figures`: ``figN_curves(...)`` computes the plotted
data, ``figN(...)`` draws it with :mod:`isoplat.plotting` and keeps the lines in
``fig.isoplat_lines`` under the same keys. Every parameter defaults to the paper's case
(:func:`paper_platform`).

The second half of the module holds the *independent* computations the chapter checks the
solver against (closed-form free-free modes, modal superposition, first-order perturbation of
the roots, quasi-static bending under the rigid body's inertia loads). They use the Krylov
functions of :mod:`isoplat.krylov` and the rigid platform, never the flexible solver of
:mod:`isoplat.platform`, so an agreement is a real check.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
from scipy.optimize import brentq

from .. import krylov, plotting, studies
from ..beam import Beam
from ..isolator import PneumaticIsolator, normalised_stiffness
from ..platform import Platform
from ..rigid import free_body_compliance

__all__ = [
    "PAPER",
    "paper_platform",
    "response_grid",
    "diameter_grid",
    "characteristic_functions",
    "characteristic_roots",
    "real_stiffness_rigid_roots",
    "rigid_mode_roots",
    "fig8_curves",
    "fig8",
    "mode_frequencies",
    "fig9_curves",
    "fig9",
    "fig10_curves",
    "fig10",
    "fig12_curves",
    "fig12",
    "fig13_curves",
    "fig13",
    "fig14_curves",
    "fig14",
    "free_free_mode",
    "free_free_modal_mass",
    "krylov_derivative_errors",
    "krylov_reference_errors",
    "characteristic_identity_error",
    "root_shifts",
    "modal_receptance",
    "modal_transmissibility",
    "modal_compliance",
    "textbook_force_compliance",
    "rigid_band_limits",
    "single_mode_band_estimates",
    "drive_point_antiresonances",
    "local_peak_factor",
    "log_slope",
    "quasi_static_shapes",
    "quasi_static_bending",
    "quasi_static_relative_displacement",
    "free_body_bending_constants",
    "quasi_static_plateaus",
    "first_mode_amplification",
    "local_maxima",
    "quasi_static_amplification",
    "quasi_static_limit",
    "quasi_static_ratios",
    "relative_motion_crossing",
    "floor_bending_fraction_frequency",
    "mode_shape_ratios",
]

#: The paper's case. Mass and length are arbitrary (all results are non-dimensional).
PAPER = {
    "mass": 300.0,
    "length": 2.4,
    "f1": 200.0,
    "loss_factor": 0.01,
    "f0": 1.0,
    "R": 16.0,
    "tau": 0.02,
}

#: Symmetric-log threshold of Fig. 8 (values of det/cosh(beta) below it are drawn linearly).
FIG8_LINTHRESH = 1e-6

_X_LABEL = "Frequency (Hz)"


def paper_platform(mass=PAPER["mass"], length=PAPER["length"]):
    """The paper's platform: f1 = 200 Hz, eta = 0.01, isolators f0 = 1 Hz, R = 16, tau = 0.02 s."""
    beam = Beam(mass=mass, length=length, f1=PAPER["f1"], loss_factor=PAPER["loss_factor"])
    iso = PneumaticIsolator(f0=PAPER["f0"], R=PAPER["R"], tau=PAPER["tau"])
    return Platform(beam, iso)


def _plat(plat):
    return paper_platform() if plat is None else plat


def response_grid(plat, f_min=0.1, f_max=2000.0):
    """Frequencies of the transmissibility and compliance figures (peaks resolved), Hz."""
    return studies.frequency_grid(plat, f_min, f_max)


def diameter_grid(plat, f_min=0.1, f_max=2000.0):
    """Lighter grid for relative displacement and misalignment (Figs 12, 14), Hz.

    A maximum over all pairs of points costs ~2 ms per frequency; 400 log points plus 61 per
    resonance (spacing 0.2 half-power widths, peak heights right to ~0.5 %) keep a figure at
    ~2 s.
    """
    return studies.frequency_grid(plat, f_min, f_max, n=400, per_peak=61)


def _undamped(beam):
    return Beam(beam.mass, beam.length, bending_stiffness=beam.bending_stiffness)


# ----------------------------------------------------------------------------------------
# Fig. 8 - graphical solution of the characteristic equation
# ----------------------------------------------------------------------------------------
def characteristic_functions(plat, f):
    r"""Characteristic functions of Fig. 8 at real frequencies ``f`` (Hz).

    ``beta`` is the real frequency parameter of the undamped beam, ``free_free`` is the
    free-free determinant :math:`U^2 - TV` (the paper numbers it (20), like the derivative
    relations before it; the book writes (20')), and ``supported`` is eq. (25) with
    :math:`k_r = \mathrm{Re}\,K(\omega) L^3/EI`: the real part of the isolator stiffness, as
    the paper's caption says.

    Returns
    -------
    beta, free_free, supported : (f.size,) arrays
    """
    f = np.asarray(f, dtype=float)
    beta = _undamped(plat.beam).frequency_parameter(f).real
    k_r = plat.relative_stiffness(f)[:, 0].real
    return beta, krylov.free_free_determinant(beta), krylov.supported_determinant(beta, k_r)


def characteristic_roots(plat, f_min=0.1, f_max=2000.0, n=4000):
    """Zero crossings of the two curves of Fig. 8 in [f_min, f_max], Hz.

    Sign changes on a log grid refined by Brent's method. Returns ``(free_free, supported)``.
    """
    grid = np.geomspace(f_min, f_max, n)
    out = []
    for j in (1, 2):
        def fun(x, j=j):
            return float(characteristic_functions(plat, np.array([x]))[j][0])

        d = characteristic_functions(plat, grid)[j]
        idx = np.nonzero(np.sign(d[1:]) * np.sign(d[:-1]) < 0)[0]
        out.append(np.array([brentq(fun, grid[i], grid[i + 1], xtol=1e-12, rtol=1e-14)
                             for i in idx]))
    return out[0], out[1]


def real_stiffness_rigid_roots(plat=None):
    r"""Frequencies where :math:`m\omega^2 = 2\,\mathrm{Re}K(\omega)` and
    :math:`J\omega^2 = \mathrm{Re}K(\omega)L^2/2`, Hz (symmetric platform, isolators at the ends).

    The rigid-body limits of the two low zero crossings of the supported curve of Fig. 8: for
    small :math:`\beta`, eq. (25) is :math:`(k_r^2/\beta^4)(1 - \beta^4/2k_r)(1 - \beta^4/6k_r)
    + O(k_r^2)`. With the real part of :math:`K` they sit above the nominal :math:`f_0` and
    :math:`\sqrt3 f_0`, because :math:`\mathrm{Re}K/K_L = (1 + R(\omega\tau)^2)/(1 +
    (\omega\tau)^2) > 1` at every :math:`f > 0`.
    """
    plat = _plat(plat)
    K_L, R, tau = plat.isolator_parameters[0]
    f0 = math.sqrt(2 * K_L / plat.beam.mass) / (2 * math.pi)

    def g(f, n):
        return (f / f0) ** 2 - n * float(normalised_stiffness(np.array([f]), R, tau)[0].real)

    return np.array([brentq(g, 0.5 * f0, 20 * f0 * math.sqrt(R), args=(n,), xtol=1e-13)
                     for n in (1.0, 3.0)])


def rigid_mode_roots(plat=None):
    r"""Isolation roots of the rigid platform from the closed-form cubics, complex Hz, (2, 3).

    A rigid mode of undamped frequency :math:`\Omega_j/2\pi` on :math:`K_L` (bounce
    :math:`f_0`, rocking :math:`\sqrt3 f_0` for the paper's end isolators) obeys
    :math:`\omega^2 = \Omega_j^2 (1 + iR\omega\tau)/(1 + i\omega\tau)` (eq. 4), i.e. the cubic
    :math:`i\tau\omega^3 + \omega^2 - iR\tau\Omega_j^2\omega - \Omega_j^2 = 0`: three roots per
    mode, not one pair, because the three-parameter :math:`K(\omega)` adds the chamber
    relaxation (one root per mode is a pure decay). Row 0 bounce, row 1 rocking, each sorted
    by :func:`isoplat.figures.rigid.cubic_isolation_roots`. Im f > 0 decays. Equal isolators
    only (``plat.isolator_parameters`` must share R and tau).
    """
    from .rigid import cubic_isolation_roots

    plat = _plat(plat)
    params = {(R, tau) for _, R, tau in plat.isolator_parameters}
    if len(params) != 1:
        raise ValueError("rigid_mode_roots needs isolators with one R and tau")
    (R, tau), = params
    return np.array([cubic_isolation_roots(fn, R, tau)
                     for fn in plat.nominal_rigid_body_frequencies()])


def fig8_curves(plat=None, f=None):
    r"""Curves of Fig. 8: :math:`\det/\cosh\beta` of the free-free and the supported beam.

    Dividing by :math:`\cosh\beta > 0` moves no zero and keeps the oscillation at high
    frequency bounded (:math:`\to -\cos\beta/2`); the figure draws it on a symmetric-log axis.
    Keys ``free_free``, ``supported`` (curves) and ``free_free_roots``, ``supported_roots``
    (the zero crossings, y = 0).
    """
    plat = _plat(plat)
    f = np.geomspace(0.1, 2000.0, 6000) if f is None else np.asarray(f, dtype=float)
    beta, dff, dsup = characteristic_functions(plat, f)
    c = np.cosh(beta)
    rff, rsup = characteristic_roots(plat, float(f.min()), float(f.max()))
    return {
        "free_free": (f, dff / c),
        "supported": (f, dsup / c),
        "free_free_roots": (rff, np.zeros(rff.size)),
        "supported_roots": (rsup, np.zeros(rsup.size)),
    }


def fig8(plat=None, f=None):
    """Fig. 8: graphical solution of the characteristic equation.

    Thin line free-free (eq. 20'), thick line supported (eq. 25 with Re K); roots marked.
    """
    curves = fig8_curves(plat, f)
    fig, ax = plotting.new_figure(height=3.9)
    lines = {}
    lines["supported"] = plotting.plot_flexible(
        ax, *curves["supported"], color=plotting.COLORS[1],
        label="supported by the isolators, eq. (25), Re K")
    lines["free_free"] = plotting.plot_rigid(
        ax, *curves["free_free"], color=plotting.COLORS[0], lw=1.2,
        label="free-free, eq. (20′)")
    lines["supported_roots"] = ax.plot(
        *curves["supported_roots"], "o", ms=6.5, mfc="none", mec=plotting.COLORS[1], mew=1.6,
        label="roots (supported)", zorder=5)[0]
    lines["free_free_roots"] = ax.plot(
        *curves["free_free_roots"], "x", ms=6, color=plotting.COLORS[0], mew=1.4,
        label="roots (free-free)", zorder=6)[0]
    ax.set_xscale("log")
    ax.set_yscale("symlog", linthresh=FIG8_LINTHRESH, linscale=0.6)
    ax.axhline(0.0, color="0.3", lw=0.7, zorder=1)
    ax.set_xlim(curves["free_free"][0].min(), curves["free_free"][0].max())
    ax.set_ylim(-1.0, 1.0)
    ax.set_yticks([-1, -1e-2, -1e-4, 0, 1e-4, 1e-2, 1])
    ax.grid(True, which="major", color="0.85", lw=0.5)
    ax.set_xlabel(_X_LABEL)
    ax.set_ylabel(r"$\det(\beta)\,/\cosh\beta$  (symmetric log)")
    plotting.legend(ax, loc="lower left", bbox_to_anchor=(0.0, 1.01), ncol=2, borderaxespad=0.0)
    fig.isoplat_lines = lines
    return fig


# ----------------------------------------------------------------------------------------
# Fig. 9 - rigid and flexural modes
# ----------------------------------------------------------------------------------------
def mode_frequencies(plat=None, n_flexural=4):
    """Frequencies that label Fig. 9, Hz: nominal bounce and rocking, damped flexural Re f_n."""
    plat = _plat(plat)
    nominal = plat.nominal_rigid_body_frequencies()
    out = {"bounce": float(nominal[0]), "rocking": float(nominal[1])}
    for i, r in enumerate(plat.natural_frequencies(n_flexural), start=1):
        out[f"mode{i}"] = float(r.real)
    return out


def fig9_curves(plat=None, n_flexural=4, xi=None):
    """Mode shapes of Fig. 9 against x/L, all with max |shape| = 1.

    Bounce and rocking are the rigid shapes (1 and 1 - 2x/L); the flexural modes come from
    :meth:`Platform.mode_shape` at the complex roots, signed positive at x = 0 (real part;
    the imaginary part of the normalised shape is ~1e-6).
    """
    plat = _plat(plat)
    xi = np.linspace(0.0, 1.0, 301) if xi is None else np.asarray(xi, dtype=float)
    out = {"bounce": (xi, np.ones_like(xi)), "rocking": (xi, 1.0 - 2.0 * xi)}
    for i, r in enumerate(plat.natural_frequencies(n_flexural), start=1):
        shape = plat.mode_shape(r, xi * plat.beam.length)
        end = complex(plat.mode_shape(r, [0.0])[0])
        out[f"mode{i}"] = (xi, (shape * (abs(end) / end)).real)  # positive at x = 0
    return out


def fig9(plat=None, n_flexural=4):
    """Fig. 9: rigid and flexural modes of the beam on soft isolators, same amplitude."""
    plat = _plat(plat)
    curves = fig9_curves(plat, n_flexural)
    freqs = mode_frequencies(plat, n_flexural)
    keys = list(curves)
    ncols = 2
    nrows = math.ceil(len(keys) / ncols)
    fig, axes = plotting.new_figure(nrows, ncols, height=1.45 * nrows + 0.3, sharex=True,
                                    sharey=True, squeeze=False)
    titles = {"bounce": "bounce (rigid)", "rocking": "rocking (rigid)"}
    lines = {}
    for k, ax in zip(keys, axes.ravel()):
        rigid = k in ("bounce", "rocking")
        name = titles.get(k, f"flexural mode {k[4:]}")
        note = " (nominal, on $K_L$)" if rigid else ""
        ax.axhline(0.0, color="0.55", lw=0.7, ls="--", zorder=1)
        draw = plotting.plot_rigid if rigid else plotting.plot_flexible
        kw = {"color": "0.1"} if rigid else {"color": plotting.COLORS[0]}
        lines[k] = draw(ax, *curves[k], **kw)
        ax.set_title(f"{name}: {freqs[k]:.{2 if rigid else 1}f} Hz{note}", fontsize=9.5)
        ax.set_ylim(-1.35, 1.35)
        ax.set_xlim(0.0, 1.0)
        ax.set_yticks([-1, 0, 1])
    for ax in axes[-1]:
        ax.set_xlabel("Position along the beam, $x/L$")
    for ax in axes[:, 0]:
        ax.set_ylabel("shape")
    for ax in axes.ravel()[len(keys):]:
        ax.set_visible(False)
    fig.isoplat_lines = lines
    return fig


# ----------------------------------------------------------------------------------------
# Fig. 10 - transmissibility
# ----------------------------------------------------------------------------------------
def fig10_curves(plat=None, f=None):
    """|u/u0| at the edge x = 0 and at the centre x = L/2, flexible and rigid."""
    plat = _plat(plat)
    f = response_grid(plat) if f is None else np.asarray(f, dtype=float)
    x = [0.0, plat.beam.length / 2]
    flex = np.abs(plat.transmissibility(f, x))
    rig = np.abs(plat.rigid().transmissibility(f, x))
    return {
        "edge_flexible": (f, flex[:, 0]),
        "edge_rigid": (f, rig[:, 0]),
        "centre_flexible": (f, flex[:, 1]),
        "centre_rigid": (f, rig[:, 1]),
    }


def _pair_panels(curves, specs, ylabel, height=5.6, ylim=None):
    fig, axes = plotting.new_figure(len(specs), 1, height=height, sharex=True)
    axes = np.atleast_1d(axes)
    lines = {}
    for ax, (label, key_flex, key_rig, title) in zip(axes, specs):
        lines[key_flex] = plotting.plot_flexible(ax, *curves[key_flex], color=plotting.COLORS[0],
                                                 label="flexible beam")
        lines[key_rig] = plotting.plot_rigid(ax, *curves[key_rig], label="rigid beam")
        plotting.loglog_axes(ax, xlabel=_X_LABEL if ax is axes[-1] else "", ylabel=ylabel,
                             ylim=ylim)
        ax.set_xlim(curves[key_flex][0].min(), curves[key_flex][0].max())
        plotting.panel_label(ax, label)
        ax.set_title(title, fontsize=9.5, loc="right")
        plotting.legend(ax, loc="lower left")
    return fig, lines


def fig10(plat=None, f=None):
    """Fig. 10: transmissibility to the edge (a) and the centre (b); thick flexible, thin rigid."""
    curves = fig10_curves(plat, f)
    fig, lines = _pair_panels(
        curves,
        [("(a)", "edge_flexible", "edge_rigid", "edge, $x = 0$"),
         ("(b)", "centre_flexible", "centre_rigid", "centre, $x = L/2$")],
        r"$|u/u_0|$", ylim=(1e-7, 10.0))
    fig.isoplat_lines = lines
    return fig


# ----------------------------------------------------------------------------------------
# Figs 12 and 14 - relative displacement and misalignment
# ----------------------------------------------------------------------------------------
def _quasi_static_grid(plat, f, n=14):
    """Where the quasi-static estimate is marked: up to half the first flexural frequency.

    A few points per decade: it is drawn as open markers, which stay visible on top of the
    thick line they lie on.
    """
    top = min(float(np.max(f)), 0.5 * float(plat.natural_frequencies(1)[0].real))
    return np.geomspace(float(np.min(f)), top, n)


def fig12_curves(plat=None, f=None):
    """Floor excitation: max relative displacement du/u0, max misalignment alpha L/u0.

    Key ``edge`` is the absolute edge response |u(0)/u0|, drawn as a reference in panel (a);
    ``quasi_static`` and ``quasi_static_misalignment`` are the quasi-static bending estimates
    (:func:`quasi_static_bending`) of the two panels.
    """
    plat = _plat(plat)
    f = diameter_grid(plat) if f is None else np.asarray(f, dtype=float)
    r = plat.floor_response(f)
    fq = _quasi_static_grid(plat, f)
    L = plat.beam.length
    return {
        "relative": (f, r.relative_displacement()),
        "misalignment": (f, r.misalignment() * L),
        "edge": (f, np.abs(r.displacement([0.0])[:, 0])),
        "quasi_static": (fq, quasi_static_bending(plat, fq, "floor", n_grid=201)),
        "quasi_static_misalignment": (
            fq, quasi_static_bending(plat, fq, "floor", quantity="misalignment", n_grid=201)),
    }


def fig14_curves(plat=None, f=None, k_ref=None):
    """Force at x = 0: k du/F (flexural part) and k alpha L/F, referred to 1/k.

    Key ``edge`` is the absolute end compliance k|u(0)/F|, drawn as a reference in panel (a);
    ``quasi_static`` and ``quasi_static_misalignment`` as in :func:`fig12_curves`.
    """
    plat = _plat(plat)
    k = plat.static_stiffness if k_ref is None else float(k_ref)
    f = diameter_grid(plat) if f is None else np.asarray(f, dtype=float)
    r = plat.force_response(f, 0.0)
    fq = _quasi_static_grid(plat, f)
    L = plat.beam.length
    return {
        "relative": (f, k * r.relative_displacement()),
        "misalignment": (f, k * r.misalignment() * L),
        "edge": (f, k * np.abs(r.displacement([0.0])[:, 0])),
        "quasi_static": (fq, k * quasi_static_bending(plat, fq, "force", 0.0, n_grid=201)),
        "quasi_static_misalignment": (
            fq, k * quasi_static_bending(plat, fq, "force", 0.0, quantity="misalignment",
                                         n_grid=201)),
    }


_QS_STYLE = {"color": "0.05", "ls": "none", "marker": "o", "ms": 5.0, "mfc": "white",
             "mew": 1.2, "zorder": 4}
_QS_LABEL = "quasi-static bending (rigid-body inertia loads)"


def _motion_figure(curves, ylabels, edge_label, ylim_a):
    fig, axes = plotting.new_figure(2, 1, height=5.6, sharex=True)
    lines = {}
    f = curves["relative"][0]
    lines["relative"] = plotting.plot_flexible(axes[0], *curves["relative"],
                                               color=plotting.COLORS[0],
                                               label=r"max relative displacement $\Delta u$")
    lines["edge"] = plotting.plot_reference(axes[0], *curves["edge"], label=edge_label)
    lines["quasi_static"] = plotting.plot_reference(
        axes[0], *curves["quasi_static"], label=_QS_LABEL, **_QS_STYLE)
    lines["misalignment"] = plotting.plot_flexible(axes[1], *curves["misalignment"],
                                                   color=plotting.COLORS[1],
                                                   label=r"max misalignment $\alpha$")
    lines["quasi_static_misalignment"] = plotting.plot_reference(
        axes[1], *curves["quasi_static_misalignment"], label=_QS_LABEL, **_QS_STYLE)
    for ax, label, ylabel in zip(axes, ("(a)", "(b)"), ylabels):
        plotting.loglog_axes(ax, xlabel=_X_LABEL if label == "(b)" else "", ylabel=ylabel,
                             ylim=ylim_a if label == "(a)" else None)
        ax.set_xlim(f.min(), f.max())
        plotting.panel_label(ax, label, loc="upper right")
        plotting.legend(ax, loc="lower center" if label == "(a)" else "lower right",
                        fontsize=8.5)
    return fig, lines


def fig12(plat=None, f=None):
    """Fig. 12: (a) max relative displacement and (b) max misalignment under floor motion."""
    curves = fig12_curves(plat, f)
    fig, lines = _motion_figure(
        curves,
        (r"$\Delta u/u_0$", r"$\alpha L/u_0$ (non-dimensional)"),
        r"absolute edge motion $|u(0)/u_0|$", (1e-7, 3.0))
    fig.isoplat_lines = lines
    return fig


def fig14(plat=None, f=None, k_ref=None):
    """Fig. 14: (a) max relative flexural displacement and (b) max misalignment per unit force."""
    curves = fig14_curves(plat, f, k_ref)
    fig, lines = _motion_figure(
        curves,
        (r"$k\,\Delta u/F$", r"$k\,\alpha L/F$ (non-dimensional)"),
        r"absolute end compliance $k|u(0)/F|$", (1e-8, 3.0))
    fig.isoplat_lines = lines
    return fig


# ----------------------------------------------------------------------------------------
# Fig. 13 - dynamic compliance
# ----------------------------------------------------------------------------------------
_FIG13_POINTS = ("end", "middle", "other")


def fig13_curves(plat=None, f=None, k_ref=None):
    """k|u/F| with the force at x = 0: at x = 0 (end), L/2 (middle) and L (other end).

    Keys ``<point>_flexible``, ``<point>_rigid`` (the supported rigid platform) and
    ``<point>_free_body``: the paper's "rigid body line", the free rigid body of
    :func:`isoplat.free_body_compliance` (Newton's second law, slope -2 on log-log axes).
    """
    plat = _plat(plat)
    k = plat.static_stiffness if k_ref is None else float(k_ref)
    f = response_grid(plat) if f is None else np.asarray(f, dtype=float)
    L = plat.beam.length
    x = [0.0, L / 2, L]
    flex = k * np.abs(plat.compliance(f, x, at=0.0))
    rig = k * np.abs(plat.rigid().compliance(f, x, at=0.0))
    free = k * np.abs(free_body_compliance(plat.beam, f, x, at=0.0))
    out = {}
    for j, name in enumerate(_FIG13_POINTS):
        out[f"{name}_flexible"] = (f, flex[:, j])
        out[f"{name}_rigid"] = (f, rig[:, j])
        out[f"{name}_free_body"] = (f, free[:, j])
    return out


def fig13(plat=None, f=None, k_ref=None):
    """Fig. 13: compliance at the end (a), transfer to the middle (b) and other end (c).

    Thick flexible, thin supported rigid platform, dashed the free rigid body.
    """
    curves = fig13_curves(plat, f, k_ref)
    fig, lines = _pair_panels(
        curves,
        [("(a)", "end_flexible", "end_rigid", "at the force, $x = 0$"),
         ("(b)", "middle_flexible", "middle_rigid", "middle, $x = L/2$"),
         ("(c)", "other_flexible", "other_rigid", "other end, $x = L$")],
        r"$k\,|u/F|$", height=7.6, ylim=(1e-7, 10.0))
    for ax, name in zip(fig.axes, _FIG13_POINTS):
        lines[f"{name}_free_body"] = plotting.plot_reference(
            ax, *curves[f"{name}_free_body"], label=r"free rigid body ($1/f^2$)")
        plotting.legend(ax, loc="lower left")
    fig.isoplat_lines = lines
    return fig


# ----------------------------------------------------------------------------------------
# Independent computations the chapter checks the solver against
# ----------------------------------------------------------------------------------------
def free_free_mode(n, xi):
    r"""Closed-form free-free mode ``n`` (eq. 19 with eqs 16-17), normalised to 1 at x = 0.

    :math:`\phi_n(\xi) = S(\beta_n\xi) - \frac{U(\beta_n)}{V(\beta_n)}T(\beta_n\xi)`, from
    :math:`C_1U + C_2V = 0`. Evaluated in the equivalent exponential form
    :math:`\tfrac12[\tfrac{1+\sigma}{2}e^{-\beta\xi} + \tfrac{1-\sigma}{2}e^{\beta\xi}
    + \cos\beta\xi - \sigma\sin\beta\xi]`, :math:`\sigma = U/V`, with :math:`1 - \sigma`
    written without cancellation, so that high modes (large :math:`\beta`) keep their digits.
    """
    beta = float(krylov.free_free_roots(n)[-1])
    xi = np.asarray(xi, dtype=float)
    em = math.exp(-beta)
    sb, cb = math.sin(beta), math.cos(beta)
    denom = 1.0 - em * em - 2.0 * sb * em  # 2 e^{-beta} (sinh - sin)
    sigma = (1.0 + em * em - 2.0 * cb * em) / denom  # (cosh - cos) / (sinh - sin)
    one_minus_sigma_e = 2.0 * (cb - sb - em) / denom  # e^{beta} (1 - sigma)
    return 0.5 * (0.5 * (1.0 + sigma) * np.exp(-beta * xi)
                  + 0.5 * one_minus_sigma_e * np.exp(beta * (xi - 1.0))
                  + np.cos(beta * xi) - sigma * np.sin(beta * xi))


@lru_cache(maxsize=64)
def free_free_modal_mass(n, n_quad=200):
    r""":math:`\int_0^1\phi_n^2\,d\xi` of the closed-form mode (the modal mass per unit m)."""
    x, w = np.polynomial.legendre.leggauss(n_quad)
    xi = 0.5 * (x + 1.0)
    return float(0.5 * np.sum(w * free_free_mode(n, xi) ** 2))


def krylov_derivative_errors(z=None, h=1e-30, relative_to="cosh"):
    r"""Largest errors of the circular derivatives (eq. 20), by the complex-step method.

    :math:`dS/dz = V`, :math:`dV/dz = U`, :math:`dU/dz = T`, :math:`dT/dz = S` (with
    :math:`z = \kappa x` the factor :math:`\kappa` of eq. 20 is the chain rule). The complex
    step :math:`\mathrm{Im} f(z + ih)/h` has no subtractive cancellation *of the step*, but it
    differentiates the formula of ``f``: the step of :math:`S = (\cosh z + \cos z)/2` is
    :math:`(\sinh z - \sin z)/2` formed by a subtraction, which cancels at small ``z``
    (error :math:`\approx 6\epsilon/z^2` relative to :math:`V \approx z^3/6`).

    Parameters
    ----------
    z : array_like, optional
        Arguments, default 801 points on [0, 20].
    h : float
        Complex step.
    relative_to : {"cosh", "value"}
        Normalise each error by :math:`\cosh z` (the size of the terms; blind to small-z
        cancellation) or by :math:`|G(z)|`, the derivative itself (``z = 0`` skipped, where
        :math:`V = U = T = 0`).

    Returns
    -------
    dict ``{"dS/dz = V": err, ...}``.
    """
    z = np.linspace(0.0, 20.0, 801) if z is None else np.asarray(z, dtype=float)
    if relative_to not in ("cosh", "value"):
        raise ValueError(f"relative_to must be 'cosh' or 'value', got {relative_to!r}")
    zc = z + 1j * h
    pairs = {"dS/dz = V": (krylov.S, krylov.V), "dV/dz = U": (krylov.V, krylov.U),
             "dU/dz = T": (krylov.U, krylov.T), "dT/dz = S": (krylov.T, krylov.S)}
    out = {}
    for key, (fn, dn) in pairs.items():
        exact = dn(z)
        err = np.abs(np.imag(fn(zc)) / h - exact)
        if relative_to == "cosh":
            out[key] = float(np.max(err / np.cosh(z)))
        else:
            keep = exact != 0
            out[key] = float(np.max(err[keep] / np.abs(exact[keep])))
    return out


def krylov_reference_errors(z=None, dps=40):
    r"""Largest error of the library's :math:`S, T, U, V` relative to their own size.

    Against the closed forms of eq. (18) evaluated with ``dps``-digit mpmath arithmetic, on
    ``z`` (default: 120 log points on [1e-4, 1] and 200 linear points on [1, 20], where
    :math:`U \approx z^2/2` and :math:`V \approx z^3/6` are small and a naive
    :math:`\cosh - \cos`, :math:`\sinh - \sin` would lose digits). Returns ``{"S": err, ...}``.
    """
    import mpmath as mp

    if z is None:
        z = np.concatenate([np.geomspace(1e-4, 1.0, 120), np.linspace(1.0, 20.0, 201)[1:]])
    z = np.asarray(z, dtype=float)
    forms = {"S": (1, 1), "T": (1, 1), "U": (1, -1), "V": (1, -1)}
    out = {}
    with mp.workdps(int(dps)):
        for name, (a, b) in forms.items():
            hyp, trig = (mp.cosh, mp.cos) if name in "SU" else (mp.sinh, mp.sin)
            ref = np.array([float((a * hyp(mp.mpf(float(v))) + b * trig(mp.mpf(float(v)))) / 2)
                            for v in z])
            lib = getattr(krylov, name)(z)
            out[name] = float(np.max(np.abs(lib - ref) / np.abs(ref)))
    return out


def characteristic_identity_error(beta=None):
    r"""Largest :math:`|U^2 - TV - (1 - \cosh\beta\cos\beta)/2| / \cosh^2\beta` on ``beta``."""
    b = np.linspace(0.0, 20.0, 2001) if beta is None else np.asarray(beta, dtype=float)
    lhs = krylov.U(b) ** 2 - krylov.T(b) * krylov.V(b)
    return float(np.max(np.abs(lhs - krylov.free_free_determinant(b)) / np.cosh(b) ** 2))


def root_shifts(plat=None, n=3):
    r"""How much the isolators raise the flexural frequencies (undamped beam), Hz.

    Returns a dict of arrays (one entry per mode):

    * ``free_free``: :math:`f_n` of eq. (20);
    * ``static``: shift with the static stiffness :math:`K_L` (isolator with tau = 0);
    * ``actual``: shift with the isolators' real, frequency-dependent :math:`K(\omega)`;
    * ``static_estimate``, ``actual_estimate``: first-order perturbation (Rayleigh),
      :math:`\delta f_n = \sum_i \mathrm{Re}K_i\,\phi_n(x_i)^2 / (8\pi^2 f_n M_n)` with the
      closed-form modes and modal masses: :math:`2f_0^2/f_n` for the paper's ends and
      :math:`K_L`, times :math:`\mathrm{Re}K(f_n)/K_L` with the actual stiffness.
    """
    plat = _plat(plat)
    iso = plat.isolator
    if not isinstance(iso, PneumaticIsolator):
        raise ValueError("root_shifts needs a PneumaticIsolator (f0, R, tau)")
    beam = _undamped(plat.beam)
    ff = beam.free_free_frequencies(n)
    static_iso = PneumaticIsolator(f0=iso.f0, R=iso.R, tau=0.0)
    static = Platform(beam, static_iso, isolator_positions=plat.isolator_positions)
    actual = Platform(beam, iso, isolator_positions=plat.isolator_positions)
    xi = np.array(plat.isolator_positions) / beam.length
    est_static, est_actual = [], []
    K_L = np.array([p[0] for p in plat.isolator_parameters])
    for j in range(n):
        phi2 = free_free_mode(j + 1, xi) ** 2
        Mn = beam.mass * free_free_modal_mass(j + 1)
        ReK = plat.isolator_stiffness(np.array([ff[j]]))[0].real
        est_static.append(np.sum(K_L * phi2) / (8 * math.pi**2 * ff[j] * Mn))
        est_actual.append(np.sum(ReK * phi2) / (8 * math.pi**2 * ff[j] * Mn))
    return {
        "free_free": ff,
        "static": static.natural_frequencies(n).real - ff,
        "actual": actual.natural_frequencies(n).real - ff,
        "static_estimate": np.array(est_static),
        "actual_estimate": np.array(est_actual),
    }


def modal_receptance(plat, f, xi, xi_p, n_modes=30):
    r"""Free-free beam receptance by modal superposition, m/N, shape (f.size, xi.size, xi_p.size).

    Rigid bounce (:math:`\phi = 1`, mass m) and rocking (:math:`\phi = 1 - 2\xi`, mass m/3)
    plus ``n_modes`` closed-form flexural modes with :math:`\omega_n^2(1 + i\eta)`:
    :math:`H = \sum \phi(\xi)\phi(\xi_p) / (M(\omega_n^2(1+i\eta) - \omega^2))`. ``f > 0``.
    """
    beam = plat.beam
    f = np.asarray(f, dtype=float)
    if np.any(f <= 0):
        raise ValueError("modal_receptance needs f > 0")
    xi = np.atleast_1d(np.asarray(xi, dtype=float))
    xi_p = np.atleast_1d(np.asarray(xi_p, dtype=float))
    w2 = (2 * np.pi * f)[:, None, None] ** 2
    m = beam.mass
    H = -np.ones((xi.size, xi_p.size)) / m / w2
    H = H - np.outer(1 - 2 * xi, 1 - 2 * xi_p) / (m / 3) / w2
    wn2 = (2 * np.pi * _undamped(beam).free_free_frequencies(n_modes)) ** 2
    for n in range(1, n_modes + 1):
        Mn = m * free_free_modal_mass(n)
        H = H + np.outer(free_free_mode(n, xi), free_free_mode(n, xi_p)) / (
            Mn * (wn2[n - 1] * (1 + 1j * beam.loss_factor) - w2))
    return H


def _modal_solve(plat, f, xi, kind, at_xi, n_modes):
    if plat.dampers:
        raise ValueError("the modal check model has no tuned mass dampers")
    L = plat.beam.length
    xs = np.array(plat.isolator_positions) / L
    K = plat.isolator_stiffness(f)  # (nf, 2)
    Hss = modal_receptance(plat, f, xs, xs, n_modes)
    A = np.eye(2)[None] + Hss * K[:, None, :]
    Hxs = modal_receptance(plat, f, xi, xs, n_modes)
    if kind == "floor":
        b = np.einsum("fij,fj->fi", Hss, K)
        us = np.linalg.solve(A, b[..., None])[..., 0]
        return np.einsum("fij,fj->fi", Hxs, K * (1.0 - us))
    Hsa = modal_receptance(plat, f, xs, [at_xi], n_modes)[..., 0]
    us = np.linalg.solve(A, Hsa[..., None])[..., 0]
    Hxa = modal_receptance(plat, f, xi, [at_xi], n_modes)[..., 0]
    return Hxa - np.einsum("fij,fj->fi", Hxs, K * us)


def modal_transmissibility(plat, f, x, n_modes=30):
    """u(x)/u0 of the platform from free-free modal superposition plus the two isolators."""
    f = np.atleast_1d(np.asarray(f, dtype=float))
    xi = np.atleast_1d(np.asarray(x, dtype=float)) / plat.beam.length
    return _modal_solve(plat, f, xi, "floor", None, n_modes)


def modal_compliance(plat, f, x, at=0.0, n_modes=30):
    """u(x)/F (m/N) of the platform from free-free modal superposition plus the isolators."""
    f = np.atleast_1d(np.asarray(f, dtype=float))
    L = plat.beam.length
    xi = np.atleast_1d(np.asarray(x, dtype=float)) / L
    return _modal_solve(plat, f, xi, "force", float(at) / L, n_modes)


def textbook_force_compliance(plat, f, x):
    r"""u(x)/F (m/N) of the paper's case from the force analogue of eqs (27)-(28), float64.

    Force F at x = 0, isolators at both ends (eq. 29). At x = 0, :math:`u'' = 0` gives
    :math:`C_3 = 0` and :math:`EI\kappa^3C_4 = -KC_1 + F`, i.e. :math:`C_4 = -\epsilon C_1 +
    \varphi` with :math:`\epsilon = k_r/\beta^3` and :math:`\varphi = FL^3/(EI\beta^3)`. At
    x = L the matrix is that of eq. (23) and only the right-hand side differs from eq. (28):

    .. math::
        C_1(U - \epsilon T) + C_2V = -\varphi T, \qquad
        C_1(T - 2\epsilon S + \epsilon^2V) + C_2(U - \epsilon T) = -\varphi(S - \epsilon V),

    and :math:`u = C_1S + C_2T + (\varphi - \epsilon C_1)V`. Textbook Krylov functions: like
    eq. (28) in float64 it loses about :math:`2\beta\log_{10}e` digits, so it serves as a
    check of the derivation below ~1 kHz only. Needs ``f > 0``, the paper's end isolators,
    no dampers. Complex EI in both :math:`\beta` and :math:`k_r`.
    """
    f = np.atleast_1d(np.asarray(f, dtype=float))
    if np.any(f <= 0):
        raise ValueError("textbook_force_compliance needs f > 0")
    L = plat.beam.length
    if plat.dampers or tuple(plat.isolator_positions) != (0.0, L):
        raise ValueError("textbook_force_compliance is the paper's case: end isolators only")
    EI = plat.beam.complex_bending_stiffness
    beta = plat.beam.frequency_parameter(f)[:, None]
    K = plat.isolator_stiffness(f)[:, :1]
    eps = K * L**3 / (EI * beta**3)
    phi = L**3 / (EI * beta**3)
    s, t, u, v = krylov.S(beta), krylov.T(beta), krylov.U(beta), krylov.V(beta)
    m11, m12 = u - eps * t, v
    m21, m22 = t - 2 * eps * s + eps**2 * v, u - eps * t
    r1, r2 = -phi * t, -phi * (s - eps * v)
    det = m11 * m22 - m12 * m21
    c1 = (r1 * m22 - m12 * r2) / det
    c2 = (m11 * r2 - m21 * r1) / det
    z = beta * np.atleast_1d(np.asarray(x, dtype=float))[None, :] / L
    return c1 * krylov.S(z) + c2 * krylov.T(z) + (phi - eps * c1) * krylov.V(z)


def _band_responses(plat, response, model):
    rig = plat.rigid()
    if response == "compliance":
        solver = plat.compliance
        modal = modal_compliance
        rigid_fn = rig.compliance
    elif response == "edge":
        solver = plat.transmissibility
        modal = modal_transmissibility
        rigid_fn = rig.transmissibility
    else:
        raise ValueError(f"response must be 'compliance' or 'edge', got {response!r}")

    def rigid(f):
        return rigid_fn(f, [0.0])[:, 0]

    if model == "modal":
        def flex(f):
            return modal(plat, f, [0.0])[:, 0]
    else:
        def flex(f):
            return solver(f, [0.0])[:, 0]
    return flex, rigid


def rigid_band_limits(plat=None, response="compliance", model="solver"):
    r"""Where the flexible platform leaves the rigid one below the first mode, Hz.

    One set of criteria for both responses (:func:`isoplat.studies.rigid_band_limit`, searched
    up to the first flexural frequency): ``"10 %"``, the complex deviation
    :math:`|H_{flex}/H_{rigid} - 1| = 0.1`; ``"3 dB"`` and ``"6 dB"``, the level difference
    :math:`|20\log_{10}|H_{flex}/H_{rigid}|| = 3, 6` (ratios 0.708 and 0.501: below the first
    mode the ratio is nearly real and falls, so the curves part downwards); ``"antiresonance"``,
    the minimum of :math:`|H_{flex}|` between 0.25 and 0.95 of the first flexural frequency,
    where the ratio passes close to zero. It comes *before* the first peak.

    Parameters
    ----------
    response : {"compliance", "edge"}
        End compliance :math:`u(0)/F` (force at x = 0) or edge transmissibility
        :math:`u(0)/u_0`.
    model : {"solver", "modal"}
        The library's solver, or the independent free-free modal superposition
        (:func:`modal_compliance`, :func:`modal_transmissibility`).
    """
    plat = _plat(plat)
    if model not in ("solver", "modal"):
        raise ValueError(f"model must be 'solver' or 'modal', got {model!r}")
    flex, rigid = _band_responses(plat, response, model)
    f_1 = float(plat.natural_frequencies(1)[0].real)
    # the departure grows monotonically below the first mode: a coarse starting grid (3.5 %
    # steps) brackets the first crossing, Brent's method does the rest
    kw = {"f_min": 0.1, "n_grid": 200}
    return {
        "10 %": studies.rigid_band_limit(flex, rigid, f_1, 0.1, **kw),
        "3 dB": studies.rigid_band_limit(flex, rigid, f_1, decibels=3.0, **kw),
        "6 dB": studies.rigid_band_limit(flex, rigid, f_1, decibels=6.0, **kw),
        "antiresonance": studies.resonance_peak(lambda f: 1.0 / np.abs(flex(f)),
                                                0.25 * f_1, 0.95 * f_1, n_grid=100)[0],
    }


def single_mode_band_estimates(plat=None, response="compliance"):
    r"""First-mode-only estimates of :func:`rigid_band_limits`, Hz.

    By modal superposition with the free-free modes (effective mass :math:`m/4` at an end),
    below the first mode the ratio of the flexible to the rigid response is, keeping mode 1
    only and :math:`x = (f/f_1)^2`,

    * end compliance (the rigid end's apparent mass is also :math:`m/4`):
      :math:`1 - x/(1 - x)`;
    * edge transmissibility (rigid bounce: the whole mass :math:`m`): :math:`1 - 4x/(1 - x)`.

    A ratio :math:`r` is reached at :math:`x = (1 - r)/(1 - r + w)`, ``w`` = 1 or 4: the 10 %
    limit at :math:`r = 0.9`, 3 dB and 6 dB at :math:`r = 10^{-3/20}, 10^{-6/20}`, and the
    antiresonance at :math:`r = 0` (:math:`f_1/\sqrt2` and :math:`f_1/\sqrt5`). ``f_1`` is the
    platform's first damped natural frequency. Same keys as :func:`rigid_band_limits`.
    """
    plat = _plat(plat)
    weights = {"compliance": 1.0, "edge": 4.0}
    if response not in weights:
        raise ValueError(f"response must be 'compliance' or 'edge', got {response!r}")
    w = weights[response]
    f_1 = float(plat.natural_frequencies(1)[0].real)
    ratios = {"10 %": 0.9, "3 dB": 10 ** (-3 / 20), "6 dB": 10 ** (-6 / 20), "antiresonance": 0.0}
    return {key: f_1 * math.sqrt((1 - r) / (1 - r + w)) for key, r in ratios.items()}


def drive_point_antiresonances(plat=None, n=4, at=0.0):
    """Minima of the drive-point compliance |u(at)/F| below and between flexural peaks, Hz.

    Drive-point antiresonances interlace with the resonances; with the isolation roots near
    1 Hz, the first flexural antiresonance lies *below* the first flexural peak. Returns the
    ``n`` minima in (0.25 f_1, f_1), (f_1, f_2), ..., (f_{n-1}, f_n).
    """
    plat = _plat(plat)
    fr = plat.natural_frequencies(n).real
    edges = np.concatenate([[0.25 * fr[0]], fr])

    def inverse(f):
        return 1.0 / np.abs(plat.compliance(f, [at], at=at)[:, 0])

    return np.array([studies.resonance_peak(inverse, 1.005 * lo, 0.995 * hi)[0]
                     for lo, hi in zip(edges[:-1], edges[1:], strict=True)])


def local_peak_factor(fun, f, step=1.05):
    """``y(f) / sqrt(y(f/step) y(f step))`` for a positive ``fun``: 1 = no peak on log axes."""
    y = np.asarray(fun(np.array([f / step, f, f * step])), dtype=float)
    return float(y[1] / math.sqrt(y[0] * y[2]))


def log_slope(f, y):
    """Least-squares slope of log10 |y| against log10 f (-2 for a 1/f^2 line)."""
    return float(np.polyfit(np.log10(np.asarray(f, dtype=float)),
                            np.log10(np.abs(np.asarray(y))), 1)[0])


def quasi_static_shapes():
    r"""Flexural shapes (rigid part removed) under unit translational / rotational inertia load.

    Non-dimensional :math:`w(\xi)`, :math:`\xi = x/L`, with
    :math:`d^4w/d\xi^4 = -(A + B(\xi - 1/2))` and the end forces fixed by equilibrium
    (:math:`A/2 - B/12` at :math:`\xi = 0`), the mean and the first moment of :math:`w`
    removed: returns the polynomials ``(g_A, g_B)``. For the floor case (:math:`B = 0`)
    :math:`g_A` is the simply supported beam under a uniform load (midspan 5/384, end slopes
    :math:`\pm 1/24`).
    """
    P = np.polynomial.Polynomial
    xi = P([0.0, 1.0])
    third = {"A": P([0.5]) - xi, "B": P([-1.0 / 12.0]) - (xi**2 / 2 - xi / 2)}
    out = []
    for w3 in third.values():
        w = w3.integ(3)
        c0 = w.integ()(1.0) - w.integ()(0.0)
        c1 = 12.0 * ((w * (xi - 0.5)).integ()(1.0) - (w * (xi - 0.5)).integ()(0.0))
        out.append(w - c0 - c1 * (xi - 0.5))
    return out[0], out[1]


def _diameter(g):
    return np.array([np.max(np.abs(row[:, None] - row[None, :])) for row in g])


def quasi_static_bending(plat, f, kind="floor", at=0.0, quantity="displacement", n_grid=1001):
    r"""Quasi-static estimate of the max relative displacement or misalignment, per u0 or m/N.

    Well below the first flexural mode the beam bends statically under the d'Alembert loads
    of its rigid-body motion, :math:`-\rho A(a_c + \ddot\theta(x - L/2))`, balanced by the end
    forces (isolators and the force at an end). The accelerations come from the *rigid*
    platform (:meth:`Platform.rigid`), the bending from polynomial integration
    (:func:`quasi_static_shapes`), the maximum over pairs of points from a grid of ``n_grid``
    points. ``quantity="displacement"`` gives :math:`\Delta u = \max|u(x_2) - u(x_1)|` (for
    floor motion :math:`\tfrac{5}{384}\beta^4|u_c|`, the simply supported beam under uniform
    load); ``"misalignment"`` gives :math:`\alpha L = L\max|u'(x_2) - u'(x_1)|`
    (:math:`\beta^4|u_c|/12` for floor motion). Only for external forces at the ends.
    """
    if quantity not in ("displacement", "misalignment"):
        raise ValueError(f"quantity must be 'displacement' or 'misalignment', got {quantity!r}")
    f = np.atleast_1d(np.asarray(f, dtype=float))
    beam = plat.beam
    L, m, EI = beam.length, beam.mass, beam.complex_bending_stiffness
    rig = plat.rigid()
    r = rig.floor_response(f) if kind == "floor" else rig.force_response(f, at)
    uc, theta = r.rigid_body_motion()
    w2 = (2 * np.pi * f) ** 2
    A = m * L**3 * (-w2 * uc) / EI
    B = m * L**4 * (-w2 * theta) / EI
    gA, gB = quasi_static_shapes()
    if quantity == "misalignment":
        gA, gB = gA.deriv(), gB.deriv()
    xi = np.linspace(0.0, 1.0, n_grid)
    return _diameter(A[:, None] * gA(xi)[None] + B[:, None] * gB(xi)[None])


def quasi_static_relative_displacement(plat, f, kind="floor", at=0.0, n_grid=1001):
    """Max relative (flexural) displacement from quasi-static bending, per u0 or m/N.

    :func:`quasi_static_bending` with ``quantity="displacement"``.
    """
    return quasi_static_bending(plat, f, kind, at, "displacement", n_grid)


def free_body_bending_constants(n_grid=4001):
    r"""Bending of the free rigid body under an end force: ``(c, c_alpha)``.

    The end force F accelerates the free beam by :math:`a_c = F/m` and
    :math:`\ddot\theta = -6F/(mL)` (moment :math:`-FL/2`, :math:`J = mL^2/12`); its d'Alembert
    load :math:`-\frac{F}{L}(4 - 6x/L)` bends the beam by :math:`\Delta u = c\,FL^3/EI` and
    tilts its parts against each other by :math:`\alpha L = c_\alpha FL^3/EI`.
    """
    gA, gB = quasi_static_shapes()
    g = gA - 6 * gB
    xi = np.linspace(0.0, 1.0, n_grid)
    w, dw = g(xi), g.deriv()(xi)
    return float(w.max() - w.min()), float(dw.max() - dw.min())


def quasi_static_plateaus(plat=None):
    r"""Closed-form plateaus of quasi-static bending in the rigid-body band (non-dimensional).

    Floor motion, above the isolation range: :math:`|u_c/u_0| \to 2|K|/m\omega^2`, so
    :math:`\Delta u/u_0 = \tfrac{5}{384}\beta^4|u_c| \to \tfrac{5}{192}|k_r|` and
    :math:`\alpha L/u_0 = \beta^4|u_c|/12 \to |k_r|/6`, with :math:`|k_r| \to Rk_r(0)` as
    :math:`K \to K_H = RK_L`. End force, referred to :math:`1/k`: the free-body bending
    :math:`k\Delta u/F \to c\,k_r(0)` and :math:`k\alpha L/F \to c_\alpha k_r(0)`
    (:func:`free_body_bending_constants`). Keys ``floor_relative``, ``floor_misalignment``,
    ``force_relative``, ``force_misalignment``. These are limits: at a finite frequency the
    isolator forces and the first mode's dynamic amplification still add a few per cent.
    """
    plat = _plat(plat)
    K_L, R, _ = plat.isolator_parameters[0]
    kr0 = K_L * plat.beam.length**3 / plat.beam.bending_stiffness
    c, c_alpha = free_body_bending_constants()
    return {
        "floor_relative": 5.0 / 192.0 * R * kr0,
        "floor_misalignment": R * kr0 / 6.0,
        "force_relative": c * kr0,
        "force_misalignment": c_alpha * kr0,
    }


def first_mode_amplification(plat, f):
    r""":math:`1/(1 - (f/f_1)^2)` with the undamped free-free :math:`f_1`.

    The dynamic amplification of the (mostly first-mode) quasi-static deflection.
    """
    f1 = float(_undamped(plat.beam).free_free_frequencies(1)[0])
    return 1.0 / (1.0 - (np.asarray(f, dtype=float) / f1) ** 2)


def local_maxima(f, y):
    """Interior local maxima of a sampled curve: arrays ``(f_i, y_i)``."""
    f, y = np.asarray(f), np.asarray(y)
    inner = np.nonzero((y[1:-1] > y[:-2]) & (y[1:-1] > y[2:]))[0] + 1
    return f[inner], y[inner]


def relative_motion_crossing(plat=None, f_lo=20.0, f_hi=None):
    r"""Floor motion: where the max relative displacement reaches the edge motion, Hz.

    The root of :math:`\Delta u/u_0 = |u(0)/u_0|` between ``f_lo`` and ``f_hi`` (default: the
    edge antiresonance, where the edge motion has its minimum), by Brent's method.
    """
    plat = _plat(plat)
    if f_hi is None:
        f_hi = rigid_band_limits(plat, "edge")["antiresonance"]

    def g(f):
        r = plat.floor_response(np.array([f]))
        return float(r.relative_displacement()[0] - abs(r.displacement([0.0])[0, 0]))

    return float(brentq(g, f_lo, f_hi, xtol=1e-10))


def floor_bending_fraction_frequency(plat=None, fraction=0.1):
    r"""Frequency where the quasi-static floor bending is ``fraction`` of the rigid motion, Hz.

    :math:`\Delta u/|u_c| = \tfrac{5}{384}\beta^4` with :math:`\beta^4 = m\omega^2L^3/EI`
    (undamped), solved for :math:`\omega`.
    """
    plat = _plat(plat)
    b = plat.beam
    w2 = fraction * 384.0 / 5.0 * b.bending_stiffness / (b.mass * b.length**3)
    return math.sqrt(w2) / (2 * math.pi)


def mode_shape_ratios(n):
    r"""Closed-form ratios of free-free mode ``n``: (diameter / |phi(0)|, |phi(1/2)| / |phi(0)|).

    At a lightly damped resonance the response is the mode, so the maximum relative
    displacement over the absolute end response tends to the first number.
    """
    xi = np.linspace(0.0, 1.0, 20001)
    phi = free_free_mode(n, xi)
    return float(phi.max() - phi.min()), float(abs(free_free_mode(n, 0.5)))


def quasi_static_amplification(plat, f_lo=0.1, f_hi=None, n=600):
    r"""Does the isolator resonance amplify the quasi-static bending? (paper, section B)

    Scans the maximum relative displacement :math:`\Delta u` from ``f_lo`` to ``f_hi``
    (default: 0.15 of the first flexural frequency, inside the rigid-body band, where the
    quasi-static plateau is read) and compares the value in the isolation-resonance range with
    the plateau.

    Returns
    -------
    dict
        ``"floor_maxima"``, ``"force_maxima"``: frequencies of the interior local maxima of
        :math:`\Delta u/u_0` and :math:`k\,\Delta u/F` (force at x = 0, flexural part), Hz;
        ``"floor_at_f0"``, ``"force_at_f0"``: the value at the bounce frequency ``f0`` over
        the plateau value at ``f_hi``; ``"force_hump"``: (frequency, value over the plateau)
        of the largest force maximum below ``f_hi`` (``(nan, nan)`` if none);
        ``"f0"``, ``"f_hi"``.
    """
    f_1 = float(plat.natural_frequencies(1)[0].real)
    f_hi = 0.15 * f_1 if f_hi is None else float(f_hi)
    f0 = float(plat.nominal_rigid_body_frequencies()[0])
    f = np.geomspace(f_lo, f_hi, int(n))
    f = np.sort(np.append(f, f0))
    out = {"f0": f0, "f_hi": f_hi}
    i0 = int(np.searchsorted(f, f0))
    for kind in ("floor", "force"):
        r = plat.floor_response(f) if kind == "floor" else plat.force_response(f, 0.0)
        du = r.relative_displacement()
        out[f"{kind}_maxima"] = local_maxima(f, du)[0]
        out[f"{kind}_at_f0"] = float(du[i0] / du[-1])
        if kind == "force":
            if out["force_maxima"].size:
                j = int(np.argmax(np.where(np.isin(f, out["force_maxima"]), du, -np.inf)))
                out["force_hump"] = (float(f[j]), float(du[j] / du[-1]))
            else:
                out["force_hump"] = (math.nan, math.nan)
    return out


def quasi_static_limit(plat, level=1e-2, f_lo=1.0, f_hi=None):
    r"""Frequency below which :math:`\Delta u/|u(0)|` stays under ``level``, Hz.

    The paper calls the quasi-static bending "orders of magnitude smaller than absolute
    displacements" in the rigid-body range. The ratio grows as :math:`f^2` (floor motion;
    the force case likewise once the rigid motion rolls off), so "two orders" (``level`` =
    1e-2) holds only below a frequency, returned for ``{"floor", "force"}`` (force at x = 0).
    Found by Brent's method on :math:`\log` of :func:`quasi_static_ratios` between ``f_lo``
    and ``f_hi`` (default: half the first flexural frequency).
    """
    level = float(level)
    if not 0.0 < level < 1.0:
        raise ValueError(f"level must be between 0 and 1, got {level!r}")
    f_1 = float(plat.natural_frequencies(1)[0].real)
    f_hi = 0.5 * f_1 if f_hi is None else float(f_hi)
    out = {}
    for kind in ("floor", "force"):
        def g(f, kind=kind):
            return math.log(quasi_static_ratios(plat, [f])[kind][0] / level)

        out[kind] = float(brentq(g, f_lo, f_hi, xtol=1e-9, rtol=1e-12))
    return out


def quasi_static_ratios(plat, f):
    r"""Maximum relative displacement over the absolute motion of the edge, :math:`\Delta u/|u(0)|`.

    ``{"floor": (f.size,), "force": (f.size,)}``: floor excitation, and the force at x = 0
    (flexural :math:`\Delta u`, rigid-body part removed).
    """
    f = np.atleast_1d(np.asarray(f, dtype=float))
    out = {}
    for kind in ("floor", "force"):
        r = plat.floor_response(f) if kind == "floor" else plat.force_response(f, 0.0)
        out[kind] = r.relative_displacement() / np.abs(r.displacement([0.0])[:, 0])
    return out
