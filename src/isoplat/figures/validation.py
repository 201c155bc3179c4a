"""Figures of the validation appendix: the closed form against mpmath and finite elements."""

from __future__ import annotations

import numpy as np

from .. import Beam, Platform, PneumaticIsolator, plotting
from ..validation.fe import fe_natural_frequencies, fe_platform_response
from ..validation.mpref import mp_platform_response
from ..validation.textbook import paper_transmissibility

__all__ = [
    "XI",
    "FORCE_AT",
    "REFERENCE_DPS",
    "ROOT_DPS",
    "paper_platform",
    "accuracy_frequencies",
    "accuracy_curves",
    "accuracy_figure",
    "textbook_transmissibility",
    "textbook_breakdown",
    "drive_point_loss",
    "convergence_curves",
    "convergence_figure",
    "root_table",
]

#: Positions (fractions of L) where the accuracy is measured.
XI = np.array([0.0, 0.13, 0.5, 0.77, 1.0])

#: Force positions (fractions of L) of the accuracy check: the paper's end, and an interior
#: point (x = 2.0 m on the paper's 2.4 m beam), where the force splits a segment of the solver.
FORCE_AT = (0.0, 5.0 / 6.0)

#: Significant digits of the mpmath reference in the accuracy check (the working precision is
#: raised with frequency on top of this, see :mod:`isoplat.validation.mpref`).
REFERENCE_DPS = 30

#: Digits of the mpmath root search in :func:`root_table` (mpref's default).
ROOT_DPS = 50


def paper_platform(mass=300.0, length=2.4):
    """The paper's platform: f0 = 1 Hz, R = 16, tau = 0.02 s, f1 = 200 Hz, eta = 0.01."""
    return Platform(Beam(mass, length, f1=200.0, loss_factor=0.01), PneumaticIsolator())


def _rel(a, b):
    """Error relative to the largest reference value over x at each frequency."""
    return np.max(np.abs(a - b), axis=1) / np.max(np.abs(b), axis=1)


def accuracy_frequencies(plat=None, f_min=1e-3, f_max=5e4, n_log=36):
    """Frequencies of the accuracy check, Hz: a log grid plus every flexural resonance.

    Returns ``(f, is_resonance)``: the sorted union of ``n_log`` log-spaced points and the
    damped natural frequencies Re f_n below ``f_max`` (where the response, and any relative
    error of the solver's pivots, is largest), and a mask of the latter.
    """
    plat = paper_platform() if plat is None else plat
    n_modes = int(np.sum(plat.beam.free_free_frequencies(200) < 1.2 * f_max))
    fr = plat.natural_frequencies(n_modes).real
    fr = fr[(fr > f_min) & (fr < f_max)]
    f = np.concatenate([np.geomspace(f_min, f_max, n_log), fr])
    order = np.argsort(f)
    is_res = np.concatenate([np.zeros(n_log, bool), np.ones(fr.size, bool)])
    return f[order], is_res[order]


def textbook_transmissibility(plat, f):
    """u(x)/u0 at the positions :data:`XI` from the paper's eqs (27)-(28) in float64.

    :func:`isoplat.validation.textbook.paper_transmissibility` with the platform's
    parameters (isolators at the ends, pneumatic isolator); ``f > 0``.
    """
    iso = plat.isolator
    return paper_transmissibility(f, XI, f0=iso.f0, R=iso.R, tau=iso.tau, f1=plat.beam.f1,
                                  eta=plat.beam.loss_factor)


def accuracy_curves(plat=None, f=None, dps=REFERENCE_DPS, force_at=FORCE_AT):
    """Relative error against the mpmath reference over frequency.

    Keys: ``"floor"`` (isoplat transmissibility), ``"force"`` (compliance, force at
    ``force_at[0]`` L), ``"force_interior"`` (force at ``force_at[1]`` L) and ``"textbook"``
    (the paper's eqs 27-28 in float64, *not* clipped: it grows far beyond 1). Errors are
    relative to the largest |reference| over the positions :data:`XI`; the reference
    (:func:`isoplat.validation.mpref.mp_platform_response`) carries ``dps`` significant digits.
    Default frequencies: :func:`accuracy_frequencies` (log grid plus the resonances).
    Non-finite textbook values (overflow) are returned as nan.
    """
    plat = paper_platform() if plat is None else plat
    f = accuracy_frequencies(plat)[0] if f is None else np.asarray(f, dtype=float)
    L = plat.beam.length
    x = XI * L
    ref_floor = mp_platform_response(plat, f, x, excitation="floor", dps=dps)
    eps = np.finfo(float).eps / 2  # an exact result still shows as eps on a log axis
    out = {"floor": (f, np.maximum(_rel(plat.transmissibility(f, x), ref_floor), eps))}
    for key, a in zip(("force", "force_interior"), force_at, strict=True):
        ref = mp_platform_response(plat, f, x, excitation="force", at=a * L, dps=dps)
        out[key] = (f, np.maximum(_rel(plat.compliance(f, x, at=a * L), ref), eps))
    with np.errstate(all="ignore"):
        text_err = _rel(textbook_transmissibility(plat, f), ref_floor)
    text_err = np.where(np.isfinite(text_err), np.maximum(text_err, eps), np.nan)
    out["textbook"] = (f, text_err)
    return out


