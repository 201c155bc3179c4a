r"""Chapter 1 figures: the two-chamber pneumatic isolator (paper section A, Figs 2 and 3).

=================================  ===========================================================
function                            figure
=================================  ===========================================================
:func:`fig2`                        Fig. 2, the isolator and its mechanical model (schematic)
:func:`dynamic_stiffness`           book: :math:`|K(\omega)|/K_L` with the :math:`K_L`,
                                    :math:`K_H` asymptotes, and the loss factor
:func:`load_dependence`             book: bounce frequency against load, chamber isolator vs
                                    steel spring; the time constant against load
:func:`fig3`                        transmissibility of a rigid mass on the isolator, with the
                                    undamped asymptotes on :math:`K_L` and :math:`K_H` (the
                                    live explorer of chapter 1; the book's Fig. 3 is drawn from
                                    the rigid platform by :func:`isoplat.figures.rigid.fig3`)
=================================  ===========================================================

Each drawing function has a ``*_curves`` twin that computes the plotted data only (see
:mod:`isoplat.figures`). All curves are real magnitudes, ready for ``Line2D.set_data``.

Line styles of this chapter: there is no flexible beam here, so the paper's thick/thin
convention does not apply. The model curve (the isolator of eq. 4) is a solid coloured line of
width :data:`LW_MAIN`; asymptotes and reference cases are thin dashed lines
(:func:`isoplat.plotting.plot_reference`), as in the paper's Fig. 3 ("thin lines represent
asymptotic behavior").

Independent cross-checks for the checks table: :func:`adiabatic_stiffness` (eq. 1 by
differentiating the adiabatic law), :func:`gas_model_stiffness` (eq. 2 from the gas equations
of the two chambers and the orifice), :func:`undamped_bounce_frequency` (eq. 3 as a root of the
rigid platform's response), :func:`onset_fixed_point` and :func:`peak_from_chamber_model`.
"""

from __future__ import annotations

import math

import numpy as np

import isoplat as ip
from isoplat import plotting, schematics, studies
from isoplat.isolator import normalised_stiffness

__all__ = [
    "LW_MAIN",
    "PAPER_ISOLATOR",
    "S2000_LIKE",
    "TYPICAL_LOAD",
    "LOAD_RANGE",
    "paper_isolator",
    "s2000_like_isolator",
    "fig2",
    "fig3_curves",
    "fig3",
    "draw_transmissibility",
    "dynamic_stiffness_curves",
    "dynamic_stiffness",
    "load_dependence_curves",
    "load_dependence",
    "loss_factor_peak",
    "steel_spring_frequency",
    "onset_fixed_point",
    "peak_from_chamber_model",
    "adiabatic_stiffness",
    "gas_model_stiffness",
    "undamped_bounce_frequency",
    "stiffness_approach",
]

#: Width of the model curve in this chapter (between the thin and the thick line of the book).
LW_MAIN = 1.7

#: The paper's isolator: f0 = 1 Hz, R = 16, tau = 0.02 s ("close to ... S2000-A").
PAPER_ISOLATOR = {"f0": 1.0, "R": 16.0, "tau": 0.02}

#: A chamber-physics isolator of S2000-like size: the book's assumption, not manufacturer data.
#: Piston area 0.010 m^2 (effective diameter 113 mm), compliance chamber V1 = 0.30 L, damping
#: chamber V2 = 4.50 L (V2/V1 = 15, so R = 16), laminar orifice 4.0e7 Pa s/m^3.
S2000_LIKE = {
    "piston_area": 0.010,
    "upper_volume": 0.30e-3,
    "lower_volume": 4.50e-3,
    "orifice_resistance": 4.0e7,
}
#: Typical load per isolator of :data:`S2000_LIKE`, kg (about 2.9 bar gauge).
TYPICAL_LOAD = 300.0
#: Load range per isolator used for the "f0 nearly constant" statement, kg (1.5-5.9 bar gauge).
LOAD_RANGE = (150.0, 600.0)


def paper_isolator() -> ip.PneumaticIsolator:
    """The paper's normalised isolator, :data:`PAPER_ISOLATOR`."""
    return ip.PneumaticIsolator(**PAPER_ISOLATOR)


