r"""Chapter 5 figures: tuned mass dampers (paper section D, eqs 30-32, Figs 20-22).

Everything here is computed by the library (:mod:`isoplat`); the drawing functions only draw.

* :func:`fig21_curves` / :func:`fig21` -- both dampers tuned to the first flexural mode;
* :func:`fig22_curves` / :func:`fig22` -- the damper at ``x = 0`` tuned to mode 1, the one at
  ``x = L`` to mode 2;
* :func:`modal_mass_curves` / :func:`modal_mass_figure` -- effective modal mass along the beam
  (book-only figure ``ch5-modal-mass``);
* :func:`tuning_curves` / :func:`tuning_figure` -- first compliance peak as a function of the
  damper tuning around eq. (32) (book-only figure ``ch5-tuning``);
* :func:`eq30_curves` / :func:`eq30_figure` -- the library's damper (force :math:`-K_a u(0)`)
  against eq. (30) as printed (force :math:`-K_a u_0`) (book-only figure ``ch5-eq30``);
* :func:`zoom_curves` / :func:`zoom_figure` -- Figs 21 and 22 together on the resonance
  zones, 100-1300 Hz (book-only figure ``ch5-zoom``);
* :func:`sdof_peak` / :func:`sdof_optimum` -- eq. (32) on the one-degree-of-freedom system it
  is derived for (the control for :func:`optimal_tuning`);
* :func:`characteristic_roots`, :func:`damper_stroke` -- complex natural frequencies (modal
  loss factors) of the damped platform and the stroke of its dampers;
* :func:`fe_response_function` / :func:`fe_peak` -- the same responses and peaks from the
  finite-element model (:mod:`isoplat.validation.fe`): the independent expectation of the
  chapter's checks.

Compliances, relative displacements per unit force and misalignments are referred to the
static compliance :math:`1/k` of the platform *without* dampers (``plat.static_stiffness``),
so that damped and undamped curves compare physical amplitudes.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate import simpson
from scipy.optimize import minimize, newton

from .. import plotting, studies
from ..absorber import TunedMassDamper, optimal_absorber, single_dof_compliance, tune_absorber
from ..beam import Beam
from ..isolator import PneumaticIsolator
from ..platform import Platform

__all__ = [
    "MASS",
    "LENGTH",
    "DAMPER_MASS_RATIO",
    "LAYOUTS",
    "QUANTITIES",
    "paper_platform",
    "paper_dampers",
    "with_dampers",
    "damped_platform",
    "resonance_band",
    "response_function",
    "peak",
    "printed_eq30_platform",
    "printed_eq30_response",
    "end_shear_residuals",
    "added_loss_factor",
    "modal_mass_curves",
    "modal_mass_figure",
    "first_peak",
    "optimal_tuning",
    "tuning_curves",
    "tuning_figure",
    "eq30_curves",
    "eq30_figure",
    "fig21_curves",
    "fig21",
    "fig22_curves",
    "fig22",
    "zoom_curves",
    "zoom_figure",
    "ZOOM_BAND",
    "sdof_peak",
    "sdof_optimum",
    "isolation_modes",
    "characteristic_roots",
    "damper_stroke",
    "stroke_function",
    "fe_response_function",
    "fe_peak",
]

#: The paper's beam mass (kg) and length (m): arbitrary, the results are non-dimensional.
MASS, LENGTH = 300.0, 2.4
#: Mass of each damper over the mass of the platform (the paper's 2.5 %).
DAMPER_MASS_RATIO = 0.025
#: Flexural mode each damper is tuned to: (damper at x = 0, damper at x = L).
LAYOUTS = {"first": (1, 1), "split": (1, 2)}
#: Responses :func:`response_function` knows (all at or from ``x = 0``, force at ``x = 0``).
QUANTITIES = (
    "transmissibility",
    "compliance",
    "relative_floor",
    "relative_force",
    "misalignment_floor",
    "misalignment_force",
)

UNDAMPED_COLOR = "0.62"  # thick grey: the platform without dampers
DAMPED_COLORS = {"fig21": plotting.COLORS[0], "fig22": plotting.COLORS[1]}
XLABEL = "Frequency (Hz)"


# ------------------------------------------------------------------------------------------
# Platforms
# ------------------------------------------------------------------------------------------
def paper_platform(mass=MASS, length=LENGTH):
    """The paper's platform, no dampers: f1 = 200 Hz, eta = 0.01, f0 = 1 Hz, R = 16, tau = 20 ms."""
    beam = Beam(mass=mass, length=length, f1=200.0, loss_factor=0.01)
    return Platform(beam, PneumaticIsolator(f0=1.0, R=16.0, tau=0.02))


def paper_dampers(plat, layout="first", mass_ratio=DAMPER_MASS_RATIO):
    """The two dampers of Fig. 21 (``layout="first"``) or Fig. 22 (``"split"``).

    Each has mass ``mass_ratio * m`` and is tuned by eq. (32) (:func:`isoplat.tune_absorber`)
    to a mode of ``plat`` (the platform *without* dampers), at ``x = 0`` and ``x = L``.
    """
    if layout not in LAYOUTS:
        raise ValueError(f"layout must be one of {sorted(LAYOUTS)}, got {layout!r}")
    ma = mass_ratio * plat.beam.mass
    ends = (0.0, plat.beam.length)
    return tuple(tune_absorber(plat, ma, mode, at) for mode, at in zip(LAYOUTS[layout], ends))


