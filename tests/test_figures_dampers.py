"""Chapter 5 figures (tuned mass dampers): curves equal the library, figures follow the style."""

from __future__ import annotations

import os

import numpy as np
import pytest

pytest.importorskip("matplotlib")
os.environ.setdefault("MPLBACKEND", "Agg")

import isoplat as ip  # noqa: E402
from isoplat import plotting  # noqa: E402
from isoplat.figures import dampers as D  # noqa: E402

F = np.concatenate([np.geomspace(0.1, 2000.0, 60), [150.0, 182.0, 200.16, 240.0, 551.4]])


@pytest.fixture(scope="module")
def bare():
    return D.paper_platform()


@pytest.fixture(scope="module")
def first(bare):
    return D.damped_platform(bare, "first")


@pytest.fixture(scope="module")
def split(bare):
    return D.damped_platform(bare, "split")


# -- platforms -------------------------------------------------------------------------------
def test_paper_dampers_follow_eq32(bare):
    m, L = bare.beam.mass, bare.beam.length
    d = D.paper_dampers(bare, "first")
    assert [x.at for x in d] == [0.0, L]
    assert all(x.mass == pytest.approx(0.025 * m) for x in d)
    f1 = bare.natural_frequencies(1)[0].real
    mu = 0.025 * m / bare.modal_mass(1, 0.0)
    ratio, eta = ip.optimal_absorber(mu)
    assert d[0].frequency == pytest.approx(ratio * f1, rel=1e-12)
    assert d[0].loss_factor == pytest.approx(eta, rel=1e-12)
    s = D.paper_dampers(bare, "split")
    f2 = bare.natural_frequencies(2)[1].real
    assert s[1].frequency == pytest.approx(ip.optimal_absorber(0.025 * m / bare.modal_mass(2, L))[0]
                                           * f2, rel=1e-12)
    # the paper's numbers: 182 Hz, 501 Hz, 0.39
    assert round(d[0].frequency) == 182 and round(s[1].frequency) == 501
    assert round(d[0].loss_factor, 2) == 0.39
    with pytest.raises(ValueError):
        D.paper_dampers(bare, "both")


def test_isolators_retune_to_damper_mass(bare, first, split):
    for p in (first, split):
        assert p.static_stiffness == pytest.approx(1.05 * bare.static_stiffness, rel=1e-12)
        assert p.nominal_rigid_body_frequencies()[0] == pytest.approx(1.0, rel=1e-12)


# -- responses and peaks ---------------------------------------------------------------------
def test_resonance_band_brackets_modes(bare):
    fn = bare.beam.free_free_frequencies(3)
    for mode in (1, 2):
        lo, hi = D.resonance_band(bare.beam, mode)
        assert lo < fn[mode - 1] < hi
        assert hi < fn[mode]
    assert D.resonance_band(bare.beam, 2)[0] == pytest.approx(D.resonance_band(bare.beam, 1)[1])


@pytest.mark.parametrize("quantity", D.QUANTITIES)
def test_response_function_matches_library(bare, first, quantity):
    f = np.array([20.0, 170.0, 600.0])
    k, L = bare.static_stiffness, bare.beam.length
    got = D.response_function(first, quantity, k_ref=k)(f)
    expect = {
        "transmissibility": np.abs(first.transmissibility(f, [0.0])[:, 0]),
        "compliance": k * np.abs(first.compliance(f, [0.0])[:, 0]),
        "relative_floor": first.floor_response(f).relative_displacement(),
        "relative_force": k * first.force_response(f).relative_displacement(),
        "misalignment_floor": L * first.floor_response(f).misalignment(),
        "misalignment_force": k * L * first.force_response(f).misalignment(),
    }[quantity]
    np.testing.assert_allclose(got, expect, rtol=1e-13)
    with pytest.raises(ValueError):
        D.response_function(first, "nonsense")


def test_peak_is_resolved_and_interior(bare, first):
    for p in (bare, first):
        f_pk, v = D.peak(p, "compliance", 1, k_ref=bare.static_stiffness)
        lo, hi = D.resonance_band(p.beam, 1)
        assert lo * 1.01 < f_pk < hi / 1.01
        dense = np.linspace(lo, hi, 40001)
        vmax = np.max(D.response_function(p, "compliance", bare.static_stiffness)(dense))
        assert v >= vmax * (1 - 1e-9)
        assert v == pytest.approx(vmax, rel=1e-4)
    # undamped peak at the first flexural frequency
    assert D.peak(bare, "transmissibility")[0] == pytest.approx(
        bare.natural_frequencies(1)[0].real, abs=0.05
    )


