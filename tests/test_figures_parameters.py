"""Figures of chapter 4 (mass and bending stiffness, Figs 15-19): data, drawing, physics."""

import dataclasses
import math

import numpy as np
import pytest

import isoplat as ip
from isoplat import plotting, studies
from isoplat.figures import parameters as fp
from isoplat.report import checks_table

from helpers import assert_figure_contract, assert_loglog_hz

# Small grids: the figure functions take any frequencies; the defaults are tested for timing
# and resolution separately (test_default_grids_resolve_peaks).
F = np.geomspace(0.1, 2000.0, 41)
F_REL = np.geomspace(0.1, 2000.0, 17)
BETA1 = 4.730040744862704






@pytest.fixture(scope="module")
def plats():
    return fp.scenario_platforms()


@pytest.fixture(scope="module")
def metrics():
    return fp.scenario_metrics()


@pytest.fixture(scope="module")
def curves():
    return {n: getattr(fp, f"fig{n}_curves")(f=F, f_relative=F_REL) for n in (15, 16, 17, 18)}


# -- the scenarios ---------------------------------------------------------------------------
def test_scenarios_are_the_papers(plats):
    base = plats["base"].beam
    factors = {15: (2, 1), 16: (1, 2), 17: (2, 2), 18: (2, 4)}
    for n, (m, s) in factors.items():
        b = plats[n].beam
        assert b.mass / base.mass == pytest.approx(m, rel=1e-14)
        assert b.bending_stiffness / base.bending_stiffness == pytest.approx(s, rel=1e-14)
        assert (b.length, b.loss_factor) == (base.length, base.loss_factor)
        # load-following isolators: f0 = 1 Hz kept, K_L = m w0^2 / 2
        assert plats[n].static_stiffness == pytest.approx(
            b.mass * (2 * math.pi) ** 2 / 2, rel=1e-13)
    assert plats["base"].beam.f1 == pytest.approx(200.0, rel=1e-12)


# -- curves are the library's numbers --------------------------------------------------------
@pytest.mark.parametrize("n", [15, 16, 17, 18])
def test_curves_equal_the_library(curves, plats, n):
    c, base, mod = curves[n], plats["base"], plats[n]
    k = base.static_stiffness  # the BASE case's 1/k, also for the modified case
    for name, p in (("base", base), ("modified", mod)):
        np.testing.assert_array_equal(c[f"a_{name}"][0], F)
        np.testing.assert_allclose(c[f"a_{name}"][1], np.abs(p.transmissibility(F, [0.0])[:, 0]),
                                   rtol=1e-13)
        np.testing.assert_allclose(c[f"c_{name}"][1], k * np.abs(p.compliance(F, [0.0])[:, 0]),
                                   rtol=1e-13)
        np.testing.assert_allclose(c[f"c_rigid_{name}"][1],
                                   k * np.abs(p.rigid().compliance(F, [0.0])[:, 0]), rtol=1e-13)
        np.testing.assert_array_equal(c[f"b_{name}"][0], F_REL)
        np.testing.assert_allclose(c[f"b_{name}"][1],
                                   p.floor_response(F_REL).relative_displacement(), rtol=1e-12)
        np.testing.assert_allclose(c[f"d_{name}"][1],
                                   k * p.force_response(F_REL, 0.0).relative_displacement(),
                                   rtol=1e-12)
    np.testing.assert_allclose(c["a_rigid"][1],
                               np.abs(mod.rigid().transmissibility(F, [0.0])[:, 0]), rtol=1e-12)


def test_compliance_is_referred_to_the_base_k(curves, plats):
    """Fig. 15 (c): with the base k, the modified curve is NOT 1 at f -> 0 but 1/2."""
    f0 = np.array([1e-4])
    c = fp.fig15_curves(f=f0, f_relative=f0)
    assert c["c_base"][1][0] == pytest.approx(1.0, rel=1e-3)  # static: k u(0)/F = 1
    assert c["c_modified"][1][0] == pytest.approx(0.5, rel=1e-3)


