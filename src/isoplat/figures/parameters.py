r"""Chapter 4 figures: role of mass and bending stiffness (paper section C, Figs 15-19).

=================================  ===========================================================
function                            figure / table
=================================  ===========================================================
:func:`fig15`                       Fig. 15, non-structural mass (mass x2, EI x1)
:func:`fig16`                       Fig. 16, bending stiffness (EI x2)
:func:`fig17`                       Fig. 17, structural mass (mass x2, EI x2)
:func:`fig18`                       Fig. 18, "super-structural" mass (mass x2, EI x4)
:func:`fig19`                       Fig. 19 replaced by a model prediction: corner compliance of
                                    203 mm and 305 mm honeycomb tables, 1.22 m x 2.44 m, in m/N,
                                    with markers at the shear-corrected f1
:func:`inertia_figure`              book: relative displacement of the model against the
                                    quasi-static inertia-force theory, base and mass x2, and
                                    their ratio
:func:`effects_rows`                the paper's bulleted lists of effects as computed rows
                                    (:func:`effects_table` renders them in colour)
:func:`design_metrics`              book: every EI (x1, x2, x4) with and without doubled mass,
                                    the paper's design rules measured (:func:`design_markdown`)
:func:`cg_factors`                  two readings of "relative motion ~ 2 x motion relative to
                                    the CG"
:func:`denser_core`                 the paper's denser-core argument, with the core shear
=================================  ===========================================================

Each of Figs 15-18 has four panels, as the paper's captions: (a) transmissibility at the edge
x = 0, (b) maximum relative displacement per unit floor excitation, (c) dynamic compliance at
x = 0 and (d) maximum relative displacement per unit force; (c) and (d) are referred to the
static compliance 1/k of the *base* case. Both curves of a panel are flexible-beam results,
so the paper's thick/thin convention (which distinguishes models) cannot tell them apart:
the base case is a solid grey line, the modified case a dashed coloured line of the same
(thick) class drawn over it -- where the two coincide the line shows grey with coloured
dashes -- and rigid-body lines are thin and near-black, on top. Fonts are sized for the
~600-680 px at which a 7-inch figure is shown in the book.

The isolators follow the load (:class:`isoplat.PneumaticIsolator`): doubling the mass doubles
K_L, so f0 stays at 1 Hz in every scenario, as in the paper.
"""

from __future__ import annotations

import html
import math
from dataclasses import dataclass, replace

import numpy as np
from numpy.polynomial import polynomial as npoly

import isoplat as ip
from isoplat import plotting, studies
from isoplat.krylov import free_free_roots
from isoplat.report import Check

__all__ = [
    "PAPER_MASS",
    "PAPER_LENGTH",
    "F_MIN",
    "F_MAX",
    "F_QUASI_STATIC",
    "THRESHOLD",
    "LW_BASE",
    "BASE_COLOR",
    "Bullet",
    "Scenario",
    "SCENARIOS",
    "paper_platform",
    "scaled_platform",
    "scenario_platforms",
    "frequency_grids",
    "scenario_curves",
    "scenario_figure",
    "fig15_curves",
    "fig15",
    "fig16_curves",
    "fig16",
    "fig17_curves",
    "fig17",
    "fig18_curves",
    "fig18",
    "scenario_metrics",
    "metrics_markdown",
    "expected_ratio",
    "EffectRow",
    "effects_rows",
    "effects_html",
    "effects_table",
    "bullet_checks",
    "DESIGN_CASES",
    "design_metrics",
    "design_markdown",
    "cg_factors",
    "free_beam_shape",
    "free_beam_constants",
    "quasi_static_relative_displacement",
    "inertia_curves",
    "inertia_figure",
    "similarity_residuals",
    "SandwichTable",
    "sandwich_table",
    "paper_tables",
    "sandwich_markdown",
    "shear_factor",
    "denser_core",
    "shear_frequency",
    "CORE_SHEAR_PER_DENSITY",
    "FIG19_YMIN",
    "fig19_peaks",
    "fig19_curves",
    "fig19",
]

#: Mass and length of the paper's platform: arbitrary, every result is non-dimensional.
PAPER_MASS = 300.0
PAPER_LENGTH = 2.4
#: Frequency band of Figs 15-18, Hz (the count of resonances "in the depicted range" uses it).
F_MIN, F_MAX = 0.1, 2000.0
#: Frequency inside the rigid-body band where quasi-static bending is read, Hz.
F_QUASI_STATIC = 20.0
#: A ratio within 1 +- THRESHOLD counts as "stays the same".
THRESHOLD = 0.05
#: Line width and colour of the base case in Figs 15-18: a solid grey line, a little wider
#: than the modified case's dashed line drawn over it (:data:`MODIFIED_DASHES`), so that where
#: the two coincide the line shows grey with coloured dashes.
LW_BASE = plotting.LW_FLEXIBLE + 1.2
BASE_COLOR = "0.60"
#: Dash pattern (offset, (on, off) in line widths) of the modified case in Figs 15-18.
MODIFIED_DASHES = (0, (2.6, 1.3))
#: Font sizes (pt) of the multi-panel figures of this chapter. A 7-inch figure is shown about
#: 600-680 px wide in the book (scale ~0.7), so 11 pt ticks render at ~14 px.
FONT_TICK, FONT_LABEL, FONT_LEGEND = 11.0, 11.5, 10.5


# ----------------------------------------------------------------------------------------
# The four scenarios and the paper's bulleted lists
# ----------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Bullet:
    """One bullet of the paper's list: its text, the metric that measures it, the claim.

    ``direction`` is the claimed change of the metric: +1 increases, -1 decreases, 0 stays.
    ``metric`` is a field of :class:`isoplat.studies.PlatformMetrics`.
    """

    text: str
    metric: str
    claim: str
    direction: int


@dataclass(frozen=True)
class Scenario:
    """A section C scenario: factors on the base case's mass and bending stiffness."""

    number: int
    title: str
    mass: float
    stiffness: float
    color: str
    bullets: tuple


def _b(text, metric, claim, direction):
    return Bullet(text, metric, claim, direction)


SCENARIOS = {
    15: Scenario(15, "non-structural mass", 2.0, 1.0, plotting.COLORS[1], (
        _b("The frequency of rigid behavior contracts", "rigid_band", "contracts", -1),
        _b("More resonances may appear in a given frequency range", "resonances_below",
           "more", +1),
        _b("Quasi-static bending due to floor excitation increases", "quasi_static_floor",
           "increases", +1),
        _b("Amplitudes of flexural resonances due to floor excitation increase",
           "peak_transmissibility", "increase", +1),
        _b("\u201cRigid body line\u201d of compliance shifts down", "rigid_line", "shifts down",
           -1),
        _b("Quasi-static bending due to force excitation stays the same", "quasi_static_force",
           "stays the same", 0),
        _b("Amplitudes of flexural resonances due to force excitation stay the same",
           "peak_compliance", "stay the same", 0),
    )),
    16: Scenario(16, "bending stiffness", 1.0, 2.0, plotting.COLORS[0], (
        _b("The frequency range of rigid behavior expands", "rigid_band", "expands", +1),
        _b("Quasi-static bending due to floor excitation decreases", "quasi_static_floor",
           "decreases", -1),
        _b("Amplitudes of flexural resonances due to floor excitation decrease",
           "peak_transmissibility", "decrease", -1),
        _b("\u201cRigid body line\u201d of compliance stays the same", "rigid_line",
           "stays the same", 0),
        _b("Quasi-static bending due to force excitation decreases", "quasi_static_force",
           "decreases", -1),
        _b("Amplitudes of flexural resonances due to force excitation decrease",
           "peak_compliance", "decrease", -1),
    )),
    17: Scenario(17, "structural mass", 2.0, 2.0, plotting.COLORS[2], (
        _b("The frequency range of rigid behavior stays the same", "rigid_band",
           "stays the same", 0),
        _b("Quasi-static bending due to floor excitation stays the same", "quasi_static_floor",
           "stays the same", 0),
        _b("Amplitudes of flexural resonances due to floor excitation stay the same",
           "peak_transmissibility", "stay the same", 0),
        _b("\u201cRigid body line\u201d of compliance shifts down", "rigid_line", "shifts down",
           -1),
        _b("Quasi-static bending due to force excitation decreases", "quasi_static_force",
           "decreases", -1),
        _b("Amplitudes of flexural resonances due to force excitation decrease",
           "peak_compliance", "decrease", -1),
    )),
    18: Scenario(18, "super-structural mass", 2.0, 4.0, plotting.COLORS[3], (
        _b("The frequency range of rigid behavior expands", "rigid_band", "expands", +1),
        _b("Quasi-static bending due to floor excitation decreases", "quasi_static_floor",
           "decreases", -1),
        _b("Amplitudes of flexural resonances due to floor excitation decreases",
           "peak_transmissibility", "decreases", -1),
        _b("\u201cRigid body line\u201d of compliance shifts down", "rigid_line", "shifts down",
           -1),
        _b("Quasi-static bending due to force excitation decreases", "quasi_static_force",
           "decreases", -1),
        _b("Amplitudes of flexural resonances due to force excitation decrease",
           "peak_compliance", "decrease", -1),
    )),
}

