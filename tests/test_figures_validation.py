import numpy as np
import pytest

from isoplat import plotting
from isoplat.figures import validation as fv
from isoplat.validation.mpref import mp_platform_response


def test_accuracy_curves_show_textbook_breakdown_and_closed_form_accuracy():
    plat = fv.paper_platform()
    f = np.array([10.0, 1000.0, 20000.0])
    c = fv.accuracy_curves(plat, f, dps=25)
    assert set(c) == {"floor", "force", "force_interior", "textbook"}
    for key in ("floor", "force", "force_interior"):
        assert np.all(c[key][1] < 1e-12), key
    assert c["textbook"][1][0] < 1e-12
    assert c["textbook"][1][-1] > 1e10  # not clipped at 1: the true error at 20 kHz
    fig = fv.accuracy_figure(c)
    assert set(fig.isoplat_lines) == {"floor", "force", "force_interior", "textbook"}
    lines = fig.isoplat_lines
    assert lines["floor"].get_linewidth() > lines["textbook"].get_linewidth()
    np.testing.assert_array_equal(fig.isoplat_lines["force"].get_ydata(), c["force"][1])
    np.testing.assert_array_equal(fig.isoplat_lines["textbook"].get_ydata(), c["textbook"][1])
    assert fig.axes[0].get_ylim()[1] > c["textbook"][1].max()  # the unclipped error is shown
    assert "Hz" in fig.axes[0].get_xlabel() and fig.axes[0].get_xscale() == "log"


def test_accuracy_grid_contains_the_resonances_and_an_interior_force():
    plat = fv.paper_platform()
    f, is_res = fv.accuracy_frequencies(plat)
    fr = plat.natural_frequencies(30).real
    fr = fr[fr < 5e4]
    np.testing.assert_array_equal(np.sort(f[is_res]), fr)
    assert np.all(np.diff(f) > 0) and np.sum(~is_res) == 36
    assert 0.0 < fv.FORCE_AT[1] < 1.0
    # at resonances (where the response is ~100 times larger) the solver stays at rounding
    c = fv.accuracy_curves(plat, fr[[0, 5, 20]])
    for key in ("floor", "force", "force_interior"):
        assert np.all(c[key][1] < 1e-12), key
    # the interior force really is an interior force: not the end compliance
    x = fv.XI * plat.beam.length
    at = fv.FORCE_AT[1] * plat.beam.length
    ref = mp_platform_response(plat, fr[:1], x, excitation="force", at=at, dps=25)
    end = plat.compliance(fr[:1], x, at=0.0)
    assert np.max(np.abs(ref - end)) > 0.1 * np.max(np.abs(end))


def test_textbook_breakdown():
    b = fv.textbook_breakdown()
    assert 2.5e3 < b["frequency"] < 5e3 and 18 < b["beta"] < 22
    assert b["error"] >= 1.0
    # the digits go at two cosh-cancellations' rate, 2 log10(e) per unit of beta
    assert b["digits_per_beta"] == pytest.approx(2 * np.log10(np.e), rel=0.1)
    # below, the error is still small
    lower = fv.accuracy_curves(None, np.array([b["frequency"] / 1.5]))["textbook"][1][0]
    assert lower < 0.5
    with pytest.raises(ValueError):
        fv.textbook_breakdown(f_lo=10.0, f_hi=100.0)


def test_drive_point_loss_is_positive_and_not_vacuous():
    plat = fv.paper_platform()
    f, q = fv.drive_point_loss(plat)
    assert np.all(f > 0) and np.all(q > 0)
    assert 1e-3 < q.min() < 1e-2  # 2.8e-3 at ~61 Hz: a real margin, not a trivial zero
    # an active (negative) damper would fail: the same measure of -C* is negative
    c = plat.compliance(f, [0.0])[:, 0].conj()
    assert np.all(-c.imag / np.abs(c) < 0)


def test_convergence_is_fourth_order():
    c = fv.convergence_curves(meshes=(16, 32, 64))
    for n, e in c.values():
        order = np.log(e[:-1] / e[1:]) / np.log(n[1:] / n[:-1])
        assert np.all((order > 3.7) & (order < 4.3))
    fig = fv.convergence_figure(c)
    assert "h^4" in fig.isoplat_lines
    plotting.png_bytes(fig)


def test_root_table_three_ways_agree():
    for _, closed, mp_root, fe in fv.root_table(n=2, n_elements=128):
        assert abs(closed - mp_root) < 1e-9 * closed
        assert abs(closed - fe) < 1e-6 * closed
