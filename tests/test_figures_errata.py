"""Errata appendix helpers: each number against an independent route (closed form, modal model)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import isoplat as ip
from isoplat.figures import beam as B
from isoplat.figures import errata as E
from isoplat.figures import parameters as P


@pytest.fixture(scope="module")
def plat():
    return B.paper_platform()


# -- markdown_table ---------------------------------------------------------------------------
def test_markdown_table_layout():
    text = E.markdown_table(["a", "b"], [["1", "$x$"], ["two\nlines", " y "]])
    assert text.splitlines() == [
        "| a | b |",
        "| --- | --- |",
        "| 1 | $x$ |",
        "| two lines | y |",
    ]


def test_markdown_table_refuses_bad_cells():
    with pytest.raises(ValueError, match=r"\|"):
        E.markdown_table(["a"], [["$|T|$"]])
    with pytest.raises(ValueError, match="cells"):
        E.markdown_table(["a", "b"], [["only one"]])
    with pytest.raises(ValueError):
        E.markdown_table([], [])


# -- eq. (10) ---------------------------------------------------------------------------------
def test_eq10_kwargs(plat):
    kw = E.eq10_kwargs(plat)
    assert kw["f0"] == pytest.approx(1.0, rel=1e-12)
    assert (kw["R"], kw["tau"]) == (16.0, 0.02)
    assert kw["length"] == plat.beam.length
    assert kw["static_stiffness"] == pytest.approx(plat.static_stiffness, rel=1e-14)
    assert E.eq10_kwargs(plat, tau=1e-3)["tau"] == 1e-3


def test_eq10_consequences_closed_forms(plat):
    c = E.eq10_consequences(plat)
    # statics: both forms give 1/k at the drive point; at the CG the printed rocking term
    # 3((1 - 1/2)/2 - 1/2)/3 = -1/4 survives, the derived one vanishes (1/2 left: bounce)
    assert c["static_end"] == pytest.approx((1.0, 1.0), rel=1e-12)
    assert c["static_cg"] == pytest.approx((0.25, 0.5), rel=1e-12)
    # high frequency: derived -> the free rigid-body line, printed -> half of it
    assert c["high_frequency"] == pytest.approx((0.5, 1.0), rel=1e-5)
    printed, derived = c["peaks"]
    assert printed == pytest.approx([1.0], rel=1e-3)
    assert derived == pytest.approx([1.0, math.sqrt(3.0)], rel=1e-3)


def test_eq10_peaks_follow_the_bounce_frequency():
    p = ip.Platform(ip.Beam(300.0, 2.4, f1=200.0, loss_factor=0.01),
                    ip.PneumaticIsolator(f0=1.5, R=16.0, tau=0.02))
    printed, derived = E.eq10_consequences(p)["peaks"]
    assert printed.size == 1 and derived.size == 2
    assert derived[1] == pytest.approx(math.sqrt(3.0), rel=1e-3)


# -- rigid band -------------------------------------------------------------------------------
# -- relative motion --------------------------------------------------------------------------
def test_resonance_ratios_follow_mode_shapes(plat):
    r = E.resonance_ratios(plat)
    diam1, centre1 = B.mode_shape_ratios(1)
    diam2, _ = B.mode_shape_ratios(2)
    assert r["floor_edge"] == pytest.approx(diam1, rel=5e-3)
    assert r["floor_centre"] == pytest.approx(diam1 / centre1, rel=5e-3)
    assert r["force_mode1"] == pytest.approx(diam1, rel=5e-3)
    assert r["force_mode2"] == pytest.approx(diam2, rel=5e-3)
    assert diam2 == pytest.approx(2.0, rel=1e-6)


def test_quasi_static_ratios_against_inertia_theory(plat):
    f = np.array([2.0, 5.0])
    q = B.quasi_static_ratios(plat, f)
    for kind in ("floor", "force"):
        r = plat.floor_response(f) if kind == "floor" else plat.force_response(f, 0.0)
        u0 = np.abs(r.displacement([0.0])[:, 0])
        expected = B.quasi_static_relative_displacement(plat, f, kind) / u0
        np.testing.assert_allclose(q[kind], expected, rtol=2e-3)
    # the bending stays while the absolute motion rolls off: the ratio grows ~ f^2
    q2 = B.quasi_static_ratios(plat, [2.0, 20.0])
    for kind in ("floor", "force"):
        assert q2[kind][1] / q2[kind][0] > 40.0


def test_cg_factors(plat):
    # chapter 4's function, in the reading the errata row quotes (motion in the CG frame)
    f_1 = plat.natural_frequencies(1)[0].real
    c = {kind: P.cg_factors(plat, [5.0, f_1], kind)["flexural"] for kind in ("floor", "force")}
    const = P.free_beam_constants()
    assert c["floor"][0] == pytest.approx(25 / 16, rel=1e-3)
    assert const["floor_cg"] == pytest.approx(25 / 16, rel=1e-9)
    assert c["force"][0] == pytest.approx(const["force_cg"], rel=0.02)
    diam1, _ = B.mode_shape_ratios(1)
    # at the resonance the shape is mode 1: diameter over the largest deviation (the end)
    assert c["floor"][1] == pytest.approx(diam1, rel=5e-3)
    for v in c.values():
        assert np.all(v <= 2.0 + 1e-12) and np.all(v >= 1.0)