def accuracy_figure(curves=None):
    """Relative error of the closed form and of the textbook form against the mpmath reference.

    The reference carries :data:`REFERENCE_DPS` (30) significant digits. The textbook error
    is drawn unclipped.
    """
    curves = accuracy_curves() if curves is None else curves
    fig, ax = plotting.new_figure(height=3.6)
    lines = {
        "floor": plotting.plot_flexible(ax, *curves["floor"], label="isoplat, transmissibility",
                                        marker="o", ms=3),
        "force": plotting.plot_flexible(ax, *curves["force"],
                                        label="isoplat, compliance (force at $x = 0$)",
                                        marker="s", ms=3),
        "force_interior": plotting.plot_flexible(
            ax, *curves["force_interior"], label="isoplat, compliance (force at $x = 5L/6$)",
            marker="D", ms=3),
        "textbook": plotting.plot_rigid(ax, *curves["textbook"],
                                        label="paper's eqs 27-28 in float64", marker="^", ms=3),
    }
    f = curves["floor"][0]
    plotting.loglog_axes(ax, ylabel="relative error", ylim=(1e-17, 1e31),
                         xlim=(f.min() / 1.5, f.max() * 1.5))
    ax.set_yticks([1e-16, 1e-12, 1e-8, 1e-4, 1.0, 1e4, 1e8, 1e12, 1e16, 1e20, 1e24, 1e28])
    ax.axhline(1e-10, color="0.4", lw=0.8, ls=":")
    ax.text(1.5e-3, 2.5e-10, "required: 1e-10", fontsize=8, color="0.3")
    ax.axhline(1.0, color="0.4", lw=0.8, ls="--")
    ax.text(1.5e-3, 2.5, "no correct digit", fontsize=8, color="0.3")
    plotting.legend(ax, loc="upper left", fontsize=8)
    fig.isoplat_lines = lines
    return fig


def textbook_breakdown(plat=None, f_lo=1e3, f_hi=1e4, per_decade=100, level=1.0,
                       dps=REFERENCE_DPS):
    """Where the paper's eqs (27)-(28) in float64 lose every digit.

    Scans a log grid of ``per_decade`` points per decade on [f_lo, f_hi] and returns the
    first frequency at which the textbook error (as in :func:`accuracy_curves`) reaches
    ``level`` (1: no correct digit left), the frequency parameter :math:`|\\beta|` there, and
    the error: keys ``"frequency"``, ``"beta"``, ``"error"``, ``"step"`` (the grid ratio, the
    resolution of ``frequency``) and ``"digits_per_beta"``: the slope of a least-squares fit
    of :math:`\\log_{10}` error against :math:`|\\beta|` where the error lies between 1e-10 and
    1e10 (two cancellations of :math:`\\cosh`-sized terms would cost
    :math:`2\\log_{10}e = 0.87` digits per unit of :math:`\\beta`). Raises if the error stays
    below ``level``.
    """
    plat = paper_platform() if plat is None else plat
    n = int(round(per_decade * np.log10(f_hi / f_lo))) + 1
    f = np.geomspace(f_lo, f_hi, n)
    ref = mp_platform_response(plat, f, XI * plat.beam.length, excitation="floor", dps=dps)
    with np.errstate(all="ignore"):
        err = _rel(textbook_transmissibility(plat, f), ref)
    above = np.nonzero(~(err < level))[0]
    if above.size == 0:
        raise ValueError(f"the textbook error stays below {level} on [{f_lo}, {f_hi}] Hz")
    i = int(above[0])
    betas = np.abs(plat.beam.frequency_parameter(f))
    fit = np.isfinite(err) & (err > 1e-10) & (err < 1e10)
    slope = float(np.polyfit(betas[fit], np.log10(err[fit]), 1)[0])
    return {"frequency": float(f[i]), "beta": float(betas[i]), "error": float(err[i]),
            "step": float(f[1] / f[0]), "digits_per_beta": slope}


