"""Chapter 3 figures (isoplat.figures.beam): curves equal the library's numbers, figures follow
the book's conventions, and the independent check computations agree with the solver."""

from __future__ import annotations

import math
import os

import numpy as np
import pytest

pytest.importorskip("matplotlib")
os.environ.setdefault("MPLBACKEND", "Agg")

import isoplat as ip  # noqa: E402
from isoplat import plotting, studies  # noqa: E402
from isoplat.figures import beam as fb  # noqa: E402
from isoplat.figures import parameters as P  # noqa: E402

from helpers import L, M  # noqa: E402

F_SMALL = np.array([0.5, 2.0, 20.0, 150.0, 200.2, 551.4, 1500.0])


def _widths_ok(fig, thick, thin=()):
    lines = fig.isoplat_lines
    for k in thick:
        assert lines[k].get_linewidth() == pytest.approx(plotting.LW_FLEXIBLE), k
    for k in thin:
        assert lines[k].get_linewidth() < plotting.LW_FLEXIBLE, k


def _loglog_hz(fig):
    for ax in fig.axes:
        if not ax.get_visible():
            continue
        assert ax.get_xscale() == "log"
        assert ax.get_yscale() == "log"
    assert "Hz" in fig.axes[-1].get_xlabel()


def _lines_hold_curves(fig, curves):
    for key, line in fig.isoplat_lines.items():
        x, y = curves[key]
        np.testing.assert_allclose(line.get_xdata(), x)
        np.testing.assert_allclose(line.get_ydata(), np.abs(y) if np.iscomplexobj(y) else y)


def test_paper_platform_is_the_papers_case(plat):
    p = fb.paper_platform(M, L)
    assert p.beam.bending_stiffness == pytest.approx(plat.beam.bending_stiffness, rel=1e-14)
    assert p.isolator_parameters == plat.isolator_parameters
    assert p.beam.loss_factor == 0.01


# -- Fig. 8 ------------------------------------------------------------------------------------
def test_fig8_curves_are_the_determinants(plat):
    f = np.geomspace(0.1, 2000.0, 500)
    c = fb.fig8_curves(plat, f)
    beta = ip.Beam(M, L, bending_stiffness=plat.beam.bending_stiffness).frequency_parameter(f)
    beta = beta.real
    kr = plat.relative_stiffness(f)[:, 0].real
    np.testing.assert_allclose(c["free_free"][1],
                               ip.krylov.free_free_determinant(beta) / np.cosh(beta))
    np.testing.assert_allclose(c["supported"][1],
                               ip.krylov.supported_determinant(beta, kr) / np.cosh(beta))
    # the free-free curve is (1/cosh - cos)/2, the closed form of U^2 - TV
    np.testing.assert_allclose(c["free_free"][1], 0.5 * (1 / np.cosh(beta) - np.cos(beta)),
                               atol=1e-15)


def test_fig8_roots(plat):
    rff, rsup = fb.characteristic_roots(plat)
    np.testing.assert_allclose(rff, plat.beam.free_free_frequencies(4), rtol=1e-10)
    # two low roots: m w^2 = 2 Re K (bounce), J w^2 = Re K L^2 / 2 (rocking, = 6 Re K / m)
    iso = plat.isolator

    def bounce(f, n):
        return (f / iso.f0) ** 2 - n * iso.stiffness([f], 1.0)[0].real / iso.stiffness([0.0],
                                                                                      1.0)[0].real

    from scipy.optimize import brentq

    low = [brentq(bounce, 0.5, 10, args=(n,)) for n in (1, 3)]
    assert rsup.size == 6
    np.testing.assert_allclose(rsup[:2], low, rtol=2e-4)
    # the flexural roots move up by ~Re K(f_n) / K_L times 2 f0^2 / f_n
    shift = rsup[2:5] - rff[:3]
    np.testing.assert_allclose(shift, fb.root_shifts(plat)["actual_estimate"], rtol=2e-3)


def test_fig8_figure(plat):
    fig = fb.fig8(plat, np.geomspace(0.1, 2000.0, 800))
    ax = fig.axes[0]
    assert ax.get_xscale() == "log" and ax.get_yscale() == "symlog"
    assert "Hz" in ax.get_xlabel()
    assert set(fig.isoplat_lines) == {"free_free", "supported", "free_free_roots",
                                      "supported_roots"}
    lines = fig.isoplat_lines
    assert lines["supported"].get_linewidth() > lines["free_free"].get_linewidth()
    _lines_hold_curves(fig, fb.fig8_curves(plat, np.geomspace(0.1, 2000.0, 800)))


