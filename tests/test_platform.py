"""Physics checks of the flexible platform that do not need a second implementation."""

import functools

import numpy as np
import pytest
from scipy.optimize import brentq

import isoplat as ip
from isoplat import krylov

from helpers import L, M, rel_err

X = np.linspace(0.0, L, 25)


def test_static_floor_is_exactly_rigid(plat, odd_plat):
    for p in (plat, odd_plat):
        T = p.transmissibility([0.0], X)
        np.testing.assert_allclose(T, 1.0, rtol=0, atol=1e-13)


def test_static_compliance_end_force_is_rigid_tilt(plat):
    # the force acts right over the isolator at x = 0: no bending moment anywhere
    C = plat.compliance([0.0], X, at=0.0)[0]
    np.testing.assert_allclose(C, (1 - X / L) / plat.static_stiffness, rtol=1e-12, atol=1e-18)


def test_static_compliance_interior_force(plat, beam):
    a = 0.3 * L
    b = L - a
    k = plat.static_stiffness
    EI = beam.complex_bending_stiffness
    x = X[X <= a]
    springs = (b / L) / k * (1 - x / L) + (a / L) / k * (x / L)
    bending = b * x * (L**2 - b**2 - x**2) / (6 * L * EI)  # simply supported, point load
    C = plat.compliance([0.0], x, at=a)[0]
    np.testing.assert_allclose(C, springs + bending, rtol=1e-12)


def test_continuous_at_zero_frequency(plat, odd_plat):
    for p in (plat, odd_plat):
        for resp in (p.floor_response, functools.partial(p.force_response, at=0.7)):
            # the isolators' damping makes the response move linearly in f: (R-1) omega tau
            u = resp([0.0, 1e-12]).displacement(X)
            assert rel_err(u[1:], u[:1]) < 1e-10


@pytest.mark.parametrize("a, b", [(0.0, L), (0.0, 0.5), (0.7, 2.1), (1.2, 1.2001)])
def test_reciprocity(odd_plat, freqs, a, b):
    cab = odd_plat.compliance(freqs, [a], at=b)[:, 0]
    cba = odd_plat.compliance(freqs, [b], at=a)[:, 0]
    np.testing.assert_allclose(cab, cba, rtol=1e-9, atol=1e-22)


def test_symmetry_floor_excites_only_symmetric_modes(plat, freqs):
    r = plat.floor_response(freqs)
    u = r.displacement(X)
    np.testing.assert_allclose(u, u[:, ::-1], rtol=1e-11, atol=0)
    slope_mid = r.slope([L / 2])[:, 0]
    # quasi-static slopes are tiny next to u / L, so measure against both
    scale = np.maximum(np.max(np.abs(r.slope(X)), axis=1), np.max(np.abs(u), axis=1) / L)
    assert np.all(np.abs(slope_mid) <= 1e-12 * scale)
    # antisymmetric modes (2nd, 4th) leave no mark: response at f2 lies between its neighbours
    f2 = plat.natural_frequencies(2)[1].real
    t = np.abs(plat.transmissibility([0.98 * f2, f2, 1.02 * f2], [0.0])[:, 0])
    assert t[1] < max(t[0], t[2]) * 1.001


def test_mirror_force(plat, freqs):
    c0 = plat.compliance(freqs, X, at=0.0)
    cL = plat.compliance(freqs, X, at=L)
    np.testing.assert_allclose(c0, cL[:, ::-1], rtol=1e-10, atol=1e-22)


@pytest.mark.parametrize("at", [0.0, 0.45, 1.2, L])
def test_damping_never_creates_energy(odd_plat, plat, freqs, at):
    # power delivered by a unit force = -omega Im(u(at)) / 2 >= 0 for e^{+i omega t}
    for p in (odd_plat, plat):
        c = p.compliance(freqs, [at], at=at)[:, 0]
        assert np.all(c.imag <= 1e-15 * np.abs(c))