def with_dampers(plat, dampers):
    """``plat`` (beam, isolator model, isolator positions) with ``dampers`` attached.

    The isolators re-tune to the carried mass (beam + dampers): the library does it.
    """
    return Platform(plat.beam, plat.isolator, tuple(dampers), plat.isolator_positions)


def damped_platform(plat=None, layout="first", mass_ratio=DAMPER_MASS_RATIO):
    """``plat`` (default: the paper's) with the dampers of :func:`paper_dampers`."""
    plat = paper_platform() if plat is None else plat
    return with_dampers(plat, paper_dampers(plat, layout, mass_ratio))


# ------------------------------------------------------------------------------------------
# Responses and resolved peaks
# ------------------------------------------------------------------------------------------
def resonance_band(beam, mode=1):
    """Frequency band (Hz) that holds the resonance zone of flexural mode ``mode``.

    Geometric midpoints between the beam's free-free frequencies (0.6 f1 below mode 1): wide
    enough to hold both peaks a tuned damper splits a mode into.
    """
    fn = beam.free_free_frequencies(mode + 1)
    lo = 0.6 * fn[0] if mode == 1 else math.sqrt(fn[mode - 2] * fn[mode - 1])
    return float(lo), float(math.sqrt(fn[mode - 1] * fn[mode]))


def response_function(p, quantity, k_ref=None):
    """Vectorised non-dimensional magnitude ``fun(f)`` of a response of platform ``p``.

    Parameters
    ----------
    p : Platform
    quantity : str
        ``"transmissibility"`` :math:`|u(0)/u_0|`; ``"compliance"`` :math:`k|u(0)/F|`;
        ``"relative_floor"`` :math:`\\Delta u/u_0`; ``"relative_force"`` :math:`k\\Delta u/F`;
        ``"misalignment_floor"`` :math:`\\alpha L/u_0`; ``"misalignment_force"``
        :math:`\\alpha L k/F` (force at ``x = 0``).
    k_ref : float, optional
        Reference stiffness, N/m; default ``p.static_stiffness``.
    """
    k = p.static_stiffness if k_ref is None else float(k_ref)
    L = p.beam.length
    funs = {
        "transmissibility": lambda f: np.abs(p.transmissibility(f, [0.0])[:, 0]),
        "compliance": lambda f: k * np.abs(p.compliance(f, [0.0], at=0.0)[:, 0]),
        "relative_floor": lambda f: p.floor_response(f).relative_displacement(),
        "relative_force": lambda f: k * p.force_response(f, 0.0).relative_displacement(),
        "misalignment_floor": lambda f: L * p.floor_response(f).misalignment(),
        "misalignment_force": lambda f: k * L * p.force_response(f, 0.0).misalignment(),
    }
    if quantity not in funs:
        raise ValueError(f"quantity must be one of {QUANTITIES}, got {quantity!r}")
    return funs[quantity]


def peak(p, quantity, mode=1, k_ref=None, n_grid=None):
    """Resolved peak ``(f, value)`` of a response in the resonance zone of ``mode``.

    :func:`isoplat.studies.resonance_peak` on :func:`resonance_band`: never read off a
    plotting grid. The relative motions (expensive) start from a coarser grid (30 points,
    3.5 % apart: the maximum still brackets a 1 %-wide peak) and zoom in three times.
    """
    lo, hi = resonance_band(p.beam, mode)
    fun = response_function(p, quantity, k_ref)
    if quantity in ("transmissibility", "compliance"):
        return studies.resonance_peak(fun, lo, hi, n_grid=240 if n_grid is None else n_grid)
    n_grid = 30 if n_grid is None else n_grid
    return studies.resonance_peak(fun, lo, hi, n_grid=n_grid, zoom=3, n_zoom=11)


# ------------------------------------------------------------------------------------------
# Eq. (30) as printed versus the physics
# ------------------------------------------------------------------------------------------
def printed_eq30_platform(damped):
    """The beam of ``damped`` without dampers, on isolators with the damped platform's K(omega).

    In eq. (30) as printed the damper appears only through the force :math:`-K_a u_0`; the
    isolators are those of the damped platform (re-tuned to the added mass). Built by scaling
    the bounce frequency of the (load-following) :class:`PneumaticIsolator` model.
    """
    iso = damped.isolator
    if not isinstance(iso, PneumaticIsolator):
        raise ValueError("printed_eq30_platform needs a PneumaticIsolator model")
    bare = Platform(damped.beam, iso, (), damped.isolator_positions)
    scale = np.array(damped.isolator_loads) / np.array(bare.isolator_loads)
    if abs(scale[0] - scale[1]) > 1e-12 * scale[0]:
        raise ValueError("the dampers must load both isolators in the same proportion")
    iso2 = PneumaticIsolator(f0=iso.f0 * math.sqrt(scale[0]), R=iso.R, tau=iso.tau)
    return Platform(damped.beam, iso2, (), damped.isolator_positions)


def printed_eq30_response(damped, f, x, order=0):
    r"""Floor response (per unit :math:`u_0`) with the damper term of eq. (30) *as printed*.

    Eq. (30) printed: :math:`EIu'''(0) = -K(u(0) - u_0) - K_a u_0` (and the mirror image at
    ``L``): each damper pushes on the beam with :math:`-K_a(\omega)u_0`, whatever the beam does.
    By linearity that is the floor response of :func:`printed_eq30_platform` plus the response
    to a force :math:`-K_a u_0` at every damper. ``order`` = derivative d^order u/dx^order.

    Returns
    -------
    complex array (f.size, x.size)
    """
    f = np.atleast_1d(np.asarray(f, dtype=float))
    bare = printed_eq30_platform(damped)
    u = bare.floor_response(f).derivative(x, order)
    Ka = damped.damper_stiffness(f)
    for i, d in enumerate(damped.dampers):
        u = u - Ka[:, i : i + 1] * bare.force_response(f, d.at).derivative(x, order)
    return u