#: Which way of a metric is an improvement (+1: larger is better, -1: smaller is better).
GOOD_DIRECTION = {"rigid_band": +1, "first_flexural": +1}


def paper_platform(mass=PAPER_MASS, length=PAPER_LENGTH):
    """The base case: f0 = 1 Hz, R = 16, tau = 0.02 s, f1 = 200 Hz, eta = 0.01."""
    beam = ip.Beam(mass=mass, length=length, f1=200.0, loss_factor=0.01)
    return ip.Platform(beam, ip.PneumaticIsolator(f0=1.0, R=16.0, tau=0.02))


def scaled_platform(plat, mass=1.0, stiffness=1.0):
    """``plat`` with its beam's mass times ``mass`` and EI times ``stiffness``.

    Same isolator model (load-following: K_L follows the new mass, f0 is kept), dampers and
    isolator positions.
    """
    return ip.Platform(plat.beam.scaled(mass=mass, stiffness=stiffness), plat.isolator,
                       dampers=plat.dampers, isolator_positions=plat.isolator_positions)


def scenario_platforms(base=None):
    """``{"base": base, 15: ..., 16: ..., 17: ..., 18: ...}``: the five platforms of section C."""
    base = paper_platform() if base is None else base
    out = {"base": base}
    for n, s in SCENARIOS.items():
        out[n] = scaled_platform(base, s.mass, s.stiffness)
    return out


# ----------------------------------------------------------------------------------------
# Figs 15-18: curves and drawing
# ----------------------------------------------------------------------------------------
def frequency_grids(base, modified, f_min=F_MIN, f_max=F_MAX, n=1500, n_relative=600,
                    per_peak=161, per_peak_relative=61):
    """Merged :func:`isoplat.studies.frequency_grid` of two platforms: (f, f_relative).

    ``f`` (transmissibility, compliance) and the coarser ``f_relative`` (relative displacement,
    which costs far more per frequency) both carry dense clusters at the flexural peaks of
    *both* platforms, so each curve's peaks are resolved.
    """
    f = np.union1d(studies.frequency_grid(base, f_min, f_max, n, per_peak=per_peak),
                   studies.frequency_grid(modified, f_min, f_max, n, per_peak=per_peak))
    f_rel = np.union1d(
        studies.frequency_grid(base, f_min, f_max, n_relative, per_peak=per_peak_relative),
        studies.frequency_grid(modified, f_min, f_max, n_relative, per_peak=per_peak_relative),
    )
    return f, f_rel


def scenario_curves(base, modified, f=None, f_relative=None, k_ref=None):
    r"""The curves of one of Figs 15-18: base case against modified case.

    Keys (``*`` is ``base`` or ``modified``):

    * ``a_*`` -- :math:`|u(0)/u_0|`; ``a_rigid`` -- the rigid platform's (the same for both
      cases: with load-following isolators it depends on f0, R, tau only);
    * ``b_*`` -- :math:`\Delta u/u_0`, maximum relative displacement, floor excitation;
    * ``c_*`` -- :math:`k_{ref}|u(0)/F|`, force at x = 0; ``c_rigid_*`` -- rigid platforms;
    * ``d_*`` -- :math:`k_{ref}\,\Delta u/F`, maximum relative flexural displacement, force
      at x = 0.

    Parameters
    ----------
    base, modified : Platform
    f, f_relative : array_like, optional
        Frequencies (Hz) of panels (a), (c) and of panels (b), (d); default
        :func:`frequency_grids`.
    k_ref : float, optional
        Reference static stiffness, N/m; default the base case's ``k``, as the paper.
    """
    if f is None or f_relative is None:
        g, g_rel = frequency_grids(base, modified)
        f = g if f is None else f
        f_relative = g_rel if f_relative is None else f_relative
    f = np.asarray(f, dtype=float)
    f_rel = np.asarray(f_relative, dtype=float)
    k = base.static_stiffness if k_ref is None else float(k_ref)
    out = {}
    for name, p in (("base", base), ("modified", modified)):
        out[f"a_{name}"] = (f, np.abs(p.transmissibility(f, [0.0])[:, 0]))
        out[f"b_{name}"] = (f_rel, p.floor_response(f_rel).relative_displacement())
        out[f"c_{name}"] = (f, k * np.abs(p.compliance(f, [0.0], at=0.0)[:, 0]))
        out[f"d_{name}"] = (f_rel, k * p.force_response(f_rel, 0.0).relative_displacement())
        out[f"c_rigid_{name}"] = (f, k * np.abs(p.rigid().compliance(f, [0.0], at=0.0)[:, 0]))
    out["a_rigid"] = (f, np.abs(base.rigid().transmissibility(f, [0.0])[:, 0]))
    return out


_PANELS = (
    ("a", r"$|u(0)/u_0|$", "(a) transmissibility, x = 0", (1e-7, 10.0)),
    ("b", r"$\Delta u/u_0$", "(b) relative displacement, floor", (1e-6, 3.0)),
    ("c", "$k\\,|u(0)/F|$\n(base-case $1/k$)", "(c) dynamic compliance, x = 0", (1e-7, 10.0)),
    ("d", "$k\\,\\Delta u/F$\n(base-case $1/k$)", "(d) relative displacement, force",
     (3e-7, 0.3)),
)


def _legible(ax, title=None):
    """Chapter font sizes on ``ax`` (ticks, labels, title), and y labels every 2nd decade
    when the axis spans more than six decades (the tick labels stay apart)."""
    from matplotlib.ticker import LogLocator

    ax.tick_params(which="both", labelsize=FONT_TICK)
    ax.xaxis.label.set_size(FONT_LABEL)
    ax.yaxis.label.set_size(FONT_LABEL)
    if title is not None:
        ax.set_title(title, fontsize=FONT_LABEL)
    if ax.get_yscale() == "log":
        lo, hi = ax.get_ylim()
        if math.log10(hi / lo) > 6.5:
            ax.yaxis.set_major_locator(LogLocator(base=10.0, numticks=6))
            ax.yaxis.set_minor_locator(LogLocator(base=10.0, subs=(1.0,), numticks=30))
    if ax.get_xscale() == "log":
        lo, hi = ax.get_xlim()
        if math.log10(hi / lo) > 4.5:  # 0.1-2000 Hz: 10^-1 ... 10^3 fit; keep every decade
            ax.xaxis.set_major_locator(LogLocator(base=10.0, numticks=30))


