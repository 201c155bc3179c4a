"""Every number the paper states, computed from its inputs and compared.

Paper inputs: f0 = 1 Hz, R = 16, tau = 0.02 s, f1 = 200 Hz, eta = 0.01, dampers of 2.5 % of
the mass. Where the model disagrees with the paper, the test asserts what the model gives and
says why; no parameter is tuned to force agreement. The same checks are tabulated in the book.
"""

import math

import numpy as np
import pytest

import isoplat as ip
from isoplat import studies

from helpers import L, M


def peak(fun, lo, hi):
    return studies.resonance_peak(fun, lo, hi)


# -- section A / B: isolator and rigid platform ----------------------------------------------
def test_isolation_onset_is_1_9_f0_not_1_4_f0(iso):
    """Paper: 'isolation takes place at frequencies higher than, approximately, 1.4 f0'.

    Does not reproduce: 1.4 f0 (sqrt 2) holds for an undamped isolator; the paper's own
    two-chamber isolator (R = 16, tau = 0.02 s) is stiffer above f0 and isolates from 1.90 f0.
    """
    assert studies.isolation_onset(iso) == pytest.approx(1.904, abs=1e-3)
    undamped = ip.PneumaticIsolator(f0=1.0, R=16.0, tau=0.0)
    assert studies.isolation_onset(undamped) == pytest.approx(math.sqrt(2), rel=1e-9)


def test_shallow_peak_near_f0(iso):
    """Paper: 'no isolation below that frequency and even a shallow peak at f = f0'."""
    f, t = peak(lambda f: np.abs(iso.transmissibility(f)), 0.1, 5.0)
    assert 0.8 < f < 1.0  # 0.873 Hz: the peak sits slightly below f0
    assert 1.1 < t < 1.3  # 1.196: shallow indeed


def test_rigid_resonances_1_and_1_7_hz(plat):
    """Paper: resonances 'placed, according to (10), at, approximately, 1 Hz and 1.7 Hz'.

    The undamped rigid-body frequencies on K_L are exactly f0 and sqrt(3) f0. With the
    isolators of eq. (4) the roots are overdamped, and the compliance of Fig. 6 has no
    local maximum at all between 0.05 and 20 Hz (partly reproduces: see errata).
    """
    np.testing.assert_allclose(plat.nominal_rigid_body_frequencies(), [1.0, 1.732], atol=5e-4)
    roots = plat.rigid().rigid_body_frequencies()
    assert np.allclose(roots[0].real, 0.0, atol=1e-9)  # bounce: three real decay rates
    f = np.geomspace(0.05, 20, 4000)
    c = np.abs(plat.rigid().compliance(f, [0.0])[:, 0])
    assert not np.any((c[1:-1] > c[:-2]) & (c[1:-1] > c[2:]))


def test_moment_of_inertia_eq9(beam):
    assert beam.moment_of_inertia == pytest.approx(M * L**2 / 12)


# -- section B: flexural beam --------------------------------------------------------------
def test_free_free_roots():
    """Paper: beta1 ~ 4.730, beta2 ~ 7.853, beta3 ~ 10.996; then (2n+1) pi / 2."""
    b = ip.free_free_roots(3)
    np.testing.assert_allclose(b, [4.730, 7.853, 10.996], atol=5e-4)
    assert abs(ip.free_free_roots(6)[-1] - 13 * math.pi / 2) < 1e-5


def test_first_three_frequencies(beam):
    """Paper: 'The first three natural frequencies ... at 200 Hz, 551 Hz and 1081 Hz.'"""
    np.testing.assert_allclose(beam.free_free_frequencies(3), [200, 551, 1081], atol=0.5)


def test_kr0(plat):
    """Paper: k_r(0) = (f0/f1)^2 beta1^4 / 2 ~ 6.257e-3 (eq. 24)."""
    kr0 = plat.relative_stiffness([0.0])[0, 0].real
    assert kr0 == pytest.approx(6.257e-3, abs=5e-7)
    assert kr0 == pytest.approx((1 / 200) ** 2 * ip.free_free_roots(1)[0] ** 4 / 2, rel=1e-12)