def test_reduction_factors(bare, first, split):
    k = bare.static_stiffness

    def ratio(p, q, mode):
        return D.peak(bare, q, mode, k)[1] / D.peak(p, q, mode, k)[1]

    assert 24 < ratio(first, "transmissibility", 1) < 26.5
    assert 27 < ratio(first, "compliance", 1) < 29
    assert 1.8 < ratio(first, "compliance", 2) < 2.3  # "about halved"
    assert 18.5 < ratio(split, "compliance", 1) < 21.5
    assert 13 < ratio(split, "compliance", 2) < 15
    assert ratio(split, "compliance", 1) < ratio(first, "compliance", 1)


def test_added_loss_factor_explains_second_peak(bare, first):
    d_eta, d_f = D.added_loss_factor(bare, first.dampers, 2)
    assert 0.009 < d_eta < 0.012 and 0.0 < d_f < 0.02
    k = bare.static_stiffness
    measured = D.peak(bare, "compliance", 2, k)[1] / D.peak(first, "compliance", 2, k)[1]
    assert measured == pytest.approx((0.01 + d_eta) / 0.01, rel=0.05)
    f2 = bare.natural_frequencies(2)[1].real
    assert D.peak(first, "compliance", 2, k)[0] == pytest.approx(f2 * (1 + d_f), rel=2e-3)


# -- eq. (30) as printed ---------------------------------------------------------------------
def test_printed_eq30_platform_has_damped_isolators(first):
    bare2 = D.printed_eq30_platform(first)
    assert bare2.dampers == ()
    np.testing.assert_allclose(bare2.isolator_stiffness(F), first.isolator_stiffness(F),
                               rtol=1e-12)
    lopsided = D.with_dampers(first, [ip.TunedMassDamper(7.5, 180.0, 0.4, 0.0)])
    with pytest.raises(ValueError):
        D.printed_eq30_platform(lopsided)


def test_boundary_conditions_of_both_readings(first):
    f = np.array([5.0, 60.0, 182.0, 200.0, 700.0, 1500.0])
    res = D.end_shear_residuals(first, f)
    assert np.all(res["library/physical"] < 1e-9)  # the library has K_a u(0)
    assert np.all(res["printed/printed"] < 1e-9)  # the superposition is eq. 30 as printed
    assert np.all(res["library/printed"][1:] > 0.1)  # ... and they differ
    assert np.all(res["printed/physical"][1:] > 0.1)


def test_printed_eq30_is_the_bare_resonance_and_breaks_isolation(bare, first):
    c = D.eq30_curves(bare, first, F)
    assert set(c) == {"undamped", "damped", "printed", "rigid"}
    fun = lambda f: np.abs(D.printed_eq30_response(first, f, [0.0])[:, 0])  # noqa: E731
    f_pk, v = ip.studies.resonance_peak(fun, 150.0, 260.0)
    assert f_pk == pytest.approx(bare.natural_frequencies(1)[0].real, abs=0.02)
    assert v > 10 * D.peak(bare, "transmissibility")[1]
    i50 = np.argmin(np.abs(F - 50.0))
    assert c["printed"][1][i50] > 5 * c["damped"][1][i50]
    np.testing.assert_allclose(c["damped"][1], np.abs(first.transmissibility(F, [0.0])[:, 0]))
    # at low frequency the damper is only a small added mass: all readings agree
    assert c["printed"][1][0] == pytest.approx(c["damped"][1][0], rel=1e-3)


# -- modal mass -----------------------------------------------------------------------------
def test_modal_mass_curves(bare):
    L, m = bare.beam.length, bare.beam.mass
    x = np.array([0.0, 0.3, 1.2, 2.4])
    c = D.modal_mass_curves(bare, x)
    assert set(c) == {"mode1", "mode2", "mode3"}
    for k in (1, 2, 3):
        xi, y = c[f"mode{k}"]
        np.testing.assert_allclose(xi, x / L)
        np.testing.assert_allclose(y, [bare.modal_mass(k, a) / m for a in x], rtol=1e-12)
        assert y[0] == pytest.approx(0.25, abs=5e-4) and y[-1] == pytest.approx(y[0], rel=1e-9)
        assert np.all(y >= y[0] * (1 - 1e-9))  # the ends are where a damper works best
    assert c["mode2"][1][2] > 1e6  # x = L/2 is a node of the antisymmetric mode


