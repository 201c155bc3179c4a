import numpy as np
import pytest

import isoplat as ip

from helpers import L, M


def test_dynamic_stiffness_limits():
    d = ip.TunedMassDamper(mass=7.5, frequency=182.0, loss_factor=0.39)
    w = 2 * np.pi * np.array([1e-3, 1e5])
    K = d.dynamic_stiffness(w / (2 * np.pi))
    # far below tuning the damper is a rigid mass, far above it is its spring k_a (1 + i eta)
    assert K[0] == pytest.approx(-7.5 * w[0] ** 2, rel=1e-9)
    k_a = 7.5 * (2 * np.pi * 182.0) ** 2
    assert K[1] == pytest.approx(k_a * (1 + 0.39j), rel=1e-5)


def test_damper_never_creates_energy():
    d = ip.TunedMassDamper(mass=2.0, frequency=50.0, loss_factor=0.2)
    f = np.logspace(-2, 4, 500)
    assert np.all(d.dynamic_stiffness(f).imag >= 0)  # power absorbed = omega Im(K_a)|u|^2 / 2


def test_undamped_damper_is_lossless_and_blocks_at_tuning():
    d = ip.TunedMassDamper(mass=2.0, frequency=50.0, loss_factor=0.0)
    f = np.array([10.0, 49.0, 51.0, 300.0])
    assert np.all(d.dynamic_stiffness(f).imag == 0)
    # antiresonance of the attachment: |K_a| -> infinity at the tuning frequency
    assert abs(d.dynamic_stiffness([49.999])[0]) > 1e4 * abs(d.dynamic_stiffness([10.0])[0])


def test_optimal_absorber_eq32():
    ratio, eta = ip.optimal_absorber(0.1)
    assert ratio == pytest.approx(1 / 1.1)
    assert eta == pytest.approx(np.sqrt(3.2 * 0.1 / 2.1))
    r, e = ip.optimal_absorber(np.array([0.01, 0.1]))
    assert r.shape == e.shape == (2,)
    with pytest.raises(ValueError, match="mass_ratio"):
        ip.optimal_absorber(0.0)


def test_tune_absorber_uses_the_computed_modal_mass(plat):
    d = ip.tune_absorber(plat, 0.025 * M, mode=1, at=L / 2)
    mu = 0.025 * M / plat.modal_mass(1, at=L / 2)
    assert d.frequency == pytest.approx(plat.natural_frequencies(1)[0].real / (1 + mu))
    assert d.at == L / 2


def test_damper_on_platform_suppresses_its_mode(plat, beam, iso):
    d = ip.tune_absorber(plat, 0.025 * M, mode=1, at=0.0)
    damped = ip.Platform(beam, iso, dampers=[d])
    f = np.linspace(190, 210, 801)
    before = np.abs(plat.compliance(f, [0.0])[:, 0]).max()
    after = np.abs(damped.compliance(f, [0.0])[:, 0]).max()
    assert after < before / 5


@pytest.mark.parametrize(
    "kwargs, word",
    [
        ({"mass": 0.0, "frequency": 100.0}, "mass"),
        ({"mass": 1.0, "frequency": -1.0}, "frequency"),
        ({"mass": 1.0, "frequency": 100.0, "loss_factor": -0.1}, "loss_factor"),
        ({"mass": 1.0, "frequency": 100.0, "at": float("nan")}, "at"),
    ],
)
def test_bad_damper_input(kwargs, word):
    with pytest.raises(ValueError, match=word):
        ip.TunedMassDamper(**kwargs)


# -- the one-degree-of-freedom system eq. (32) is derived for ---------------------------------
def _two_dof_compliance(g, mu, r, eta, eta_p=0.0):
    """K X / F from the 2x2 matrix equations (M = K = 1), not from the condensed formula."""
    out = []
    for gi in np.atleast_1d(g):
        w2 = gi**2
        ka = mu * r**2 * (1 + 1j * eta)  # damper spring, k_a = m_a omega_a^2
        A = np.array([[1 + 1j * eta_p + ka - w2, -ka], [-ka, ka - mu * w2]])
        out.append(np.linalg.solve(A, [1.0, 0.0])[0])
    return np.array(out)