def s2000_like_isolator(**overrides) -> ip.ChamberIsolator:
    """The chamber-physics isolator :data:`S2000_LIKE` (keyword overrides allowed)."""
    return ip.PneumaticIsolator.from_chambers(**{**S2000_LIKE, **overrides})


def _lines(fig, lines):
    fig.isoplat_lines = dict(lines)
    return fig


# ----------------------------------------------------------------------------------------
# Fig. 2 - schematic
# ----------------------------------------------------------------------------------------
def fig2():
    """Fig. 2: the two-chamber isolator (a) and its mechanical model (b); a schematic."""
    return _lines(schematics.fig2_isolator(), {})


# ----------------------------------------------------------------------------------------
# Dynamic stiffness and loss factor (book figure ch1-stiffness)
# ----------------------------------------------------------------------------------------
def loss_factor_peak(iso=None, f_lo=None, f_hi=None):
    """Numerically located maximum of the loss factor Im K / Re K: ``(f, eta)``.

    The search band defaults to two decades either side of ``1/(2 pi tau)``.
    """
    iso = paper_isolator() if iso is None else iso
    fc = 1.0 / (2 * math.pi * iso.tau)
    lo = fc / 100 if f_lo is None else f_lo
    hi = fc * 100 if f_hi is None else f_hi
    return studies.resonance_peak(iso.loss_factor, lo, hi)


def dynamic_stiffness_curves(iso=None, f=None):
    r"""Curves of the dynamic stiffness figure.

    Keys: ``"magnitude"`` :math:`|K(\omega)|/K_L`; ``"K_L"`` and ``"K_H"`` the limits 1 and R;
    ``"loss_factor"`` :math:`\mathrm{Im}\,K/\mathrm{Re}\,K`; ``"loss_peak"`` its numerically
    located maximum (one point).
    """
    iso = paper_isolator() if iso is None else iso
    f = np.geomspace(0.01, 1000.0, 1200) if f is None else np.asarray(f, dtype=float)
    load = 1.0  # K/K_L does not depend on the load of a load-following isolator
    k = iso.stiffness(f, load) / iso.static_stiffness(load)
    fp, ep = loss_factor_peak(iso)
    return {
        "magnitude": (f, np.abs(k)),
        "K_L": (f, np.ones_like(f)),
        "K_H": (f, np.full_like(f, iso.R)),
        "loss_factor": (f, iso.loss_factor(f)),
        "loss_peak": (np.array([fp]), np.array([ep])),
    }


def dynamic_stiffness(iso=None, f=None):
    """Book figure: (a) |K|/K_L with the K_L and K_H limits; (b) the loss factor."""
    iso = paper_isolator() if iso is None else iso
    c = dynamic_stiffness_curves(iso, f)
    fig, (a, b) = plotting.new_figure(1, 2, height=3.0)
    col = plotting.COLORS[0]
    lines = {
        "magnitude": plotting.plot_rigid(
            a, *c["magnitude"], color=col, lw=LW_MAIN, label=r"$|K(\omega)|/K_L$, eq. (4)"
        ),
        "K_H": plotting.plot_reference(
            a, *c["K_H"], color=plotting.COLORS[1], label=r"$K_H/K_L = R$ (upper chamber alone)"
        ),
        "K_L": plotting.plot_reference(
            a, *c["K_L"], color=plotting.COLORS[2], label=r"$K_L/K_L = 1$ (chambers as one)"
        ),
    }
    # the K_H line spans the whole axis: leave room above it for the legend
    plotting.loglog_axes(a, ylim=(0.5, 20 * iso.R), ylabel=r"$|K(\omega)|\,/\,K_L$")
    plotting.legend(a, loc="upper left", fontsize=8.0)
    plotting.panel_label(a, "(a)", loc="lower right")
    lines["loss_factor"] = plotting.plot_rigid(
        b, *c["loss_factor"], color=col, lw=LW_MAIN, label=r"$\eta = \mathrm{Im}\,K/\mathrm{Re}\,K$"
    )
    (lines["loss_peak"],) = b.plot(
        *c["loss_peak"], "o", color=plotting.COLORS[1], ms=5, zorder=5,
        label="peak (numerical)",
    )
    plotting.loglog_axes(b, ylim=(1e-3, 5.0), ylabel=r"loss factor $\eta$")
    plotting.legend(b, loc="lower center", fontsize=8.0)
    plotting.panel_label(b, "(b)", loc="upper left")
    return _lines(fig, lines)


