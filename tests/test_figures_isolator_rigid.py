"""Figures of chapters 1 (isolator) and 2 (rigid platform): data, drawing, physics."""

import math

import numpy as np
import pytest

import isoplat as ip
from isoplat import plotting
from isoplat.figures import isolator as fi
from isoplat.figures import rigid as fr
from isoplat.isolator import ATMOSPHERIC_PRESSURE, GAMMA_AIR, STANDARD_GRAVITY

from helpers import assert_figure_contract, assert_loglog_hz

F0, R, TAU = 1.0, 16.0, 0.02


def _khat(f):
    """Eq. (4) / K_L written out here, independently of the library."""
    wt = 2j * np.pi * np.asarray(f) * TAU
    return (1 + R * wt) / (1 + wt)


def _legend_covers(ax, lines, pad=4.0):
    """Names of the lines with a drawn vertex inside the legend box of ``ax`` (grown by
    ``pad`` pixels: a line running along the legend's frame is hidden too)."""
    fig = ax.figure
    fig.canvas.draw()
    box = ax.get_legend().get_window_extent().padded(pad)
    hit = []
    for name, line in lines.items():
        xy = np.column_stack([line.get_xdata(), line.get_ydata()]).astype(float)
        xy = xy[np.all(np.isfinite(xy), axis=1) & (xy[:, 1] > 0)]
        if xy.size == 0:
            continue
        d = ax.transData.transform(xy)
        inside = ((d[:, 0] > box.x0) & (d[:, 0] < box.x1) & (d[:, 1] > box.y0)
                  & (d[:, 1] < box.y1))
        if np.any(inside):
            hit.append(name)
    return hit


def _arrows(ax):
    """(tail, head, double-headed?) of the straight FancyArrowPatch arrows of a schematic."""
    from matplotlib.patches import FancyArrowPatch

    out = []
    for p in ax.patches:
        if isinstance(p, FancyArrowPatch) and p._posA_posB is not None:
            (x0, y0), (x1, y1) = p._posA_posB
            double = type(p.get_arrowstyle()).__name__.endswith("AB")
            out.append(((x0, y0), (x1, y1), double))
    return out


# -- chapter 1 ---------------------------------------------------------------------------
def test_fig2_is_the_schematic():
    fig = fi.fig2()
    assert fig.isoplat_lines == {}
    assert len(fig.axes) == 2


def test_fig2_load_and_displacement_point_the_same_way():
    """P1 and u1 are both positive in the sense that compresses the air (P1 = K u1)."""
    fig = fi.fig2()
    for ax in fig.axes:
        single = [(t, h) for t, h, double in _arrows(ax) if not double]
        assert len(single) == 2  # P1 and u1
        dys = [h[1] - t[1] for t, h in single]
        assert all(dy < 0 for dy in dys), dys  # both downward: into the chamber
        texts = {t.get_text() for t in ax.texts}
        assert {r"$P_1$", r"$u_1$"} <= texts


def test_fig2_labels():
    fig = fi.fig2()
    a, b = fig.axes
    ta = [t.get_text() for t in a.texts]
    tb = [t.get_text() for t in b.texts]
    # the orifice is labelled as a flow resistance in (a), C12 is the dashpot of (b)
    assert any("orifice" in t and "R_o" in t for t in ta)
    assert not any("C_{12}" in t for t in ta)
    assert r"$C_{12}$" in tb and any("R_o A^2" in t for t in tb)


def test_fig2_chamber_labels_clear_of_the_walls():
    from matplotlib.patches import Rectangle

    from isoplat import schematics

    fig = fi.fig2()
    fig.canvas.draw()
    a = fig.axes[0]
    walls = [p.get_window_extent() for p in a.patches
             if isinstance(p, Rectangle) and p.get_facecolor()[:3] == pytest.approx(
                 plotting_rgb(schematics.HOUSING_FILL))]
    assert len(walls) >= 3
    labels = [t for t in a.texts if "chamber" in t.get_text() or t.get_text() in
              (r"$V_1$", r"$V_2$")]
    assert len(labels) == 4
    for t in labels:
        box = t.get_window_extent()
        for w in walls:
            assert not box.overlaps(w), t.get_text()


