"""The live explorers, driven without a browser: set a control, compare the drawn data with
the library's numbers for the same parameters."""

import subprocess
import sys

import numpy as np
import pytest

import isoplat as ip
from isoplat import explore


def paper():
    return ip.Platform(ip.Beam(300.0, 2.4, f1=200.0, loss_factor=0.01), ip.PneumaticIsolator())


def test_isolator_explorer_follows_the_library():
    ex = explore.isolator_explorer(n=300)
    ex.set(f0=1.5, R=8.0, tau=0.05)
    f, y = ex.plotted("isolator")
    iso = ip.PneumaticIsolator(f0=1.5, R=8.0, tau=0.05)
    np.testing.assert_allclose(y, np.abs(iso.transmissibility(f)), rtol=1e-12)
    fp, yp = ex.plotted("peak")
    assert yp[0] == pytest.approx(np.abs(iso.transmissibility(fp))[0], rel=1e-12)
    # legend labels no longer quote the base-case values
    assert "16" not in ex.figure.isoplat_lines["isolator"].get_label()


def test_rigid_explorer_follows_the_library():
    ex = explore.rigid_explorer(n=200)
    ex.set(R=4.0)
    f, y = ex.plotted("supported_mid")
    p = ip.Platform(paper().beam, ip.PneumaticIsolator(R=4.0))
    expected = p.static_stiffness * np.abs(p.rigid().compliance(f, [1.2], at=0.0)[:, 0])
    np.testing.assert_allclose(y, expected, rtol=1e-12)


@pytest.mark.parametrize("excitation", ["floor", "force"])
def test_beam_explorer_follows_the_library(excitation):
    ex = explore.beam_explorer(n=300)
    ex.set(f1=350.0, eta=0.03, excitation=excitation, x=0.25, at=0.6)
    f, y = ex.plotted("flexible")
    base = paper()
    beam = ip.Beam(300.0, 2.4, f1=350.0, loss_factor=0.03)
    p = ip.Platform(beam, base.isolator)
    if excitation == "floor":
        expected = np.abs(p.transmissibility(f, [0.6])[:, 0])
        rigid = np.abs(p.rigid().transmissibility(f, [0.6])[:, 0])
    else:
        k = base.static_stiffness
        expected = k * np.abs(p.compliance(f, [0.6], at=1.44)[:, 0])
        rigid = k * np.abs(p.rigid().compliance(f, [0.6], at=1.44)[:, 0])
    np.testing.assert_allclose(y, expected, rtol=1e-10)
    np.testing.assert_allclose(ex.plotted("rigid")[1], rigid, rtol=1e-12)


def test_mass_stiffness_explorer_follows_the_library():
    ex = explore.mass_stiffness_explorer(n=200, n_relative=60)
    ex.set(mass=2.0, stiffness=4.0)
    base = paper()
    p = ip.Platform(base.beam.scaled(mass=2.0, stiffness=4.0), base.isolator)
    f, y = ex.plotted("c_modified")
    np.testing.assert_allclose(
        y, base.static_stiffness * np.abs(p.compliance(f, [0.0], at=0.0)[:, 0]), rtol=1e-12)
    f, y = ex.plotted("b_modified")
    refined = p.floor_response(f).relative_displacement()
    # the live panels use grid maxima: never above (to rounding: under floor motion du is a
    # difference of amplitudes near 1), and within 1e-2 of the refined value
    assert np.all(y <= refined * (1 + 1e-8))
    assert np.max(1 - y / refined) < 1e-2
    # the base case did not move
    fb, yb = ex.plotted("c_base")
    np.testing.assert_allclose(
        yb, base.static_stiffness * np.abs(base.compliance(fb, [0.0])[:, 0]), rtol=1e-12)


def test_damper_explorer_follows_the_library():
    ex = explore.damper_explorer(n=300)
    ex.set(mass_percent=1.0, tuning=1.05, eta=0.3, x=0.1, layout="mode 1 and mode 2")
    base = paper()
    L = 2.4
    d = []
    for at, mode in ((0.24, 1), (2.16, 2)):
        ratio, _ = ip.optimal_absorber(3.0 / base.modal_mass(mode, at=at))
        d.append(ip.TunedMassDamper(3.0, 1.05 * ratio * base.natural_frequencies(2)[mode - 1].real,
                                    0.3, at))
    p = ip.Platform(base.beam, base.isolator, dampers=d)
    f, y = ex.plotted("compliance_damped")
    np.testing.assert_allclose(
        y, base.static_stiffness * np.abs(p.compliance(f, [0.0], at=0.0)[:, 0]), rtol=1e-10)
    assert L == base.beam.length


def test_controls_validate_and_reset():
    ex = explore.isolator_explorer(n=100)
    with pytest.raises(ValueError, match="R must lie"):
        ex.set(R=0.5)
    with pytest.raises(ValueError, match="unknown control"):
        ex.set(mass=2.0)
    ex.set(R=4.0)
    ex.set(**{c.name: c.value for c in ex.controls})
    f, y = ex.plotted("isolator")
    np.testing.assert_allclose(y, np.abs(ip.PneumaticIsolator().transmissibility(f)), rtol=1e-12)


def test_widget_view_and_static_fallback():
    ex = explore.rigid_explorer(n=100)
    bundle = ex._repr_mimebundle_()
    assert "application/vnd.jupyter.widget-view+json" in bundle
    # what a page without a kernel shows: one line (the chapter draws the figure itself)
    assert "image/png" not in bundle
    assert "kernel" in bundle["text/plain"] and ex.title in bundle["text/markdown"]
    before = ex._image.value
    ex.set(f0=2.0)
    assert ex._image.value != before  # the live image is redrawn from the new data


def test_library_imports_without_ipywidgets():
    code = (
        "import sys; sys.modules['ipywidgets'] = None\n"
        "import numpy as np, isoplat as ip\n"
        "from isoplat import explore\n"
        "ex = explore.isolator_explorer(n=50)\n"
        "ex.set(R=4.0)\n"
        "print(ex._repr_mimebundle_().keys())\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert "image/png" in out.stdout and "widget-view" not in out.stdout


def test_live_curves_resolve_the_flexural_peaks():
    # a plain 2000-point log grid shows the 200 Hz peak 7 % low; the live grid must not
    from isoplat import studies

    for f1 in (200.0, 330.0):
        ex = explore.beam_explorer()
        ex.set(f1=f1)
        f, y = ex.plotted("flexible")
        p = ip.Platform(ip.Beam(300.0, 2.4, f1=f1, loss_factor=0.01), ip.PneumaticIsolator())
        exact = studies.resonance_peak(
            lambda g, p=p: np.abs(p.transmissibility(g, [0.0])[:, 0]), 0.8 * f1, 1.2 * f1)[1]
        assert np.max(y[(f > 0.8 * f1) & (f < 1.2 * f1)]) == pytest.approx(exact, rel=1e-3)