# ----------------------------------------------------------------------------------------
# Bounce frequency against load (book figure ch1-load)
# ----------------------------------------------------------------------------------------
def steel_spring_frequency(loads, stiffness):
    r"""Bounce frequency of a mass on a linear (steel) spring, :math:`\sqrt{k/m}/2\pi`, Hz.

    A linear spring is not a load-following isolator, so the library has no class for it.
    """
    return np.sqrt(stiffness / np.asarray(loads, dtype=float)) / (2 * math.pi)


def load_dependence_curves(chamber=None, loads=None, typical_load=TYPICAL_LOAD, paper=None):
    r"""Curves of the load figure (x = load per isolator in kg, not frequency).

    Keys: ``"chamber"`` f0 of the chamber isolator (eq. 1 with :math:`p_0 = p_{atm} + mg/A`),
    ``"steel"`` f0 of a steel spring with the same f0 at ``typical_load``,
    ``"load_following"`` the paper's idealised isolator (f0 exactly constant),
    ``"typical"`` the design point (one point), ``"tau"`` the chamber isolator's time
    constant and ``"tau_paper"`` the paper's 0.02 s.
    """
    chamber = s2000_like_isolator() if chamber is None else chamber
    paper = paper_isolator() if paper is None else paper
    m = np.geomspace(50.0, 1000.0, 300) if loads is None else np.asarray(loads, dtype=float)
    f_ch = np.array([chamber.natural_frequency(mi) for mi in m])
    f_typ = chamber.natural_frequency(typical_load)
    k_steel = typical_load * (2 * math.pi * f_typ) ** 2
    tau = np.array([chamber.parameters(mi)[2] for mi in m])
    return {
        "chamber": (m, f_ch),
        "steel": (m, steel_spring_frequency(m, k_steel)),
        "load_following": (m, np.array([paper.natural_frequency(mi) for mi in m])),
        "typical": (np.array([typical_load]), np.array([f_typ])),
        "tau": (m, tau),
        "tau_paper": (m, np.full_like(m, paper.tau)),
    }


def _load_axes(ax, ylabel, ylim):
    """Load axis (log, plain-number ticks in kg) against a linear y axis."""
    from matplotlib.ticker import FixedLocator, NullFormatter, ScalarFormatter

    ax.set_xscale("log")
    lo, hi = ax.get_xlim()
    ticks = [t for t in (20, 50, 100, 200, 500, 1000, 2000, 5000) if lo <= t <= hi]
    ax.xaxis.set_major_locator(FixedLocator(ticks))
    ax.xaxis.set_major_formatter(ScalarFormatter())
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.set_ylim(*ylim)
    ax.grid(True, which="major", color="0.80", linewidth=0.6)
    ax.set_axisbelow(True)
    ax.set_xlabel("Load per isolator (kg)")
    ax.set_ylabel(ylabel)


def load_dependence(chamber=None, loads=None, typical_load=TYPICAL_LOAD, paper=None,
                    load_range=LOAD_RANGE):
    """Book figure: (a) bounce frequency vs load; (b) time constant tau vs load."""
    c = load_dependence_curves(chamber, loads, typical_load, paper)
    fig, (a, b) = plotting.new_figure(1, 2, height=3.0)
    col = plotting.COLORS[0]
    for ax in (a, b):
        ax.axvspan(*load_range, color="0.93", zorder=0, lw=0)
    lines = {
        "chamber": plotting.plot_rigid(
            a, *c["chamber"], color=col, lw=LW_MAIN, label="chamber isolator, eq. (1)"
        ),
        "steel": plotting.plot_reference(
            a, *c["steel"], color=plotting.COLORS[1], label=r"steel spring ($\propto 1/\sqrt{m}$)"
        ),
        "load_following": plotting.plot_reference(
            a, *c["load_following"], color=plotting.COLORS[2], ls=":",
            label="paper's idealised isolator",
        ),
    }
    (lines["typical"],) = a.plot(*c["typical"], "o", color="0.1", ms=4.5, zorder=5,
                                 label="design load")
    _load_axes(a, ylabel=r"bounce frequency $f_0$ (Hz)",
               ylim=(0.0, 1.1 * max(np.max(c["steel"][1]), np.max(c["chamber"][1]))))
    plotting.legend(a, loc="upper right", fontsize=8.0)
    plotting.panel_label(a, "(a)", loc="lower left")
    lines["tau"] = plotting.plot_rigid(b, *c["tau"], color=col, lw=LW_MAIN,
                                       label=r"chamber isolator, $\tau = C_{12}/(K_1+K_2)$")
    lines["tau_paper"] = plotting.plot_reference(b, *c["tau_paper"], color=plotting.COLORS[2],
                                                 ls=":", label=r"paper, $\tau$ = 0.02 s")
    _load_axes(b, ylabel=r"time constant $\tau$ (s)",
               ylim=(0.0, 1.25 * max(np.max(c["tau"][1]), np.max(c["tau_paper"][1]))))
    plotting.legend(b, loc="upper right", fontsize=8.0)
    plotting.panel_label(b, "(b)", loc="lower left")
    return _lines(fig, lines)