def plotting_rgb(color):
    from matplotlib.colors import to_rgb

    return to_rgb(color)


def test_fig3_curves_are_the_library_and_the_closed_forms():
    f = np.geomspace(0.1, 100, 333)
    c = fi.fig3_curves(f=f)
    iso = fi.paper_isolator()
    np.testing.assert_allclose(c["isolator"][1], np.abs(iso.transmissibility(f)), rtol=1e-13)
    # the same from the closed form T = K/(K - m w^2) with K from eq. (4) written out here
    kh = _khat(f)
    np.testing.assert_allclose(c["isolator"][1], np.abs(kh / (kh - (f / F0) ** 2)), rtol=1e-12)
    np.testing.assert_allclose(c["low"][1], np.abs(1 / (1 - (f / F0) ** 2)), rtol=1e-12)
    np.testing.assert_allclose(c["high"][1], np.abs(1 / (1 - (f / F0) ** 2 / R)), rtol=1e-12)


def test_fig3_physics():
    f = np.geomspace(0.01, 1000, 2000)
    c = fi.fig3_curves(f=f)
    t, lo, hi = c["isolator"][1], c["low"][1], c["high"][1]
    assert t[0] == pytest.approx(lo[0], rel=1e-3)  # chambers act as one at low frequency
    assert t[-1] == pytest.approx(hi[-1], rel=1e-3)  # upper chamber alone at high frequency
    assert t[-1] / lo[-1] == pytest.approx(R, rel=1e-3)  # 16 times less isolation than on K_L
    fp, tp = c["peak"][0][0], c["peak"][1][0]
    assert fp == pytest.approx(0.8731, abs=1e-4) and tp == pytest.approx(1.1964, abs=1e-4)
    assert tp >= t.max() - 1e-12  # the refined peak is the maximum of the curve
    fo = c["onset"][0][0]
    assert fo == pytest.approx(1.9036, abs=1e-4)
    kh = _khat(fo)
    assert abs(kh / (kh - fo**2)) == pytest.approx(1.0, abs=1e-10)
    assert fo**2 == pytest.approx(2 * kh.real, rel=1e-10)  # closed form of |T| = 1
    assert fo > math.sqrt(2) * F0 * 1.3  # not the undamped sqrt(2) f0


def test_fig3_isolator_drawing():
    """The chapter-1 explorer's figure: a mass on one isolator."""
    c = fi.fig3_curves()
    fig = fi.fig3()
    assert_figure_contract(fig, c)
    ax = fig.axes[0]
    assert_loglog_hz(ax)
    lines = fig.isoplat_lines
    assert lines["isolator"].get_linewidth() == pytest.approx(fi.LW_MAIN)
    assert lines["isolator"].get_linestyle() == "-"
    for key in ("low", "high"):
        assert lines[key].get_linewidth() == pytest.approx(plotting.LW_REFERENCE)
        assert lines[key].get_linestyle() != "-"
    assert fi.LW_MAIN > plotting.LW_REFERENCE