def test_supported_roots_within_0_01_hz(beam):
    """Paper: roots of eq. (25) 'almost identical (within 0.01 Hz)' with those of eq. (20).

    Reproduces with the static stiffness K_L: +0.0100 Hz at 200 Hz. Not with the stiffness the
    isolators actually have at 200 Hz (Re K ~ R K_L, which Fig. 8 says it plots): +0.16 Hz.
    """
    undamped = ip.Beam(M, L, f1=200.0)
    ff = undamped.free_free_frequencies(3)
    static = ip.Platform(undamped, ip.PneumaticIsolator(tau=0.0)).natural_frequencies(3)
    shift = static.real - ff
    assert np.all(shift > 0) and shift[0] == pytest.approx(0.0100, abs=5e-5)
    assert np.all(shift <= 0.0100 + 5e-6)
    real_k = ip.Platform(undamped, ip.PneumaticIsolator(f0=4.0, tau=0.0))  # K = R K_L = 16 K_L
    assert real_k.natural_frequencies(1)[0].real - ff[0] == pytest.approx(0.160, abs=2e-3)
    dynamic = ip.Platform(undamped, ip.PneumaticIsolator()).natural_frequencies(1)
    assert dynamic[0].real - ff[0] == pytest.approx(0.160, abs=2e-3)


def test_two_extra_roots_are_the_rigid_body_roots(plat):
    """Paper: 'two additional complex roots ... practically coincident with ... rigid body'."""
    np.testing.assert_allclose(plat.rigid_body_frequencies(),
                               plat.rigid().rigid_body_frequencies(), rtol=5e-3)


def test_rigid_body_band_is_56_hz_not_150_hz(plat):
    """Paper: rigid-body behaviour 'up to about 150 Hz'.

    Does not reproduce on a quantitative criterion: the end compliance departs from the rigid
    one by 10 % at 56 Hz, by 3 dB at 90 Hz and by 6 dB at 111 Hz; the end transmissibility by
    10 % at 30 Hz (the first mode has a modal mass of only m/4 at the ends). What lies near
    150 Hz is the drive-point antiresonance (138 Hz), where the ratio goes through zero.
    """
    rig = plat.rigid()

    def flex_c(f):
        return plat.compliance(f, [0.0])[:, 0]

    def rig_c(f):
        return rig.compliance(f, [0.0])[:, 0]

    assert studies.rigid_band_limit(flex_c, rig_c, 200.0) == pytest.approx(56.0, abs=0.5)
    assert studies.rigid_band_limit(flex_c, rig_c, 200.0, math.sqrt(2) - 1) == pytest.approx(
        103.2, abs=0.5)
    # The level criterion, checked against its definition on a dense grid: below the returned
    # frequency the two stay within the level; at it the ratio is exactly 10^(-dB/20) (the
    # drive-point ratio is real and < 1 below f1, so the departure is downwards).
    anti = studies.resonance_peak(lambda f: 1.0 / np.abs(flex_c(f)), 100.0, 190.0)[0]
    prev = 0.0
    for db in (3.0, 6.0):
        f_db = studies.rigid_band_limit(flex_c, rig_c, 200.0, decibels=db)
        g = np.geomspace(0.1, f_db, 4000)[:-1]
        level = 20 * np.log10(np.abs(flex_c(g) / rig_c(g)))
        assert np.all(np.abs(level) < db)
        ratio = flex_c(np.array([f_db])) / rig_c(np.array([f_db]))
        assert abs(ratio[0]) == pytest.approx(10 ** (-db / 20), rel=1e-9)
        assert prev < f_db < anti < 150.0
        prev = f_db
    with pytest.raises(ValueError, match="decibels"):
        studies.rigid_band_limit(flex_c, rig_c, 200.0, decibels=-3.0)