def test_modal_mass_figure(bare):
    fig = D.modal_mass_figure(bare, np.linspace(0.0, bare.beam.length, 9))
    ax = fig.axes[0]
    assert ax.get_yscale() == "log" and "x_a/L" in ax.get_xlabel()
    for k in ("mode1", "mode2", "mode3"):
        assert fig.isoplat_lines[k].get_linewidth() == plotting.LW_FLEXIBLE


# -- eq. (32) optimality --------------------------------------------------------------------
def test_first_peak_and_optimum(bare, first):
    L = bare.beam.length
    mu = 0.025 * bare.beam.mass / bare.modal_mass(1, 0.0)
    r32, e32 = ip.optimal_absorber(mu)
    p32 = D.first_peak(bare, r32, e32, (0.0, L))
    assert p32 == pytest.approx(D.peak(first, "compliance", 1, bare.static_stiffness)[1],
                                rel=1e-9)
    r, e, p = D.optimal_tuning(bare, (0.0,))
    assert p < D.first_peak(bare, r32, e32, (0.0,))
    for dr, de in ((0.01, 0), (-0.01, 0), (0, 0.03), (0, -0.03)):
        assert D.first_peak(bare, r + dr, e + de, (0.0,)) > p


def test_tuning_curves_and_figure(bare):
    c = D.tuning_curves(bare, ratios=[0.85, 0.91, 0.97], etas=[0.2, 0.39, 0.8])
    for key in ("one", "two"):
        r, y = c[f"ratio_{key}"]
        assert y.shape == (3,) and np.all(y > 0)
        assert c[f"best_ratio_{key}"][1][0] <= np.min(y) * (1 + 1e-9)
        assert c[f"eq32_ratio_{key}"][1][0] == pytest.approx(
            c[f"eq32_eta_{key}"][1][0])
    fig = D.tuning_figure(bare, ratios=[0.85, 0.91, 0.97], etas=[0.2, 0.39, 0.8])
    assert set(fig.isoplat_lines) == set(c)
    assert fig.isoplat_lines["ratio_one"].get_linewidth() == plotting.LW_FLEXIBLE


# -- Figs 21 and 22 ---------------------------------------------------------------------------
@pytest.mark.parametrize("name", ["fig21", "fig22"])
def test_curves_equal_library(bare, first, split, name):
    damped = first if name == "fig21" else split
    c = getattr(D, f"{name}_curves")(bare, damped, F)
    k = bare.static_stiffness
    rig = bare.rigid()
    expect = {
        "transmissibility_undamped": np.abs(bare.transmissibility(F, [0.0])[:, 0]),
        "transmissibility_damped": np.abs(damped.transmissibility(F, [0.0])[:, 0]),
        "transmissibility_rigid": np.abs(rig.transmissibility(F, [0.0])[:, 0]),
        "compliance_undamped": k * np.abs(bare.compliance(F, [0.0])[:, 0]),
        "compliance_damped": k * np.abs(damped.compliance(F, [0.0])[:, 0]),
        "compliance_rigid": k * np.abs(rig.compliance(F, [0.0])[:, 0]),
    }
    assert set(c) == set(expect)
    for key, y in expect.items():
        np.testing.assert_array_equal(c[key][0], F)
        np.testing.assert_allclose(c[key][1], y, rtol=1e-13)
    # dampers leave the isolation band alone and cut the first resonance
    low = F < 10.0
    np.testing.assert_allclose(c["transmissibility_damped"][1][low],
                               c["transmissibility_undamped"][1][low], rtol=0.06)
    i1 = np.argmin(np.abs(F - 200.16))
    assert c["compliance_damped"][1][i1] < c["compliance_undamped"][1][i1] / 10


def test_default_curves_use_the_peak_resolving_grid(bare):
    c = D.fig21_curves()
    f, y = c["transmissibility_undamped"]
    np.testing.assert_array_equal(f, ip.studies.frequency_grid(bare, 0.1, 2000.0, 1500))
    assert np.max(y[(f > 150) & (f < 260)]) == pytest.approx(
        D.peak(bare, "transmissibility")[1], rel=2e-3)