def test_single_dof_compliance_is_the_two_dof_system():
    g = np.array([0.0, 0.3, 0.9, 0.95, 1.0, 1.1, 2.5])
    for mu, r, e, ep in ((0.1, 0.91, 0.39, 0.0), (0.05, 1.02, 0.1, 0.02)):
        np.testing.assert_allclose(ip.absorber.single_dof_compliance(g, mu, r, e, ep),
                                   _two_dof_compliance(g, mu, r, e, ep), rtol=1e-12)
    assert ip.absorber.single_dof_compliance(0.0, 0.1, 0.9, 0.4) == pytest.approx(1.0)


@pytest.mark.parametrize("mu", [0.025, 0.1, 0.2])
def test_fixed_points_do_not_depend_on_the_loss_factor(mu):
    for r in (1 / (1 + mu), 0.95):
        g, h = ip.absorber.fixed_points(mu, r)
        assert g[0] < r < g[1] or g[0] < 1 < g[1]
        for eta in (0.05, 0.3, 1.5):
            np.testing.assert_allclose(
                np.abs(ip.absorber.single_dof_compliance(g, mu, r, eta)), h, rtol=1e-9
            )
        # elsewhere the curves do depend on eta
        c = [abs(ip.absorber.single_dof_compliance(1.0, mu, r, e)) for e in (0.05, 0.3)]
        assert abs(c[0] - c[1]) > 0.1 * c[1]
    g, h = ip.absorber.fixed_points(mu, 1 / (1 + mu))
    np.testing.assert_allclose(h, np.sqrt(1 + 2 / mu), rtol=1e-12)  # equal heights
    assert abs(np.diff(ip.absorber.fixed_points(mu, 0.95)[1])[0]) > 0.05  # mistuned: unequal


@pytest.mark.parametrize("mu", [0.025, 0.1, 0.2])
def test_fixed_point_loss_factors_give_eq32(mu):
    e1, e2 = ip.absorber.fixed_point_loss_factors(mu)
    assert e1 < e2
    assert (e1**2 + e2**2) / 2 == pytest.approx(ip.optimal_absorber(mu)[1] ** 2, rel=1e-12)
    r = 1 / (1 + mu)
    g, _ = ip.absorber.fixed_points(mu, r)

    def slope(gi, eta, h=1e-6):
        c = lambda x: abs(ip.absorber.single_dof_compliance(x, mu, r, eta)) ** 2  # noqa: E731
        return (c(gi + h) - c(gi - h)) / (2 * h)

    # flat at the lower point with eta_1, at the upper one with eta_2, not the other way round
    scale = np.sqrt(1 + 2 / mu) ** 2
    assert abs(slope(g[0], e1)) < 1e-6 * scale and abs(slope(g[1], e2)) < 1e-6 * scale
    assert abs(slope(g[0], e2)) > 1e-2 * scale and abs(slope(g[1], e1)) > 1e-2 * scale
    with pytest.raises(ValueError, match="mass_ratio"):
        ip.absorber.fixed_point_loss_factors(-0.1)


@pytest.mark.parametrize("kw, name", [
    ({"mass_ratio": -0.1}, "mass_ratio"), ({"frequency_ratio": 0.0}, "frequency_ratio"),
    ({"loss_factor": float("nan")}, "loss_factor"), ({"g": [1.0, float("nan")]}, "g"),
])
def test_single_dof_model_rejects_bad_input(kw, name):
    from isoplat.absorber import single_dof_compliance

    args = {"g": [0.5, 1.0], "mass_ratio": 0.1, "frequency_ratio": 0.9, "loss_factor": 0.39}
    args.update(kw)
    with pytest.raises(ValueError, match=name):
        single_dof_compliance(**args)