def end_shear_residuals(damped, f):
    r"""How well floor responses satisfy the two readings of eq. (30) at ``x = 0``.

    With :math:`K` the isolator and :math:`K_a` the damper(s) at ``x = 0``, the residuals
    :math:`EIu'''(0) - [-K(u(0) - u_0) - K_a u(0)]` ("physical") and
    :math:`EIu'''(0) - [-K(u(0) - u_0) - K_a u_0]` ("printed"), each divided by
    :math:`|K(u(0)-u_0)| + |K_a u(0)| + |K_a u_0|`, for the library's solution and for
    :func:`printed_eq30_response`. Returns a dict of (f.size,) arrays keyed
    ``"library/physical"``, ``"library/printed"``, ``"printed/physical"``, ``"printed/printed"``.
    """
    f = np.atleast_1d(np.asarray(f, dtype=float))
    EI = damped.beam.complex_bending_stiffness
    K = damped.isolator_stiffness(f)[:, 0]
    at0 = [i for i, d in enumerate(damped.dampers) if d.at == 0.0]
    Ka = damped.damper_stiffness(f)[:, at0].sum(axis=1)
    r = damped.floor_response(f)
    sols = {
        "library": (r.displacement([0.0])[:, 0], r.derivative([0.0], 3)[:, 0]),
        "printed": (
            printed_eq30_response(damped, f, [0.0])[:, 0],
            printed_eq30_response(damped, f, [0.0], order=3)[:, 0],
        ),
    }
    out = {}
    for name, (u, u3) in sols.items():
        scale = np.abs(K * (u - 1.0)) + np.abs(Ka * u) + np.abs(Ka)
        out[f"{name}/physical"] = np.abs(EI * u3 + K * (u - 1.0) + Ka * u) / scale
        out[f"{name}/printed"] = np.abs(EI * u3 + K * (u - 1.0) + Ka) / scale
    return out


def added_loss_factor(plat, dampers, mode):
    r"""First-order estimate of the loss factor dampers add to a mode they are *not* tuned to.

    A damper far from its own tuning is a small complex spring :math:`K_a(\omega_k)` on the
    mode's effective mass :math:`m_k(x_a)` (stiffness :math:`m_k\omega_k^2`), so

    .. math:: \Delta\eta_k \approx \sum_a \frac{\mathrm{Im}\,K_a(\omega_k)}{m_k(x_a)\,\omega_k^2},
              \qquad \frac{\Delta f_k}{f_k} \approx
              \sum_a \frac{\mathrm{Re}\,K_a(\omega_k)}{2 m_k(x_a)\,\omega_k^2}.

    Parameters
    ----------
    plat : Platform
        The platform without the dampers (its mode ``mode`` and modal masses are used).
    dampers : sequence of TunedMassDamper
    mode : int

    Returns
    -------
    d_eta, df_over_f : float
    """
    fk = float(plat.natural_frequencies(mode)[mode - 1].real)
    w2 = (2 * math.pi * fk) ** 2
    d_eta = d_f = 0.0
    for d in dampers:
        Ka = complex(d.dynamic_stiffness(fk))
        stiff = plat.modal_mass(mode, at=d.at) * w2
        d_eta += Ka.imag / stiff
        d_f += Ka.real / (2 * stiff)
    return d_eta, d_f


def eq30_curves(plat=None, damped=None, f=None):
    """Transmissibility |u(0)/u0|: no dampers, dampers (library, K_a u(0)), eq. 30 printed.

    Keys ``"undamped"``, ``"damped"``, ``"printed"``, ``"rigid"`` (rigid platform without
    dampers); ``damped`` defaults to the Fig. 21 dampers.
    """
    plat = paper_platform() if plat is None else plat
    damped = damped_platform(plat, "first") if damped is None else damped
    f = studies.frequency_grid(plat, 0.1, 2000.0, 1500) if f is None else np.asarray(f, float)
    return {
        "undamped": (f, np.abs(plat.transmissibility(f, [0.0])[:, 0])),
        "damped": (f, np.abs(damped.transmissibility(f, [0.0])[:, 0])),
        "printed": (f, np.abs(printed_eq30_response(damped, f, [0.0])[:, 0])),
        "rigid": (f, np.abs(plat.rigid().transmissibility(f, [0.0])[:, 0])),
    }


def eq30_figure(plat=None, damped=None, f=None):
    """Book-only figure ``ch5-eq30``: the damper riding on the beam versus eq. (30) as printed."""
    c = eq30_curves(plat, damped, f)
    fig, ax = plotting.new_figure(width=plotting.FIG_WIDTH, height=3.6)
    lines = {
        "undamped": plotting.plot_flexible(
            ax, *c["undamped"], color=UNDAMPED_COLOR, label="no dampers"
        ),
        "printed": plotting.plot_flexible(
            ax, *c["printed"], color=plotting.COLORS[1], ls="--",
            label=r"eq. (30) as printed: $-K_a u_0$",
        ),
        "damped": plotting.plot_flexible(
            ax, *c["damped"], color=plotting.COLORS[0], label=r"dampers on the beam: $-K_a u(0)$"
        ),
        "rigid": plotting.plot_rigid(ax, *c["rigid"], label="rigid beam, no dampers"),
    }
    plotting.loglog_axes(ax, xlim=(0.1, 2000.0), ylim=(1e-7, 300.0), xlabel=XLABEL,
                         ylabel=r"Transmissibility $|u(0)/u_0|$")
    plotting.legend(ax, loc="lower left")
    fig.isoplat_lines = lines
    return fig


