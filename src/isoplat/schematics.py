r"""The paper's schematic figures, drawn in code with matplotlib patches.

Each ``fig*`` function returns a new :class:`matplotlib.figure.Figure` (Agg canvas, not
registered with pyplot); show it with :func:`isoplat.plotting.show` or write it with
:func:`isoplat.plotting.save_png`. The drawings use the book's conventions: ``x`` along
the beam from the left end, displacement ``u`` and forces positive upward, rotations and
moments positive counter-clockwise, time dependence :math:`e^{i\omega t}`.

=============================  =====================================================
function                        paper figure
=============================  =====================================================
:func:`fig1_model`              Fig. 1, beam on two isolators, floor / force input
:func:`fig2_isolator`           Fig. 2, two-chamber pneumatic isolator and its model
:func:`fig4_rigid_motion`       Fig. 4, rigid-body motion of the beam
:func:`fig5_force_reduction`    Fig. 5, edge force reduced to the centre of gravity
:func:`fig7_sign_convention`    Fig. 7, coordinates and sign convention of ``M``, ``Q``
:func:`fig11_relative_motion`   Fig. 11, relative displacement and misalignment
:func:`fig20_dampers`           Fig. 20, platform with tuned mass dampers
=============================  =====================================================

Matplotlib is imported only when a figure is drawn.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from . import plotting

if TYPE_CHECKING:  # pragma: no cover - typing only
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

__all__ = [
    "fig1_model",
    "fig2_isolator",
    "fig4_rigid_motion",
    "fig5_force_reduction",
    "fig7_sign_convention",
    "fig11_relative_motion",
    "fig20_dampers",
    "ALL_FIGURES",
]

# ----------------------------------------------------------------------------------------
# Colours and line weights of the drawings
# ----------------------------------------------------------------------------------------
INK = "0.1"  # structure outlines
BEAM_FILL = "#dfe5ee"  # the platform
MASS_FILL = "#c8d7ec"  # damper masses, payload
HOUSING_FILL = "#e9e9e9"  # isolator housing walls
AIR_FILL = "#f4f8fc"  # air inside the chambers
DIAPHRAGM = "#444444"
EXCITE = "#D55E00"  # excitations: floor motion u0, force F
KINEM = "#0072B2"  # responses / coordinates: u, theta, slopes
DIM = "0.35"  # dimension lines
LW = 1.3  # main outline width
LW_THIN = 0.9
FS = 11.0  # label font size
FS_SMALL = 9.5


# ----------------------------------------------------------------------------------------
# Drawing primitives (all in data coordinates of an equal-aspect, axis-free axes)
# ----------------------------------------------------------------------------------------
def _canvas(
    width: float,
    height: float,
    panels: int = 1,
    *,
    xlim: Sequence[float],
    ylim: Sequence[float],
) -> tuple[Figure, list[Axes]]:
    """Figure with ``panels`` side-by-side drawing axes sharing the same data window."""
    fig, axes = plotting.new_figure(1, panels, width=width, height=height, squeeze=False)
    fig.get_layout_engine().set(w_pad=0.02, h_pad=0.02, wspace=0.03, hspace=0.0)
    out = []
    for ax in axes.ravel():
        ax.set_xlim(*xlim)
        ax.set_ylim(*ylim)
        ax.set_aspect("equal", adjustable="box")
        ax.set_axis_off()
        out.append(ax)
    return fig, out


def _line(ax: Axes, xs: Sequence[float], ys: Sequence[float], **kw: Any) -> None:
    kw.setdefault("color", INK)
    kw.setdefault("lw", LW)
    kw.setdefault("solid_capstyle", "round")
    kw.setdefault("solid_joinstyle", "round")
    ax.plot(xs, ys, **kw)


def _text(ax: Axes, x: float, y: float, s: str, **kw: Any) -> None:
    kw.setdefault("fontsize", FS)
    kw.setdefault("ha", "center")
    kw.setdefault("va", "center")
    kw.setdefault("color", INK)
    ax.text(x, y, s, **kw)


def _arrow(
    ax: Axes,
    tail: Sequence[float],
    head: Sequence[float],
    *,
    color: str = INK,
    lw: float = 1.4,
    style: str = "-|>",
    scale: float = 12.0,
    zorder: float = 6,
    **kw: Any,
) -> None:
    from matplotlib.patches import FancyArrowPatch

    ax.add_patch(
        FancyArrowPatch(
            tuple(tail),
            tuple(head),
            arrowstyle=style,
            mutation_scale=scale,
            color=color,
            lw=lw,
            shrinkA=0,
            shrinkB=0,
            zorder=zorder,
            joinstyle="miter",
            capstyle="butt",
            **kw,
        )
    )


def _dimension(
    ax: Axes,
    x0: float,
    x1: float,
    y: float,
    label: str,
    *,
    tick: float = 0.08,
    text_dy: float = 0.13,
    ticks_down: bool = True,
) -> None:
    """Horizontal dimension line with arrowheads and end ticks."""
    _arrow(ax, (x0, y), (x1, y), style="<|-|>", color=DIM, lw=0.8, scale=9)
    sgn = -1.0 if ticks_down else 1.0
    for x in (x0, x1):
        _line(ax, [x, x], [y - tick, y + tick * 0.5 * (1 - sgn) + tick * 0.0], color=DIM, lw=0.8)
        _line(ax, [x, x], [y, y + sgn * 2.2 * tick], color=DIM, lw=0.6, ls=(0, (2, 2)))
    _text(ax, 0.5 * (x0 + x1), y + text_dy, label, color=INK)


def _spring(
    ax: Axes,
    x: float,
    y0: float,
    y1: float,
    *,
    width: float = 0.22,
    coils: int = 6,
    lead: float | None = None,
    lw: float = LW,
    color: str = INK,
) -> None:
    """Vertical zigzag spring from (x, y0) to (x, y1)."""
    length = y1 - y0
    lead = 0.18 * abs(length) if lead is None else lead
    sgn = 1.0 if length >= 0 else -1.0
    ya, yb = y0 + sgn * lead, y1 - sgn * lead
    n = 2 * coils
    ys = np.linspace(ya, yb, n + 1)
    xs = np.full(n + 1, x, dtype=float)
    xs[1:-1:2] = x + width / 2
    xs[2:-1:2] = x - width / 2
    X = np.concatenate([[x], xs, [x]])
    Y = np.concatenate([[y0], ys, [y1]])
    _line(ax, X, Y, lw=lw, color=color)


def _dashpot(
    ax: Axes,
    x: float,
    y0: float,
    y1: float,
    *,
    width: float = 0.22,
    lw: float = LW,
    color: str = INK,
) -> None:
    """Vertical dashpot (viscous damper) from (x, y0) (cylinder end) to (x, y1) (rod end)."""
    from matplotlib.patches import Rectangle

    length = y1 - y0
    sgn = 1.0 if length >= 0 else -1.0
    L = abs(length)
    c0 = y0 + sgn * 0.22 * L  # cylinder bottom
    c1 = y0 + sgn * 0.70 * L  # cylinder open end
    p = y0 + sgn * 0.50 * L  # piston plate
    w = width
    # oil inside the cylinder
    ax.add_patch(
        Rectangle(
            (x - w / 2, min(c0, p)),
            w,
            abs(p - c0),
            facecolor="#e3e8ef",
            edgecolor="none",
            zorder=1,
        )
    )
    _line(ax, [x, x], [y0, c0], lw=lw, color=color)
    _line(ax, [x - w / 2, x - w / 2, x + w / 2, x + w / 2], [c1, c0, c0, c1], lw=lw, color=color)
    _line(ax, [x - 0.36 * w, x + 0.36 * w], [p, p], lw=lw * 1.6, color=color, solid_capstyle="butt")
    _line(ax, [x, x], [p, y1], lw=lw, color=color)


def _ground(
    ax: Axes,
    x0: float,
    x1: float,
    y: float,
    *,
    depth: float = 0.12,
    spacing: float = 0.12,
    lw: float = LW,
) -> None:
    """Ground line at height y with short hatch strokes below it."""
    _line(ax, [x0, x1], [y, y], lw=lw, solid_capstyle="butt")
    xs = np.arange(x0 + spacing * 0.5, x1 + 1e-9, spacing)
    for xh in xs:
        _line(ax, [xh, xh - depth], [y, y - depth], lw=0.7, solid_capstyle="butt")


def _beam(
    ax: Axes,
    x0: float,
    x1: float,
    y: float,
    h: float,
    *,
    fill: str = BEAM_FILL,
    lw: float = LW,
    zorder: float = 3,
) -> None:
    """Beam as a filled rectangle, bottom face at y, height h."""
    from matplotlib.patches import Rectangle

    ax.add_patch(
        Rectangle((x0, y), x1 - x0, h, facecolor=fill, edgecolor=INK, lw=lw, zorder=zorder)
    )


def _box(
    ax: Axes,
    cx: float,
    cy: float,
    w: float,
    h: float,
    *,
    fill: str = MASS_FILL,
    label: str | None = None,
    fs: float = FS,
    zorder: float = 4,
) -> None:
    from matplotlib.patches import Rectangle

    ax.add_patch(
        Rectangle(
            (cx - w / 2, cy - h / 2), w, h, facecolor=fill, edgecolor=INK, lw=LW, zorder=zorder
        )
    )
    if label:
        _text(ax, cx, cy, label, fontsize=fs, zorder=zorder + 1)


def _plate(ax: Axes, x: float, y: float, w: float, *, lw: float = LW * 1.8) -> None:
    _line(ax, [x - w / 2, x + w / 2], [y, y], lw=lw, solid_capstyle="butt")


def _cg(ax: Axes, x: float, y: float, r: float = 0.075, zorder: float = 7) -> None:
    """Centre-of-gravity symbol: a circle with two opposite black quadrants."""
    from matplotlib.patches import Circle, Wedge

    ax.add_patch(Circle((x, y), r, facecolor="white", edgecolor=INK, lw=1.0, zorder=zorder))
    for a in (0.0, 180.0):
        ax.add_patch(
            Wedge((x, y), r, a, a + 90.0, facecolor=INK, edgecolor="none", zorder=zorder + 0.1)
        )


def _arc_arrow(
    ax: Axes,
    cx: float,
    cy: float,
    r: float,
    deg0: float,
    deg1: float,
    *,
    color: str = INK,
    lw: float = 1.4,
    scale: float = 11.0,
    style: str = "-|>",
) -> None:
    """Circular-arc arrow from angle deg0 to deg1 (degrees, head at deg1)."""
    from matplotlib.patches import FancyArrowPatch
    from matplotlib.path import Path

    t = np.radians(np.linspace(deg0, deg1, 60))
    verts = np.column_stack([cx + r * np.cos(t), cy + r * np.sin(t)])
    codes = [Path.MOVETO] + [Path.LINETO] * (len(verts) - 1)
    ax.add_patch(
        FancyArrowPatch(
            path=Path(verts, codes),
            arrowstyle=style,
            mutation_scale=scale,
            color=color,
            lw=lw,
            zorder=6,
            joinstyle="miter",
            capstyle="butt",
        )
    )


def _isolator(
    ax: Axes,
    x: float,
    y_floor: float,
    y_beam: float,
    label: str | None,
    *,
    label_side: str = "right",
) -> None:
    """An isolator drawn as a complex-stiffness spring K(omega) between floor and beam."""
    _plate(ax, x, y_floor + 0.06, 0.34, lw=LW)
    _line(ax, [x, x], [y_floor, y_floor + 0.06])
    _spring(ax, x, y_floor + 0.06, y_beam, width=0.24, coils=5, lead=0.1)
    if label:
        dx = 0.2 if label_side == "right" else -0.2
        ha = "left" if label_side == "right" else "right"
        _text(ax, x + dx, 0.5 * (y_floor + y_beam) + 0.02, label, ha=ha)


def _floor_arrows(ax: Axes, xs: Sequence[float], y: float, label: str = r"$u_0$") -> None:
    """Double-headed arrows below the floor: harmonic floor motion u0."""
    for i, x in enumerate(xs):
        _arrow(ax, (x, y - 0.62), (x, y - 0.18), color=EXCITE, style="<|-|>", lw=1.5, scale=11)
        if i == 0:
            _text(ax, x + 0.14, y - 0.40, label, color=EXCITE, ha="left")


def _tmd(
    ax: Axes,
    x: float,
    y_beam_top: float,
    *,
    height: float = 0.66,
    label: bool = True,
    label_side: str = "right",
) -> float:
    """Tuned mass damper on top of the beam at x: spring k_a parallel to a dashpot, mass m_a.

    Returns the top of the mass block."""
    base = y_beam_top
    top = base + height
    dx = 0.13
    pw = 0.46
    _plate(ax, x, base + 0.05, pw, lw=LW)
    _line(ax, [x, x], [base, base + 0.05])
    _plate(ax, x, top, pw, lw=LW)
    _spring(ax, x - dx, base + 0.05, top, width=0.15, coils=4, lead=0.07, lw=1.1)
    _dashpot(ax, x + dx, base + 0.05, top, width=0.13, lw=1.1)
    mh = 0.34
    _box(ax, x, top + mh / 2, 0.56, mh, label=r"$m_a$" if label else None, fs=FS_SMALL)
    if label:
        dxl = 0.30 if label_side == "right" else -0.30
        ha = "left" if label_side == "right" else "right"
        _text(
            ax,
            x + dxl,
            base + 0.05 + 0.5 * (top - base - 0.05),
            r"$k_a,\,\eta_a$",
            ha=ha,
            fontsize=FS_SMALL,
        )
    return top + mh


def _panel_tag(ax: Axes, label: str) -> None:
    ax.text(
        0.0,
        1.0,
        label,
        transform=ax.transAxes,
        ha="left",
        va="top",
        fontsize=FS,
        fontweight="bold",
        color=INK,
    )


# ----------------------------------------------------------------------------------------
# Fig. 1 - model of a pneumatically isolated platform
# ----------------------------------------------------------------------------------------
def _platform_on_isolators(ax: Axes, *, excitation: str, dampers: bool) -> None:
    L = 4.0
    yf = 0.0  # floor level
    yb = 0.95  # beam bottom
    h = 0.30  # beam height
    top = yb + h
    xs = (0.0, L)
    force_below = excitation == "force" and dampers
    _ground(ax, -0.45, L + 0.45, yf)
    sides = ("left" if force_below else "right", "left")
    for x, side in zip(xs, sides, strict=True):
        _isolator(ax, x, yf, yb, r"$K(\omega)$", label_side=side)
    _beam(ax, 0.0, L, yb, h)
    _text(ax, L / 2, yb + h / 2, r"$m,\ EI,\ \rho A$", fontsize=FS_SMALL)
    if dampers:
        for x, side in zip(xs, ("right", "left"), strict=True):
            _tmd(ax, x, top, label=True, label_side=side)
    if excitation == "floor":
        _floor_arrows(ax, xs, yf)
        # the length, once per figure (panel (a)); panel (b) shows the same beam
        dim_y = top + (1.28 if dampers else 0.45)
        _dimension(ax, 0.0, L, dim_y, r"$L$", text_dy=0.15)
    elif excitation == "force":
        if force_below:
            # the damper occupies the top of the end: F acts at x = 0, drawn from below
            # just beside the isolator
            x_f = 0.34
            _arrow(ax, (x_f, yb - 0.62), (x_f, yb), color=EXCITE, lw=1.8, scale=14)
            _text(ax, x_f + 0.12, yb - 0.40, r"$F$", color=EXCITE, ha="left")
        else:
            _arrow(ax, (0.0, top), (0.0, top + 0.62), color=EXCITE, lw=1.8, scale=14)
            _text(ax, 0.13, top + 0.45, r"$F$", color=EXCITE, ha="left")
        _text(ax, L / 2, yf - 0.40, "fixed floor", fontsize=FS_SMALL, color=DIM)
    else:  # pragma: no cover - internal use only
        raise ValueError(excitation)
    # x axis marker at the left end, on the beam axis
    y_axis = yb + h / 2
    x_start = 0.0
    _arrow(ax, (x_start, y_axis), (x_start + 0.55, y_axis), color=KINEM, lw=1.1, scale=9, zorder=8)
    _text(ax, x_start + 0.62, y_axis, r"$x$", color=KINEM, ha="left", fontsize=FS_SMALL, zorder=8)


def fig1_model() -> Figure:
    """Fig. 1: the beam on two pneumatic isolators.

    (a) kinematic excitation: the floor moves with amplitude :math:`u_0` under both
    isolators; (b) force excitation: a force :math:`F` at the left end :math:`x = 0`.

    Returns
    -------
    matplotlib.figure.Figure
        The two-panel schematic.
    """
    fig, (a, b) = _canvas(7.0, 2.3, 2, xlim=(-0.75, 4.75), ylim=(-0.85, 2.05))
    _platform_on_isolators(a, excitation="floor", dampers=False)
    _platform_on_isolators(b, excitation="force", dampers=False)
    _panel_tag(a, "(a)")
    _panel_tag(b, "(b)")
    return fig


# ----------------------------------------------------------------------------------------
# Fig. 2 - two-chamber pneumatic isolator and its mechanical model
# ----------------------------------------------------------------------------------------
def _isolator_section(ax: Axes) -> None:
    from matplotlib.patches import PathPatch, Rectangle
    from matplotlib.path import Path

    W = 2.5  # outer width of the housing
    t = 0.10  # wall thickness
    x0, x1 = -W / 2, W / 2
    yb = 0.0  # bottom of the housing
    yp = 1.45  # partition between V2 (below) and V1 (above)
    yt = 3.05  # top rim of the housing
    _ground(ax, x0 - 0.3, x1 + 0.3, yb, spacing=0.13)
    # air inside
    ax.add_patch(
        Rectangle(
            (x0 + t, yb + t),
            W - 2 * t,
            2.45 - yb - t,
            facecolor=AIR_FILL,
            edgecolor="none",
            zorder=0.5,
        )
    )
    # housing: walls and bottom
    for xw in (x0, x1 - t):
        ax.add_patch(
            Rectangle((xw, yb), t, yt - yb, facecolor=HOUSING_FILL, edgecolor=INK, lw=LW, zorder=2)
        )
    ax.add_patch(Rectangle((x0, yb), W, t, facecolor=HOUSING_FILL, edgecolor=INK, lw=LW, zorder=2))
    # partition with the orifice
    xo = 0.55  # orifice position
    gap = 0.10
    for xa, xb in ((x0 + t, xo - gap / 2), (xo + gap / 2, x1 - t)):
        ax.add_patch(
            Rectangle(
                (xa, yp - t / 2), xb - xa, t, facecolor=HOUSING_FILL, edgecolor=INK, lw=LW, zorder=2
            )
        )
    _arrow(ax, (xo, yp - 0.45), (xo, yp + 0.45), color=KINEM, style="<|-|>", lw=1.0, scale=8)
    # chamber labels (two lines each, clear of the walls and of the flow arrow)
    xc = -0.38
    _text(ax, xc, yp + 0.72, r"$V_1$", fontsize=FS + 1)
    _text(ax, xc, yp + 0.36, "compliance\nchamber", fontsize=FS_SMALL - 1.5, linespacing=1.0)
    _text(ax, xc, 0.98, r"$V_2$", fontsize=FS + 1)
    _text(ax, xc, 0.62, "damping\nchamber", fontsize=FS_SMALL - 1.5, linespacing=1.0)
    # piston: a cup whose lower part hangs in the upper chamber
    pw = 1.56
    px0, px1 = -pw / 2, pw / 2
    pb = 2.45  # piston bottom
    ptop = 3.35
    ax.add_patch(
        Rectangle((px0, pb), pw, ptop - pb, facecolor="#d0d0d0", edgecolor=INK, lw=LW, zorder=4)
    )

    # rolling diaphragm: down the housing wall, a U-turn, up the piston side
    def fold(xw: float, xp: float) -> None:
        xm = 0.5 * (xw + xp)
        r = 0.5 * abs(xw - xp) - 0.03
        ylow = pb - 0.22  # lowest point of the fold
        th = np.linspace(np.pi, 2.0 * np.pi, 40)
        sgn = 1.0 if xp > xw else -1.0
        xs = xm - sgn * r * np.cos(th)
        ys = ylow + r + r * np.sin(th)
        xwi = xm - sgn * r
        xpi = xm + sgn * r
        verts = np.vstack(
            [
                [xwi, yt],
                [xwi, ylow + r],
                np.column_stack([xs, ys])[1:-1],
                [xpi, ylow + r],
                [xpi, pb + 0.45],
            ]
        )
        ax.add_patch(
            PathPatch(
                Path(verts),
                facecolor="none",
                edgecolor=DIAPHRAGM,
                lw=2.2,
                zorder=5,
                capstyle="round",
                joinstyle="round",
            )
        )

    fold(x0 + t, px0)
    fold(x1 - t, px1)
    # clamp ring of the diaphragm on the housing rim
    for xw in (x0 - 0.02, x1 - t - 0.02):
        ax.add_patch(Rectangle((xw, yt), t + 0.04, 0.08, facecolor=INK, edgecolor=INK, zorder=6))
    # payload resting on the piston
    _box(ax, 0.0, ptop + 0.18, 1.9, 0.36, fill=MASS_FILL, label="payload", fs=FS_SMALL)
    # labels with leader lines
    lx = x1 + 0.32
    _text(ax, lx, 3.30, "piston", ha="left", fontsize=FS_SMALL)
    _line(ax, [lx - 0.04, px1 - 0.06], [3.30, 3.0], lw=0.7)
    _text(ax, lx, 2.45, "rolling\ndiaphragm", ha="left", fontsize=FS_SMALL)
    xf = 0.5 * (x1 - t + px1)  # middle of the right-hand fold
    _line(ax, [lx - 0.04, xf + 0.06], [2.45, 2.27], lw=0.7)
    _text(ax, lx, 1.45, "orifice,\nresistance $R_o$", ha="left", fontsize=FS_SMALL,
          linespacing=1.0)
    _line(ax, [lx - 0.04, xo + gap / 2 + 0.04], [1.45, yp], lw=0.7)
    _text(ax, lx, 0.55, "housing", ha="left", fontsize=FS_SMALL)
    _line(ax, [lx - 0.04, x1 - 0.03], [0.55, 0.55], lw=0.7)
    # load and displacement, both positive in the sense that compresses the air: P1 = K u1
    yl = ptop + 0.36
    _arrow(ax, (-0.4, yl + 0.62), (-0.4, yl), color=EXCITE, lw=1.6)
    _text(ax, -0.52, yl + 0.36, r"$P_1$", color=EXCITE, ha="right")
    _arrow(ax, (0.45, yl + 0.62), (0.45, yl + 0.04), color=KINEM, lw=1.3)
    _text(ax, 0.57, yl + 0.36, r"$u_1$", color=KINEM, ha="left")


def _isolator_model(ax: Axes) -> None:
    yb = 0.0
    ytop = 3.05
    ymid = 1.45
    xl, xr = -0.55, 1.0  # series branch, diaphragm branch
    _ground(ax, -1.35, 1.35, yb, spacing=0.13)
    # top plate (the load point)
    _plate(ax, 0.22, ytop, 2.2)
    # diaphragm stiffness Kd in parallel with everything
    _spring(ax, xr, yb, ytop, width=0.26, coils=7, lead=0.35)
    _text(ax, xr + 0.24, 1.50, r"$K_d$", ha="left")
    # upper chamber K1 (series) from the top plate down to the intermediate bar
    _spring(ax, xl, ymid, ytop, width=0.26, coils=4, lead=0.18)
    _text(ax, xl - 0.24, 0.5 * (ymid + ytop), r"$K_1$", ha="right")
    # intermediate bar
    _plate(ax, xl, ymid, 0.95, lw=LW * 1.6)
    # lower chamber K2 parallel with orifice C12
    _spring(ax, xl - 0.24, yb, ymid, width=0.2, coils=4, lead=0.16)
    _dashpot(ax, xl + 0.24, yb, ymid, width=0.2)
    _text(ax, xl - 0.44, 0.62, r"$K_2$", ha="right")
    # the orifice's equivalent dashpot
    _text(ax, xl + 0.40, 0.80, r"$C_{12}$", ha="left")
    _text(ax, xl + 0.40, 0.50, r"$= R_o A^2$", ha="left", fontsize=FS_SMALL - 0.5)
    # force and displacement at the top, both positive downward (compressing): P1 = K u1
    _arrow(ax, (-0.35, ytop + 0.70), (-0.35, ytop + 0.06), color=EXCITE, lw=1.6)
    _text(ax, -0.47, ytop + 0.46, r"$P_1$", color=EXCITE, ha="right")
    _arrow(ax, (0.55, ytop + 0.70), (0.55, ytop + 0.08), color=KINEM, lw=1.3)
    _text(ax, 0.67, ytop + 0.46, r"$u_1$", color=KINEM, ha="left")
    _text(
        ax,
        0.1,
        -0.42,
        r"$K(\omega)=\left[K_1^{-1}+(K_2+i\omega C_{12})^{-1}\right]^{-1}+K_d$",
        fontsize=FS_SMALL,
    )


def fig2_isolator() -> Figure:
    r"""Fig. 2: the two-chamber pneumatic isolator.

    (a) Section of the isolator: the piston carrying the payload is sealed by a rolling
    diaphragm; the upper (compliance) chamber :math:`V_1` and the lower (damping) chamber
    :math:`V_2` are joined by a laminar-flow orifice of resistance :math:`R_o`. (b) Its
    mechanical model (paper eq. 2): the upper-chamber stiffness :math:`K_1` in series with the
    lower-chamber stiffness :math:`K_2` in parallel with the orifice's equivalent dashpot
    :math:`C_{12} = R_o A^2`, and the diaphragm stiffness :math:`K_d` in parallel with both.
    The load :math:`P_1` and the displacement :math:`u_1` are drawn in the same direction:
    both are positive in the sense that compresses the air, so that :math:`P_1 = K(\omega)u_1`.

    Returns
    -------
    matplotlib.figure.Figure
        The two-panel schematic.
    """
    from matplotlib.gridspec import GridSpec

    fig, _ = plotting.new_figure(1, 1, width=7.0, height=3.5)
    fig.clear()
    gs = GridSpec(1, 2, figure=fig, width_ratios=[1.15, 1.0])
    a = fig.add_subplot(gs[0, 0])
    b = fig.add_subplot(gs[0, 1])
    for ax, xl in ((a, (-1.65, 2.6)), (b, (-1.9, 2.0))):
        ax.set_xlim(*xl)
        ax.set_ylim(-0.65, 4.6)
        ax.set_aspect("equal", adjustable="box")
        ax.set_axis_off()
    _isolator_section(a)
    _isolator_model(b)
    _panel_tag(a, "(a)")
    _panel_tag(b, "(b)")
    return fig


# ----------------------------------------------------------------------------------------
# Fig. 4 - rigid-body motion
# ----------------------------------------------------------------------------------------
def fig4_rigid_motion() -> Figure:
    r"""Fig. 4: motion of the beam as a rigid body.

    The centre of gravity rises by :math:`u_c` and the beam turns by :math:`\theta` about
    it, so that :math:`u(x) = u_c + (x - L/2)\,\theta` (paper eq. 6).

    Returns
    -------
    matplotlib.figure.Figure
        The schematic.
    """
    from matplotlib.patches import Polygon

    fig, (ax,) = _canvas(6.4, 2.5, 1, xlim=(-0.3, 6.0), ylim=(-0.55, 1.92))
    L = 4.4
    y0 = 0.42  # undeformed axis
    h = 0.16
    uc = 0.55
    th = np.radians(8.0)
    xc = L / 2
    from matplotlib.patches import Rectangle

    # reference (initial) position, dashed outline
    ax.add_patch(
        Rectangle(
            (0.0, y0 - h / 2),
            L,
            h,
            facecolor="none",
            edgecolor=DIM,
            lw=1.0,
            ls=(0, (4, 3)),
            zorder=2,
        )
    )
    # displaced rigid beam: translated by u_c, turned by theta about the CG
    c, s_ = np.cos(th), np.sin(th)
    corners = np.array([[-L / 2, -h / 2], [L / 2, -h / 2], [L / 2, h / 2], [-L / 2, h / 2]])
    rot = corners @ np.array([[c, s_], [-s_, c]]) + [xc, y0 + uc]
    ax.add_patch(Polygon(rot, closed=True, facecolor=BEAM_FILL, edgecolor=INK, lw=LW, zorder=3))
    # horizontal through the displaced CG, and the turned axis extended past the end
    r_th = 2.62
    _line(ax, [xc, xc + r_th + 0.25], [y0 + uc, y0 + uc], color=DIM, lw=0.8, ls=(0, (4, 3)))
    r_end = np.array([L / 2 + 0.02, r_th + 0.25])
    _line(ax, xc + r_end * c, y0 + uc + r_end * s_, color=DIM, lw=0.8, ls=(0, (4, 3)))
    _cg(ax, xc, y0, r=0.07)
    _cg(ax, xc, y0 + uc, r=0.07)
    _text(ax, xc + 0.16, y0 - 0.2, "CG", fontsize=FS_SMALL, color=DIM, ha="left")
    # u_c
    _arrow(ax, (xc - 0.3, y0), (xc - 0.3, y0 + uc - 0.03), color=KINEM, lw=1.4, scale=10)
    _text(ax, xc - 0.42, y0 + uc * 0.5, r"$u_c$", color=KINEM, ha="right")
    # theta
    _arc_arrow(ax, xc, y0 + uc, r_th, 0.0, np.degrees(th), color=KINEM, lw=1.3, scale=9)
    _text(ax, xc + r_th + 0.1, y0 + uc + 0.17, r"$\theta$", color=KINEM, ha="left")
    # a point x and its displacement u(x)
    xp = 4.0
    up = uc + (xp - xc) * np.tan(th)
    _line(ax, [xp, xp], [y0 - 0.30, y0 + up + 0.25], color=DIM, lw=0.7, ls=(0, (2, 2)))
    _arrow(ax, (xp + 0.13, y0), (xp + 0.13, y0 + up - 0.02), color=KINEM, lw=1.4, scale=10)
    _text(ax, xp + 0.25, y0 + up * 0.5, r"$u(x)$", color=KINEM, ha="left")
    # x measured from the left end
    ya = -0.3
    _arrow(ax, (0.0, ya), (xp, ya), color=DIM, lw=0.8, scale=9)
    _line(ax, [0.0, 0.0], [ya - 0.06, y0 - h / 2], color=DIM, lw=0.7, ls=(0, (2, 2)))
    _text(ax, xp + 0.1, ya, r"$x$", fontsize=FS_SMALL, ha="left")
    _text(ax, 0.0, ya - 0.17, r"$0$", fontsize=FS_SMALL)
    _line(ax, [xc, xc], [ya - 0.05, ya + 0.05], color=DIM, lw=0.8)
    _text(ax, xc, ya - 0.17, r"$L/2$", fontsize=FS_SMALL, color=DIM)
    # the relation
    _text(
        ax,
        6.0,
        1.75,
        r"$u(x) = u_c + \left(x - \dfrac{L}{2}\right)\theta$",
        ha="right",
        fontsize=FS + 0.5,
    )
    return fig


# ----------------------------------------------------------------------------------------
# Fig. 5 - reduction of the edge force to the centre of gravity
# ----------------------------------------------------------------------------------------
def fig5_force_reduction() -> Figure:
    r"""Fig. 5: an edge force is a force through the CG plus a moment.

    The force :math:`F` at :math:`x = 0` equals the same force at the centre of gravity
    plus the moment :math:`M_c = -FL/2` (counter-clockwise positive, so the moment turns
    clockwise for :math:`F > 0`).

    Returns
    -------
    matplotlib.figure.Figure
        The schematic.
    """
    fig, (ax,) = _canvas(7.0, 1.75, 1, xlim=(-0.35, 10.1), ylim=(-1.0, 1.45))
    L = 4.2
    h = 0.24
    y = 0.0
    gap = 1.25
    xs2 = L + gap
    for x0 in (0.0, xs2):
        _beam(ax, x0, x0 + L, y - h / 2, h)
        _cg(ax, x0 + L / 2, y, r=0.08)
    # left: F at the edge
    _arrow(ax, (0.0, y + h / 2), (0.0, y + h / 2 + 1.0), color=EXCITE, lw=1.8, scale=14)
    _text(ax, 0.14, y + h / 2 + 0.78, r"$F$", color=EXCITE, ha="left")
    _dimension(ax, 0.0, L / 2, y - 0.42, r"$L/2$", text_dy=-0.24, ticks_down=False)
    _text(ax, L / 2 + 0.14, y + 0.26, "CG", fontsize=FS_SMALL, color=DIM, ha="left")
    # equivalence sign
    _text(ax, L + gap / 2, y, r"$=$", fontsize=20)
    # right: F at the CG plus the (clockwise) moment FL/2
    xc = xs2 + L / 2
    _arrow(ax, (xc, y + 0.09), (xc, y + h / 2 + 1.0), color=EXCITE, lw=1.8, scale=14)
    _text(ax, xc + 0.14, y + h / 2 + 0.78, r"$F$", color=EXCITE, ha="left")
    _arc_arrow(ax, xc, y, 0.55, 150.0, -125.0, color=EXCITE, lw=1.6, scale=12)
    _text(ax, xc - 0.68, y + 0.5, r"$FL/2$", color=EXCITE, ha="right")
    _text(ax, xc, y - 0.78, r"$M_c = -FL/2$  (counter-clockwise positive)", fontsize=FS_SMALL - 0.5)
    return fig


# ----------------------------------------------------------------------------------------
# Fig. 7 - coordinate system and sign convention
# ----------------------------------------------------------------------------------------
def fig7_sign_convention() -> Figure:
    r"""Fig. 7: coordinates and the sign convention of the beam.

    Left: the beam with the coordinate :math:`x` from the left end and the displacement
    :math:`u` positive upward. Right: a beam element :math:`dx` with positive bending
    moments :math:`M = EI\,u''` (sagging) and shear forces :math:`Q = \partial M/\partial x`:
    on the left face :math:`Q` acts upward and :math:`M` clockwise, on the right face
    :math:`Q + dQ` acts downward and :math:`M + dM` counter-clockwise. With this
    convention an upward point force :math:`P` at :math:`x_p` makes
    :math:`EI\,u'''` jump by :math:`P`, so :math:`EI\,u'''(0) = P_0` and
    :math:`EI\,u'''(L) = -P_L` (paper eqs. 21, 26, 29).

    Returns
    -------
    matplotlib.figure.Figure
        The schematic.
    """
    from matplotlib.patches import Rectangle

    fig, (ax,) = _canvas(7.0, 2.5, 1, xlim=(-0.45, 10.6), ylim=(-0.85, 2.75))
    # --- whole beam with coordinates
    L = 4.3
    h = 0.26
    yb = 0.6
    _beam(ax, 0.0, L, yb - h / 2, h)
    _arrow(ax, (0.0, yb), (L + 0.7, yb), color=KINEM, lw=1.1, scale=10, zorder=8)
    _text(ax, L + 0.78, yb, r"$x$", color=KINEM, ha="left")
    _arrow(ax, (0.0, yb), (0.0, yb + 1.35), color=KINEM, lw=1.1, scale=10, zorder=8)
    _text(ax, 0.12, yb + 1.30, r"$u$", color=KINEM, ha="left")
    _text(ax, -0.1, yb - 0.3, r"$0$", fontsize=FS_SMALL, ha="center")
    _dimension(ax, 0.0, L, yb - 0.62, r"$L$", text_dy=-0.22, ticks_down=False)
    # the element position
    xe0, xe1 = 2.55, 3.05
    ax.add_patch(
        Rectangle(
            (xe0, yb - h / 2), xe1 - xe0, h, facecolor="#b9c6d8", edgecolor=INK, lw=0.9, zorder=4
        )
    )
    _text(ax, 0.5 * (xe0 + xe1), yb + 0.33, r"$dx$", fontsize=FS_SMALL)
    # --- enlarged element
    e0, e1 = 7.0, 8.7
    ey0, ey1 = 0.3, 1.1
    ec = 0.5 * (ey0 + ey1)
    _line(ax, [xe1, e0], [yb + h / 2, ey1], color=DIM, lw=0.6, ls=(0, (2, 2)))
    _line(ax, [xe1, e0], [yb - h / 2, ey0], color=DIM, lw=0.6, ls=(0, (2, 2)))
    ax.add_patch(
        Rectangle(
            (e0, ey0), e1 - e0, ey1 - ey0, facecolor=BEAM_FILL, edgecolor=INK, lw=LW, zorder=3
        )
    )
    _line(ax, [e0 + 0.05, e1 - 0.05], [ec, ec], color=DIM, lw=0.6, ls=(0, (6, 2, 1, 2)))
    # shear forces on the faces: up on the left face, down on the right face
    dq = 0.34
    _arrow(ax, (e0 - 0.07, ec - dq), (e0 - 0.07, ec + dq), color=EXCITE, lw=1.7, scale=11)
    _text(ax, e0 - 0.14, ey0 - 0.06, r"$Q$", color=EXCITE, ha="left", va="top")
    _arrow(ax, (e1 + 0.07, ec + dq), (e1 + 0.07, ec - dq), color=EXCITE, lw=1.7, scale=11)
    _text(ax, e1 + 0.14, ey1 + 0.06, r"$Q + dQ$", color=EXCITE, ha="right", va="bottom")
    # moments (sagging positive): clockwise on the left face, counter-clockwise on the right
    rm = 0.66
    _arc_arrow(ax, e0, ec, rm, 235.0, 125.0, color=KINEM, lw=1.5, scale=11)
    _arc_arrow(ax, e1, ec, rm, -55.0, 55.0, color=KINEM, lw=1.5, scale=11)
    _text(ax, e0 - 0.42, ec + 0.72, r"$M$", color=KINEM, ha="right")
    _text(ax, e1 + 0.42, ec - 0.72, r"$M + dM$", color=KINEM, ha="left")
    # relations
    _text(
        ax,
        0.5 * (e0 + e1),
        2.35,
        r"$M = EI\,\dfrac{\partial^2 u}{\partial x^2},\qquad"
        r"Q = \dfrac{\partial M}{\partial x}$",
        fontsize=FS,
    )
    _text(ax, 0.5 * (e0 + e1), -0.5, "positive directions", fontsize=FS_SMALL, color=DIM)
    return fig


# ----------------------------------------------------------------------------------------
# Fig. 11 - relative displacement and misalignment
# ----------------------------------------------------------------------------------------
def fig11_relative_motion() -> Figure:
    r"""Fig. 11: relative displacement and misalignment of the beam axis.

    The deformed axis :math:`u(x)` with two points :math:`x_1`, :math:`x_2`: the relative
    displacement :math:`\Delta u = u(x_2) - u(x_1)` and the misalignment
    :math:`\alpha = u'(x_2) - u'(x_1)`, the angle between the tangents. The book plots the
    maxima of :math:`|\Delta u|` and :math:`|\alpha|` over all pairs of points.

    Returns
    -------
    matplotlib.figure.Figure
        The schematic.
    """
    fig, (ax,) = _canvas(6.4, 2.75, 1, xlim=(-0.3, 6.0), ylim=(-0.2, 2.45))
    L = 5.0
    y0 = 0.35

    def u(x: np.ndarray) -> np.ndarray:
        s = np.asarray(x) / L
        return 1.42 + 0.50 * np.cos(2.0 * np.pi * (s - 0.08)) - 0.18 * s

    def du(x: float) -> float:
        eps = 1e-5
        return float((u(x + eps) - u(x - eps)) / (2 * eps))

    xs = np.linspace(0.0, L, 300)
    # undeformed axis
    _line(ax, [0.0, L], [y0, y0], color=DIM, lw=0.9, ls=(0, (5, 3)))
    _text(ax, L + 0.05, y0, "undeformed\naxis", ha="left", fontsize=FS_SMALL - 1, color=DIM)
    # deformed axis (thick)
    ax.plot(xs, y0 + u(xs) - 0.55, color=INK, lw=2.4, solid_capstyle="round", zorder=4)
    yy = lambda x: y0 + float(u(x)) - 0.55  # noqa: E731
    x1, x2 = 1.15, 3.55
    for xp, lab in ((x1, r"$x_1$"), (x2, r"$x_2$")):
        _line(ax, [xp, xp], [y0 - 0.12, yy(xp)], color=DIM, lw=0.7, ls=(0, (2, 2)))
        ax.plot([xp], [yy(xp)], "o", ms=5.5, color=KINEM, zorder=6)
        _text(ax, xp, y0 - 0.2, lab, fontsize=FS, va="top")
    # tangents
    for xp in (x1, x2):
        d = du(xp)
        t = np.array([-0.85, 0.85])
        _line(ax, xp + t, yy(xp) + d * t, color=KINEM, lw=1.1)
    # parallel to the tangent at x1 drawn through x2 (dashed), and the angle alpha
    d1, d2 = du(x1), du(x2)
    t = np.array([0.0, 1.05])
    _line(ax, x2 + t, yy(x2) + d1 * t, color=KINEM, lw=1.0, ls=(0, (3, 2)))
    a1, a2 = np.degrees(np.arctan(d1)), np.degrees(np.arctan(d2))
    _arc_arrow(ax, x2, yy(x2), 0.72, a2, a1, color=EXCITE, lw=1.3, scale=9, style="<|-|>")
    amid = np.radians(0.5 * (a1 + a2))
    _text(
        ax,
        x2 + 0.9 * np.cos(amid) + 0.05,
        yy(x2) + 0.9 * np.sin(amid),
        r"$\alpha$",
        color=EXCITE,
        ha="left",
    )
    # relative displacement delta u between the two points
    xd = x2 + 0.0
    ylo, yhi = sorted((yy(x1), yy(x2)))
    _line(ax, [x1, x2 - 0.05], [yy(x1), yy(x1)], color=DIM, lw=0.7, ls=(0, (2, 2)))
    _arrow(
        ax, (xd - 0.12, yy(x1)), (xd - 0.12, yy(x2)), color=EXCITE, style="<|-|>", lw=1.3, scale=9
    )
    _text(ax, xd - 0.24, 0.5 * (yy(x1) + yy(x2)), r"$\Delta u$", color=EXCITE, ha="right")
    # labels
    _text(ax, L - 0.1, yy(L - 0.1) + 0.25, r"$u(x)$", ha="right")
    _text(
        ax,
        2.7,
        2.28,
        r"$\Delta u = u(x_2) - u(x_1),\qquad \alpha = u'(x_2) - u'(x_1)$",
        fontsize=FS,
    )
    return fig


# ----------------------------------------------------------------------------------------
# Fig. 20 - platform with tuned mass dampers
# ----------------------------------------------------------------------------------------
def fig20_dampers() -> Figure:
    r"""Fig. 20: the isolated beam with a tuned mass damper at each end.

    Each damper is a mass :math:`m_a` on a spring of stiffness :math:`k_a` with loss factor
    :math:`\eta_a` (spring and dashpot in parallel), tuned to :math:`f_a`.
    (a) floor excitation :math:`u_0`; (b) force :math:`F` at the left end.

    Returns
    -------
    matplotlib.figure.Figure
        The two-panel schematic.
    """
    fig, (a, b) = _canvas(7.0, 3.0, 2, xlim=(-0.8, 4.8), ylim=(-0.85, 2.95))
    _platform_on_isolators(a, excitation="floor", dampers=True)
    _platform_on_isolators(b, excitation="force", dampers=True)
    _panel_tag(a, "(a)")
    _panel_tag(b, "(b)")
    return fig


#: All schematic functions, keyed by the paper's figure number.
ALL_FIGURES = {
    1: fig1_model,
    2: fig2_isolator,
    4: fig4_rigid_motion,
    5: fig5_force_reduction,
    7: fig7_sign_convention,
    11: fig11_relative_motion,
    20: fig20_dampers,
}