# -- Fig. 9 ------------------------------------------------------------------------------------
def test_fig9_mode_shapes(plat):
    c = fb.fig9_curves(plat)
    assert list(c) == ["bounce", "rocking", "mode1", "mode2", "mode3", "mode4"]
    for k, (_xi, y) in c.items():
        assert np.max(np.abs(y)) == pytest.approx(1.0, abs=1e-3), k
    roots = plat.natural_frequencies(4)
    xi = c["mode1"][0]
    for n in range(1, 5):
        y = c[f"mode{n}"][1]
        shape = plat.mode_shape(roots[n - 1], xi * L)
        np.testing.assert_allclose(np.abs(y), np.abs(shape), atol=1e-5)
        assert y[0] > 0
        # symmetric / antisymmetric, and close to the closed-form free-free mode
        np.testing.assert_allclose(y[::-1], (-1) ** (n + 1) * y, atol=1e-6)
        np.testing.assert_allclose(y, fb.free_free_mode(n, xi), atol=2e-3)
        assert np.sum(np.diff(np.sign(y)) != 0) == n + 1  # n + 1 nodes


def test_fig9_figure_labels_computed_frequencies(plat):
    fig = fb.fig9(plat)
    titles = [ax.get_title() for ax in fig.axes if ax.get_visible()]
    freqs = fb.mode_frequencies(plat)
    assert f"{freqs['mode1']:.1f} Hz" in titles[2] and "200.2" in titles[2]
    assert "551.4" in titles[3] and "1.73" in titles[1]
    _widths_ok(fig, ["mode1", "mode2", "mode3", "mode4"], ["bounce", "rocking"])


# -- Fig. 10 -----------------------------------------------------------------------------------
def test_fig10_curves_equal_library(plat):
    c = fb.fig10_curves(plat, F_SMALL)
    x = [0.0, L / 2]
    np.testing.assert_allclose(c["edge_flexible"][1],
                               np.abs(plat.transmissibility(F_SMALL, x)[:, 0]))
    np.testing.assert_allclose(c["centre_flexible"][1],
                               np.abs(plat.transmissibility(F_SMALL, x)[:, 1]))
    np.testing.assert_allclose(c["edge_rigid"][1],
                               np.abs(plat.rigid().transmissibility(F_SMALL, x)[:, 0]))
    np.testing.assert_allclose(c["centre_rigid"][1], c["edge_rigid"][1])  # pure bounce


def test_fig10_default_grid_resolves_peaks(plat):
    c = fb.fig10_curves(plat)
    f, y = c["edge_flexible"]
    f1 = plat.natural_frequencies(1)[0].real
    exact = studies.resonance_peak(lambda g: np.abs(plat.transmissibility(g, [0.0])[:, 0]),
                                   f1 - 5, f1 + 5)[1]
    band = (f > f1 - 5) & (f < f1 + 5)
    assert y[band].max() == pytest.approx(exact, rel=5e-3)


def test_floor_excites_only_symmetric_modes(plat):
    f = fb.response_grid(plat)
    x = np.linspace(0, L, 9)
    u = plat.transmissibility(f, x)
    assert np.max(np.abs(u - u[:, ::-1]) / np.abs(u).max(axis=1, keepdims=True)) < 1e-9
    # no peak at the second (antisymmetric) mode: smooth there, unlike the compliance
    f2 = plat.natural_frequencies(2)[1].real
    g = np.array([f2 / 1.05, f2, f2 * 1.05])
    t = np.abs(plat.transmissibility(g, [0.0])[:, 0])
    c = np.abs(plat.compliance(g, [0.0])[:, 0])
    assert t[1] / math.sqrt(t[0] * t[2]) == pytest.approx(1.0, abs=0.1)
    assert c[1] / math.sqrt(c[0] * c[2]) > 5


def test_fig10_figure(plat):
    fig = fb.fig10(plat, F_SMALL)
    _loglog_hz(fig)
    _widths_ok(fig, ["edge_flexible", "centre_flexible"], ["edge_rigid", "centre_rigid"])
    _lines_hold_curves(fig, fb.fig10_curves(plat, F_SMALL))