# ------------------------------------------------------------------------------------------
# Effective modal mass along the beam
# ------------------------------------------------------------------------------------------
def modal_mass_curves(plat=None, x=None, modes=(1, 2, 3)):
    """Effective modal mass :math:`m_k(x)/m` along the beam, keys ``"mode1"``, ...

    Each curve is ``(x/L, plat.modal_mass(mode, x)/m)``; it is infinite at the nodes.
    """
    plat = paper_platform() if plat is None else plat
    L, m = plat.beam.length, plat.beam.mass
    x = np.linspace(0.0, L, 97) if x is None else np.asarray(x, dtype=float)
    return {
        f"mode{k}": (x / L, np.array([plat.modal_mass(k, at=a) for a in x]) / m) for k in modes
    }


def modal_mass_figure(plat=None, x=None, modes=(1, 2, 3)):
    """Book-only figure ``ch5-modal-mass``: effective modal mass along the beam (log scale)."""
    c = modal_mass_curves(plat, x, modes)
    fig, ax = plotting.new_figure(width=plotting.FIG_WIDTH, height=3.3)
    lines = {}
    for i, (key, (xi, y)) in enumerate(c.items()):
        lines[key] = plotting.plot_flexible(
            ax, xi, y, color=plotting.COLORS[i], label=f"mode {key[4:]}"
        )
    lines["paper"] = ax.axhline(0.25, color="0.35", lw=plotting.LW_REFERENCE, ls="--",
                                label=r"$m_k = 0.25\,m$")
    ax.set_yscale("log")
    ax.set_xlim(0.0, 1.0)
    ax.set_ylim(0.1, 100.0)
    ax.grid(True, which="major", color="0.80", linewidth=0.6)
    ax.set_xlabel(r"Damper position $x_a/L$")
    ax.set_ylabel(r"Effective modal mass $m_k(x_a)/m$")
    # above the axes: inside, it would hide the spikes at the nodes
    plotting.legend(ax, loc="lower center", bbox_to_anchor=(0.5, 1.01), ncol=4)
    fig.isoplat_lines = lines
    return fig


# ------------------------------------------------------------------------------------------
# Is eq. (32) optimal for this beam?
# ------------------------------------------------------------------------------------------
def first_peak(plat, ratio, eta, positions=(0.0,), mass_ratio=DAMPER_MASS_RATIO):
    """First-zone peak of :math:`k|u(0)/F|` with dampers tuned to ``ratio * f1``, loss ``eta``.

    ``f1`` is the first flexural frequency of ``plat`` (no dampers), one damper of mass
    ``mass_ratio * m`` at each of ``positions``; ``k`` of ``plat``.
    """
    f1 = float(plat.natural_frequencies(1)[0].real)
    ma = mass_ratio * plat.beam.mass
    p = with_dampers(plat, [TunedMassDamper(ma, ratio * f1, eta, x) for x in positions])
    # damped humps are broad (eta_a >~ 0.1): a coarser starting grid than peak()'s is enough
    return peak(p, "compliance", 1, k_ref=plat.static_stiffness, n_grid=80)[1]


def optimal_tuning(plat=None, positions=(0.0,), mass_ratio=DAMPER_MASS_RATIO):
    """Tuning ratio and loss factor that minimise :func:`first_peak` (Nelder-Mead from eq. 32).

    Returns
    -------
    ratio, eta, peak : float
    """
    plat = paper_platform() if plat is None else plat
    mu = mass_ratio * plat.beam.mass / plat.modal_mass(1, at=positions[0])
    start = optimal_absorber(mu)
    res = minimize(
        lambda v: math.log(first_peak(plat, v[0], abs(v[1]), positions, mass_ratio)),
        start, method="Nelder-Mead", options={"xatol": 1e-4, "fatol": 1e-7},
    )
    return float(res.x[0]), float(abs(res.x[1])), float(math.exp(res.fun))


def tuning_curves(plat=None, mass_ratio=DAMPER_MASS_RATIO, ratios=None, etas=None):
    """First compliance peak versus the tuning around eq. (32), one damper and two.

    Keys, for ``layout`` = ``"one"`` (damper at x = 0) and ``"two"`` (dampers at 0 and L):
    ``"ratio_<layout>"`` peak vs f_a/f_1 at eq. 32's eta_a; ``"eta_<layout>"`` peak vs eta_a at
    eq. 32's ratio; ``"eq32_ratio_<layout>"``, ``"eq32_eta_<layout>"`` eq. 32's point;
    ``"best_ratio_<layout>"``, ``"best_eta_<layout>"`` the optimum over both parameters.
    """
    plat = paper_platform() if plat is None else plat
    L = plat.beam.length
    ratios = np.linspace(0.80, 1.05, 26) if ratios is None else np.asarray(ratios, float)
    etas = np.linspace(0.10, 1.00, 25) if etas is None else np.asarray(etas, float)
    mu = mass_ratio * plat.beam.mass / plat.modal_mass(1, at=0.0)
    r32, e32 = optimal_absorber(mu)
    out = {}
    for key, pos in (("one", (0.0,)), ("two", (0.0, L))):
        out[f"ratio_{key}"] = (
            ratios, np.array([first_peak(plat, r, e32, pos, mass_ratio) for r in ratios])
        )
        out[f"eta_{key}"] = (
            etas, np.array([first_peak(plat, r32, e, pos, mass_ratio) for e in etas])
        )
        p32 = first_peak(plat, r32, e32, pos, mass_ratio)
        out[f"eq32_ratio_{key}"] = (np.array([r32]), np.array([p32]))
        out[f"eq32_eta_{key}"] = (np.array([e32]), np.array([p32]))
        rb, eb, pb = optimal_tuning(plat, pos, mass_ratio)
        out[f"best_ratio_{key}"] = (np.array([rb]), np.array([pb]))
        out[f"best_eta_{key}"] = (np.array([eb]), np.array([pb]))
    return out