def test_dynamic_stiffness_curves():
    f = np.geomspace(1e-4, 1e5, 500)
    c = fi.dynamic_stiffness_curves(f=f)
    model = ip.TwoChamberModel.from_normalised(1.0, R, TAU)  # eq. (2) route
    np.testing.assert_allclose(c["magnitude"][1], np.abs(model.stiffness(f)) / model.K_L,
                               rtol=1e-12)
    assert c["magnitude"][1][0] == pytest.approx(1.0, rel=1e-5)
    assert c["magnitude"][1][-1] == pytest.approx(R, rel=1e-5)
    np.testing.assert_allclose(c["K_L"][1], 1.0)
    np.testing.assert_allclose(c["K_H"][1], R)
    kh = _khat(f)
    np.testing.assert_allclose(c["loss_factor"][1], kh.imag / kh.real, rtol=1e-12)
    fp, ep = c["loss_peak"][0][0], c["loss_peak"][1][0]
    assert ep == pytest.approx((R - 1) / (2 * math.sqrt(R)), rel=1e-9)
    assert fp == pytest.approx(1 / (2 * math.pi * TAU * math.sqrt(R)), rel=1e-5)


def test_dynamic_stiffness_drawing():
    c = fi.dynamic_stiffness_curves()
    fig = fi.dynamic_stiffness()
    assert_figure_contract(fig, c)
    for ax in fig.axes:
        assert_loglog_hz(ax)
    assert fig.isoplat_lines["K_H"].get_linestyle() != "-"


def test_dynamic_stiffness_legends_cover_no_curve():
    fig = fi.dynamic_stiffness()
    lines = fig.isoplat_lines
    for ax in fig.axes:
        mine = {k: v for k, v in lines.items() if v.axes is ax}
        assert _legend_covers(ax, mine) == []


def test_stiffness_approach():
    iso = fi.paper_isolator()
    for q in (0.5, 0.9, 0.99):
        fq = fi.stiffness_approach(iso, q)
        assert abs(_khat(fq)) == pytest.approx(q * R, rel=1e-12)
    assert 15.0 < fi.stiffness_approach(iso, 0.9) < 25.0  # "approaches R above ~20 Hz"


def test_load_dependence_curves():
    m = np.geomspace(50, 1000, 40)
    c = fi.load_dependence_curves(loads=m)
    s = fi.S2000_LIKE
    A, V = s["piston_area"], s["upper_volume"] + s["lower_volume"]
    f_closed = np.sqrt(GAMMA_AIR * STANDARD_GRAVITY * A / V
                       * (1 + ATMOSPHERIC_PRESSURE * A / (m * STANDARD_GRAVITY))) / (2 * np.pi)
    np.testing.assert_allclose(c["chamber"][1], f_closed, rtol=1e-12)
    # steel spring: f0 ~ 1/sqrt(m), equal to the chamber isolator's at the design load
    np.testing.assert_allclose(c["steel"][1] * np.sqrt(m), c["steel"][1][0] * np.sqrt(m[0]),
                               rtol=1e-12)
    ft = c["typical"][1][0]
    assert ft == pytest.approx(fi.s2000_like_isolator().natural_frequency(fi.TYPICAL_LOAD))
    assert ft == pytest.approx(1.0, abs=0.02)  # "f0 ~ 1 Hz at a typical load"
    np.testing.assert_allclose(c["load_following"][1], F0)
    p0 = ATMOSPHERIC_PRESSURE + m * STANDARD_GRAVITY / A
    tau = s["orifice_resistance"] / (GAMMA_AIR * p0 * (1 / s["upper_volume"]
                                                      + 1 / s["lower_volume"]))
    np.testing.assert_allclose(c["tau"][1], tau, rtol=1e-12)
    # the chamber isolator varies far less with load than the steel spring
    span_ch = c["chamber"][1][0] / c["chamber"][1][-1]
    span_st = c["steel"][1][0] / c["steel"][1][-1]
    assert span_ch < 0.5 * span_st


def test_s2000_like_numbers():
    iso = fi.s2000_like_isolator()
    K_L, r, tau = iso.parameters(fi.TYPICAL_LOAD)
    assert r == pytest.approx(1 + fi.S2000_LIKE["lower_volume"] / fi.S2000_LIKE["upper_volume"])
    assert r == pytest.approx(16.0, rel=1e-12)
    assert tau == pytest.approx(0.02, rel=0.02)


