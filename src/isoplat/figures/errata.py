r"""Appendix A (errata): the few computations the errata page needs that no chapter module has.

Pure functions, no drawing. Everything else on the errata page calls the chapter modules
(:mod:`isoplat.figures.isolator`, :mod:`~isoplat.figures.rigid`, :mod:`~isoplat.figures.beam`,
:mod:`~isoplat.figures.parameters`, :mod:`~isoplat.figures.dampers`) directly.

=====================================  ========================================================
function                               what
=====================================  ========================================================
:func:`markdown_table`                 a MyST/GFM table from a header and rows of cells
:func:`eq10_consequences`              eq. (10) as printed against the derived eq. (10): static
                                       values, compliance peaks, high-frequency limit
:func:`rigid_band_limits`              where the flexible beam leaves the rigid platform: end
                                       compliance and edge transmissibility (10 %, 3 dB,
                                       6 dB) and their antiresonances
:func:`resonance_ratios`               peak relative displacement over peak absolute response
                                       at the first two flexural modes
:func:`quasi_static_ratios`            relative displacement over the absolute edge motion
:func:`cg_factors`                     relative displacement over the largest motion relative
                                       to the centre of mass
:func:`quasi_static_amplification`     whether the isolation resonance amplifies the
                                       quasi-static bending
=====================================  ========================================================
"""

from __future__ import annotations

import math

import numpy as np

from .. import rigid as _rigid
from .. import studies
from .rigid import eq10_printed, local_maxima

__all__ = [
    "markdown_table",
    "eq10_kwargs",
    "eq10_consequences",
    "rigid_band_limits",
    "resonance_ratios",
    "quasi_static_ratios",
    "cg_factors",
    "quasi_static_amplification",
]


def markdown_table(header, rows):
    r"""A MyST (GitHub-flavoured) Markdown table.

    Parameters
    ----------
    header : sequence of str
        Column titles.
    rows : sequence of sequences of str
        One sequence of cells per row, as many cells as ``header``. Newlines inside a cell
        become spaces.

    A literal ``|`` would end the cell (also inside ``$...$`` math), so it is refused: write
    :math:`|x|` as ``\lvert x\rvert``.

    Returns
    -------
    str
    """
    header = [str(h) for h in header]
    if not header:
        raise ValueError("header must have at least one column")
    lines = []
    for j, cells in enumerate([header, *rows]):
        cells = [str(c).replace("\n", " ").strip() for c in cells]
        if len(cells) != len(header):
            raise ValueError(f"row {j} has {len(cells)} cells, the header {len(header)}")
        for c in cells:
            if "|" in c:
                raise ValueError(f"cell {c!r} contains '|': write |x| as \\lvert x\\rvert")
        lines.append("| " + " | ".join(cells) + " |")
        if j == 0:
            lines.append("|" + " --- |" * len(header))
    return "\n".join(lines)


def eq10_kwargs(plat, tau=None):
    """Keyword arguments of eq. (10) (:func:`isoplat.end_force_compliance`) for ``plat``.

    ``f0``, ``R``, ``tau`` of its first isolator (``tau`` overridable), ``length`` and
    ``static_stiffness`` = :math:`K_L`.
    """
    K_L, R, tau0 = plat.isolator_parameters[0]
    f0 = plat.isolator.natural_frequency(plat.isolator_loads[0])
    return {"f0": f0, "R": R, "tau": tau0 if tau is None else float(tau),
            "length": plat.beam.length, "static_stiffness": K_L}