def test_rigid_body_lines(curves):
    """Rigid transmissibility: the same for every case. Rigid compliance (base k): 1/mass."""
    for n, mass in ((15, 2), (16, 1), (17, 2), (18, 2)):
        c = curves[n]
        np.testing.assert_allclose(c["c_rigid_modified"][1], c["c_rigid_base"][1] / mass,
                                   rtol=1e-12)
        np.testing.assert_allclose(c["a_rigid"][1], curves[15]["a_rigid"][1], rtol=1e-13)


def test_structural_mass_floor_curves_identical_force_curves_half(curves):
    c = curves[17]
    np.testing.assert_allclose(c["a_modified"][1], c["a_base"][1], rtol=1e-12)
    np.testing.assert_allclose(c["b_modified"][1], c["b_base"][1], rtol=1e-8)
    np.testing.assert_allclose(c["c_modified"][1], c["c_base"][1] / 2, rtol=1e-12)
    np.testing.assert_allclose(c["d_modified"][1], c["d_base"][1] / 2, rtol=1e-8)
    # ... and the non-structural mass changes both (the test can fail)
    c15 = curves[15]
    assert np.max(np.abs(c15["a_modified"][1] / c15["a_base"][1] - 1)) > 0.5


def test_super_structural_floor_equals_stiffness_x2(curves):
    """Mass x2, EI x4 has the f1 of EI x2: same floor response, half the force response."""
    np.testing.assert_allclose(curves[18]["a_modified"][1], curves[16]["a_modified"][1],
                               rtol=1e-12)
    np.testing.assert_allclose(curves[18]["c_modified"][1], curves[16]["c_modified"][1] / 2,
                               rtol=1e-12)


def test_default_grids_resolve_peaks(plats):
    """The merged grids carry a cluster at every peak of both platforms."""
    f, f_rel = fp.frequency_grids(plats["base"], plats[15])
    for p in (plats["base"], plats[15]):
        for r in p.natural_frequencies(4):
            for g in (f, f_rel):
                near = g[np.abs(g - r.real) < abs(r.imag)]
                assert near.size >= 5
    assert f_rel.size < 2000  # relative displacement is costly per frequency


# -- figures -----------------------------------------------------------------------------------
@pytest.mark.parametrize("n", [15, 16, 17, 18])
def test_scenario_figure(curves, n):
    c = curves[n]
    fig = getattr(fp, f"fig{n}")(f=F, f_relative=F_REL)
    assert len(fig.axes) == 4
    for ax in fig.axes:
        assert_loglog_hz(ax)
        assert ax.get_ylabel()
        # legible at the rendered width: tick labels and axis labels at the chapter's sizes
        assert all(t.get_fontsize() >= fp.FONT_TICK for t in ax.get_yticklabels())
        assert ax.xaxis.label.get_fontsize() >= fp.FONT_LABEL
    lines = fig.isoplat_lines
    for p in "abcd":
        base, mod = lines[f"{p}_base"], lines[f"{p}_modified"]
        assert base.get_linewidth() == pytest.approx(fp.LW_BASE)
        assert mod.get_linewidth() == pytest.approx(plotting.LW_FLEXIBLE)
        assert base.get_linewidth() > plotting.LW_FLEXIBLE  # both flexible: thick
        # where the two coincide, the dashes of the modified case show the grey line below
        assert base.get_linestyle() == "-" and mod.get_linestyle() == "--"
        assert mod.get_zorder() > base.get_zorder()
    for key in ("a_rigid", "c_rigid_base", "c_rigid_modified"):
        assert lines[key].get_linewidth() == pytest.approx(plotting.LW_RIGID)
        # rigid lines on top of the thick ones (visible where they coincide, below ~50 Hz)
        assert lines[key].get_zorder() > lines["c_modified"].get_zorder()
    assert lines["c_rigid_modified"].get_linestyle() != lines["c_rigid_base"].get_linestyle()
    assert lines["a_modified"].get_color() == fp.SCENARIOS[n].color
    assert "base" in fig.axes[2].get_ylabel()  # referred to the base case's 1/k
    assert "base" in fig.axes[3].get_ylabel()
    labels = [t.get_text() for t in fig.legends[0].get_texts()]
    assert "base case" in labels and "rigid body, modified" in labels
    assert_figure_contract(fig, c)