def test_load_dependence_drawing():
    c = fi.load_dependence_curves()
    fig = fi.load_dependence()
    assert_figure_contract(fig, c)
    for ax in fig.axes:
        assert ax.get_xscale() == "log" and "(kg)" in ax.get_xlabel()
        assert ax.get_yscale() == "linear"  # f0 from 0.9 to 1.5 Hz must be readable
        assert ax.get_ylim()[0] == 0.0
    assert "(Hz)" in fig.axes[0].get_ylabel() and "(s)" in fig.axes[1].get_ylabel()
    fig.canvas.draw()
    labels = [t.get_text() for t in fig.axes[0].get_yticklabels() if t.get_text()]
    assert len(labels) >= 4  # several labelled ticks, not one


def test_adiabatic_stiffness_is_eq1():
    p0, A, V = 3.9e5, 0.01, 4.8e-3
    assert fi.adiabatic_stiffness(p0, A, V) == pytest.approx(
        ip.chamber_stiffness(p0, A, V), rel=1e-6)
    # isothermal (gamma = 1) is softer by 1/gamma
    assert fi.adiabatic_stiffness(p0, A, V, gamma=1.0) == pytest.approx(
        ip.chamber_stiffness(p0, A, V) / GAMMA_AIR, rel=1e-6)


def test_gas_model_is_eq2():
    ch = fi.s2000_like_isolator()
    s = fi.S2000_LIKE
    f = np.geomspace(1e-3, 1e4, 300)
    for load in (150.0, 300.0, 600.0):
        p0 = ch.pressure(load)
        k_gas = fi.gas_model_stiffness(f, p0, s["piston_area"], s["upper_volume"],
                                       s["lower_volume"], s["orifice_resistance"])
        np.testing.assert_allclose(k_gas, ch.chambers(load).stiffness(f), rtol=1e-10)
    # a wrong orifice resistance is seen
    k_bad = fi.gas_model_stiffness(f, p0, s["piston_area"], s["upper_volume"],
                                   s["lower_volume"], 2 * s["orifice_resistance"])
    assert np.max(np.abs(k_bad / ch.chambers(600.0).stiffness(f) - 1)) > 0.1


def test_undamped_bounce_frequency_is_eq3():
    for f0, m in ((1.0, 300.0), (1.7, 120.0)):
        plat = ip.Platform(ip.Beam(mass=m, length=2.0, f1=200.0, loss_factor=0.01),
                           ip.PneumaticIsolator(f0=f0, R=R, tau=TAU))
        K_L = plat.isolator_parameters[0][0]
        fb = fi.undamped_bounce_frequency(plat)
        assert fb == pytest.approx(math.sqrt(2 * K_L / m) / (2 * math.pi), rel=1e-10)
        assert fb == pytest.approx(f0, rel=1e-10)


# -- chapter 2 ---------------------------------------------------------------------------
def test_fig4_fig5_are_schematics():
    for fn in (fr.fig4, fr.fig5):
        fig = fn()
        assert fig.isoplat_lines == {}


def test_fig6_curves_library_and_closed_forms():
    plat = fr.paper_platform()
    f = np.geomspace(0.01, 1e4, 400)
    c = fr.fig6_curves(plat, f)
    k = plat.static_stiffness
    L = plat.beam.length
    sup = k * np.abs(plat.rigid().compliance(f, [0.0, L / 2, L]))
    for j, name in enumerate(("0", "mid", "L")):
        np.testing.assert_allclose(c[f"supported_{name}"][1], sup[:, j], rtol=1e-13)
    # free rigid body referred to 1/k, k = m w0^2 / 2: 2 (f0/f)^2, (f0/f)^2 / 2, (f0/f)^2
    np.testing.assert_allclose(c["free_0"][1], 2 * (F0 / f) ** 2, rtol=1e-12)
    np.testing.assert_allclose(c["free_mid"][1], 0.5 * (F0 / f) ** 2, rtol=1e-12)
    np.testing.assert_allclose(c["free_L"][1], (F0 / f) ** 2, rtol=1e-12)
    # statics: 1/k at the drive point, 1/(2k) at the centre, 0 at the far end (lever)
    assert c["supported_0"][1][0] == pytest.approx(1.0, rel=1e-3)
    assert c["supported_mid"][1][0] == pytest.approx(0.5, rel=1e-3)
    assert c["supported_L"][1][0] < 1e-3
    # coincidence with the rigid-body line at high frequency
    for name in ("0", "mid", "L"):
        assert c[f"supported_{name}"][1][-1] / c[f"free_{name}"][1][-1] == pytest.approx(
            1.0, rel=1e-5)