def scenario_figure(curves, label, color):
    """Draw :func:`scenario_curves` as the paper's 2 x 2 figure.

    Both cases are the full flexible model: the base case is a solid grey line
    (:data:`LW_BASE`), the modified case (``label``) a dashed thick line in ``color`` drawn
    over it, so that where the two coincide the line is grey with coloured dashes. Rigid
    platforms are thin near-black lines drawn on top (solid: base, dash-dotted: modified).
    One legend for the figure, above the panels.
    """
    fig, axes = plotting.new_figure(2, 2, height=6.9)
    axes = axes.ravel()
    lines = {}
    for ax, (p, ylabel, title, ylim) in zip(axes, _PANELS):
        lines[f"{p}_base"] = plotting.plot_flexible(
            ax, *curves[f"{p}_base"], color=BASE_COLOR, lw=LW_BASE, label="base case",
            zorder=2)
        lines[f"{p}_modified"] = plotting.plot_flexible(
            ax, *curves[f"{p}_modified"], color=color, ls=MODIFIED_DASHES, label=label,
            zorder=3)
        f_all = curves[f"{p}_base"][0]
        plotting.loglog_axes(ax, xlim=(f_all[0], f_all[-1]), ylim=ylim, ylabel=ylabel,
                             xlabel="Frequency (Hz)")
        _legible(ax, title)
    lines["a_rigid"] = plotting.plot_rigid(axes[0], *curves["a_rigid"],
                                           label="rigid body (both cases)", zorder=4)
    lines["c_rigid_base"] = plotting.plot_rigid(axes[2], *curves["c_rigid_base"], color="0.1",
                                                label="rigid body, base", zorder=4)
    lines["c_rigid_modified"] = plotting.plot_rigid(
        axes[2], *curves["c_rigid_modified"], color="0.1", ls=(0, (6, 2, 1.5, 2)),
        label="rigid body, modified", zorder=5)
    # one legend: in (a) the rigid-body line is the same for both cases (see its label)
    handles = [lines[k] for k in ("c_base", "c_modified", "c_rigid_base", "c_rigid_modified")]
    plotting.legend(fig, handles=handles, labels=[h.get_label() for h in handles],
                    loc="outside upper center", ncols=2, fontsize=FONT_LEGEND,
                    handlelength=3.4)
    fig.isoplat_lines = lines
    return fig


def _label(s):
    parts = []
    if s.mass != 1:
        parts.append(f"mass \u00d7{s.mass:g}")
    if s.stiffness != 1:
        parts.append(f"EI \u00d7{s.stiffness:g}")
    return ", ".join(parts)


def _fig_curves(number, base, f, f_relative):
    base = paper_platform() if base is None else base
    s = SCENARIOS[number]
    return scenario_curves(base, scaled_platform(base, s.mass, s.stiffness), f, f_relative)


def _fig(number, base, f, f_relative):
    s = SCENARIOS[number]
    return scenario_figure(_fig_curves(number, base, f, f_relative), _label(s), s.color)


def fig15_curves(base=None, f=None, f_relative=None):
    """Curves of Fig. 15: non-structural mass, mass x2 with EI unchanged."""
    return _fig_curves(15, base, f, f_relative)


def fig15(base=None, f=None, f_relative=None):
    """Fig. 15: effect of non-structural mass (mass x2, EI x1) against the base case."""
    return _fig(15, base, f, f_relative)


def fig16_curves(base=None, f=None, f_relative=None):
    """Curves of Fig. 16: bending stiffness x2, mass unchanged."""
    return _fig_curves(16, base, f, f_relative)


def fig16(base=None, f=None, f_relative=None):
    """Fig. 16: effect of increased bending stiffness (EI x2) against the base case."""
    return _fig(16, base, f, f_relative)


def fig17_curves(base=None, f=None, f_relative=None):
    """Curves of Fig. 17: structural mass, mass and EI x2."""
    return _fig_curves(17, base, f, f_relative)


def fig17(base=None, f=None, f_relative=None):
    """Fig. 17: effect of structural mass (mass x2, EI x2) against the base case."""
    return _fig(17, base, f, f_relative)


def fig18_curves(base=None, f=None, f_relative=None):
    """Curves of Fig. 18: "super-structural" mass, mass x2 and EI x4."""
    return _fig_curves(18, base, f, f_relative)


def fig18(base=None, f=None, f_relative=None):
    """Fig. 18: effect of "super-structural" mass (mass x2, EI x4) against the base case."""
    return _fig(18, base, f, f_relative)


# ----------------------------------------------------------------------------------------
# Metrics, scaling laws and the bulleted lists
# ----------------------------------------------------------------------------------------
def scenario_metrics(base=None, f_quasi_static=F_QUASI_STATIC, f_max=F_MAX):
    """:func:`isoplat.studies.platform_metrics` of the five platforms, all with the base k.

    Returns ``{"base": PlatformMetrics, 15: ..., 16: ..., 17: ..., 18: ...}``.
    """
    plats = scenario_platforms(base)
    k = plats["base"].static_stiffness
    return {n: studies.platform_metrics(p, k, f_quasi_static=f_quasi_static, f_max=f_max)
            for n, p in plats.items()}


_METRIC_NAMES = {
    "first_flexural": ("first flexural frequency, on the isolators", "Hz"),
    "resonances_below": ("flexural resonances below {f_max:g} Hz", ""),
    "rigid_band": ("rigid band (compliance within 10 %)", "Hz"),
    "quasi_static_floor": ("quasi-static \u0394u/u0", ""),
    "peak_transmissibility": ("peak \\|u(0)/u0\\|", ""),
    "peak_relative_floor": ("peak \u0394u/u0", ""),
    "rigid_line": ("rigid-body line k\\|u(0)/F\\|", ""),
    "quasi_static_force": ("quasi-static k\u0394u/F", ""),
    "peak_compliance": ("peak k\\|u(0)/F\\|", ""),
    "peak_relative_force": ("peak k\u0394u/F", ""),
}


def metrics_markdown(metrics, f_quasi_static=F_QUASI_STATIC, f_max=F_MAX):
    """A Markdown table of the metrics of the five platforms (columns: base, 15-18)."""
    keys = ["base"] + [n for n in SCENARIOS]
    head = ["metric", "base"] + [f"Fig. {n}: {_label(SCENARIOS[n])}" for n in SCENARIOS]
    rows = ["| " + " | ".join(head) + " |", "|" + " --- |" * len(head)]
    for name, (text, unit) in _METRIC_NAMES.items():
        label = text.format(f_max=f_max) + (f" ({unit})" if unit else "")
        if name.startswith("quasi_static") or name == "rigid_line":
            label += f", at {f_quasi_static:g} Hz"
        vals = []
        for key in keys:
            v = getattr(metrics[key], name)
            vals.append(f"{v:d}" if isinstance(v, int) else f"{v:.4g}")
        rows.append("| " + " | ".join([label] + vals) + " |")
    return "\n".join(rows)


def _count_free_free_asymptotic(beam, f_max):
    """Free-free frequencies below f_max from the asymptotic roots beta_n = (2n + 1) pi / 2."""
    c = math.sqrt(beam.bending_stiffness / beam.mass_per_length) / (2 * math.pi * beam.length**2)
    n = 0
    while c * ((2 * n + 3) * math.pi / 2) ** 2 < f_max:
        n += 1
    return n