def tuning_figure(plat=None, mass_ratio=DAMPER_MASS_RATIO, ratios=None, etas=None, curves=None):
    """Book-only figure ``ch5-tuning``: (a) peak vs tuning ratio, (b) peak vs loss factor.

    ``curves``: the result of :func:`tuning_curves` for these arguments, if already computed.
    """
    c = tuning_curves(plat, mass_ratio, ratios, etas) if curves is None else curves
    fig, (a, b) = plotting.new_figure(1, 2, width=plotting.FIG_WIDTH, height=3.2, sharey=True)
    lines = {}
    names = {"one": "one damper, x = 0", "two": "two dampers, x = 0 and L"}
    for i, key in enumerate(("one", "two")):
        col = plotting.COLORS[i]
        for ax, var in ((a, "ratio"), (b, "eta")):
            lines[f"{var}_{key}"] = plotting.plot_flexible(
                ax, *c[f"{var}_{key}"], color=col, label=names[key]
            )
            (lines[f"eq32_{var}_{key}"],) = ax.plot(
                *c[f"eq32_{var}_{key}"], "o", color=col, ms=7, mfc="white", mew=1.8,
                zorder=5,
            )
            (lines[f"best_{var}_{key}"],) = ax.plot(
                *c[f"best_{var}_{key}"], "*", color=col, ms=11,
                zorder=5,
            )
    a.set_yscale("log")
    for ax in (a, b):
        ax.grid(True, which="both", color="0.88", linewidth=0.5)
    a.set_xlabel(r"Tuning ratio $f_a/f_1$ ($\eta_a$ of eq. 32)")
    b.set_xlabel(r"Damper loss factor $\eta_a$ ($f_a/f_1$ of eq. 32)")
    a.set_ylabel(r"First peak of $k\,|u(0)/F|$")
    plotting.panel_label(a, "(a)", loc="upper right")
    plotting.panel_label(b, "(b)", loc="upper right")
    # grey legend proxies for the markers (empty lines: nothing is drawn)
    (circle,) = b.plot([], [], ls="none", marker="o", ms=7, mfc="white", mew=1.8, color="0.3")
    (star,) = b.plot([], [], ls="none", marker="*", ms=11, color="0.3")
    handles = [lines["eta_one"], lines["eta_two"], circle, star]
    plotting.legend(b, handles, [names["one"], names["two"], "eq. (32)",
                                 "optimum, both free"], loc="upper center")
    fig.isoplat_lines = lines
    return fig


# ------------------------------------------------------------------------------------------
# Figs 21 and 22
# ------------------------------------------------------------------------------------------
def _damped_curves(plat, damped, f):
    k = plat.static_stiffness
    rig = plat.rigid()
    return {
        "transmissibility_undamped": (f, np.abs(plat.transmissibility(f, [0.0])[:, 0])),
        "transmissibility_damped": (f, np.abs(damped.transmissibility(f, [0.0])[:, 0])),
        "transmissibility_rigid": (f, np.abs(rig.transmissibility(f, [0.0])[:, 0])),
        "compliance_undamped": (f, k * np.abs(plat.compliance(f, [0.0], at=0.0)[:, 0])),
        "compliance_damped": (f, k * np.abs(damped.compliance(f, [0.0], at=0.0)[:, 0])),
        "compliance_rigid": (f, k * np.abs(rig.compliance(f, [0.0], at=0.0)[:, 0])),
    }


def _setup(plat, damped, f, layout):
    plat = paper_platform() if plat is None else plat
    damped = damped_platform(plat, layout) if damped is None else damped
    # the undamped platform's grid: clusters at its sharp peaks; damped peaks are broad
    f = studies.frequency_grid(plat, 0.1, 2000.0, 1500) if f is None else np.asarray(f, float)
    return plat, damped, f


def fig21_curves(plat=None, damped=None, f=None):
    """Fig. 21 data: both dampers tuned to the first flexural mode.

    Keys ``"transmissibility_<case>"`` (:math:`|u(0)/u_0|`) and ``"compliance_<case>"``
    (:math:`k|u(0)/F|`, ``k`` of ``plat`` without dampers), ``case`` in ``undamped``,
    ``damped``, ``rigid`` (rigid beam, no dampers).

    Parameters
    ----------
    plat : Platform, optional
        Platform without dampers (default :func:`paper_platform`).
    damped : Platform, optional
        Platform with dampers (default: :func:`damped_platform` ``(plat, "first")``).
    f : array_like, optional
        Frequencies, Hz (default :func:`isoplat.studies.frequency_grid` of ``plat``).
    """
    return _damped_curves(*_setup(plat, damped, f, "first"))