# -- effects tables ----------------------------------------------------------------------------
@pytest.mark.parametrize("n", [15, 16, 17, 18])
def test_every_bullet_reproduces(metrics, n):
    rows = fp.effects_rows(n, metrics)
    assert len(rows) == len(fp.SCENARIOS[n].bullets)
    for r in rows:
        assert r.ratio == pytest.approx(r.modified / r.base)
        assert r.agrees, (r.bullet, r.ratio)
        assert r.ratio == pytest.approx(r.expected, rel=max(r.rtol, 1e-12))
    checks_table(fp.bullet_checks(rows))  # asserts every row


def test_effect_threshold_and_sentiment(metrics):
    rows = {r.metric: r for r in fp.effects_rows(15, metrics)}
    assert rows["rigid_band"].effect == "decreases" and rows["rigid_band"].sentiment == "negative"
    assert rows["rigid_line"].sentiment == "positive"  # less absolute motion per newton
    assert rows["quasi_static_force"].effect == "stays the same"
    assert rows["quasi_static_force"].sentiment == "neutral"
    # a threshold below the 0.8 % residue turns "stays the same" into a change: can fail
    tight = {r.metric: r for r in fp.effects_rows(15, metrics, threshold=1e-4)}
    assert not tight["quasi_static_force"].agrees
    rows16 = {r.metric: r for r in fp.effects_rows(16, metrics)}
    assert rows16["rigid_band"].sentiment == "positive"


def test_effects_html(metrics):
    rows = fp.effects_rows(15, metrics)
    html = fp.effects_table(rows)._repr_html_()
    assert html.startswith("<table") and html.count("<tr>") == len(rows) + 1
    assert "#cf222e" in html and "#1a7f37" in html and "#0550ae" in html
    assert "http" not in html and "<link" not in html and "class=" not in html
    assert html.count("\u2714") == len(rows)  # every bullet of Fig. 15 reproduces
    assert "does not reproduce" in fp.effects_html(fp.effects_rows(15, metrics, threshold=1e-4))


def test_metrics_markdown(metrics):
    text = fp.metrics_markdown(metrics)
    lines = text.splitlines()
    assert len(lines) == 2 + 10
    assert all(line.count("|") - line.count("\\|") == 7 for line in lines)


def test_scaling_laws():
    assert fp.expected_ratio("rigid_band", 2, 1)[0] == pytest.approx(1 / math.sqrt(2))
    assert fp.expected_ratio("peak_transmissibility", 2, 4)[0] == pytest.approx(0.5)
    assert fp.expected_ratio("peak_compliance", 2, 4)[0] == pytest.approx(0.25)
    assert fp.expected_ratio("rigid_line", 2, 4)[0] == pytest.approx(0.5)
    # base: 200, 551, 1081, 1787 Hz below 2000 Hz; mass x2 adds 1264 and 1889 minus none
    assert fp.expected_ratio("resonances_below", 2, 1)[0] == pytest.approx(5 / 4)
    with pytest.raises(ValueError):
        fp.expected_ratio("no_such_metric", 1, 1)