def drive_point_loss(plat=None, f=None):
    r"""Normalised power a force delivers at its own point, :math:`-\mathrm{Im}\,C/|C|`.

    With :math:`e^{+i\omega t}` the mean power of a unit force is
    :math:`-\tfrac12\omega\,\mathrm{Im}\,C(0, 0)` W per N^2: passive damping needs
    :math:`-\mathrm{Im}\,C > 0` at every f > 0 (the sine of the phase lag of the drive-point
    compliance). Returns ``(f, -Im C / |C|)``; default f: 300 log points, 0.01 Hz - 50 kHz.
    """
    plat = paper_platform() if plat is None else plat
    f = np.geomspace(0.01, 5e4, 300) if f is None else np.asarray(f, dtype=float)
    c = plat.compliance(f, [0.0], at=0.0)[:, 0]
    return f, -c.imag / np.abs(c)


def convergence_curves(plat=None, f=None, meshes=(8, 16, 32, 64, 128, 256)):
    """FE error against the closed form versus the number of elements, per frequency.

    Keys are the frequencies (as ``"<f> Hz"``); values ``(n_elements, error)``.
    """
    plat = paper_platform() if plat is None else plat
    if f is None:
        fr = plat.natural_frequencies(3).real
        f = np.array([50.0, fr[0], fr[1], fr[2]])
    x = np.linspace(0.0, plat.beam.length, 11)
    exact = plat.compliance(f, x, at=0.0)
    n = np.asarray(meshes)
    errs = np.array([
        _rel(fe_platform_response(plat, f, x, excitation="force", at=0.0, n_elements=int(k)),
             exact)
        for k in n
    ])  # (meshes, f)
    return {f"{fv:.1f} Hz": (n, errs[:, j]) for j, fv in enumerate(f)}


def convergence_figure(curves=None):
    """Mesh convergence of the FE compliance towards the closed form, with an h^4 guide."""
    curves = convergence_curves() if curves is None else curves
    fig, ax = plotting.new_figure(height=3.4)
    lines = {}
    for key, (n, e) in curves.items():
        lines[key] = plotting.plot_flexible(ax, n, e, marker="o", ms=3, lw=1.4, label=key)
    n0 = next(iter(curves.values()))[0]
    top = max(e[0] for _, e in curves.values())
    guide = 3.0 * top * (n0 / n0[0]) ** -4.0  # above the curves, so it hides none of them
    lines["h^4"] = plotting.plot_reference(ax, n0, guide, label=r"slope $h^4$")
    plotting.loglog_axes(ax, xlabel="number of finite elements", ylabel="relative error")
    plotting.legend(ax, loc="lower left")
    fig.isoplat_lines = lines
    return fig


def root_table(plat=None, n=3, n_elements=256):
    """Flexural natural frequencies three ways (undamped isolators on K_L), Hz.

    Returns rows ``(mode, closed form, mpmath, FE)``: the closed-form and mpmath roots of the
    platform with ``tau = 0`` (isolators = real springs K_L, no damping anywhere), and the
    FE eigenfrequencies of the same model. The mpmath root search carries
    :data:`ROOT_DPS` (50) digits.
    """
    from ..validation.mpref import mp_natural_frequency

    plat = paper_platform() if plat is None else plat
    b = plat.beam
    undamped = Platform(Beam(b.mass, b.length, bending_stiffness=b.bending_stiffness),
                        PneumaticIsolator(f0=plat.isolator.f0, R=plat.isolator.R, tau=0.0))
    closed = undamped.natural_frequencies(n).real
    isolators = [(x, *p) for x, p in zip(undamped.isolator_positions,
                                         undamped.isolator_parameters, strict=True)]
    mp_roots = [complex(mp_natural_frequency(g, mass=b.mass, length=b.length,
                                             bending_stiffness=b.bending_stiffness,
                                             loss_factor=0.0, isolators=isolators,
                                             dps=ROOT_DPS)).real
                for g in closed]
    fe = fe_natural_frequencies(n + 2, mass=b.mass, length=b.length,
                                bending_stiffness=b.bending_stiffness, isolators=isolators,
                                n_elements=n_elements)[2:]
    return [(k + 1, closed[k], mp_roots[k], fe[k]) for k in range(n)]