@pytest.mark.parametrize("name", ["fig21", "fig22"])
def test_figure_style(bare, first, split, name):
    damped = first if name == "fig21" else split
    fig = getattr(D, name)(bare, damped, F)
    lines = fig.isoplat_lines
    assert set(lines) == set(getattr(D, f"{name}_curves")(bare, damped, F))
    for key, line in lines.items():
        lw = plotting.LW_RIGID if key.endswith("rigid") else plotting.LW_FLEXIBLE
        assert line.get_linewidth() == lw, key
    assert lines["compliance_undamped"].get_color() == D.UNDAMPED_COLOR
    assert lines["compliance_damped"].get_color() != D.UNDAMPED_COLOR
    assert len(fig.axes) == 2
    for ax in fig.axes:
        assert ax.get_xscale() == "log" and ax.get_yscale() == "log"
        assert "Hz" in ax.get_xlabel()
    x, y = lines["compliance_damped"].get_data()
    np.testing.assert_allclose(y, getattr(D, f"{name}_curves")(bare, damped, F)
                               ["compliance_damped"][1])


def test_eq30_figure_style(bare, first):
    fig = D.eq30_figure(bare, first, F)
    ax = fig.axes[0]
    assert ax.get_xscale() == "log" and ax.get_yscale() == "log" and "Hz" in ax.get_xlabel()
    assert fig.isoplat_lines["rigid"].get_linewidth() == plotting.LW_RIGID
    assert fig.isoplat_lines["printed"].get_linewidth() == plotting.LW_FLEXIBLE


# -- legends do not hide curves (Figs 21, 22, zoom, modal mass) -------------------------------
def _points_inside_legend(fig):
    """Number of drawn curve points that fall inside a legend box (display coordinates)."""
    fig.canvas.draw()
    n = 0
    for ax in fig.axes:
        leg = ax.get_legend()
        if leg is None:
            continue
        box = leg.get_window_extent()
        for line in ax.get_lines():
            x, y = line.get_data()
            if len(x) == 0:
                continue
            xy = ax.transData.transform(np.column_stack([x, y]))
            a = ax.bbox  # only points drawn (inside the axes) can be hidden
            drawn = ((xy[:, 0] >= a.x0) & (xy[:, 0] <= a.x1)
                     & (xy[:, 1] >= a.y0) & (xy[:, 1] <= a.y1))
            inside = drawn & ((xy[:, 0] > box.x0) & (xy[:, 0] < box.x1)
                              & (xy[:, 1] > box.y0) & (xy[:, 1] < box.y1))
            n += int(np.sum(inside))
    return n


def test_legends_leave_the_curves_visible(bare, first, split):
    f = ip.studies.frequency_grid(bare, 0.1, 2000.0, 400)
    for fig in (D.fig21(bare, first, f), D.fig22(bare, split, f),
                D.zoom_figure(bare, first, split), D.modal_mass_figure(bare)):
        assert _points_inside_legend(fig) == 0
    # ... and the check can fail: the old legends hid curves
    fig = D.fig21(bare, first, f)
    plotting.legend(fig.axes[0], loc="upper right")
    assert _points_inside_legend(fig) > 0
    fig = D.modal_mass_figure(bare)
    plotting.legend(fig.axes[0], loc="upper center", ncol=4)
    assert _points_inside_legend(fig) > 0


# -- zoom on the resonance zones ----------------------------------------------------------------
def test_zoom_curves_and_figure(bare, first, split):
    f = np.array([120.0, 161.5, 200.16, 551.4, 1080.9, 1250.0])
    c = D.zoom_curves(bare, first, split, f)
    k = bare.static_stiffness
    for q, fun in (("transmissibility", lambda p: np.abs(p.transmissibility(f, [0.0])[:, 0])),
                   ("compliance", lambda p: k * np.abs(p.compliance(f, [0.0])[:, 0]))):
        for case, p in (("undamped", bare), ("fig21", first), ("fig22", split),
                        ("rigid", bare.rigid())):
            np.testing.assert_allclose(c[f"{q}_{case}"][1], fun(p), rtol=1e-13)
    fig = D.zoom_figure(bare, first, split, f)
    assert set(fig.isoplat_lines) == set(c)
    for key, line in fig.isoplat_lines.items():
        lw = plotting.LW_RIGID if key.endswith("rigid") else plotting.LW_FLEXIBLE
        assert line.get_linewidth() == lw
    for ax in fig.axes:
        assert ax.get_xscale() == "log" and ax.get_yscale() == "log" and "Hz" in ax.get_xlabel()
        assert ax.get_xlim() == pytest.approx(D.ZOOM_BAND)
    # default grid resolves the undamped peak
    f_d, y = D.zoom_curves(bare, first, split)["transmissibility_undamped"]
    assert y.max() == pytest.approx(D.peak(bare, "transmissibility")[1], rel=2e-3)