def expected_ratio(metric, mass, stiffness, base=None, f_max=F_MAX):
    r"""Scaling-law prediction of ``metric(modified) / metric(base)``: (value, law, rtol).

    From the non-dimensional form of the problem (the floor response depends on f0, R, tau,
    f1, eta; the force response referred to the platform's own k on the same) plus the
    quasi-static and modal limits:

    * ``rigid_band``, ``first_flexural``: :math:`\propto f_1 \propto \sqrt{EI/m}`;
    * floor excitation, ``quasi_static_floor``, ``peak_transmissibility``,
      ``peak_relative_floor``: :math:`\propto (f_0/f_1)^2 \propto m/EI`;
    * force excitation referred to the base case's k, ``quasi_static_force``,
      ``peak_compliance``, ``peak_relative_force``: :math:`\propto k L^3/EI \propto 1/EI`;
    * ``rigid_line``: :math:`\propto 1/m` (exact with load-following isolators);
    * ``resonances_below``: the asymptotic count of free-free frequencies below ``f_max``.

    ``rtol`` is the tolerance the law is expected to hold to: rounding for the exact cases
    (``rigid_line``, and everything when m and EI scale alike), otherwise 2 % (the laws
    neglect dynamic corrections of order (f/f1)^2 and the isolators' share of the loads).
    """
    exact = math.isclose(mass, stiffness, rel_tol=1e-12)
    if metric in ("rigid_band", "first_flexural"):
        return math.sqrt(stiffness / mass), "\u221a(EI/m)", (1e-9 if exact else 0.02)
    if metric in ("quasi_static_floor", "peak_transmissibility", "peak_relative_floor"):
        return mass / stiffness, "m/EI", (1e-9 if exact else 0.02)
    if metric in ("quasi_static_force", "peak_compliance", "peak_relative_force"):
        return 1.0 / stiffness, "1/EI", (1e-9 if exact else 0.02)
    if metric == "rigid_line":
        return 1.0 / mass, "1/m", 1e-9
    if metric == "resonances_below":
        base = paper_platform() if base is None else base
        n0 = _count_free_free_asymptotic(base.beam, f_max)
        n1 = _count_free_free_asymptotic(base.beam.scaled(mass=mass, stiffness=stiffness), f_max)
        return n1 / n0, "count of (2n+1)\u03c0/2 roots", 0.0
    raise ValueError(f"no scaling law for metric {metric!r}")


@dataclass(frozen=True)
class EffectRow:
    """One bullet of a paper's list, measured: the row of an effects table."""

    figure: int
    bullet: str
    metric: str
    base: float
    modified: float
    ratio: float
    effect: str
    direction: int
    sentiment: str
    claim: str
    claim_direction: int
    agrees: bool
    expected: float
    law: str
    rtol: float


def _direction(ratio, threshold):
    if ratio > 1.0 + threshold:
        return +1
    if ratio < 1.0 - threshold:
        return -1
    return 0


_EFFECT = {+1: "increases", -1: "decreases", 0: "stays the same"}


def effects_rows(number, metrics, threshold=THRESHOLD, base=None, f_max=F_MAX):
    """The paper's list of effects of Fig. ``number`` as computed rows.

    Parameters
    ----------
    number : int
        15, 16, 17 or 18.
    metrics : dict
        :func:`scenario_metrics` (needs ``"base"`` and ``number``).
    threshold : float
        A ratio modified/base within ``1 +- threshold`` "stays the same".

    Returns
    -------
    list of EffectRow
        One per bullet: base and modified values of the bullet's metric, their ratio, the
        effect named by the numbers, its sentiment (positive = an improvement of the platform,
        negative = a deterioration, neutral = no change) and whether it agrees with the claim.
    """
    s = SCENARIOS[number]
    out = []
    for b in s.bullets:
        v0 = float(getattr(metrics["base"], b.metric))
        v1 = float(getattr(metrics[number], b.metric))
        ratio = v1 / v0
        d = _direction(ratio, threshold)
        good = GOOD_DIRECTION.get(b.metric, -1)
        sentiment = "neutral" if d == 0 else ("positive" if d == good else "negative")
        exp, law, rtol = expected_ratio(b.metric, s.mass, s.stiffness, base, f_max)
        out.append(EffectRow(number, b.text, b.metric, v0, v1, ratio, _EFFECT[d], d,
                             sentiment, b.claim, b.direction, d == b.direction, exp, law,
                             rtol))
    return out


#: Colours of the effects table, as the paper's lists: green positive, red negative, blue
#: neutral; with a symbol, so the table also reads without colour.
SENTIMENT_STYLE = {
    "positive": ("#1a7f37", "\u25b2 positive"),
    "negative": ("#cf222e", "\u25bc negative"),
    "neutral": ("#0550ae", "\u25cf neutral"),
}


def _fmt(v):
    if isinstance(v, (int, np.integer)) or (float(v).is_integer() and abs(v) < 1e4):
        return f"{int(v)}"
    text = f"{v:.4g}"
    if "e" in text:
        mant, exp = text.split("e")
        text = f"{mant}e{int(exp)}"
    return text


def effects_html(rows, threshold=THRESHOLD):
    """A small self-contained HTML table of :func:`effects_rows` (inline styles only).

    Columns: the paper's bullet (coloured by the computed sentiment, with the metric under it),
    base and modified values, their ratio, the computed effect, the paper's claim and verdict.
    """
    cell = "padding:3px 5px;border-bottom:1px solid #ddd;vertical-align:top;text-align:{a}"
    head = [("paper's bullet (metric)", "left"), ("base \u2192 modified", "right"),
            ("ratio", "right"), ("effect, computed", "left"), ("paper says: verdict", "left")]
    out = ['<table style="border-collapse:collapse;font-size:0.82em;width:100%">',
           "<thead><tr>"]
    out += [f'<th style="{cell.format(a=a)}">{html.escape(h)}</th>' for h, a in head]
    out.append("</tr></thead><tbody>")
    for r in rows:
        color, tag = SENTIMENT_STYLE[r.sentiment]
        verdict = "\u2714" if r.agrees else "\u2718 does not reproduce"
        cells = [
            (f'<span style="color:{color}">{html.escape(r.bullet)}</span><br>'
             f'<span style="color:#666;font-size:0.9em;font-family:monospace">'
             f"{html.escape(r.metric)}</span>", "left"),
            (f"{_fmt(r.base)} \u2192 {_fmt(r.modified)}", "right"),
            (f"{r.ratio:.3f}", "right"),
            (f'<span style="color:{color};font-weight:bold">{html.escape(r.effect)}</span><br>'
             f'<span style="color:{color}">{tag}</span>', "left"),
            (f"{html.escape(r.claim)}: {verdict}", "left"),
        ]
        out.append("<tr>" + "".join(f'<td style="{cell.format(a=a)}">{c}</td>'
                                    for c, a in cells) + "</tr>")
    out.append("</tbody></table>")
    out.append(f'<p style="font-size:0.8em">Effect: ratio modified/base above '
               f"{1 + threshold:g} increases, below {1 - threshold:g} decreases, otherwise "
               "stays the same. Colour as the paper's lists: green positive, red negative, blue "
               "neutral (assigned here from the computed change: the paper's colours are lost "
               "in its text).</p>")
    return "".join(out)


class _HTML(str):
    """A string that Jupyter displays as HTML (and prints as itself)."""

    def _repr_html_(self):
        return str(self)


def effects_table(rows, threshold=THRESHOLD):
    """:func:`effects_html` as an object that a notebook displays as the HTML table."""
    return _HTML(effects_html(rows, threshold))


#: Short names of the metrics, for the reasons of the checks table (Markdown, breakable).
_SHORT_NAMES = {
    "first_flexural": "first flexural frequency",
    "resonances_below": "number of resonances",
    "rigid_band": "rigid band",
    "quasi_static_floor": "quasi-static \u0394u/u0",
    "peak_transmissibility": "peak \\|u(0)/u0\\|",
    "peak_relative_floor": "peak \u0394u/u0",
    "rigid_line": "rigid-body line",
    "quasi_static_force": "quasi-static k\u0394u/F",
    "peak_compliance": "peak k\\|u(0)/F\\|",
    "peak_relative_force": "peak k\u0394u/F",
}