def test_edge_antiresonance_from_modal_masses(plat):
    """Rigid bounce (mass m) and mode 1 (mass m/4 at the ends) cancel near f1/sqrt(5)."""
    fa = studies.resonance_peak(lambda g: 1 / np.abs(plat.transmissibility(g, [0.0])[:, 0]),
                                50, 150)[0]
    assert fa == pytest.approx(200 / math.sqrt(5), rel=0.02)
    fm = studies.resonance_peak(
        lambda g: 1 / np.abs(fb.modal_transmissibility(plat, g, [0.0])[:, 0]), 50, 150)[0]
    assert fa == pytest.approx(fm, abs=0.02)


# -- Figs 12 and 14 ----------------------------------------------------------------------------
def test_fig12_curves_equal_library(plat):
    c = fb.fig12_curves(plat, F_SMALL)
    r = plat.floor_response(F_SMALL)
    np.testing.assert_allclose(c["relative"][1], r.relative_displacement())
    np.testing.assert_allclose(c["misalignment"][1], r.misalignment() * L)
    np.testing.assert_allclose(c["edge"][1], np.abs(r.displacement([0.0])[:, 0]))
    fq, q = c["quasi_static"]
    assert fq.max() <= 0.5 * 200.2
    lo = fq < 25
    np.testing.assert_allclose(q[lo], plat.floor_response(fq[lo]).relative_displacement(),
                               rtol=0.015)
    fa, qa = c["quasi_static_misalignment"]
    np.testing.assert_array_equal(fa, fq)
    np.testing.assert_allclose(qa[lo], L * plat.floor_response(fq[lo]).misalignment(),
                               rtol=0.015)


def test_fig14_curves_equal_library(plat):
    k = plat.static_stiffness
    c = fb.fig14_curves(plat, F_SMALL)
    r = plat.force_response(F_SMALL, 0.0)
    np.testing.assert_allclose(c["relative"][1], k * r.relative_displacement())
    np.testing.assert_allclose(c["misalignment"][1], k * r.misalignment() * L)
    np.testing.assert_allclose(c["edge"][1], k * np.abs(r.displacement([0.0])[:, 0]))
    c2 = fb.fig14_curves(plat, F_SMALL, k_ref=2 * k)
    np.testing.assert_allclose(c2["relative"][1], 2 * c["relative"][1])
    fq, q = c["quasi_static"]
    lo = fq < 25
    np.testing.assert_allclose(
        q[lo], k * plat.force_response(fq[lo], 0.0).relative_displacement(), rtol=0.015)


def test_quasi_static_bending_is_flat_in_the_rigid_zone(plat):
    """Force: k du/F tends to k_r(0) times the free-body bending constant (no roll-off)."""
    k = plat.static_stiffness
    f = np.array([10.0, 20.0, 30.0, 60.0])
    du = k * plat.force_response(f, 0.0).relative_displacement()
    qs = k * fb.quasi_static_relative_displacement(plat, f, "force")
    f1 = plat.natural_frequencies(1)[0].real
    assert np.all(du / qs > 1) and np.all(du / qs < 1 / (1 - (f / f1) ** 2))  # dynamic part
    # with the first mode's amplification the quasi-static estimate is within 0.5 % (to 30 Hz)
    amp = fb.first_mode_amplification(plat, f)
    np.testing.assert_allclose(du[:3], qs[:3] * amp[:3], rtol=5e-3)
    gA, gB = fb.quasi_static_shapes()
    xi = np.linspace(0, 1, 4001)
    g = gA(xi) - 6 * gB(xi)  # a_c = F/m, alpha = -6F/(mL): the free body under an end force
    c, c_alpha = fb.free_body_bending_constants()
    assert c == pytest.approx(g.max() - g.min(), rel=1e-12)
    assert c_alpha == pytest.approx(1 / 12, rel=1e-9)  # end slopes of the free body's bending
    plateau = c * plat.relative_stiffness([0.0])[0, 0].real
    assert fb.quasi_static_plateaus(plat)["force_relative"] == pytest.approx(plateau, rel=1e-12)
    # the isolator forces fade: far above the isolation range the estimate is the limit
    far = k * fb.quasi_static_relative_displacement(plat, np.array([1000.0]), "force")[0]
    assert far == pytest.approx(plateau, rel=1e-3)
    assert abs(qs[-1] / plateau - 1) < abs(qs[1] / plateau - 1)
    # floor: the simply supported beam under its uniform inertia load, 5/384 beta^4
    r = plat.floor_response(np.array([10.0]))
    beta4 = (plat.beam.frequency_parameter([10.0]) ** 4).real
    uc = r.rigid_body_motion()[0]
    assert r.relative_displacement()[0] == pytest.approx(5 / 384 * beta4[0] * abs(uc[0]),
                                                         rel=3e-3)
    # ... and its end slopes +-1/24: alpha L = beta^4 |u_c| / 12
    assert L * r.misalignment()[0] == pytest.approx(beta4[0] * abs(uc[0]) / 12, rel=3e-3)