def eq10_consequences(plat, tau_light=1e-4, f_high=1e4, n_grid=6000):
    r"""What the printed eq. (10) gives against the derived one, at the end and the CG.

    Parameters
    ----------
    plat : Platform
        Symmetric platform, isolators at the ends (the paper's case), force at x = 0.
    tau_light : float
        Time constant (s) of a *lightly damped* version of the isolator (same f0 and R), on
        which the compliance peaks mark the resonances of each form.
    f_high : float
        Frequency (Hz) of the high-frequency limit.
    n_grid : int
        Log grid over [0.2 f0, 5 f0] on which the peaks are first located.

    Returns
    -------
    dict of (printed, derived) pairs
        ``"static_end"``, ``"static_cg"``: :math:`k\,u/F` at x = 0 and x = L/2 at f = 0;
        ``"high_frequency"``: :math:`|u(0)/F|` over the free rigid-body line at ``f_high``;
        ``"peaks"``: arrays of the frequencies (in units of f0) of the compliance peaks at
        x = 0 on the lightly damped isolator, each refined by
        :func:`isoplat.studies.resonance_peak`.
    """
    kw = eq10_kwargs(plat)
    L = plat.beam.length
    k = kw["static_stiffness"]
    x = [0.0, L / 2]
    zero = np.array([0.0])
    printed0 = k * eq10_printed(zero, x, **kw)[0].real
    derived0 = k * _rigid.end_force_compliance(zero, x, **kw)[0].real
    fh = np.array([float(f_high)])
    free = abs(_rigid.free_body_compliance(plat.beam, fh, [0.0])[0, 0])
    hf = (abs(eq10_printed(fh, [0.0], **kw)[0, 0]) / free,
          abs(_rigid.end_force_compliance(fh, [0.0], **kw)[0, 0]) / free)

    light = eq10_kwargs(plat, tau=tau_light)
    f0 = light["f0"]
    grid = np.geomspace(0.2 * f0, 5.0 * f0, int(n_grid))
    peaks = []
    for form in (eq10_printed, _rigid.end_force_compliance):
        def mag(f, form=form):
            return np.abs(form(np.asarray(f, dtype=float), [0.0], **light)[:, 0])

        found = [studies.resonance_peak(mag, fp / 1.002, fp * 1.002, n_grid=41)[0]
                 for fp in local_maxima(grid, mag(grid))]
        peaks.append(np.array(found) / f0)
    return {
        "static_end": (float(printed0[0]), float(derived0[0])),
        "static_cg": (float(printed0[1]), float(derived0[1])),
        "high_frequency": (float(hf[0]), float(hf[1])),
        "peaks": (peaks[0], peaks[1]),
    }


def _first_two(plat):
    f_1, f_2 = plat.natural_frequencies(2).real
    return float(f_1), float(f_2)


def rigid_band_limits(plat):
    r"""Where the flexible platform leaves the rigid one (same isolators), Hz.

    One set of criteria for both responses (:func:`isoplat.studies.rigid_band_limit`, searched
    up to the first flexural frequency): a 10 % complex deviation, and a 3 dB and a 6 dB level
    difference, :math:`|20\log_{10}|	ext{flexible}/	ext{rigid}||`. Below the first mode both
    ratios are real and fall below 1, so the curves part downwards, towards an antiresonance
    that comes *before* the first peak.

    Returns
    -------
    dict
        ``"compliance_10"``, ``"compliance_3dB"``, ``"compliance_6dB"`` for the end compliance
        :math:`u(0)/F`; ``"edge_10"``, ``"edge_3dB"``, ``"edge_6dB"`` for the edge
        transmissibility :math:`u(0)/u_0`; ``"compliance_antiresonance"`` and
        ``"edge_antiresonance"``: the minima of :math:`|u(0)/F|` and :math:`|u(0)/u_0|`
        between 0.25 and 0.95 of the first flexural frequency.
    """
    rig = plat.rigid()
    f_1, _ = _first_two(plat)
    responses = {
        "compliance": (lambda f: plat.compliance(f, [0.0])[:, 0],
                       lambda f: rig.compliance(f, [0.0])[:, 0]),
        "edge": (lambda f: plat.transmissibility(f, [0.0])[:, 0],
                 lambda f: rig.transmissibility(f, [0.0])[:, 0]),
    }
    out = {}
    for name, (flex, rigid) in responses.items():
        out[f"{name}_10"] = studies.rigid_band_limit(flex, rigid, f_1, 0.1)
        for db in (3, 6):
            out[f"{name}_{db}dB"] = studies.rigid_band_limit(flex, rigid, f_1, decibels=db)
        out[f"{name}_antiresonance"] = studies.resonance_peak(
            lambda f, flex=flex: 1.0 / np.abs(flex(f)), 0.25 * f_1, 0.95 * f_1)[0]
    return out