def fig22_curves(plat=None, damped=None, f=None):
    """Fig. 22 data: damper at x = 0 tuned to mode 1, at x = L to mode 2 (keys as Fig. 21)."""
    return _damped_curves(*_setup(plat, damped, f, "split"))


def _draw(curves, name, damped_label):
    fig, (a, b) = plotting.new_figure(1, 2, width=plotting.FIG_WIDTH, height=3.3)
    col = DAMPED_COLORS[name]
    lines = {}
    for ax, q, ylabel, ylim in (
        (a, "transmissibility", r"Transmissibility $|u(0)/u_0|$", (1e-7, 10.0)),
        (b, "compliance", r"Compliance $k\,|u(0)/F|$", (1e-7, 10.0)),
    ):
        lines[f"{q}_undamped"] = plotting.plot_flexible(
            ax, *curves[f"{q}_undamped"], color=UNDAMPED_COLOR, label="no dampers"
        )
        lines[f"{q}_damped"] = plotting.plot_flexible(
            ax, *curves[f"{q}_damped"], color=col, label=damped_label
        )
        lines[f"{q}_rigid"] = plotting.plot_rigid(
            ax, *curves[f"{q}_rigid"], label="rigid beam"
        )
        plotting.loglog_axes(ax, xlim=(0.1, 2000.0), ylim=ylim, xlabel=XLABEL, ylabel=ylabel)
    plotting.panel_label(a, "(a)", loc="upper right")
    plotting.panel_label(b, "(b)", loc="upper right")
    # lower left: empty below 1e-5 at low frequencies (upper right would hide the curves)
    plotting.legend(a, loc="lower left")
    fig.isoplat_lines = lines
    return fig


def fig21(plat=None, damped=None, f=None):
    """Fig. 21: (a) transmissibility and (b) compliance at x = 0, both dampers on mode 1."""
    return _draw(fig21_curves(plat, damped, f), "fig21", "dampers on mode 1")


def fig22(plat=None, damped=None, f=None):
    """Fig. 22: as Fig. 21 with the damper at x = L tuned to the second mode."""
    return _draw(fig22_curves(plat, damped, f), "fig22", "dampers on modes 1, 2")


# ------------------------------------------------------------------------------------------
# Zoom on the resonance zones (Figs 21 and 22 together)
# ------------------------------------------------------------------------------------------
#: Band of the zoom figure, Hz: the first three flexural resonances of the paper's beam.
ZOOM_BAND = (100.0, 1300.0)


def zoom_curves(plat=None, first=None, split=None, f=None):
    """Figs 21 and 22 on :data:`ZOOM_BAND`: keys ``"<q>_undamped"``, ``"<q>_fig21"``,
    ``"<q>_fig22"``, ``"<q>_rigid"`` for ``q`` in ``transmissibility``, ``compliance``
    (:math:`|u(0)/u_0|` and :math:`k|u(0)/F|`, ``k`` of ``plat`` without dampers)."""
    plat = paper_platform() if plat is None else plat
    first = damped_platform(plat, "first") if first is None else first
    split = damped_platform(plat, "split") if split is None else split
    f = studies.frequency_grid(plat, *ZOOM_BAND, 500) if f is None else np.asarray(f, float)
    c21 = _damped_curves(plat, first, f)
    c22 = _damped_curves(plat, split, f)
    out = {}
    for q in ("transmissibility", "compliance"):
        out[f"{q}_undamped"] = c21[f"{q}_undamped"]
        out[f"{q}_fig21"] = c21[f"{q}_damped"]
        out[f"{q}_fig22"] = c22[f"{q}_damped"]
        out[f"{q}_rigid"] = c21[f"{q}_rigid"]
    return out


def zoom_figure(plat=None, first=None, split=None, f=None):
    """Book-only figure ``ch5-zoom``: (a) transmissibility, (b) compliance, 100-1300 Hz."""
    from matplotlib.ticker import FixedFormatter, FixedLocator

    c = zoom_curves(plat, first, split, f)
    fig, (a, b) = plotting.new_figure(1, 2, width=plotting.FIG_WIDTH, height=3.4)
    lines = {}
    for ax, q, ylabel, ylim in (
        (a, "transmissibility", r"Transmissibility $|u(0)/u_0|$", (1e-7, 0.3)),
        (b, "compliance", r"Compliance $k\,|u(0)/F|$", (1e-7, 1e-2)),
    ):
        lines[f"{q}_undamped"] = plotting.plot_flexible(
            ax, *c[f"{q}_undamped"], color=UNDAMPED_COLOR, label="no dampers"
        )
        lines[f"{q}_fig21"] = plotting.plot_flexible(
            ax, *c[f"{q}_fig21"], color=DAMPED_COLORS["fig21"], label="Fig. 21: both on mode 1"
        )
        lines[f"{q}_fig22"] = plotting.plot_flexible(
            ax, *c[f"{q}_fig22"], color=DAMPED_COLORS["fig22"], ls="--",
            label="Fig. 22: modes 1 and 2",
        )
        lines[f"{q}_rigid"] = plotting.plot_rigid(ax, *c[f"{q}_rigid"], label="rigid beam")
        plotting.loglog_axes(ax, xlim=ZOOM_BAND, ylim=ylim, xlabel=XLABEL, ylabel=ylabel)
        # one decade only: label 100, 200, 500, 1000 Hz
        ticks = [100.0, 200.0, 500.0, 1000.0]
        ax.xaxis.set_major_locator(FixedLocator(ticks))
        ax.xaxis.set_major_formatter(FixedFormatter([f"{t:.0f}" for t in ticks]))
    plotting.panel_label(a, "(a)", loc="upper right")
    plotting.panel_label(b, "(b)", loc="upper right")
    # lower left of (a) is empty (the curves stay above 1e-4 below 400 Hz)
    plotting.legend(a, loc="lower left")
    fig.isoplat_lines = lines
    return fig