# ----------------------------------------------------------------------------------------
# Fig. 3 - transmissibility
# ----------------------------------------------------------------------------------------
def fig3_curves(iso=None, f=None):
    r"""Curves of Fig. 3, magnitudes.

    Keys: ``"isolator"`` :math:`|u/u_0|` of a rigid mass on the isolator (eqs 4, 5);
    ``"low"`` the undamped single-degree-of-freedom system on :math:`K_L` (natural frequency
    :math:`f_0`: both chambers act as one); ``"high"`` the undamped system on
    :math:`K_H = R K_L` (natural frequency :math:`\sqrt{R} f_0`: the upper chamber alone);
    ``"peak"`` the maximum of ``"isolator"`` and ``"onset"`` the frequency where
    :math:`|u/u_0| = 1` (one point each, :func:`isoplat.studies.resonance_peak` and
    :func:`isoplat.studies.isolation_onset`).
    """
    iso = paper_isolator() if iso is None else iso
    f = np.geomspace(0.1, 100.0, 1400) if f is None else np.asarray(f, dtype=float)
    low = ip.PneumaticIsolator(f0=iso.f0, R=iso.R, tau=0.0)
    high = ip.PneumaticIsolator(f0=iso.f0 * math.sqrt(iso.R), R=iso.R, tau=0.0)
    fp, tp = studies.resonance_peak(lambda fr: np.abs(iso.transmissibility(fr)),
                                    iso.f0 / 20, iso.f0 * math.sqrt(2))
    with np.errstate(divide="ignore", invalid="ignore"):  # undamped asymptotes at resonance
        return {
            "isolator": (f, np.abs(iso.transmissibility(f))),
            "low": (f, np.abs(low.transmissibility(f))),
            "high": (f, np.abs(high.transmissibility(f))),
            "peak": (np.array([fp]), np.array([tp])),
            "onset": (np.array([studies.isolation_onset(iso)]), np.array([1.0])),
        }


def draw_transmissibility(curves, main_key, main_label, R, f0, ax=None):
    """Draw the curves of Fig. 3 (``main_key`` plus ``"low"``, ``"high"``, ``"peak"``,
    ``"onset"``) with the paper's line styles: the model solid, the asymptotes thin and dashed.

    Shared by :func:`fig3` (a mass on one isolator) and :func:`isoplat.figures.rigid.fig3`
    (the rigid platform of eq. 5), so that both look the same. Returns ``(fig, lines)``.
    """
    if ax is None:
        fig, ax = plotting.new_figure(height=3.6)
    else:
        fig = ax.figure
    lines = {
        main_key: plotting.plot_rigid(
            ax, *curves[main_key], color=plotting.COLORS[0], lw=LW_MAIN, label=main_label,
        ),
        "low": plotting.plot_reference(
            ax, *curves["low"], color=plotting.COLORS[2],
            label=rf"undamped on $K_L$ (chambers as one), $f_0$ = {f0:g} Hz",
        ),
        "high": plotting.plot_reference(
            ax, *curves["high"], color=plotting.COLORS[1], ls="-.",
            label=rf"undamped on $K_H$ (upper chamber), $\sqrt{{R}}\,f_0$ = "
            rf"{f0 * math.sqrt(R):g} Hz",
        ),
    }
    (lines["peak"],) = ax.plot(*curves["peak"], "o", color="0.1", ms=4.5, zorder=5,
                               label="peak (shallow)")
    (lines["onset"],) = ax.plot(*curves["onset"], "s", mfc="white", mec="0.1", ms=5, zorder=5,
                                label=r"isolation onset, $|u/u_0| = 1$")
    ax.axhline(1.0, color="0.6", lw=0.6, zorder=1)
    f = curves[main_key][0]
    plotting.loglog_axes(ax, xlim=(f[0], f[-1]), ylim=(1e-4, 30.0),
                         ylabel=r"transmissibility $|u/u_0|$")
    plotting.legend(ax, loc="lower left", fontsize=8.0)
    return fig, lines