# -- inertia forces ----------------------------------------------------------------------------
def test_free_beam_constants():
    c = fp.free_beam_constants()
    assert c["floor"] == pytest.approx(5 / 384, rel=1e-9)  # uniform load, simply supported
    assert c["floor_cg"] == pytest.approx(25 / 16, rel=1e-6)
    assert c["force"] == pytest.approx(0.0143055, rel=1e-5)
    shape = fp.free_beam_shape()
    # the flexural shape is free of rigid-body motion: zero mean and zero first moment
    xi = np.linspace(0, 1, 100001)
    s = np.polynomial.polynomial.polyval(xi, shape)
    assert abs(np.trapezoid(s, xi)) < 1e-10 and abs(np.trapezoid(s * (xi - 0.5), xi)) < 1e-10
    # EI w'' = F L xi (1 - xi)^2
    d2 = np.polynomial.polynomial.polyval(xi, np.polynomial.polynomial.polyder(shape, 2))
    np.testing.assert_allclose(d2, xi * (1 - xi) ** 2, atol=1e-14)


def test_quasi_static_theory_matches_the_model(plats):
    f = np.array([0.5, 2.0, 5.0])
    for n in ("base", 15, 16):
        p = plats[n]
        model_floor = p.floor_response(f).relative_displacement()
        model_force = p.force_response(f, 0.0).relative_displacement()
        np.testing.assert_allclose(fp.quasi_static_relative_displacement(p, f, "floor"),
                                   model_floor, rtol=2e-3)
        np.testing.assert_allclose(fp.quasi_static_relative_displacement(p, f, "force"),
                                   model_force, rtol=2e-3)
    # the theory's mass laws are exact: floor x2, force unchanged
    f = np.geomspace(0.1, 100, 7)
    qa = fp.quasi_static_relative_displacement(plats["base"], f, "floor")
    qb = fp.quasi_static_relative_displacement(plats[15], f, "floor")
    np.testing.assert_allclose(qb, 2 * qa, rtol=1e-9)
    qa = fp.quasi_static_relative_displacement(plats["base"], f, "force")
    qb = fp.quasi_static_relative_displacement(plats[15], f, "force")
    np.testing.assert_allclose(qb, qa, rtol=1e-9)
    # above the isolation band: Delta u = c_F F L^3 / EI
    beam = plats["base"].beam
    hi = fp.quasi_static_relative_displacement(plats["base"], [300.0], "force")[0]
    assert hi == pytest.approx(fp.free_beam_constants()["force"] * beam.length**3
                               / beam.bending_stiffness, rel=2e-3)
    with pytest.raises(ValueError):
        fp.quasi_static_relative_displacement(plats["base"], f, "sideways")


def test_inertia_figure(plats):
    f = np.geomspace(0.1, 100, 60)
    c = fp.inertia_curves(f=f)
    fig = fp.inertia_figure(f=f)
    assert len(fig.axes) == 4
    for ax in fig.axes:
        assert_loglog_hz(ax)
        assert ax.get_ylabel()  # every panel labelled, (b) included
    assert "base-case $1/k$" in fig.axes[1].get_ylabel()
    lines = fig.isoplat_lines
    assert lines["floor_base"].get_linewidth() == pytest.approx(fp.LW_BASE)
    # the theory is drawn as markers (visible on top of the thick model lines)
    for key in ("floor_base_qs", "floor_mass_qs", "force_base_qs", "force_mass_qs"):
        assert lines[key].get_linestyle() == "None" and lines[key].get_marker() not in (None, "")
        assert lines[key].get_zorder() > lines["floor_mass"].get_zorder()
    assert lines["floor_base_qs"].get_marker() != lines["floor_mass_qs"].get_marker()
    # markers at a subset of the frequencies, values of the theory there
    fq = c["force_base_qs"][0]
    assert 15 <= fq.size <= 25 and set(fq) <= set(f)
    k = plats["base"].static_stiffness
    theory = fp.quasi_static_relative_displacement(plats["base"], fq, "force")
    np.testing.assert_allclose(c["force_base_qs"][1], k * theory, rtol=1e-12)
    # ratio panels: model / theory, -> 1 at low frequency, the heavier beam departs first
    for kind in ("floor", "force"):
        for name in ("base", "mass"):
            np.testing.assert_allclose(c[f"{kind}_{name}_ratio"][1],
                                       c[f"{kind}_{name}"][1] / _theory(c, kind, name, f, plats),
                                       rtol=1e-12)
            assert abs(c[f"{kind}_{name}_ratio"][1][0] - 1) < 1e-3
        assert c[f"{kind}_mass_ratio"][1][-1] > c[f"{kind}_base_ratio"][1][-1] > 1.1
    # single-mode amplification: 1/(1 - f^2/f1^2) below 0.9 f1, close to the ratio
    f1 = plats["base"].natural_frequencies(1)[0].real
    fa, amp = c["force_base_amp"]
    np.testing.assert_allclose(amp, 1 / (1 - (fa / f1) ** 2), rtol=1e-12)
    assert fa.max() < 0.9 * f1
    np.testing.assert_allclose(amp, c["force_base_ratio"][1][: fa.size], rtol=0.05)
    np.testing.assert_allclose(c["floor_mass"][1][:4], 2 * c["floor_base"][1][:4], rtol=5e-3)
    assert_figure_contract(fig, c)