# ------------------------------------------------------------------------------------------
# Eq. (32) on the one-degree-of-freedom system it is derived for
# ------------------------------------------------------------------------------------------
def sdof_peak(mass_ratio, ratio, eta, primary_loss_factor=0.0):
    r"""Highest peak of :math:`|KX/F|` of :func:`isoplat.absorber.single_dof_compliance`.

    Searched on :math:`0.4 \le \omega/\omega_p \le 2` (both humps) by
    :func:`isoplat.studies.resonance_peak`. Returns ``(g_peak, value)``.
    """
    def fun(g):
        return np.abs(single_dof_compliance(g, mass_ratio, ratio, eta, primary_loss_factor))

    return studies.resonance_peak(fun, 0.4, 2.0, n_grid=3000)


def sdof_optimum(mass_ratio, primary_loss_factor=0.0):
    """Tuning ratio and loss factor minimising :func:`sdof_peak` (Nelder-Mead from eq. 32).

    Returns
    -------
    ratio, eta, peak : float
    """
    res = minimize(
        lambda v: math.log(sdof_peak(mass_ratio, v[0], abs(v[1]), primary_loss_factor)[1]),
        optimal_absorber(mass_ratio), method="Nelder-Mead",
        options={"xatol": 1e-6, "fatol": 1e-10},
    )
    return float(res.x[0]), float(abs(res.x[1])), float(math.exp(res.fun))


# ------------------------------------------------------------------------------------------
# Natural frequencies and damper stroke of the damped platform
# ------------------------------------------------------------------------------------------
def isolation_modes(p):
    r"""The isolation ("rigid body") roots of ``p``, actual and on springs :math:`K_L`.

    Returns a dict:

    * ``"bounce"``, ``"rocking"`` -- :meth:`Platform.rigid_body_frequencies` (3 complex Hz each);
    * ``"bounce_overdamped"`` -- True when every bounce root is a pure decay;
    * ``"rocking_pair"`` -- the oscillating rocking root (Re > 0), ``"rocking_frequency"`` its
      modulus (Hz) and ``"rocking_zeta"`` its damping ratio :math:`\mathrm{Im}f/|f|`;
    * ``"spring_bounce"``, ``"spring_rocking"`` -- the roots (Hz, real part) of the same
      flexible platform, dampers included, with every isolator replaced by its static spring
      :math:`K_L` (a :class:`PneumaticIsolator` with :math:`\tau = 0`): the "bouncing"
      frequencies the load-following isolators are meant to hold.
    """
    if not isinstance(p.isolator, PneumaticIsolator):
        raise ValueError("isolation_modes needs a PneumaticIsolator model")
    bounce, rocking = p.rigid_body_frequencies()
    osc = rocking[rocking.real > 1e-6 * np.abs(rocking)]
    springs = PneumaticIsolator(f0=p.isolator.f0, R=p.isolator.R, tau=0.0)  # K = K_L
    sb, sr = Platform(p.beam, springs, p.dampers, p.isolator_positions).rigid_body_frequencies()
    pair = complex(osc[0])
    return {
        "bounce": bounce,
        "rocking": rocking,
        "bounce_overdamped": bool(np.all(np.abs(bounce.real) < 1e-3 * np.abs(bounce))),
        "rocking_pair": pair,
        "rocking_frequency": abs(pair),
        "rocking_zeta": pair.imag / abs(pair),
        "spring_bounce": float(np.max(sb.real)),
        "spring_rocking": float(np.max(sr.real)),
    }


def characteristic_roots(p, f_lo, f_hi, n_re=8, im_fractions=(0.02, 0.15)):
    r"""All complex natural frequencies of ``p`` with ``f_lo < Re f < f_hi``, Hz, ascending.

    :meth:`Platform.natural_frequencies` follows only the roots that continue the beam's
    flexural modes; a tuned damper adds a root of its own next to its mode. Here the
    characteristic function of the platform (eq. 25 with eqs. 30-31) is searched by the
    secant method from a grid of complex starting points (``n_re`` log-spaced real parts times
    ``im_fractions``) plus each damper's own root :math:`f_a\sqrt{1 + i\eta_a}` and each
    flexural root, and every root found is confirmed by :meth:`Platform.mode_shape` (which
    raises unless the frequency is a natural one). ``2 Im f / Re f`` is the modal loss factor.

    Notes
    -----
    Uses the platform's private ``_det_function`` (the one ``natural_frequencies`` uses): the
    library has no public root search from a starting point. A multi-start search can miss a
    root; the flexural roots in the band are always included.
    """
    starts = [complex(re, fr * re) for re in np.geomspace(f_lo, f_hi, n_re) for fr in im_fractions]
    starts += [complex(d.frequency * np.sqrt(1 + 1j * d.loss_factor)) for d in p.dampers]
    n_flex = int(np.sum(p.beam.free_free_frequencies(40) < 1.2 * f_hi))
    flexural = [complex(r) for r in p.natural_frequencies(n_flex) if f_lo < r.real < f_hi]
    found = list(flexural)
    for guess in starts:
        det = p._det_function(guess)
        try:
            root = complex(newton(det, guess, x1=guess * (1 + 1e-4), tol=1e-300,
                                  rtol=1e-13, maxiter=60))
        except (RuntimeError, OverflowError, ZeroDivisionError):
            continue
        if not (np.isfinite(root) and f_lo < root.real < f_hi and root.imag > 0):
            continue
        if any(abs(root - r) < 1e-7 * abs(r) for r in found):
            continue
        p.mode_shape(root, [0.0])  # raises ValueError if not a natural frequency
        found.append(root)
    return np.array(sorted(found, key=lambda z: z.real))