def bullet_checks(rows, threshold=THRESHOLD):
    """One :class:`isoplat.report.Check` per bullet: ratio against its scaling law."""
    out = []
    for r in rows:
        name = _SHORT_NAMES.get(r.metric, r.metric)
        reason = (f"{name} \u00d7{r.ratio:.3f}: {r.effect} (\u00b1{threshold:.0%}); "
                  f"scaling law {r.law} gives \u00d7{r.expected:.3g}")
        out.append(Check(f"Fig. {r.figure}: {r.bullet}", r.claim, r.ratio, r.expected,
                         r.agrees, reason, rtol=r.rtol, atol=0.0, fmt=".3f"))
    return out


# ----------------------------------------------------------------------------------------
# Mass at fixed bending stiffness: the paper's design claims, measured
# ----------------------------------------------------------------------------------------
#: (mass factor, EI factor) of the design comparison: each EI with and without doubled mass.
DESIGN_CASES = ((1.0, 1.0), (2.0, 1.0), (1.0, 2.0), (2.0, 2.0), (1.0, 4.0), (2.0, 4.0))

_DESIGN_COLUMNS = (
    ("first_flexural", "f1 on the isolators (Hz)", ".1f"),
    ("peak_transmissibility", "peak \\|u(0)/u0\\|", ".4f"),
    ("peak_relative_floor", "peak \u0394u/u0", ".4f"),
    ("peak_compliance", "peak k\\|u(0)/F\\|", ".5f"),
    ("peak_relative_force", "peak k\u0394u/F", ".5f"),
    ("quasi_static_force", "quasi-static k\u0394u/F, {fq:g} Hz", ".2e"),
    ("rigid_line", "rigid-body line k\\|u(0)/F\\|, {fq:g} Hz", ".5f"),
)


def design_metrics(base=None, cases=DESIGN_CASES, f_quasi_static=F_QUASI_STATIC, f_max=F_MAX,
                   known=None):
    """:func:`isoplat.studies.platform_metrics` of ``base`` scaled by each (mass, EI) factor
    pair of ``cases``, all referred to the base case's k: ``{(mass, EI): PlatformMetrics}``.

    ``known``: the :func:`scenario_metrics` of the same ``base``, ``f_quasi_static`` and
    ``f_max``, if already computed; the cases of Figs 15-18 and the base case are taken from it
    instead of being recomputed.
    """
    base = paper_platform() if base is None else base
    k = base.static_stiffness
    reuse = {}
    if known is not None:
        reuse[1.0, 1.0] = known["base"]
        for n, s in SCENARIOS.items():
            reuse[s.mass, s.stiffness] = known[n]
    out = {}
    for m, s in cases:
        key = (float(m), float(s))
        out[key] = reuse.get(key) or studies.platform_metrics(
            scaled_platform(base, m, s), k, f_quasi_static=f_quasi_static, f_max=f_max)
    return out


def design_markdown(metrics, f_quasi_static=F_QUASI_STATIC):
    """Markdown table of :func:`design_metrics`: one column per (mass, EI) case, grouped by EI.

    Compliances and relative displacements under the force are referred to the base case's
    1/k (as Figs 15-18), so that cases of one EI compare physical responses to the same force.
    """
    cases = sorted(metrics, key=lambda c: (c[1], c[0]))
    head = ["metric"] + [f"EI \u00d7{s:g}, m \u00d7{m:g}" for m, s in cases]
    rows = ["| " + " | ".join(head) + " |", "|" + " --- |" * len(head)]
    for name, label, fmt in _DESIGN_COLUMNS:
        vals = [_fmt_num(getattr(metrics[c], name), fmt) for c in cases]
        rows.append("| " + " | ".join([label.format(fq=f_quasi_static)] + vals) + " |")
    return "\n".join(rows)


def _fmt_num(v, fmt):
    text = format(v, fmt)
    if "e" in text:  # 2.340e-05 -> 2.340e-5: narrower columns
        mant, exp = text.split("e")
        text = f"{mant}e{int(exp)}"
    return text


# ----------------------------------------------------------------------------------------
# Inertia forces: the quasi-static theory of relative motion
# ----------------------------------------------------------------------------------------
def _flexural_part(c):
    """Polynomial (ascending) minus its mass-weighted rigid-body part on [0, 1]."""
    c = np.asarray(c, dtype=float)

    def integral(p):
        q = npoly.polyint(p)
        return npoly.polyval(1.0, q) - npoly.polyval(0.0, q)

    mean = integral(c)
    rot = 12.0 * integral(npoly.polymul(c, [-0.5, 1.0]))
    return npoly.polysub(c, npoly.polyadd([mean], npoly.polymul([rot], [-0.5, 1.0])))


def free_beam_shape():
    r"""Quasi-static flexural shape of a free beam under a unit end force, in units of
    :math:`F L^3/EI`, as polynomial coefficients in :math:`\xi = x/L` (ascending).

    A force F at x = 0 accelerates the free beam; the d'Alembert inertia load
    :math:`q = -\rho A(a_c + \ddot\theta (x - L/2)) = -(F/L)(4 - 6\xi)` balances it, so that
    :math:`EI w''' = F(1-\xi)(1-3\xi)` and :math:`EI w'' = F L\,\xi(1-\xi)^2`. Integrated
    twice, minus the rigid-body part: no mass and no frequency remain.
    """
    return _flexural_part([0.0, 0.0, 0.0, 1.0 / 6.0, -1.0 / 6.0, 1.0 / 20.0])


def free_beam_constants(n=200001):
    r"""Range of quasi-static flexural shapes of a free beam, units of :math:`W L^3/EI`.

    Returns ``{"force": c_F, "floor": 5/384, "force_cg": ..., "floor_cg": ...}``:
    ``force`` is :math:`\Delta u\,EI/(F L^3)` for an end force balanced by inertia;
    ``floor`` is :math:`\Delta u\,EI/(W L^3)` for the uniform inertia load :math:`W = m a_c`
    carried by the two end supports (classically 5/384); ``*_cg`` are the ratios of the
    maximum relative displacement to the maximum motion relative to the centre of mass.
    """
    xi = np.linspace(0.0, 1.0, n)
    s = npoly.polyval(xi, free_beam_shape())
    sym = s + s[::-1]          # equal end forces W/2 at both ends, per unit of each force
    return {
        "force": float(np.ptp(s)),
        "floor": float(np.ptp(sym)) / 2.0,
        "force_cg": float(np.ptp(s) / np.max(np.abs(s))),
        "floor_cg": float(np.ptp(sym) / np.max(np.abs(sym))),
    }


def cg_factors(plat, f, kind, n=2001):
    r"""Two readings of the paper's "relative motion ~ motion relative to the CG, by ~2".

    For each frequency, the maximum relative displacement :math:`\Delta u`
    (:meth:`Response.relative_displacement`) divided by

    * ``"flexural"``: :math:`\max_x|w(x)|`, with :math:`w` the flexural displacement (u minus
      the mass-weighted rigid-body part: motion relative to the CG *frame*, translating and
      rotating with the rigid-body motion);
    * ``"centre"``: :math:`\max_x|w(x) - w(L/2)|`, motion relative to the material point at
      the centre of the beam (for floor motion :math:`w(x) - w(L/2) = u(x) - u(L/2)`).

    Returns ``{"flexural": (f.size,), "centre": (f.size,)}``; maxima over ``n`` points.
    """
    f = np.atleast_1d(np.asarray(f, dtype=float))
    if kind not in ("floor", "force"):
        raise ValueError(f"kind must be 'floor' or 'force', got {kind!r}")
    r = plat.floor_response(f) if kind == "floor" else plat.force_response(f, 0.0)
    L = plat.beam.length
    x = np.linspace(0.0, L, n)
    w = r.flexural_displacement(x)
    wc = r.flexural_displacement([L / 2])
    du = r.relative_displacement()
    return {"flexural": du / np.max(np.abs(w), axis=1),
            "centre": du / np.max(np.abs(w - wc), axis=1)}