def test_quasi_static_misalignment_matches_the_solver(plat):
    k = plat.static_stiffness
    f = np.array([0.3, 2.0, 10.0, 30.0])
    amp = fb.first_mode_amplification(plat, f)
    floor = fb.quasi_static_bending(plat, f, "floor", quantity="misalignment")
    np.testing.assert_allclose(L * plat.floor_response(f).misalignment(), floor * amp,
                               rtol=5e-3)
    force = k * fb.quasi_static_bending(plat, f, "force", quantity="misalignment")
    np.testing.assert_allclose(k * L * plat.force_response(f, 0.0).misalignment(), force * amp,
                               rtol=5e-3)
    p = fb.quasi_static_plateaus(plat)
    kr0 = plat.relative_stiffness([0.0])[0, 0].real
    assert p["floor_misalignment"] == pytest.approx(16 * kr0 / 6, rel=1e-12)
    assert p["floor_relative"] == pytest.approx(5 / 192 * 16 * kr0, rel=1e-12)
    with pytest.raises(ValueError):
        fb.quasi_static_bending(plat, f, quantity="slope")


def test_quasi_static_bending_is_not_amplified_by_an_isolator_resonance(plat):
    """Floor: monotonic below f1/2; force: one ~13 % hump at the rocking pair (6.6 Hz)."""
    k = plat.static_stiffness
    f = np.geomspace(0.1, 100.0, 300)
    floor = plat.floor_response(f).relative_displacement()
    assert np.all(np.diff(floor) > 0) and fb.local_maxima(f, floor)[0].size == 0
    force = k * plat.force_response(f, 0.0).relative_displacement()
    fm, ym = fb.local_maxima(f, force)
    assert fm.size == 1 and 6.0 < fm[0] < 7.2
    plateau = k * plat.force_response(np.array([30.0]), 0.0).relative_displacement()[0]
    assert 1.10 < ym[0] / plateau < 1.16
    rock = plat.rigid_body_frequencies()[1]
    pair = rock[np.abs(rock.real) > 1e-3]
    assert abs(pair[0]) == pytest.approx(fm[0], rel=0.05)


def test_fig12_fig14_figures(plat):
    for make, curves in ((fb.fig12, fb.fig12_curves), (fb.fig14, fb.fig14_curves)):
        fig = make(plat, F_SMALL)
        _loglog_hz(fig)
        _widths_ok(fig, ["relative", "misalignment"],
                   ["edge", "quasi_static", "quasi_static_misalignment"])
        lines = fig.isoplat_lines
        # the quasi-static estimate is drawn as markers (visible on the thick line), one per
        # panel, and only the edge reference is in panel (a) alone
        assert lines["quasi_static"].get_linestyle() == "None"
        assert lines["quasi_static"].get_marker() == "o"
        assert lines["quasi_static"].axes is fig.axes[0]
        assert lines["quasi_static_misalignment"].axes is fig.axes[1]
        assert lines["edge"].axes is fig.axes[0]
        _lines_hold_curves(fig, curves(plat, F_SMALL))
        assert "non-dimensional" in fig.axes[1].get_ylabel()


def test_relative_displacement_over_absolute_at_resonance(plat):
    """At a resonance the response is the mode: du/|u(0)| -> diameter of the mode shape."""
    f1, f2 = plat.natural_frequencies(2).real
    d1, c1 = fb.mode_shape_ratios(1)
    assert d1 == pytest.approx(1 + 0.6078, abs=1e-4) and c1 == pytest.approx(0.6078, abs=1e-4)
    assert fb.mode_shape_ratios(2)[0] == pytest.approx(2.0, abs=1e-9)
    g = np.array([f1, f2])
    r = plat.force_response(g, 0.0)
    ratio = r.relative_displacement() / np.abs(r.displacement([0.0])[:, 0])
    np.testing.assert_allclose(ratio, [d1, 2.0], rtol=0.01)