def test_fig6_drawing():
    c = fr.fig6_curves()
    fig = fr.fig6()
    assert_figure_contract(fig, c)
    assert len(fig.axes) == 3
    for ax in fig.axes:
        assert ax.get_xscale() == "log" and ax.get_yscale() == "log"
    assert "Hz" in fig.axes[-1].get_xlabel()
    for name in ("0", "mid", "L"):
        sup, free = fig.isoplat_lines[f"supported_{name}"], fig.isoplat_lines[f"free_{name}"]
        assert sup.get_linewidth() == pytest.approx(plotting.LW_RIGID)  # thin: rigid body
        assert sup.get_linestyle() == "-"
        assert free.get_linestyle() == "--"


def test_fig6_panels_are_stacked_and_legible():
    fig = fr.fig6()
    fig.canvas.draw()
    boxes = [ax.get_window_extent() for ax in fig.axes]
    for upper, lower in zip(boxes, boxes[1:]):
        assert upper.y0 > lower.y1  # stacked, not side by side
        assert upper.width == pytest.approx(lower.width, rel=1e-6)
    assert boxes[0].height > 1.6 * fig.dpi  # each panel taller than 1.6 inch
    # no tick label of one panel runs into another panel
    for ax in fig.axes:
        for other in fig.axes:
            if other is ax:
                continue
            ob = other.get_window_extent()
            for t in ax.get_xticklabels() + ax.get_yticklabels():
                if t.get_visible() and t.get_text():
                    assert not t.get_window_extent().overlaps(ob)


def test_fig3_curves_are_the_rigid_platform():
    plat = fr.paper_platform()
    f = np.geomspace(0.1, 100, 333)
    c = fr.fig3_curves(plat, f)
    L = plat.beam.length
    t = np.abs(plat.rigid().transmissibility(f, [0.0, L / 2, L]))
    np.testing.assert_allclose(c["platform"][1], t[:, 0], rtol=1e-13)
    np.testing.assert_allclose(t[:, 2], t[:, 0], rtol=1e-12)  # every point alike
    kh = _khat(f)
    np.testing.assert_allclose(c["platform"][1], np.abs(kh / (kh - (f / F0) ** 2)), rtol=1e-12)
    np.testing.assert_allclose(c["low"][1], np.abs(1 / (1 - (f / F0) ** 2)), rtol=1e-12)
    np.testing.assert_allclose(c["high"][1], np.abs(1 / (1 - (f / F0) ** 2 / R)), rtol=1e-12)
    # the same curves as the single isolator of chapter 1 (a mass on one isolator)
    ci = fi.fig3_curves(fi.paper_isolator(), f)
    np.testing.assert_allclose(c["platform"][1], ci["isolator"][1], rtol=1e-12)
    assert c["peak"][0][0] == pytest.approx(ci["peak"][0][0], rel=1e-6)
    assert c["peak"][1][0] == pytest.approx(ci["peak"][1][0], rel=1e-10)
    fo = c["onset"][0][0]
    assert fo == pytest.approx(fi.onset_fixed_point(fi.paper_isolator()), rel=1e-10)
    assert fo == pytest.approx(fr.platform_isolation_onset(plat), rel=1e-12)
    assert fo > 1.3 * math.sqrt(2) * F0