def quasi_static_relative_displacement(plat, f, kind):
    r"""Maximum relative displacement of the quasi-static inertia-force theory.

    The beam moves as the rigid platform (:meth:`Platform.rigid`); the end forces on it are
    then known -- the isolator reactions :math:`-K(\omega)(u_r - u_0)` and, for ``kind =
    "force"``, the unit force at x = 0 -- and the inertia loads of the rigid-body motion
    balance them. Each end force P bends the free beam into :math:`P L^3/EI` times
    :func:`free_beam_shape` (mirrored for x = L); the result is exact as
    :math:`f/f_1 \to 0` and misses the dynamic amplification, of order :math:`(f/f_1)^2`.

    Parameters
    ----------
    plat : Platform
        Isolators at x = 0 and L, no dampers.
    f : array_like
        Frequencies, Hz.
    kind : {"floor", "force"}
        Per unit floor motion, or per newton at x = 0 (m/N).
    """
    L = plat.beam.length
    if plat.dampers or not np.allclose(plat.isolator_positions, (0.0, L)):
        raise ValueError("the quasi-static theory here needs isolators at 0 and L, no dampers")
    f = np.atleast_1d(np.asarray(f, dtype=float))
    rig = plat.rigid()
    K = plat.isolator_stiffness(f)
    if kind == "force":
        ur = rig.compliance(f, [0.0, L], at=0.0)
        p0 = 1.0 - K[:, 0] * ur[:, 0]
        p1 = -K[:, 1] * ur[:, 1]
    elif kind == "floor":
        ur = rig.transmissibility(f, [0.0, L])
        p0 = -K[:, 0] * (ur[:, 0] - 1.0)
        p1 = -K[:, 1] * (ur[:, 1] - 1.0)
    else:
        raise ValueError(f"kind must be 'floor' or 'force', got {kind!r}")
    shape = free_beam_shape()
    derivs = [shape, npoly.polyder(shape, 1), npoly.polyder(shape, 2)]
    scale = L**3 / plat.beam.bending_stiffness

    def g(xi, d, rows=None):
        a, b = (p0, p1) if rows is None else (p0[rows], p1[rows])
        xi = np.asarray(xi, dtype=float)
        s0 = npoly.polyval(xi, derivs[d])
        s1 = npoly.polyval(1.0 - xi, derivs[d]) * (-1.0) ** d
        return scale * (a[:, None] * s0 + b[:, None] * s1)

    return ip.curve_diameter(g, f.size, n_grid=41)[0]


def inertia_curves(base=None, mass=2.0, f=None, n_markers=20):
    r"""Model and quasi-static theory of the relative displacement, base and mass x ``mass``.

    Keys (``*`` is ``base`` or ``mass``; force curves referred to the base case's 1/k):

    * ``{floor,force}_*`` -- the model, :meth:`Response.relative_displacement`, at ``f``;
    * ``{floor,force}_*_qs`` -- :func:`quasi_static_relative_displacement` at about
      ``n_markers`` of the frequencies ``f`` (drawn as markers);
    * ``{floor,force}_*_ratio`` -- model / theory at ``f``;
    * ``{floor,force}_*_amp`` -- the single-mode dynamic amplification
      :math:`1/(1 - f^2/f_1^2)`, with :math:`f_1` the platform's first flexural root (real
      part), below :math:`0.9 f_1`: what the quasi-static theory leaves out.
    """
    base = paper_platform() if base is None else base
    heavy = scaled_platform(base, mass=mass)
    f = np.geomspace(0.1, 100.0, 120) if f is None else np.asarray(f, dtype=float)
    step = max(1, int(round(f.size / n_markers)))
    k = base.static_stiffness
    out = {}
    for name, p in (("base", base), ("mass", heavy)):
        f1 = float(p.natural_frequencies(1)[0].real)
        below = f[f < 0.9 * f1]
        for kind in ("floor", "force"):
            resp = p.floor_response(f) if kind == "floor" else p.force_response(f, 0.0)
            scale = 1.0 if kind == "floor" else k
            model = resp.relative_displacement()
            theory = quasi_static_relative_displacement(p, f, kind)
            out[f"{kind}_{name}"] = (f, scale * model)
            out[f"{kind}_{name}_qs"] = (f[::step], scale * theory[::step])
            out[f"{kind}_{name}_ratio"] = (f, model / theory)
            out[f"{kind}_{name}_amp"] = (below, 1.0 / (1.0 - (below / f1) ** 2))
    return out


def inertia_figure(base=None, mass=2.0, f=None):
    """Book figure: relative displacement of the model against the quasi-static theory.

    Top: the model (thick; solid grey base case, dashed coloured mass x ``mass``) and the
    theory (markers: open circles base, crosses mass x ``mass``). Bottom: model / theory, with
    the single-mode amplification 1/(1 - f^2/f1^2) (thin dashed) for comparison.
    """
    from matplotlib.ticker import FixedLocator, NullFormatter, ScalarFormatter

    c = inertia_curves(base, mass, f)
    fig, axes = plotting.new_figure(2, 2, height=6.8)
    color = SCENARIOS[15].color
    heavy = f"mass \u00d7{mass:g}"
    lines = {}
    titles = {"floor": ("(a) floor excitation", "(c) floor: model / theory"),
              "force": ("(b) force at x = 0", "(d) force: model / theory")}
    ylabels = {"floor": "$\\Delta u/u_0$", "force": "$k\\,\\Delta u/F$ (base-case $1/k$)"}
    for j, kind in enumerate(("floor", "force")):
        top, bottom = axes[0, j], axes[1, j]
        lines[f"{kind}_base"] = plotting.plot_flexible(
            top, *c[f"{kind}_base"], color=BASE_COLOR, lw=LW_BASE, label="model, base case",
            zorder=2)
        lines[f"{kind}_mass"] = plotting.plot_flexible(
            top, *c[f"{kind}_mass"], color=color, ls=MODIFIED_DASHES, label=f"model, {heavy}",
            zorder=3)
        lines[f"{kind}_base_qs"] = plotting.plot_reference(
            top, *c[f"{kind}_base_qs"], color="0.1", ls="none", marker="o", ms=6.5,
            mfc="none", mew=1.1, label="quasi-static theory, base", zorder=4)
        lines[f"{kind}_mass_qs"] = plotting.plot_reference(
            top, *c[f"{kind}_mass_qs"], color="0.1", ls="none", marker="x", ms=5.5, mew=1.1,
            label=f"quasi-static theory, {heavy}", zorder=5)
        lines[f"{kind}_base_ratio"] = plotting.plot_flexible(
            bottom, *c[f"{kind}_base_ratio"], color=BASE_COLOR, lw=LW_BASE, zorder=2,
            label="model / theory, base case")
        lines[f"{kind}_mass_ratio"] = plotting.plot_flexible(
            bottom, *c[f"{kind}_mass_ratio"], color=color, ls=MODIFIED_DASHES, zorder=3,
            label=f"model / theory, {heavy}")
        lines[f"{kind}_base_amp"] = plotting.plot_reference(
            bottom, *c[f"{kind}_base_amp"], color="0.1", zorder=4,
            label="$1/(1 - f^2/f_1^2)$, each case")
        lines[f"{kind}_mass_amp"] = plotting.plot_reference(
            bottom, *c[f"{kind}_mass_amp"], color="0.1", zorder=4)
        f_all = c[f"{kind}_base"][0]
        plotting.loglog_axes(top, xlim=(f_all[0], f_all[-1]), ylabel=ylabels[kind])
        plotting.loglog_axes(bottom, xlim=(f_all[0], f_all[-1]), ylim=(0.9, 2.6),
                             xlabel="Frequency (Hz)", ylabel="model / theory")
        bottom.yaxis.set_major_locator(FixedLocator([1.0, 1.5, 2.0, 2.5]))
        bottom.yaxis.set_major_formatter(ScalarFormatter())
        bottom.yaxis.set_minor_locator(FixedLocator([0.9, 1.1, 1.2, 1.3, 1.4]))
        bottom.yaxis.set_minor_formatter(NullFormatter())
        _legible(top, titles[kind][0])
        _legible(bottom, titles[kind][1])
    handles = [lines[k] for k in ("floor_base", "floor_mass", "floor_base_qs", "floor_mass_qs",
                                  "floor_base_amp")]
    plotting.legend(fig, handles=handles, labels=[h.get_label() for h in handles],
                    loc="outside upper center", ncols=2, fontsize=FONT_LEGEND)
    fig.isoplat_lines = lines
    return fig