def test_no_damping_no_dissipation(beam):
    undamped = ip.Platform(ip.Beam(M, L, f1=200.0, loss_factor=0.0), ip.PneumaticIsolator(tau=0.0))
    f = np.linspace(0.5, 3000, 777)
    c = undamped.compliance(f, [0.0, 0.9], at=0.0)
    assert np.max(np.abs(c.imag) / np.abs(c)) < 1e-10


def test_non_dimensional_form(iso, freqs):
    """Transmissibility and k * compliance depend on f0, R, tau, f1, eta and x/L only."""
    xi = np.linspace(0, 1, 13)
    out = []
    for m, length in [(M, L), (37.0, 0.61)]:
        p = ip.Platform(ip.Beam(m, length, f1=200.0, loss_factor=0.01), iso)
        out.append((p.transmissibility(freqs, xi * length),
                    p.static_stiffness * p.compliance(freqs, xi * length, at=0.0)))
    assert rel_err(out[0][0], out[1][0]) < 1e-11
    assert rel_err(out[0][1], out[1][1]) < 1e-11


def test_stiff_beam_tends_to_rigid(iso):
    stiff = ip.Platform(ip.Beam(M, L, f1=2e7, loss_factor=0.01), iso)
    f = np.logspace(-2, 3, 200)
    for a in (0.0, 0.8):
        flex = stiff.compliance(f, X, at=a)
        rig = stiff.rigid().compliance(f, X, at=a)
        assert rel_err(flex, rig) < 1e-6
    assert rel_err(stiff.transmissibility(f, X), stiff.rigid().transmissibility(f, X)) < 1e-6


def test_high_frequency_limit_semi_infinite_beam(iso):
    """f -> infinity: waves die out before the far end; end compliance -> -(1+i)/(EI kappa^3)."""
    beam = ip.Beam(M, L, f1=200.0, loss_factor=0.2)
    p = ip.Platform(beam, iso)
    f = np.array([2e4, 5e4, 2e5])
    c = p.compliance(f, [0.0], at=0.0)[:, 0]
    kappa = beam.frequency_parameter(f) / L
    semi = -(1 + 1j) / (beam.complex_bending_stiffness * kappa**3)
    err = np.abs(c / semi - 1)
    assert err[-1] < 1e-4 and err[0] > err[-1]


def test_rigid_tends_to_free_body_line(plat):
    f = np.array([1e2, 1e3, 1e4])
    rig = plat.rigid().compliance(f, [0.0, L / 2, L], at=0.0)
    free = ip.free_body_compliance(plat.beam, f, [0.0, L / 2, L], at=0.0)
    err = np.max(np.abs(rig / free - 1), axis=1)
    assert err[-1] < 1e-6
    assert err[0] > err[1] > err[2]  # converges like (f0/f)^2 times R


def test_derived_eq10_equals_rigid_solver(plat, freqs):
    iso = plat.isolator
    eq10 = ip.end_force_compliance(freqs, X, f0=iso.f0, R=iso.R, tau=iso.tau, length=L,
                                   static_stiffness=plat.static_stiffness)
    np.testing.assert_allclose(eq10, plat.rigid().compliance(freqs, X, at=0.0), rtol=1e-12,
                               atol=1e-15 / plat.static_stiffness)


def test_static_end_compliance_is_one_over_k(plat):
    c = plat.rigid().compliance([0.0], [0.0])[0, 0]
    assert c * plat.static_stiffness == pytest.approx(1.0, abs=1e-14)


def test_mode_shapes_alternate_symmetry(plat):
    roots = plat.natural_frequencies(4)
    x = np.array([0.0, 0.3 * L, 0.7 * L, L])
    for n, fr in enumerate(roots, start=1):
        phi = plat.mode_shape(fr, x)
        sign = 1 if n % 2 == 1 else -1
        np.testing.assert_allclose(phi[::-1], sign * phi, atol=1e-9)
        assert np.max(np.abs(plat.mode_shape(fr, np.linspace(0, L, 401)))) == pytest.approx(1.0)