def _theory(c, kind, name, f, plats):
    p = plats["base"] if name == "base" else plats[15]
    scale = 1.0 if kind == "floor" else plats["base"].static_stiffness
    return scale * fp.quasi_static_relative_displacement(p, f, kind)


def test_cg_factors(plats):
    base = plats["base"]
    floor = fp.cg_factors(base, [0.5, 5.0], "floor")
    # CG-frame reading: the quasi-static closed form 25/16 (uniform load on end supports)
    np.testing.assert_allclose(floor["flexural"], fp.free_beam_constants()["floor_cg"],
                               rtol=2e-3)
    # centre-point reading: the symmetric shape has its extremes at the centre and the ends
    np.testing.assert_allclose(floor["centre"], 1.0, rtol=1e-9)
    force = fp.cg_factors(base, [5.0], "force")
    assert force["flexural"][0] == pytest.approx(fp.free_beam_constants()["force_cg"], rel=0.02)
    assert 1.0 <= force["centre"][0] < 1.05
    # neither reading reaches the paper's factor 2 (which is only an upper bound)
    assert max(floor["flexural"].max(), force["flexural"].max()) < 2.0
    with pytest.raises(ValueError):
        fp.cg_factors(base, [5.0], "sideways")


def test_design_metrics(metrics):
    d = fp.design_metrics()
    assert set(d) == set(fp.DESIGN_CASES)
    # reusing the scenario metrics gives the same numbers as recomputing them
    reused = fp.design_metrics(known=metrics)
    for key in ((1.0, 1.0), (2.0, 2.0), (2.0, 4.0)):
        for name, value in vars(d[key]).items():
            assert getattr(reused[key], name) == pytest.approx(value, rel=1e-9)
    assert reused[1.0, 1.0] is metrics["base"] and reused[2.0, 4.0] is metrics[18]
    # at a fixed EI, doubling the mass: floor-excited peaks x2, force-excited ones unchanged
    # (within the 2 % of dynamic corrections), rigid-body line x1/2, f1 / sqrt(2)
    for s in (1.0, 2.0, 4.0):
        a, b = d[1.0, s], d[2.0, s]
        assert b.peak_transmissibility / a.peak_transmissibility == pytest.approx(2, rel=0.02)
        assert b.peak_relative_floor / a.peak_relative_floor == pytest.approx(2, rel=0.02)
        assert b.peak_compliance / a.peak_compliance == pytest.approx(1, rel=0.02)
        assert b.peak_relative_force / a.peak_relative_force == pytest.approx(1, rel=0.02)
        assert b.rigid_line / a.rigid_line == pytest.approx(0.5, rel=1e-9)
        assert b.first_flexural / a.first_flexural == pytest.approx(1 / math.sqrt(2), rel=2e-3)
    # EI x4 alone beats mass x2 + EI x4 under floor excitation: the paper's "best results"
    assert d[1.0, 4.0].peak_transmissibility < 0.55 * d[2.0, 4.0].peak_transmissibility
    text = fp.design_markdown(d)
    lines = text.splitlines()
    assert len(lines) == 2 + 7
    assert all(line.count("|") - line.count("\\|") == 8 for line in lines)
    assert "EI \u00d74, m \u00d72" in lines[0]