def similarity_residuals(a, b, f=None, f_relative=None, k_ref=None):
    r"""How exactly two platforms with the same f1 (and f0, R, tau, eta) share their responses.

    The floor responses must be identical; the force responses referred to a common ``k_ref``
    must be in the ratio :math:`m_a/m_b` (each is :math:`1/k'` times one function).

    Returns
    -------
    dict
        ``transmissibility``, ``relative_floor``: max over f of :math:`|X_b/X_a - 1|`;
        ``compliance``, ``relative_force``: max of :math:`|X_b/X_a - m_a/m_b|/(m_a/m_b)`
        (complex ratios for transmissibility and compliance).
    """
    if f is None or f_relative is None:
        g, g_rel = frequency_grids(a, b, n=600, n_relative=200, per_peak=61,
                                   per_peak_relative=31)
        f = g if f is None else f
        f_relative = g_rel if f_relative is None else f_relative
    f = np.asarray(f, dtype=float)
    fr = np.asarray(f_relative, dtype=float)
    q = a.beam.mass / b.beam.mass
    ta, tb = a.transmissibility(f, [0.0])[:, 0], b.transmissibility(f, [0.0])[:, 0]
    ca, cb = a.compliance(f, [0.0])[:, 0], b.compliance(f, [0.0])[:, 0]
    ra, rb = a.floor_response(fr).relative_displacement(), b.floor_response(fr)
    rb = rb.relative_displacement()
    sa = a.force_response(fr, 0.0).relative_displacement()
    sb = b.force_response(fr, 0.0).relative_displacement()
    return {
        "transmissibility": float(np.max(np.abs(tb / ta - 1.0))),
        "relative_floor": float(np.max(np.abs(rb / ra - 1.0))),
        "compliance": float(np.max(np.abs(cb / ca - q)) / q),
        "relative_force": float(np.max(np.abs(sb / sa - q)) / q),
    }


# ----------------------------------------------------------------------------------------
# Fig. 19: thickness of a honeycomb table (model prediction, not the paper's measurement)
# ----------------------------------------------------------------------------------------
#: Assumed transverse shear modulus of the honeycomb core per unit core density, Pa m^3/kg:
#: 1 GPa at 160 kg/m^3 (steel honeycomb, ~2 % relative density). Honeycomb shear moduli scale
#: about linearly with the relative density, so a denser core is also a stiffer one in shear.
CORE_SHEAR_PER_DENSITY = 1.0e9 / 160.0


@dataclass(frozen=True)
class SandwichTable:
    r"""A honeycomb sandwich table as a beam along its length (the book's assumptions).

    Bending stiffness from the face sheets only, :math:`EI = E_f t_f b h^2/2` with
    :math:`h = H - t_f` the distance between the face-sheet mid-planes (the sheets' own
    bending, :math:`E_f b t_f^3/6`, and the core's are neglected); mass = face sheets + core +
    side panels (of the table's full height H around its perimeter, so they grow with H) +
    an optional fixed extra mass. The core's shear modulus enters only :func:`shear_factor`
    (the beam itself is Bernoulli-Euler: :attr:`f1` is an upper bound).
    """

    thickness: float
    length: float
    width: float
    face_thickness: float
    face_modulus: float
    face_density: float
    core_density: float
    core_shear_modulus: float
    side_thickness: float
    side_density: float
    edge_mass: float
    loss_factor: float

    @property
    def face_distance(self) -> float:
        """h = H - t_f, m."""
        return self.thickness - self.face_thickness

    @property
    def core_height(self) -> float:
        """H - 2 t_f, m."""
        return self.thickness - 2.0 * self.face_thickness

    @property
    def face_mass(self) -> float:
        """Both face sheets, kg."""
        return 2.0 * self.face_density * self.face_thickness * self.length * self.width

    @property
    def core_mass(self) -> float:
        """Honeycomb core, kg."""
        return self.core_density * self.core_height * self.length * self.width

    @property
    def side_mass(self) -> float:
        """Side panels, full height H around the perimeter 2 (L + b), kg."""
        perimeter = 2.0 * (self.length + self.width)
        return self.side_density * self.side_thickness * self.thickness * perimeter

    @property
    def mass(self) -> float:
        """Total mass, kg."""
        return self.face_mass + self.core_mass + self.side_mass + self.edge_mass

    @property
    def bending_stiffness(self) -> float:
        """EI = E_f t_f b h^2 / 2, N m^2."""
        return self.face_modulus * self.face_thickness * self.width * self.face_distance**2 / 2

    @property
    def beam(self) -> ip.Beam:
        """The table as an :class:`isoplat.Beam` (``bending_stiffness=EI``)."""
        return ip.Beam(mass=self.mass, length=self.length,
                       bending_stiffness=self.bending_stiffness, loss_factor=self.loss_factor)

    @property
    def f1(self) -> float:
        """First free-free flexural frequency of the Bernoulli-Euler beam model, Hz."""
        return self.beam.f1

    @property
    def f1_shear(self) -> float:
        """:attr:`f1` times :func:`shear_factor` with the table's core shear modulus, Hz."""
        return self.f1 * shear_factor(self)


def sandwich_table(thickness, length=2.44, width=1.22, face_thickness=4.8e-3,
                   face_modulus=200e9, face_density=7850.0, core_density=160.0,
                   core_shear_modulus=None, side_thickness=2.0e-3, side_density=7850.0,
                   edge_mass=0.0, loss_factor=0.01):
    """A :class:`SandwichTable`; defaults: 4.8 mm steel skins, steel honeycomb 160 kg/m^3.

    The defaults are the book's assumptions for a 1.22 m x 2.44 m optical table, not data of a
    particular product: steel face sheets (E = 200 GPa, 7850 kg/m^3) 4.8 mm thick, a steel
    honeycomb core of 160 kg/m^3 (0.25 mm foil, ~25 mm cells: relative density ~2 %) with a
    shear modulus proportional to its density (:data:`CORE_SHEAR_PER_DENSITY`: 1 GPa at
    160 kg/m^3) unless ``core_shear_modulus`` is given, 2 mm steel side panels of the table's
    height around the perimeter, no other mass (``edge_mass``, kg, fixed), loss factor 0.01
    (structural damping only, as the paper's tables).
    """
    if core_shear_modulus is None:
        core_shear_modulus = CORE_SHEAR_PER_DENSITY * core_density
    return SandwichTable(float(thickness), float(length), float(width), float(face_thickness),
                         float(face_modulus), float(face_density), float(core_density),
                         float(core_shear_modulus), float(side_thickness), float(side_density),
                         float(edge_mass), float(loss_factor))


def paper_tables(**kw):
    """The two tables of Fig. 19: 203 mm and 305 mm thick, same footprint."""
    return {"203": sandwich_table(0.203, **kw), "305": sandwich_table(0.305, **kw)}