# -- Fig. 13 -----------------------------------------------------------------------------------
def test_fig13_curves_equal_library(plat):
    k = plat.static_stiffness
    c = fb.fig13_curves(plat, F_SMALL)
    x = [0.0, L / 2, L]
    flex = k * np.abs(plat.compliance(F_SMALL, x, at=0.0))
    rig = k * np.abs(plat.rigid().compliance(F_SMALL, x, at=0.0))
    free = k * np.abs(ip.free_body_compliance(plat.beam, F_SMALL, x, at=0.0))
    for j, name in enumerate(("end", "middle", "other")):
        np.testing.assert_allclose(c[f"{name}_flexible"][1], flex[:, j])
        np.testing.assert_allclose(c[f"{name}_rigid"][1], rig[:, j])
        np.testing.assert_allclose(c[f"{name}_free_body"][1], free[:, j])
        # the paper's "rigid body line": slope 1/f^2, by a fit
        assert fb.log_slope(*c[f"{name}_free_body"]) == pytest.approx(-2.0, abs=1e-9)
    # Newton: 4/(m w^2) at the end (apparent mass m/4), 1/(m w^2) mid-span, 2/(m w^2) far end
    w2 = (2 * np.pi * F_SMALL) ** 2
    np.testing.assert_allclose(c["end_free_body"][1], 4 * k / (M * w2), rtol=1e-12)
    np.testing.assert_allclose(c["other_free_body"][1], 2 * k / (M * w2), rtol=1e-12)
    # far above the isolation range the supported rigid platform approaches the free body
    hf = fb.fig13_curves(plat, np.array([2000.0]))
    assert hf["end_rigid"][1][0] == pytest.approx(hf["end_free_body"][1][0], rel=2e-3)
    # statics: the force sits on the isolator at x = 0
    s = fb.fig13_curves(plat, np.array([1e-4]))
    assert s["end_flexible"][1][0] == pytest.approx(1.0, rel=1e-6)
    assert s["middle_flexible"][1][0] == pytest.approx(0.5, rel=1e-6)
    assert s["other_flexible"][1][0] < 1e-6


def test_fig13_figure(plat):
    fig = fb.fig13(plat, F_SMALL)
    assert len(fig.axes) == 3
    _loglog_hz(fig)
    _widths_ok(fig, ["end_flexible", "middle_flexible", "other_flexible"],
               ["end_rigid", "middle_rigid", "other_rigid", "end_free_body",
                "middle_free_body", "other_free_body"])
    assert fig.isoplat_lines["end_free_body"].get_linestyle() == "--"
    _lines_hold_curves(fig, fb.fig13_curves(plat, F_SMALL))


def test_rigid_band_limits_one_criterion_set(plat):
    """10 %, 3 dB, 6 dB and the antiresonance, for the compliance and the transmissibility.

    Compliance: 56.0, 89.9, 110.5 Hz and the drive-point antiresonance at 137.9 Hz; edge
    transmissibility: 30.4, 51.1, 65.4 and 88.2 Hz. Solver and modal superposition agree.
    """
    expected = {"compliance": (56.0, 89.9, 110.5, 137.9), "edge": (30.4, 51.1, 65.4, 88.2)}
    for response, values in expected.items():
        exact = fb.rigid_band_limits(plat, response)
        modal = fb.rigid_band_limits(plat, response, model="modal")
        one = fb.single_mode_band_estimates(plat, response)
        for key, v in zip(("10 %", "3 dB", "6 dB", "antiresonance"), values, strict=True):
            assert exact[key] == pytest.approx(v, abs=0.1), (response, key)
            assert exact[key] == pytest.approx(modal[key], rel=1e-4), (response, key)
            # mode 1 alone: the same picture, a few per cent higher
            assert 1.0 < one[key] / exact[key] < 1.1, (response, key)
        assert exact["10 %"] < exact["3 dB"] < exact["6 dB"] < exact["antiresonance"]
    f1 = plat.natural_frequencies(1)[0].real
    single = fb.single_mode_band_estimates(plat, "edge")
    assert single["antiresonance"] == pytest.approx(f1 / math.sqrt(5), rel=1e-12)
    assert fb.single_mode_band_estimates(plat)["antiresonance"] == pytest.approx(
        f1 / math.sqrt(2), rel=1e-12)
    # the level criterion: at the 3 dB limit |flexible/rigid| is 10^(-3/20)
    c3 = fb.rigid_band_limits(plat)["3 dB"]
    ratio = plat.compliance([c3], [0.0])[0, 0] / plat.rigid().compliance([c3], [0.0])[0, 0]
    assert abs(ratio) == pytest.approx(10 ** (-3 / 20), rel=1e-8)
    with pytest.raises(ValueError):
        fb.rigid_band_limits(plat, "centre")
    with pytest.raises(ValueError):
        fb.rigid_band_limits(plat, model="fe")


