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
:func:`resonance_ratios`               peak relative displacement over peak absolute response
                                       at the first two flexural modes
=====================================  ========================================================
"""

from __future__ import annotations

import numpy as np

from .. import rigid as _rigid
from .. import studies
from .rigid import eq10_printed, local_maxima

__all__ = [
    "markdown_table",
    "eq10_kwargs",
    "eq10_consequences",
    "resonance_ratios",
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