def test_relative_displacement_almost_twice_absolute(plat):
    """Paper: at the flexural resonance 'relative displacement reaches almost twice the
    absolute resonance response' (floor, Fig. 12) and, under force, almost twice at 200 Hz and
    about twice at 551 Hz (Fig. 14). Model: 1.61, 1.61 and 2.00 (the edge response is the
    absolute reference; against the centre it would be 2.65)."""
    du = peak(lambda f: plat.floor_response(f).relative_displacement(), 150, 260)[1]
    t = peak(lambda f: np.abs(plat.transmissibility(f, [0.0])[:, 0]), 150, 260)[1]
    assert du / t == pytest.approx(1.607, abs=0.005)
    for lo, hi, ratio in [(150, 260, 1.607), (450, 650, 2.0)]:
        duf = peak(lambda f: plat.force_response(f, 0.0).relative_displacement(), lo, hi)[1]
        c = peak(lambda f: np.abs(plat.compliance(f, [0.0])[:, 0]), lo, hi)[1]
        assert duf / c == pytest.approx(ratio, abs=0.01)


def test_quasi_static_bending_much_smaller_than_motion(plat):
    """Paper: quasi-static deformations are 'orders of magnitude smaller than absolute
    displacements away from the flexural resonances' -- true below ~5 Hz; at 20 Hz the ratio
    is 1/15 (floor) and 1/58 (force)."""
    f = np.array([2.0, 20.0])
    for r in (plat.floor_response(f), plat.force_response(f, 0.0)):
        ratio = r.relative_displacement() / np.abs(r.displacement([0.0])[:, 0])
        assert ratio[0] < 1e-2 and ratio[1] < 0.1


# -- section C: mass and stiffness -----------------------------------------------------------
@pytest.fixture(scope="module")
def metrics(beam, iso, plat):
    k = plat.static_stiffness
    cases = {
        "base": beam,
        "mass": beam.scaled(mass=2),
        "stiffness": beam.scaled(stiffness=2),
        "structural": beam.scaled(mass=2, stiffness=2),
        "super": beam.scaled(mass=2, stiffness=4),
    }
    return {n: studies.platform_metrics(ip.Platform(b, iso), k) for n, b in cases.items()}


def _ratio(metrics, case, name):
    return getattr(metrics[case], name) / getattr(metrics["base"], name)


def test_fig15_nonstructural_mass(metrics):
    """Bullets of Fig. 15: rigid range contracts, more resonances, floor bending and floor
    resonance up (x2), rigid-body line down (x1/2), force bending and resonance the same."""
    r = lambda n: _ratio(metrics, "mass", n)  # noqa: E731
    assert r("rigid_band") == pytest.approx(1 / math.sqrt(2), rel=0.01)
    assert metrics["mass"].resonances_below > metrics["base"].resonances_below
    assert r("quasi_static_floor") == pytest.approx(2.0, rel=0.02)
    assert r("peak_transmissibility") == pytest.approx(2.0, rel=0.02)
    assert r("rigid_line") == pytest.approx(0.5, rel=1e-3)
    assert r("quasi_static_force") == pytest.approx(1.0, abs=0.02)
    assert r("peak_compliance") == pytest.approx(1.0, abs=0.02)


def test_fig16_bending_stiffness(metrics):
    r = lambda n: _ratio(metrics, "stiffness", n)  # noqa: E731
    assert r("rigid_band") == pytest.approx(math.sqrt(2), rel=0.01)
    for n in ("quasi_static_floor", "peak_transmissibility", "quasi_static_force",
              "peak_compliance"):
        assert r(n) == pytest.approx(0.5, rel=0.02)
    assert r("rigid_line") == pytest.approx(1.0, rel=1e-12)


def test_fig17_structural_mass(metrics):
    """Mass and stiffness x2: floor response identical (paper: 'no new graph'), force halves."""
    r = lambda n: _ratio(metrics, "structural", n)  # noqa: E731
    for n in ("rigid_band", "quasi_static_floor", "peak_transmissibility",
              "peak_relative_floor", "first_flexural"):
        assert r(n) == pytest.approx(1.0, rel=1e-9)
    for n in ("rigid_line", "quasi_static_force", "peak_compliance"):
        assert r(n) == pytest.approx(0.5, rel=0.02)