def denser_core(table, factor=2.0):
    """``table`` with its core ``factor`` times denser: core mass and core shear modulus
    both x ``factor`` (shear modulus proportional to density), face sheets unchanged."""
    return replace(table, core_density=factor * table.core_density,
                   core_shear_modulus=factor * table.core_shear_modulus)


def shear_factor(table, core_shear_modulus=None):
    r"""Rough reduction of f1 by the core's shear compliance (Timoshenko-type estimate).

    :math:`f_1/f_{1,EB} \approx [1 + (\beta_1/L)^2\,EI/S]^{-1/2}` with the sandwich shear
    stiffness :math:`S = G_c b h^2/t_c` (:math:`t_c` the core height). Exact for a simply
    supported mode with :math:`\beta_1 = \pi`; used here with the free-free
    :math:`\beta_1` (first root of :math:`\cos\beta\cosh\beta = 1`) only to gauge the size of
    the effect. ``core_shear_modulus`` (Pa) defaults to the table's own.
    """
    G = table.core_shear_modulus if core_shear_modulus is None else core_shear_modulus
    beta1 = float(free_free_roots(1)[0])
    S = G * table.width * table.face_distance**2 / table.core_height
    return 1.0 / math.sqrt(1.0 + (beta1 / table.length) ** 2 * table.bending_stiffness / S)


def shear_frequency(table, core_shear_modulus=None):
    r"""First frequency of the sandwich as a pure shear beam (no bending compliance), Hz.

    :math:`f_s = (\beta_1/L)\sqrt{S L/m}/2\pi`, :math:`S = G_c b h^2/t_c`: with the
    Bernoulli-Euler :math:`f_1` it gives the shear-corrected frequency of
    :func:`shear_factor` as :math:`1/f^2 = 1/f_1^2 + 1/f_s^2` (Dunkerley's combination).
    """
    G = table.core_shear_modulus if core_shear_modulus is None else core_shear_modulus
    beta1 = float(free_free_roots(1)[0])
    S = G * table.width * table.face_distance**2 / table.core_height
    return beta1 / table.length * math.sqrt(S * table.length / table.mass) / (2 * math.pi)


def sandwich_markdown(tables, shear=True):
    """Markdown table of the sandwich tables: h, masses, EI, f1 (and the shear estimate)."""
    head = ["table H (mm)", "h (mm)", "mass: sheets + core + sides (kg)", "m (kg)",
            "EI (N m\u00b2)", "f1, Bernoulli-Euler (Hz)"]
    if shear:
        head.append("f1 with core shear (Hz)")
    rows = ["| " + " | ".join(head) + " |", "|" + " --- |" * len(head)]
    for t in tables.values():
        extra = f" + {t.edge_mass:.0f}" if t.edge_mass else ""
        vals = [f"{t.thickness * 1e3:.0f}", f"{t.face_distance * 1e3:.1f}",
                f"{t.face_mass:.0f} + {t.core_mass:.0f} + {t.side_mass:.0f}{extra}",
                f"{t.mass:.0f}", f"{t.bending_stiffness:.3g}", f"{t.f1:.0f}"]
        if shear:
            vals.append(f"\u2248 {t.f1_shear:.0f} (G_c = {t.core_shear_modulus / 1e9:.3g} GPa)")
        rows.append("| " + " | ".join(vals) + " |")
    return "\n".join(rows)


def fig19_peaks(tables=None, isolator=None):
    """First corner-compliance peak of each table: ``{name: (f_peak Hz, |u(0)/F| m/N)}``.

    Located by :func:`isoplat.studies.resonance_peak` around the beam's f1.
    """
    tables = paper_tables() if tables is None else tables
    iso = ip.PneumaticIsolator(f0=1.0, R=16.0, tau=0.02) if isolator is None else isolator
    out = {}
    for n, t in tables.items():
        p = ip.Platform(t.beam, iso)
        out[n] = studies.resonance_peak(
            lambda f, p=p: np.abs(p.compliance(f, [0.0], at=0.0)[:, 0]), 0.8 * t.f1, 1.2 * t.f1)
    return out


#: Lower end of the y axis of Fig. 19 (m/N); the shear markers start there.
FIG19_YMIN = 1e-11


def fig19_curves(tables=None, isolator=None, f=None):
    """Curves of the Fig. 19 replacement: corner compliance |u(0)/F| of each table, m/N.

    Keys ``"t<name>"`` (Bernoulli-Euler beam on load-following isolators at the ends, force
    and response at the corner x = 0), ``"rigid_<name>"`` (the same platform, rigid) and
    ``"shear_<name>"``: a vertical marker at the table's :attr:`SandwichTable.f1_shear`, from
    the bottom of the plot to the height of the Bernoulli-Euler first peak
    (:func:`fig19_peaks`).
    """
    tables = paper_tables() if tables is None else tables
    iso = ip.PneumaticIsolator(f0=1.0, R=16.0, tau=0.02) if isolator is None else isolator
    plats = {n: ip.Platform(t.beam, iso) for n, t in tables.items()}
    if f is None:
        f = np.unique(np.concatenate(
            [studies.frequency_grid(p, 1.0, F_MAX, 1200) for p in plats.values()]))
    f = np.asarray(f, dtype=float)
    peaks = fig19_peaks(tables, iso)
    out = {}
    for n, p in plats.items():
        out[f"t{n}"] = (f, np.abs(p.compliance(f, [0.0], at=0.0)[:, 0]))
        out[f"rigid_{n}"] = (f, np.abs(p.rigid().compliance(f, [0.0], at=0.0)[:, 0]))
        fs = tables[n].f1_shear
        out[f"shear_{n}"] = (np.array([fs, fs]), np.array([FIG19_YMIN, peaks[n][1]]))
    return out


def fig19(tables=None, isolator=None, f=None):
    """Fig. 19 replaced by the model: corner compliances of 203 mm and 305 mm tables (m/N).

    Thick: the Bernoulli-Euler beams; thin dashed: the same tables as rigid bodies; dotted
    verticals ending in a triangle: the first flexural frequency with the core's shear
    compliance (:func:`shear_factor`), where the first peak moves (the plotted peaks are at
    the Bernoulli-Euler f1, an upper bound).
    """
    tables = paper_tables() if tables is None else tables
    c = fig19_curves(tables, isolator, f)
    fig, ax = plotting.new_figure(height=4.2)
    colors = dict(zip(tables, (plotting.COLORS[1], plotting.COLORS[0], plotting.COLORS[2])))
    lines = {}
    for n, t in tables.items():
        lines[f"t{n}"] = plotting.plot_flexible(
            ax, *c[f"t{n}"], color=colors[n],
            label=f"{t.thickness * 1e3:.0f} mm: m = {t.mass:.0f} kg, f1 = {t.f1:.0f} Hz")
    for n, t in tables.items():
        lines[f"rigid_{n}"] = plotting.plot_rigid(
            ax, *c[f"rigid_{n}"], color=colors[n], ls=(0, (4, 2)),
            label=f"{t.thickness * 1e3:.0f} mm, rigid body")
    for n, t in tables.items():
        lines[f"shear_{n}"] = plotting.plot_reference(
            ax, *c[f"shear_{n}"], color=colors[n], ls=":", lw=1.6, marker="v", ms=7,
            markevery=[1], label=f"{t.thickness * 1e3:.0f} mm, f1 with core shear "
            f"\u2248 {t.f1_shear:.0f} Hz", zorder=4)
    f_all = c[f"t{next(iter(tables))}"][0]
    plotting.loglog_axes(ax, xlim=(f_all[0], f_all[-1]), xlabel="Frequency (Hz)",
                         ylabel="corner compliance $|u(0)/F|$ (m/N)")
    ax.set_ylim(FIG19_YMIN, 3e-4)
    _legible(ax)
    plotting.legend(ax, loc="lower left", fontsize=FONT_LEGEND - 0.5, ncols=1)
    fig.isoplat_lines = lines
    return fig