def fig3(iso=None, f=None):
    """Transmissibility of a mass on the isolator, with the thin undamped asymptotes.

    The same curves as the paper's Fig. 3 (a rigid mass on one isolator moves like the rigid
    platform on two); the book draws Fig. 3 from the platform with
    :func:`isoplat.figures.rigid.fig3`. This version is the live explorer's figure.
    """
    iso = paper_isolator() if iso is None else iso
    c = fig3_curves(iso, f)
    fig, lines = draw_transmissibility(
        c, "isolator", rf"isolator, eq. (4): $R$ = {iso.R:g}, $\tau$ = {iso.tau:g} s",
        iso.R, iso.f0)
    return _lines(fig, lines)


# ----------------------------------------------------------------------------------------
# Independent cross-checks for the checks table
# ----------------------------------------------------------------------------------------
def onset_fixed_point(iso=None):
    r"""Isolation onset from the closed form of :math:`|T| = 1`, Hz.

    :math:`|\hat K| = |\hat K - \Omega^2|` gives :math:`\Omega^2 = 2\,\mathrm{Re}\,\hat K(\omega)`
    (:math:`\hat K = K/K_L`, :math:`\Omega = f/f_0`): solved here as a fixed point with Brent's
    method, independently of :func:`isoplat.studies.isolation_onset` (which finds |T| = 1).
    """
    from scipy.optimize import brentq

    iso = paper_isolator() if iso is None else iso

    def g(f):
        return (f / iso.f0) ** 2 - 2.0 * normalised_stiffness(np.array([f]), iso.R, iso.tau)[0].real

    return float(brentq(g, 1.0001 * iso.f0, 100.0 * iso.f0, xtol=1e-14, rtol=1e-14))


def peak_from_chamber_model(iso=None, load=1.0, f_lo=None, f_hi=None, n=200_001):
    r"""Transmissibility peak ``(f, |T|)`` computed through the chamber model of eq. (2).

    A mass ``load`` on the equivalent :class:`isoplat.TwoChamberModel` (K1, K2, C12), with
    :math:`T = K/(K - m\omega^2)`, maximised on a dense linear grid: a different formula and a
    different search from :func:`isoplat.studies.resonance_peak` on eq. (4).
    """
    iso = paper_isolator() if iso is None else iso
    f = np.linspace(0.5 * iso.f0 if f_lo is None else f_lo,
                    1.5 * iso.f0 if f_hi is None else f_hi, n)
    K = iso.chambers(load).stiffness(f)
    t = np.abs(K / (K - load * (2 * np.pi * f) ** 2))
    i = int(np.argmax(t))
    return float(f[i]), float(t[i])


def adiabatic_stiffness(pressure, area, volume, gamma=None, du=1e-7):
    r"""Stiffness of one air chamber from the adiabatic law itself, N/m (an eq. 1 check).

    Pushing the piston in by :math:`u` leaves the volume :math:`V - Au`; with
    :math:`pV^\gamma` constant the force on the piston is
    :math:`A\,p_0\,[(V/(V - Au))^\gamma - 1]`. Its slope at :math:`u = 0` by a central
    difference (step ``du``, m), without the linearisation that gives eq. (1).
    """
    from isoplat.isolator import GAMMA_AIR

    g = GAMMA_AIR if gamma is None else float(gamma)

    def force(u):
        return area * pressure * ((volume / (volume - area * u)) ** g - 1.0)

    return (force(du) - force(-du)) / (2.0 * du)