def test_fig18_super_structural_mass(metrics):
    r = lambda n: _ratio(metrics, "super", n)  # noqa: E731
    assert r("rigid_band") > 1.3
    for n in ("quasi_static_floor", "peak_transmissibility"):
        assert r(n) == pytest.approx(0.5, rel=0.02)
    for n in ("rigid_line",):
        assert r(n) == pytest.approx(0.5, rel=1e-3)
    for n in ("quasi_static_force", "peak_compliance"):
        assert r(n) == pytest.approx(0.25, rel=0.02)


# -- section D: tuned mass dampers -----------------------------------------------------------
def test_modal_mass_quarter(plat):
    """Paper: 'Direct calculation (omitted here) gives effective modal masses m_k = 0.25 m'."""
    for mode in (1, 2):
        for at in (0.0, L):
            assert plat.modal_mass(mode, at=at) / M == pytest.approx(0.25, abs=5e-4)


def test_damper_tuning_182_501_039(plat):
    """Paper: mu = 0.1; f_a = 182 Hz (first), 501 Hz (second); eta_a = 0.39 (eq. 32)."""
    m_a = 0.025 * M
    d1 = ip.tune_absorber(plat, m_a, mode=1, at=0.0)
    d2 = ip.tune_absorber(plat, m_a, mode=2, at=L)
    assert m_a / plat.modal_mass(1, 0.0) == pytest.approx(0.1, abs=2e-4)
    assert round(d1.frequency) == 182
    assert round(d2.frequency) == 501
    assert round(d1.loss_factor, 2) == 0.39 and round(d2.loss_factor, 2) == 0.39


@pytest.fixture(scope="module")
def damped(beam, iso, plat):
    m_a = 0.025 * M
    first0 = ip.tune_absorber(plat, m_a, 1, 0.0)
    first_l = ip.tune_absorber(plat, m_a, 1, L)
    second_l = ip.tune_absorber(plat, m_a, 2, L)
    return {
        "base": plat,
        "both_first": ip.Platform(beam, iso, dampers=[first0, first_l]),
        "split": ip.Platform(beam, iso, dampers=[first0, second_l]),
    }


def _peaks(p, k):
    t1 = peak(lambda f: np.abs(p.transmissibility(f, [0.0])[:, 0]), 150, 260)[1]
    c1 = peak(lambda f: k * np.abs(p.compliance(f, [0.0])[:, 0]), 150, 260)[1]
    c2 = peak(lambda f: k * np.abs(p.compliance(f, [0.0])[:, 0]), 450, 650)[1]
    return t1, c1, c2


def test_dampers_both_on_first_mode(damped):
    """Paper: first peak 'reduced almost 20 times (Fig. 21), however, the second peak stays
    almost the same'. Model: 25x (transmissibility), 28x (compliance); the second compliance
    peak is halved by the dampers' loss (partly reproduces)."""
    k = damped["base"].static_stiffness
    t1, c1, c2 = _peaks(damped["base"], k)
    d1, e1, e2 = _peaks(damped["both_first"], k)
    assert t1 / d1 == pytest.approx(25.2, abs=0.3)
    assert c1 / e1 == pytest.approx(28.1, abs=0.3)
    assert c2 / e2 == pytest.approx(2.03, abs=0.05)


def test_dampers_split(damped):
    """Paper (Fig. 22): 'both resonances are suppressed, but to a lesser extent'."""
    k = damped["base"].static_stiffness
    t1, c1, c2 = _peaks(damped["base"], k)
    d1, e1, e2 = _peaks(damped["split"], k)
    b1, f1, _ = _peaks(damped["both_first"], k)
    assert c1 / e1 == pytest.approx(20.0, abs=0.3)
    assert c2 / e2 == pytest.approx(13.9, abs=0.3)
    assert e1 > f1 and d1 > b1  # the first peak is suppressed less than with both dampers on it


def test_dampers_retune_isolators(damped):
    """Paper: isolators adjust to the added weight of dampers to keep the bouncing frequency."""
    p = damped["both_first"]
    assert p.supported_mass == pytest.approx(1.05 * M)
    assert p.nominal_rigid_body_frequencies()[0] == pytest.approx(1.0, rel=1e-12)