def test_modes_are_roots(plat):
    fr = plat.natural_frequencies(2)[0]
    # response to a force grows without bound as f approaches the (complex) root
    c = plat.compliance([fr.real], [0.0])[0, 0]
    c_far = plat.compliance([0.8 * fr.real], [0.0])[0, 0]
    assert abs(c) > 20 * abs(c_far)
    with pytest.raises(ValueError, match="not a natural frequency"):
        plat.mode_shape(0.9 * fr, [0.0])


def test_rigid_body_roots_satisfy_flexible_and_rigid_equations(plat):
    flex = plat.rigid_body_frequencies()
    rig = plat.rigid().rigid_body_frequencies()
    assert flex.shape == rig.shape == (2, 3)
    # flexibility barely moves the isolation roots (f1 / f0 = 200)
    np.testing.assert_allclose(flex, rig, rtol=5e-3)
    np.testing.assert_allclose(plat.nominal_rigid_body_frequencies(), [1.0, np.sqrt(3.0)],
                               rtol=1e-12)
    assert np.all(flex.imag > 0)  # every isolation root decays


def test_modal_loss_factor_is_beam_loss_factor(plat):
    fr = plat.natural_frequencies(3)
    assert np.all(fr.imag > 0)
    np.testing.assert_allclose(2 * fr.imag / fr.real, 0.01, rtol=0.02)


def test_flexural_displacement_has_no_rigid_part(odd_plat):
    r = odd_plat.force_response(np.array([0.0, 3.0, 150.0, 700.0]), at=0.5)
    x = np.linspace(0, L, 2001)
    w = r.flexural_displacement(x)
    wts = np.full(x.size, x[1] - x[0])
    wts[[0, -1]] *= 0.5
    mean = (w * wts).sum(1) / L
    first = (w * (x - L / 2) * wts).sum(1) / L
    scale = np.max(np.abs(w), axis=1)
    assert np.all(np.abs(mean) < 1e-6 * scale)
    assert np.all(np.abs(first) < 1e-6 * scale * L)


def test_contact_positions_are_general(beam, iso):
    p = ip.Platform(beam, iso, isolator_positions=(0.4, 2.0))
    assert p.isolator_loads[0] == pytest.approx(M * (2.0 - 1.2) / 1.6)
    # Isolators at the nodes of the first free-free mode do not touch it: its frequency
    # stays at f1, while isolators at the ends raise it by ~0.16 Hz (K near 200 Hz ~ R K_L).
    b1 = ip.free_free_roots(1)[0]
    c = -krylov.U(b1) / krylov.V(b1)  # C2/C1 of the free-free mode (eq. 20)
    xi = brentq(lambda t: krylov.S(b1 * t) + c * krylov.T(b1 * t), 0.1, 0.4)
    nodes = np.array([xi, 1 - xi]) * L
    at_nodes = ip.Platform(beam, iso, isolator_positions=nodes)
    end = ip.Platform(beam, iso)
    f1 = beam.free_free_frequencies(1)[0] * np.sqrt(1 + 0.01j)
    assert abs(at_nodes.natural_frequencies(1)[0] - f1) < 2e-4
    assert abs(end.natural_frequencies(1)[0] - f1) > 0.1
    # the second (antisymmetric) mode still feels isolators away from its nodes
    f2 = beam.free_free_frequencies(2)[1] * np.sqrt(1 + 0.01j)
    assert abs(at_nodes.natural_frequencies(2)[1] - f2) > 0.005


@pytest.mark.parametrize(
    "call, word",
    [
        (lambda p: p.transmissibility([float("nan")], [0.0]), "f "),
        (lambda p: p.transmissibility([-1.0], [0.0]), ">= 0"),
        (lambda p: p.transmissibility([1.0], [L * 1.01]), "x "),
        (lambda p: p.transmissibility([1.0], [-0.1]), "x "),
        (lambda p: p.compliance([1.0], [0.0], at=3.0), "at"),
        (lambda p: p.natural_frequencies(0), "n "),
        (lambda p: p.modal_mass(1, at=-1.0), "at"),
        (lambda p: p.floor_response([1.0]).derivative([0.0], 4), "order"),
    ],
)
def test_bad_platform_input(plat, call, word):
    with pytest.raises(ValueError, match=word):
        call(plat)