def gas_model_stiffness(f, pressure, area, upper_volume, lower_volume, orifice_resistance,
                        gamma=None, diaphragm_stiffness=0.0):
    r"""Dynamic stiffness :math:`P_1/u_1` from the gas equations of Fig. 2(a), N/m (eq. 2 check).

    Unknowns per frequency: the flowed volume :math:`Ay` and the pressure rises
    :math:`\delta p_1, \delta p_2` of the chambers, from the linearised adiabatic law of each
    chamber and laminar flow :math:`i\omega A y = (\delta p_1 - \delta p_2)/R_o`, solved as a
    3x3 linear system; then :math:`P_1 = A\,\delta p_1 + K_d u_1` with :math:`u_1 = 1`. No
    :math:`K_1`, :math:`K_2` or :math:`C_{12}` is formed, so it checks the mechanical model.
    """
    from isoplat.isolator import GAMMA_AIR

    g = GAMMA_AIR if gamma is None else float(gamma)
    f = np.atleast_1d(np.asarray(f, dtype=float))
    A, p0, V1, V2, Ro = area, pressure, upper_volume, lower_volume, orifice_resistance
    out = np.empty(f.size, dtype=complex)
    for i, fi in enumerate(f):
        w = 2 * math.pi * fi
        # unknowns (dp1, dp2, y); u1 = 1
        M = np.array([
            [1.0, 0.0, g * p0 * A / V1],        # dp1 = g p0 A (u1 - y) / V1
            [0.0, 1.0, -g * p0 * A / V2],       # dp2 = g p0 A y / V2
            [1.0, -1.0, -1j * w * A * Ro],      # dp1 - dp2 = Ro A i w y
        ], dtype=complex)
        rhs = np.array([g * p0 * A / V1, 0.0, 0.0], dtype=complex)
        dp1 = np.linalg.solve(M, rhs)[0]
        out[i] = A * dp1 + diaphragm_stiffness
    return out


def undamped_bounce_frequency(plat):
    r"""Bounce frequency of ``plat`` on undamped springs :math:`K_L`, Hz (an eq. 3 check).

    The platform's own isolators with :math:`\tau = 0` (so :math:`K = K_L`), made rigid; the
    root of the real reciprocal :math:`1/\mathrm{Re}(u/F)` of its compliance at the centre
    of gravity for a force there (pure bounce), bracketed on a log grid. It uses the
    platform solver, not the closed form :math:`\sqrt{2K_L/m}/2\pi` of eq. (3).
    """
    from scipy.optimize import brentq

    iso = plat.isolator
    und = ip.Platform(plat.beam, ip.PneumaticIsolator(f0=iso.f0, R=iso.R, tau=0.0),
                      isolator_positions=plat.isolator_positions).rigid()
    xc = plat.beam.length / 2

    def recip(fr):
        with np.errstate(divide="ignore", invalid="ignore"):
            c = und.compliance(np.array([fr]), [xc], at=xc)[0, 0].real
        return float(1.0 / c) if np.isfinite(c) else 0.0  # infinite exactly at the root

    grid = np.geomspace(iso.f0 / 10, iso.f0 * 10, 200)
    vals = np.array([recip(g) for g in grid])
    i = int(np.nonzero(np.sign(vals[:-1]) != np.sign(vals[1:]))[0][0])
    if vals[i] == 0.0:
        return float(grid[i])
    return float(brentq(recip, grid[i], grid[i + 1], xtol=1e-14, rtol=1e-14))


def stiffness_approach(iso=None, fraction=0.9):
    r"""Frequency where :math:`|K(\omega)|/K_L` reaches ``fraction`` of R, Hz.

    From :math:`|\hat K|^2 = (1 + R^2x^2)/(1 + x^2)`, :math:`x = \omega\tau`, solved for x
    in closed form: :math:`x^2 = (q^2 - 1)/(R^2 - q^2)` with :math:`q = \mathrm{fraction}\cdot R`.
    """
    iso = paper_isolator() if iso is None else iso
    q = fraction * iso.R
    x = math.sqrt((q * q - 1.0) / (iso.R ** 2 - q * q))
    return x / (2 * math.pi * iso.tau)