def test_drive_point_antiresonances_interlace_with_the_peaks(plat):
    anti = fb.drive_point_antiresonances(plat, 4)
    peaks = plat.natural_frequencies(4).real
    assert anti[0] == pytest.approx(137.94, abs=0.05)
    assert np.all(anti < peaks) and np.all(anti[1:] > peaks[:-1])
    c = np.abs(plat.compliance(np.concatenate([anti, anti * 1.01, anti / 1.01]), [0.0])[:, 0])
    assert np.all(c[:4] < c[4:8]) and np.all(c[:4] < c[8:])


def test_textbook_force_compliance_is_the_derived_analogue_of_eq28(plat):
    """Eqs (29a)-(29b): C4 = -eps C1 + phi, right-hand sides -phi T and -phi (S - eps V)."""
    f = np.geomspace(0.1, 600.0, 120)
    x = [0.0, 0.7, L / 2, L]
    exact = plat.compliance(f, x)
    derived = fb.textbook_force_compliance(plat, f, x)
    assert np.max(np.abs(derived - exact) / np.abs(exact).max(axis=1, keepdims=True)) < 1e-9
    # a sign slip in phi (the force) would flip the response: the check can fail
    assert np.max(np.abs(-derived - exact)) > 1e-3 * np.max(np.abs(exact))
    with pytest.raises(ValueError):
        fb.textbook_force_compliance(plat, [0.0], x)


def test_local_peak_factor_and_log_slope():
    assert fb.local_peak_factor(lambda f: 1 / f**2, 10.0) == pytest.approx(1.0, rel=1e-12)
    assert fb.local_peak_factor(lambda f: 1 / np.abs(f - 9.9), 10.0) > 2
    f = np.geomspace(1, 100, 20)
    assert fb.log_slope(f, 3 / f**2) == pytest.approx(-2.0, abs=1e-12)


def test_relative_motion_crossing_and_bending_fraction(plat):
    fc = fb.relative_motion_crossing(plat)
    r = plat.floor_response(np.array([fc]))
    assert r.relative_displacement()[0] == pytest.approx(abs(r.displacement([0.0])[0, 0]),
                                                         rel=1e-8)
    edge = fb.rigid_band_limits(plat, "edge")
    assert edge["3 dB"] < fc < edge["6 dB"]  # the chapter's wording relies on it
    ft = fb.floor_bending_fraction_frequency(plat, 0.1)
    beta4 = plat.beam.frequency_parameter([ft])[0] ** 4 * (1 + 1j * plat.beam.loss_factor)
    assert 5 / 384 * beta4.real == pytest.approx(0.1, rel=1e-12)


# -- independent computations ------------------------------------------------------------------
def test_krylov_identities():
    assert max(fb.krylov_derivative_errors().values()) < 1e-14
    # relative to the derivative itself the complex step of S = (cosh + cos)/2 cancels at
    # small z (it is (sinh - sin)/2): the check, not the library, loses digits there
    value = fb.krylov_derivative_errors(relative_to="value")
    assert 1e-14 < value["dS/dz = V"] < 1e-11
    assert max(v for k, v in value.items() if k != "dS/dz = V") < 1e-14
    # the library's functions relative to their own size, against mpmath: no cancellation
    assert max(fb.krylov_reference_errors(dps=30).values()) < 1e-15
    naive_v = 0.5 * (np.sinh(1e-3) - np.sin(1e-3))  # what the series avoids
    assert abs(naive_v / ip.krylov.V(1e-3) - 1) > 1e-12
    with pytest.raises(ValueError):
        fb.krylov_derivative_errors(relative_to="sinh")
    assert fb.characteristic_identity_error() < 1e-14
    for n in range(1, 9):
        assert fb.free_free_modal_mass(n) == pytest.approx(0.25, abs=1e-9)