def resonance_ratios(plat, half_widths=(4.0, 8.0), n_grid=40):
    r"""Peak maximum relative displacement over peak absolute response at flexural modes 1, 2.

    Each peak is resolved separately (:func:`isoplat.studies.resonance_peak`) in the band
    :math:`f_n \pm` ``half_widths[n-1]`` Hz around the damped natural frequency.

    Returns
    -------
    dict
        ``"floor_edge"``, ``"floor_centre"``: :math:`\Delta u/u_0` at mode 1 over the peak
        :math:`|u(0)/u_0|` and :math:`|u(L/2)/u_0|`; ``"force_mode1"``, ``"force_mode2"``:
        the flexural :math:`\Delta u/F` over the peak end compliance :math:`|u(0)/F|`, force
        at x = 0.
    """
    L = plat.beam.length
    f_1, f_2 = _first_two(plat)
    b1 = (f_1 - half_widths[0], f_1 + half_widths[0])
    b2 = (f_2 - half_widths[1], f_2 + half_widths[1])

    def peak(fun, band):
        return studies.resonance_peak(fun, *band, n_grid=n_grid)[1]

    def du_floor(f):
        return plat.floor_response(f).relative_displacement()

    def du_force(f):
        return plat.force_response(f, 0.0).relative_displacement()

    def t_at(x):
        return lambda f: np.abs(plat.transmissibility(f, [x])[:, 0])

    def c_end(f):
        return np.abs(plat.compliance(f, [0.0])[:, 0])

    du1 = peak(du_floor, b1)
    return {
        "floor_edge": du1 / peak(t_at(0.0), b1),
        "floor_centre": du1 / peak(t_at(L / 2), b1),
        "force_mode1": peak(du_force, b1) / peak(c_end, b1),
        "force_mode2": peak(du_force, b2) / peak(c_end, b2),
    }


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


def cg_factors(plat, f, n=2001):
    r"""Maximum relative displacement over the largest motion relative to the centre of mass.

    The motion relative to the CG is the flexural displacement ``flexural_displacement(x)``
    (the mass-weighted rigid-body part removed), its largest magnitude taken on ``n`` points.
    By definition the ratio is at most 2. Returns ``{"floor": (f.size,), "force": (f.size,)}``.
    """
    f = np.atleast_1d(np.asarray(f, dtype=float))
    x = np.linspace(0.0, plat.beam.length, int(n))
    out = {}
    for kind in ("floor", "force"):
        r = plat.floor_response(f) if kind == "floor" else plat.force_response(f, 0.0)
        out[kind] = r.relative_displacement() / np.max(np.abs(r.flexural_displacement(x)), axis=1)
    return out



def quasi_static_amplification(plat, f_lo=0.1, f_hi=None, n=600):
    r"""Does the isolator resonance amplify the quasi-static bending? (paper, section B)

    Scans the maximum relative displacement :math:`\Delta u` from ``f_lo`` to ``f_hi``
    (default: 0.15 of the first flexural frequency, inside the rigid-body band) and compares
    the value in the isolation-resonance range with the quasi-static plateau at ``f_hi``.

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
        out[f"{kind}_maxima"] = local_maxima(f, du)
        out[f"{kind}_at_f0"] = float(du[i0] / du[-1])
        if kind == "force":
            if out["force_maxima"].size:
                j = int(np.argmax(np.where(np.isin(f, out["force_maxima"]), du, -np.inf)))
                out["force_hump"] = (float(f[j]), float(du[j] / du[-1]))
            else:
                out["force_hump"] = (math.nan, math.nan)
    return out