@pytest.mark.parametrize(
    "kwargs, word",
    [
        ({"mass": -1.0, "length": L, "f1": 200.0}, "mass"),
        ({"mass": 0.0, "length": L, "f1": 200.0}, "mass"),
        ({"mass": M, "length": 0.0, "f1": 200.0}, "length"),
        ({"mass": M, "length": L, "f1": -200.0}, "f1"),
        ({"mass": M, "length": L, "f1": 200.0, "loss_factor": -0.1}, "loss_factor"),
        ({"mass": M, "length": L}, "exactly one"),
        ({"mass": M, "length": L, "f1": 200.0, "bending_stiffness": 1e6}, "exactly one"),
        ({"mass": M, "length": L, "bending_stiffness": float("nan")}, "bending_stiffness"),
    ],
)
def test_bad_beam_input(kwargs, word):
    with pytest.raises(ValueError, match=word):
        ip.Beam(**kwargs)


def test_bad_platform_construction(beam, iso):
    with pytest.raises(ValueError, match="isolator_positions"):
        ip.Platform(beam, iso, isolator_positions=(0.0, 3.0))
    with pytest.raises(ValueError, match="exactly 2"):
        ip.Platform(beam, iso, isolator_positions=(0.0, 1.0, 2.0))
    with pytest.raises(ValueError, match="tips over"):
        ip.Platform(beam, iso, isolator_positions=(0.0, 0.5))
    with pytest.raises(ValueError, match="damper position"):
        ip.Platform(beam, iso, dampers=[ip.TunedMassDamper(1.0, 100.0, 0.1, at=5.0)])
    with pytest.raises(ValueError, match="beam"):
        ip.Platform("beam", iso)


def test_roots_with_strongly_coupled_dampers(plat, beam, iso):
    """Dampers tuned to mode 1 split it far from 200 Hz; continuation still finds true roots."""
    from isoplat.validation.mpref import mp_natural_frequency

    d0 = ip.tune_absorber(plat, 0.025 * M, 1, 0.0)
    dl = ip.tune_absorber(plat, 0.025 * M, 1, L)
    p = ip.Platform(beam, iso, dampers=[d0, dl])
    roots = p.natural_frequencies(2)
    kw = dict(
        mass=M, length=L, bending_stiffness=beam.bending_stiffness, loss_factor=0.01,
        isolators=[(x, *prm) for x, prm in zip(p.isolator_positions, p.isolator_parameters)],
        dampers=[(d.at, d.mass, d.frequency, d.loss_factor) for d in p.dampers],
    )
    for r in roots:
        ref = complex(mp_natural_frequency(r * (1 + 1e-7), dps=30, **kw))
        assert abs(r - ref) < 1e-9 * abs(ref)
    assert abs(roots[0] - plat.natural_frequencies(1)[0]) > 10  # strongly moved by the dampers
    assert roots[0].imag / roots[0].real > 0.05  # and heavily damped


def test_rigid_body_frequencies_without_orifice_damping(beam):
    # tau = 0: K = K_L at every frequency, so the isolation modes are undamped pairs at f0 and
    # sqrt(3) f0 on a rigid beam; the relaxation root i/(2 pi tau) is at infinity.
    p = ip.Platform(beam, ip.PneumaticIsolator(f0=1.0, R=16.0, tau=0.0))
    rigid = p.rigid().rigid_body_frequencies()
    np.testing.assert_allclose(rigid[:, :2].real, [[-1.0, 1.0], [-3**0.5, 3**0.5]], rtol=1e-12)
    assert np.all(np.isinf(rigid[:, 2].imag))
    flex = p.rigid_body_frequencies()
    # the beam bends a little under its own inertia: slightly lower, lightly damped (eta)
    lower = rigid[:, 1].real
    assert np.all((flex[:, 1].real < lower) & (flex[:, 1].real > 0.999 * lower))
    assert np.all((flex[:, :2].imag > 0) & (flex[:, :2].imag < 1e-5))
    np.testing.assert_allclose(flex[:, 0], -flex[:, 1].conj(), rtol=1e-15)