def test_root_shifts(plat):
    s = fb.root_shifts(plat)
    np.testing.assert_allclose(s["free_free"], [200.0, 551.3077, 1080.7835], atol=1e-3)
    np.testing.assert_allclose(s["static"], s["static_estimate"], rtol=1e-4)
    np.testing.assert_allclose(s["actual"], s["actual_estimate"], rtol=1e-3)
    assert s["static"][0] == pytest.approx(2 * 1.0**2 / 200.0, rel=1e-4)
    assert s["actual"][0] == pytest.approx(0.16, abs=2e-3)


def test_rigid_mode_roots_are_the_cubics(plat):
    cubic = fb.rigid_mode_roots(plat)
    assert cubic.shape == (2, 3)
    refined = plat.rigid().rigid_body_frequencies()
    for j in range(2):
        for r in refined[j]:
            assert np.min(np.abs(cubic[j] - r)) < 1e-9 * abs(r)
    # each root solves w^2 (1 + i w tau) = W^2 (1 + i R w tau)
    for W, row in zip(2 * np.pi * plat.nominal_rigid_body_frequencies(), cubic, strict=True):
        w = 2 * np.pi * row
        np.testing.assert_allclose(w**2 * (1 + 0.02j * w), W**2 * (1 + 16 * 0.02j * w),
                                   rtol=1e-10)
    assert np.all(cubic.imag > 0)  # all decay
    assert np.allclose(cubic[0].real, 0.0, atol=1e-9)  # bounce: overdamped


def test_modal_model_matches_solver(plat):
    f = np.array([0.3, 3.0, 30.0, 300.0])
    x = [0.0, 0.7, L / 2, L]
    np.testing.assert_allclose(fb.modal_transmissibility(plat, f, x),
                               plat.transmissibility(f, x), rtol=2e-3)
    np.testing.assert_allclose(fb.modal_compliance(plat, f, x, at=0.0),
                               plat.compliance(f, x, at=0.0), rtol=2e-3)
    with pytest.raises(ValueError):
        fb.modal_receptance(plat, [0.0], [0.0], [0.0])


# -- quasi-static bending and the isolation resonance -----------------------------------------
def test_quasi_static_bending_is_not_amplified_by_the_isolation_resonance(plat):
    q = fb.quasi_static_amplification(plat)
    # Floor: the bending follows the inertia force, m omega^2 u_cg, so it grows as
    # f^2 |T_rigid(f)| from the isolation range to the plateau: no maximum, 1/13 at f0.
    iso = ip.PneumaticIsolator(1.0, 16.0, 0.02)
    T = np.abs(iso.transmissibility([q["f0"], q["f_hi"]]))
    assert q["floor_maxima"].size == 0
    assert q["floor_at_f0"] == pytest.approx((q["f0"] / q["f_hi"]) ** 2 * T[0] / T[1], rel=0.03)
    # Force: one mild hump, at the damped rocking pair (|f_r| ~ 6.6 Hz), not at f0
    rocking = plat.rigid().rigid_body_frequencies()[1]
    pair = rocking[np.abs(rocking.real) > 1e-9 * np.abs(rocking)]
    f_h, v_h = q["force_hump"]
    assert q["force_maxima"].size == 1
    assert f_h == pytest.approx(abs(pair[0]), rel=0.05)
    assert 1.0 < v_h < 1.3
    assert q["force_at_f0"] < 1.0


def test_quasi_static_limit_against_the_inertia_force_theory(plat):
    lim = fb.quasi_static_limit(plat)
    for kind in ("floor", "force"):
        assert fb.quasi_static_ratios(plat, [lim[kind]])[kind][0] == pytest.approx(1e-2, rel=1e-9)
        # the quasi-static theory of chapter 4 (the beam bent by the rigid body's inertia
        # loads) over the rigid platform's edge motion gives the same frequency
        rig = plat.rigid()
        f = np.array([lim[kind]])
        edge = (rig.floor_response(f) if kind == "floor"
                else rig.force_response(f, 0.0)).displacement([0.0])[0, 0]
        theory = P.quasi_static_relative_displacement(plat, f, kind)[0] / abs(edge)
        assert theory == pytest.approx(1e-2, rel=0.02)
    assert 5.0 < lim["floor"] < lim["force"] < 30.0
    with pytest.raises(ValueError, match="level"):
        fb.quasi_static_limit(plat, level=2.0)