def test_fig3_platform_onset_other_isolator():
    iso = ip.PneumaticIsolator(f0=1.5, R=4.0, tau=0.05)
    plat = ip.Platform(ip.Beam(mass=200.0, length=3.0, f1=150.0, loss_factor=0.01), iso)
    assert fr.platform_isolation_onset(plat) == pytest.approx(fi.onset_fixed_point(iso),
                                                              rel=1e-10)


def test_fig3_platform_drawing():
    c = fr.fig3_curves()
    fig = fr.fig3()
    assert_figure_contract(fig, c)
    assert_loglog_hz(fig.axes[0])
    lines = fig.isoplat_lines
    assert lines["platform"].get_linewidth() == pytest.approx(fi.LW_MAIN)
    for key in ("low", "high"):  # the paper: "thin lines represent asymptotic behavior"
        assert lines[key].get_linewidth() == pytest.approx(plotting.LW_REFERENCE)
        assert lines[key].get_linestyle() != "-"
    fresh = fr.fig3()
    assert _legend_covers(fresh.axes[0], fresh.isoplat_lines) == []


def test_eq10_derived_equals_solver_and_printed_is_wrong():
    plat = fr.paper_platform()
    c = fr.eq10_comparison_curves(plat, np.geomspace(1e-3, 5000, 300))
    fs, ys = c["solver"]
    kw = fr._eq10_kwargs(plat)
    k = plat.static_stiffness
    np.testing.assert_allclose(ys, k * np.abs(ip.end_force_compliance(fs, [0.0], **kw)[:, 0]),
                               rtol=1e-12)
    d, p, free = c["derived"][1], c["printed"][1], c["free"][1]
    assert p[0] == pytest.approx(1.0, rel=1e-3)  # printed static value happens to be right
    assert p[-1] / d[-1] == pytest.approx(0.5, rel=1e-4)  # but half the rigid-body line
    assert d[-1] / free[-1] == pytest.approx(1.0, rel=1e-4)
    # printed rocking term does not vanish at the centre of gravity; derived one does
    f = np.array([0.5, 2.0, 10.0])
    L = plat.beam.length
    bounce = 1 / (2 * k * (_khat(f) - (f / F0) ** 2))
    np.testing.assert_allclose(ip.end_force_compliance(f, [L / 2], **kw)[:, 0], bounce,
                               rtol=1e-12)
    assert np.all(np.abs(fr.eq10_printed(f, [L / 2], **kw)[:, 0] - bounce)
                  > 0.1 * np.abs(bounce))


def test_eq10_drawing():
    c = fr.eq10_comparison_curves()
    fig = fr.eq10_comparison()
    assert_figure_contract(fig, c)
    assert_loglog_hz(fig.axes[0])
    assert fig.isoplat_lines["free"].get_linestyle() == "--"


def test_isolation_modes():
    plat = fr.paper_platform()
    c = fr.isolation_modes_curves(plat)
    f, paper = c["paper"]
    inner = (paper[1:-1] > paper[:-2]) & (paper[1:-1] > paper[2:])
    assert not np.any(inner)  # no resonance peak with the paper's isolators
    low = c["undamped_low"][1]
    high = c["undamped_high"][1]
    for f_res, curve in ((1.0, low), (math.sqrt(3), low), (4.0, high), (math.sqrt(48), high)):
        i = np.argmin(np.abs(f - f_res))
        assert curve[i] > 100  # undamped resonances
    assert high[0] == pytest.approx(1 / R, rel=1e-3)  # K_H springs, referred to the paper's k
    fig = fr.isolation_modes(plat)
    assert_figure_contract(fig, c)
    assert_loglog_hz(fig.axes[0])