def test_bullet_check_reasons_are_readable(metrics):
    rows = fp.bullet_checks(fp.effects_rows(15, metrics))
    for r in rows:
        assert "_" not in r.reason  # no raw metric names (unbreakable in the table)
        assert "\u00d7" in r.reason


def test_similarity_residuals(plats):
    f = np.geomspace(0.1, 2000, 50)
    fr = np.geomspace(0.1, 2000, 15)
    same = fp.similarity_residuals(plats["base"], plats[17], f, fr)
    assert max(same.values()) < 1e-8
    other = fp.similarity_residuals(plats["base"], plats[15], f, fr)
    assert other["transmissibility"] > 0.1 and other["compliance"] > 0.1


# -- Fig. 19: table thickness ------------------------------------------------------------------
def test_sandwich_table_numbers():
    t = fp.sandwich_table(0.203)
    assert t.face_distance == pytest.approx(0.203 - 0.0048)
    assert t.face_mass == pytest.approx(2 * 7850 * 0.0048 * 1.22 * 2.44)
    assert t.core_mass == pytest.approx(160 * (0.203 - 0.0096) * 1.22 * 2.44)
    # 2 mm steel side panels of the full height around the perimeter: ~23 kg at 203 mm
    assert t.side_mass == pytest.approx(7850 * 0.002 * 0.203 * 2 * (2.44 + 1.22))
    assert 23.0 < t.side_mass < 23.6
    assert t.mass == pytest.approx(t.face_mass + t.core_mass + t.side_mass)
    assert fp.sandwich_table(0.203, edge_mass=5.0).mass == pytest.approx(t.mass + 5.0)
    assert t.bending_stiffness == pytest.approx(200e9 * 0.0048 * 1.22 * t.face_distance**2 / 2)
    # f1 of the Beam (bending_stiffness=EI) against the closed form
    f1 = BETA1**2 / (2 * math.pi * 2.44**2) * math.sqrt(t.bending_stiffness * 2.44 / t.mass)
    assert t.f1 == pytest.approx(f1, rel=1e-9)
    thin, thick = fp.paper_tables().values()
    assert thick.side_mass / thin.side_mass == pytest.approx(305 / 203)  # sides grow with H
    assert thick.bending_stiffness / thin.bending_stiffness == pytest.approx(
        (0.3002 / 0.1982) ** 2, rel=1e-9)
    assert 1.0 < thick.mass / thin.mass < 1.5  # mass grows less than EI: super-structural
    # core shear modulus proportional to the core density: 1 GPa at 160 kg/m^3
    assert t.core_shear_modulus == pytest.approx(1e9)
    assert fp.sandwich_table(0.203, core_density=240).core_shear_modulus == pytest.approx(1.5e9)
    assert fp.sandwich_table(0.203, core_shear_modulus=3e9).core_shear_modulus == 3e9
    assert 0.5 < fp.shear_factor(thin) < 1.0
    assert fp.shear_factor(thin) == fp.shear_factor(thin, 1e9)
    assert fp.shear_factor(thick) < fp.shear_factor(thin)
    assert fp.shear_factor(thin, 2e9) > fp.shear_factor(thin)
    for tab in (thin, thick):
        assert tab.f1_shear == pytest.approx(tab.f1 * fp.shear_factor(tab), rel=1e-12)
        # Dunkerley: 1/f^2 = 1/f_bending^2 + 1/f_shear^2, an independent route
        fs = fp.shear_frequency(tab)
        assert tab.f1_shear == pytest.approx((tab.f1**-2 + fs**-2) ** -0.5, rel=1e-9)
    md = fp.sandwich_markdown(fp.paper_tables())
    assert "f1" in md and "sides" in md and "core shear" in md
    assert "core shear" not in fp.sandwich_markdown(fp.paper_tables(), shear=False)