# -- the second visible peak: mode 3 in transmissibility, mode 2 in compliance -------------------
def test_second_peaks(bare, first):
    k = bare.static_stiffness

    def ratio(q, mode):
        return D.peak(bare, q, mode, k)[1] / D.peak(first, q, mode, k)[1]

    assert 1.12 < ratio("transmissibility", 3) < 1.2   # "almost the same" in Fig. 21(a)
    assert 1.18 < ratio("compliance", 3) < 1.26
    assert ratio("compliance", 2) > 1.8                  # halved in Fig. 21(b)
    # mode 2 is not excited by the symmetric floor motion of the symmetric platform
    f2 = bare.natural_frequencies(2)[1].real
    near = np.linspace(0.98 * f2, 1.02 * f2, 401)
    T = np.abs(bare.transmissibility(near, [0.0])[:, 0])
    assert np.argmax(T) in (0, near.size - 1)  # no peak at mode 2
    d_eta3, _ = D.added_loss_factor(bare, first.dampers, 3)
    assert ratio("compliance", 3) == pytest.approx((0.01 + d_eta3) / 0.01, rel=0.03)


# -- eq. (32) on one degree of freedom -------------------------------------------------------
def test_sdof_optimum_is_close_to_eq32():
    for mu, lo, hi in ((0.1, 1.002, 1.004), (0.2, 1.007, 1.010)):
        r32, e32 = ip.optimal_absorber(mu)
        r, e, p = D.sdof_optimum(mu)
        assert r == pytest.approx(1 / (1 + mu), rel=2e-4)  # Den Hartog's tuning
        assert e > e32  # a little more damping than the fixed-point recipe
        assert lo < D.sdof_peak(mu, r32, e32)[1] / p < hi
        # the optimum is one: mistuning either parameter raises the peak
        for dr, de in ((0.01, 0), (-0.01, 0), (0, 0.03), (0, -0.03)):
            assert D.sdof_peak(mu, r + dr, e + de)[1] > p
    e_opt = D.sdof_optimum(0.1)[1]
    assert 0.392 < e_opt < 0.396
    # the peak is one of the two humps, above the fixed-point height
    g, v = D.sdof_peak(0.1, 1 / 1.1, ip.optimal_absorber(0.1)[1])
    assert v > np.sqrt(1 + 2 / 0.1) and (0.8 < g < 0.9 or 1.0 < g < 1.1)


# -- roots, isolation modes and damper stroke ------------------------------------------------
def test_characteristic_roots(bare, first, split):
    for p in (first, split):
        roots = D.characteristic_roots(p, 100.0, 1300.0)
        denser = D.characteristic_roots(p, 100.0, 1300.0, n_re=20, im_fractions=(0.01, 0.05, 0.1,
                                                                                  0.2, 0.3))
        np.testing.assert_allclose(roots, denser, rtol=1e-8)
        assert np.all(np.diff(roots.real) > 0) and np.all(roots.imag > 0)
        flex = p.natural_frequencies(3)
        for r in flex:
            assert np.min(np.abs(roots - r)) < 1e-8 * abs(r)
        assert roots.size == 5  # 3 flexural + 2 damper roots
    r = D.characteristic_roots(first, 100.0, 1300.0)
    eta_r = 2 * r.imag / r.real
    assert np.all(eta_r[:3] > 0.15) and eta_r[4] == pytest.approx(0.0123, abs=5e-4)
    # the lowest root sits under the higher (low-frequency) hump of the transmissibility
    assert r[0].real == pytest.approx(D.peak(first, "transmissibility")[0], rel=0.01)
    # without dampers: just the flexural roots, loss factor eta
    r0 = D.characteristic_roots(bare, 100.0, 1300.0)
    # the isolators add 0.4 % to mode 1's loss factor
    np.testing.assert_allclose(2 * r0.imag / r0.real, 0.01, rtol=6e-3)
    assert r0.size == 3