def test_isolation_modes_drawing():
    fig = fr.isolation_modes()
    for line in fig.isoplat_lines.values():  # all rigid platforms: all thin
        assert line.get_linewidth() == pytest.approx(plotting.LW_RIGID)
    assert _legend_covers(fig.axes[0], fig.isoplat_lines) == []
    # in particular not the K_L antiresonance at sqrt(3/2) f0 (k u(0)/F = 0 there)
    ax = fig.axes[0]
    box = ax.get_legend().get_window_extent()
    x_anti = ax.transData.transform((math.sqrt(1.5) * F0, 1e-2))[0]
    assert not (box.x0 < x_anti < box.x1 and box.y0 < ax.transData.transform(
        (1.0, 1.0))[1])


def test_rigid_transmissibility_is_the_isolators():
    plat = fr.paper_platform()
    f = np.geomspace(0.05, 50, 200)
    L = plat.beam.length
    t = plat.rigid().transmissibility(f, [0.0, L / 3, L])
    kh = _khat(f)
    np.testing.assert_allclose(t, (kh / (kh - (f / F0) ** 2))[:, None] * np.ones(3), rtol=1e-12)


def test_coincidence_frequency():
    plat = fr.paper_platform()
    fc = fr.coincidence_frequency(plat)
    kw = fr._eq10_kwargs(plat)
    alt = fr.coincidence_frequency(
        plat, compliance=lambda f: ip.end_force_compliance(f, [0.0], **kw)[:, 0])
    assert fc == pytest.approx(alt, rel=1e-9)
    # asymptotics: |ratio - 1| ~ 2.5 |K/K_L| / Omega^2 with K -> K_H = R K_L
    assert fc == pytest.approx(F0 * math.sqrt(2.5 * R / 0.01), rel=0.02)
    und = fr._undamped(plat, F0)
    fu = fr.coincidence_frequency(und.rigid(), x=0.0)
    assert fu == pytest.approx(F0 * math.sqrt(2.5 / 0.01), rel=0.05)


def test_coincidence_frequency_on_magnitudes():
    plat = fr.paper_platform()
    fc = fr.coincidence_frequency(plat)
    fm = fr.coincidence_frequency(plat, criterion="magnitude")
    assert fm <= fc + 1e-9  # the magnitude criterion ignores the phase, so it is weaker
    assert fm == pytest.approx(fc, rel=0.02)
    # at the crossing the magnitudes differ by exactly the tolerance
    c = plat.rigid().compliance(np.array([fm]), [0.0])[0, 0]
    free = ip.free_body_compliance(plat.beam, np.array([fm]), [0.0], at=0.0)[0, 0]
    assert abs(abs(c) / abs(free) - 1) == pytest.approx(0.01, rel=1e-6)
    with pytest.raises(ValueError, match="criterion"):
        fr.coincidence_frequency(plat, criterion="phase")


def test_roots_table():
    plat = fr.paper_platform()
    text = fr.roots_table(plat)
    rows = [r for r in text.splitlines()[2:] if r.strip()]
    assert len(rows) == 6
    assert all(r.count("|") == 4 for r in rows)  # no stray pipes inside the cells
    assert sum("no oscillation" in r for r in rows[:3]) == 3  # bounce: overdamped
    assert sum("damped oscillation" in r for r in rows[3:]) == 2  # rocking: one damped pair
    # independent: roots of the real cubic tau s^3 - s^2 + R tau W^2 s - W^2 = 0 (omega = i s)
    roots = plat.rigid().rigid_body_frequencies()
    for j, fn in enumerate((F0, math.sqrt(3) * F0)):
        w2 = (2 * math.pi * fn) ** 2
        s = np.roots([TAU, -1.0, R * TAU * w2, -w2])
        def order(z):
            return sorted(z, key=lambda r: (round(r.real, 6), r.imag))

        expected = order(1j * s / (2 * math.pi))
        np.testing.assert_allclose(order(roots[j]), expected, rtol=1e-9, atol=1e-9)