def test_denser_core():
    t = fp.sandwich_table(0.203)
    d = fp.denser_core(t, 2.0)
    assert d.core_mass == pytest.approx(2 * t.core_mass)
    assert d.core_shear_modulus == pytest.approx(2 * t.core_shear_modulus)
    assert d.bending_stiffness == t.bending_stiffness
    # Bernoulli-Euler: f1 falls as sqrt(m/m'); with the stiffer core the fall is smaller
    eb = d.f1 / t.f1
    assert eb == pytest.approx(math.sqrt(t.mass / d.mass), rel=1e-9)
    shear = d.f1_shear / t.f1_shear
    assert eb < shear < 1.0  # the deterioration holds, but is smaller
    # a core that got heavier but not stiffer in shear loses more
    same_g = dataclasses.replace(t, core_density=2 * t.core_density)
    assert same_g.f1_shear / t.f1_shear < shear


def test_fig19():
    f = np.geomspace(1, 2000, 60)
    c = fp.fig19_curves(f=f)
    iso = ip.PneumaticIsolator(1.0, 16.0, 0.02)
    peaks = fp.fig19_peaks()
    for name, t in fp.paper_tables().items():
        p = ip.Platform(t.beam, iso)
        np.testing.assert_allclose(c[f"t{name}"][1], np.abs(p.compliance(f, [0.0])[:, 0]),
                                   rtol=1e-13)  # m/N, not referred to 1/k
        np.testing.assert_allclose(c[f"rigid_{name}"][1],
                                   np.abs(p.rigid().compliance(f, [0.0])[:, 0]), rtol=1e-13)
        # the shear marker: a vertical at the shear-corrected f1, below the plotted peak
        fx, fy = c[f"shear_{name}"]
        np.testing.assert_allclose(fx, t.f1_shear, rtol=1e-12)
        assert fx[0] < 0.9 * peaks[name][0]
        assert fy[0] == fp.FIG19_YMIN and fy[1] == pytest.approx(peaks[name][1])
    fig = fp.fig19(f=f)
    ax = fig.axes[0]
    assert_loglog_hz(ax)
    assert "m/N" in ax.get_ylabel()
    lines = fig.isoplat_lines
    assert lines["t305"].get_linewidth() == pytest.approx(plotting.LW_FLEXIBLE)
    assert lines["rigid_203"].get_linewidth() == pytest.approx(plotting.LW_RIGID)
    assert lines["shear_203"].get_marker() == "v"
    assert "core shear" in lines["shear_305"].get_label()
    assert_figure_contract(fig, c)


def test_fig19_peak_follows_modal_estimate():
    """Peak corner compliance ~ 1/(m_k w1^2 eta), m_k = m/4: 4 L^3 / (beta1^4 EI eta)."""
    iso = ip.PneumaticIsolator(1.0, 16.0, 0.02)
    for t in fp.paper_tables().values():
        p = ip.Platform(t.beam, iso)
        _, peak = studies.resonance_peak(
            lambda f, p=p: np.abs(p.compliance(f, [0.0])[:, 0]), 0.8 * t.f1, 1.2 * t.f1)
        est = 4 * t.length**3 / (BETA1**4 * t.bending_stiffness * t.loss_factor)
        assert peak == pytest.approx(est, rel=0.01)


def test_fig19_peaks_are_the_compliance_maxima():
    peaks = fp.fig19_peaks()
    c = fp.fig19_curves(f=np.linspace(200, 400, 2001))
    for name, (fpk, val) in peaks.items():
        assert val >= c[f"t{name}"][1].max() * (1 - 1e-9)
        assert abs(fpk - fp.paper_tables()[name].f1) < 2.0