def test_isolation_modes(bare, first):
    m0, m1 = D.isolation_modes(bare), D.isolation_modes(first)
    for m in (m0, m1):
        assert m["bounce_overdamped"]
        assert m["spring_bounce"] == pytest.approx(1.0, abs=1e-4)  # f0, re-tuned isolators
    assert m0["rocking_frequency"] == pytest.approx(6.63, abs=0.01)
    assert m0["rocking_zeta"] == pytest.approx(0.56, abs=0.01)
    assert m0["spring_rocking"] == pytest.approx(np.sqrt(3), rel=1e-4)
    # closed form with the dampers' moment of inertia: omega^2 = K_L (L^2/2) / J
    assert m1["spring_rocking"] == pytest.approx(first.nominal_rigid_body_frequencies()[1],
                                                 rel=1e-4)
    assert m1["spring_rocking"] < m0["spring_rocking"] - 0.05


def test_damper_stroke(first):
    k = first.static_stiffness
    f = np.array([50.0, 150.0, 181.95, 240.0, 900.0])
    for exc in ("floor", "force"):
        s = D.damper_stroke(first, f, exc)
        r = first.floor_response(f) if exc == "floor" else first.force_response(f, 0.0)
        u = r.displacement([0.0, first.beam.length])
        Ka = first.damper_stiffness(f)
        for i, d in enumerate(first.dampers):
            ka = d.mass * (2 * np.pi * d.frequency) ** 2 * (1 + 1j * d.loss_factor)
            # the spring force k_a (1 + i eta_a)(u - w) is the force K_a u the foot supplies
            np.testing.assert_allclose(-s[:, i] * ka, Ka[:, i] * u[:, i], rtol=1e-10)
        np.testing.assert_allclose(D.stroke_function(first, exc, 1, k_ref=k)(f),
                                   (1.0 if exc == "floor" else k) * np.abs(s[:, 1]), rtol=1e-13)
    d = first.dampers[0]
    s = D.damper_stroke(first, [d.frequency])[0, 0]
    u = first.floor_response([d.frequency]).displacement([0.0])[0, 0]
    assert abs(s) == pytest.approx(abs(u) / d.loss_factor, rel=1e-10)
    with pytest.raises(ValueError):
        D.damper_stroke(first, f, "wind")


# -- the finite-element reference -------------------------------------------------------------
@pytest.mark.parametrize("quantity", D.QUANTITIES)
def test_fe_response_function_matches_library(bare, first, quantity):
    f = np.array([20.0, 161.5, 200.16, 600.0])
    k = bare.static_stiffness
    for p in (bare, first):
        lib = D.response_function(p, quantity, k)(f)
        fe = D.fe_response_function(p, quantity, k)(f)
        np.testing.assert_allclose(fe, lib, rtol=2e-4)
    with pytest.raises(ValueError):
        D.fe_response_function(first, "nonsense")


def test_fe_peak(bare, first):
    k = bare.static_stiffness
    for p in (bare, first):
        f_pk, v = D.peak(p, "compliance", 1, k)
        f_fe, v_fe = D.fe_peak(p, "compliance", 1, k_ref=k, near=f_pk)
        assert f_fe == pytest.approx(f_pk, rel=1e-4) and v_fe == pytest.approx(v, rel=1e-5)
    # searched on the whole first zone it finds the higher (lower-frequency) hump
    f_fe, v_fe = D.fe_peak(first, "transmissibility", 1)
    assert f_fe == pytest.approx(D.peak(first, "transmissibility")[0], rel=1e-4)
    assert f_fe < first.dampers[0].frequency


def test_relative_peaks_are_resolved(bare, first):
    k = bare.static_stiffness
    lo, hi = D.resonance_band(bare.beam, 1)
    for p in (bare, first):
        for q in ("relative_floor", "misalignment_force"):
            f_pk, v = D.peak(p, q, 1, k)
            dense = np.linspace(max(lo, f_pk - 3.0), min(hi, f_pk + 3.0), 601)
            vmax = np.max(D.response_function(p, q, k)(dense))
            assert v >= vmax * (1 - 1e-9) and v == pytest.approx(vmax, rel=1e-4)