def damper_stroke(p, f, excitation="floor", at=0.0):
    r"""Stroke :math:`w - u` of each damper of ``p`` (mass motion relative to its foot).

    From the damper's own equation, :math:`w = u/(1 - \omega^2/(\omega_a^2(1 + i\eta_a)))`, so
    :math:`w - u = u(x_a)\,\rho/(1 - \rho)`, :math:`\rho = \omega^2/(\omega_a^2(1+i\eta_a))`.
    Per unit floor amplitude (``excitation="floor"``) or per newton at ``at`` (``"force"``,
    m/N).

    Returns
    -------
    complex array (f.size, number of dampers)
    """
    f = np.atleast_1d(np.asarray(f, dtype=float))
    if excitation not in ("floor", "force"):
        raise ValueError(f"excitation must be 'floor' or 'force', got {excitation!r}")
    r = p.floor_response(f) if excitation == "floor" else p.force_response(f, at)
    u = r.displacement([d.at for d in p.dampers])
    rho = np.array([(f / d.frequency) ** 2 / (1 + 1j * d.loss_factor) for d in p.dampers]).T
    return u * rho / (1.0 - rho)


def stroke_function(p, excitation="floor", damper=0, k_ref=None):
    """Vectorised non-dimensional stroke of damper ``damper``: :math:`|w-u|/u_0` (floor) or
    :math:`k|w-u|/F` (force at ``x = 0``; ``k`` default ``p.static_stiffness``)."""
    k = p.static_stiffness if k_ref is None else float(k_ref)
    scale = 1.0 if excitation == "floor" else k
    return lambda f: scale * np.abs(damper_stroke(p, f, excitation)[:, damper])


# ------------------------------------------------------------------------------------------
# The independent reference: the finite-element model
# ------------------------------------------------------------------------------------------
def _diameter(z):
    """max_{i,j} |z_i - z_j| of each row of a complex array (brute force)."""
    return np.array([np.max(np.abs(row[:, None] - row[None, :])) for row in z])


def fe_response_function(p, quantity, k_ref=None, n_elements=96, n_x=201):
    r"""As :func:`response_function`, from the finite-element model :mod:`isoplat.validation.fe`.

    Hermite beam elements (independent of the Krylov-function solution); relative
    displacements and misalignments are the brute-force maxima over ``n_x`` equally spaced
    points (the rigid-body part under a force by Simpson's rule, uniform :math:`\rho A`).
    """
    from ..validation import fe

    k = p.static_stiffness if k_ref is None else float(k_ref)
    L = p.beam.length
    x = np.linspace(0.0, L, n_x)

    def resp(f, excitation, xs, derivative=0):
        return fe.fe_platform_response(p, f, xs, excitation=excitation, at=0.0,
                                       n_elements=n_elements, derivative=derivative)

    def flexural(f):
        u = resp(f, "force", x)
        uc = simpson(u, x=x, axis=1) / L
        theta = 12.0 * simpson(u * (x - L / 2), x=x, axis=1) / L**3
        return u - uc[:, None] - theta[:, None] * (x - L / 2)

    funs = {
        "transmissibility": lambda f: np.abs(resp(f, "floor", [0.0])[:, 0]),
        "compliance": lambda f: k * np.abs(resp(f, "force", [0.0])[:, 0]),
        "relative_floor": lambda f: _diameter(resp(f, "floor", x)),
        "relative_force": lambda f: k * _diameter(flexural(f)),
        "misalignment_floor": lambda f: L * _diameter(resp(f, "floor", x, 1)),
        "misalignment_force": lambda f: k * L * _diameter(resp(f, "force", x, 1)),
    }
    if quantity not in funs:
        raise ValueError(f"quantity must be one of {QUANTITIES}, got {quantity!r}")
    return funs[quantity]


def fe_peak(p, quantity, mode=1, k_ref=None, near=None, width=0.03, n_grid=None, **fe_kw):
    """Peak ``(f, value)`` of a response from the finite-element model.

    Searched on :func:`resonance_band` of ``mode`` (``near=None``) or on
    ``near * (1 -+ width)`` around a peak found otherwise; ``fe_kw`` go to
    :func:`fe_response_function`.
    """
    fun = fe_response_function(p, quantity, k_ref, **fe_kw)
    if near is None:
        lo, hi = resonance_band(p.beam, mode)
        n_grid = 40 if n_grid is None else n_grid  # 2.6 % apart: brackets a 1 %-wide peak
        return studies.resonance_peak(fun, lo, hi, n_grid=n_grid, zoom=4, n_zoom=11)
    n_grid = 9 if n_grid is None else n_grid
    return studies.resonance_peak(fun, near * (1 - width), near * (1 + width), n_grid=n_grid,
                                  zoom=3, n_zoom=9)
