"""High-precision checks: the mpmath transfer-matrix reference against itself, against the
paper's end-supported formulas (eqs. 27-28) and against the closed-form library.

The reference (:mod:`isoplat.validation.mpref`) is built from the problem data alone; the
library is only asked for its answers, and its derived parameters (EI0, load-following K_L)
are checked separately against values computed here from first principles.
"""

from __future__ import annotations

import functools
import math

import mpmath as mp
import numpy as np
import pytest

import isoplat as ip
from isoplat.validation import mpref

# ---------------------------------------------------------------------------------------------
# problem data (paper defaults, section B; dampers as in section D)
# ---------------------------------------------------------------------------------------------

MASS = 300.0
LENGTH = 2.4
F1 = 200.0
ETA = 0.01
F0, R_ISO, TAU = 1.0, 16.0, 0.02
TMD_MASS, TMD_FREQ, TMD_ETA = 7.5, 182.0, 0.39
OFF_POSITIONS = (0.2 * LENGTH, 0.9 * LENGTH)  # (0.48, 2.16) m
FORCE_AT = 0.7

FREQS = (
    0.0, 1e-3, 0.1, 1.0, 1.7, 10.0, 150.0, 199.9, 200.0, 200.1,
    551.0, 1081.0, 2000.0, 5000.0, 10000.0, 20000.0, 50000.0,
)  # fmt: skip
XS = (0.0, 0.13 * LENGTH, 0.5 * LENGTH, LENGTH)
XS_FORCE = (*XS, FORCE_AT)

LIB_RTOL = 1e-10
# Known roots of cosh(b) cos(b) = 1 (independent expectations, standard tables).
FREE_FREE_ROOTS = (4.730040744862704, 7.853204624095838, 10.99560783800167)

OMEGA0 = 2.0 * math.pi * F0


@functools.cache
def _beta1_float() -> float:
    return float(mpref.mp_free_free_roots(1, dps=30)[0])


def _ei0() -> float:
    """EI0 = m L^3 (2 pi f1)^2 / beta1^4 (paper, after eq. 20)."""
    return MASS * LENGTH**3 * (2.0 * math.pi * F1) ** 2 / _beta1_float() ** 4


def _lever_k_l(positions, dampers) -> tuple[float, float]:
    """Load-following K_L of two isolators from lever statics of beam + dampers."""
    total = MASS + sum(m for _, m in dampers)
    x_cg = (MASS * LENGTH / 2.0 + sum(x * m for x, m in dampers)) / total
    x1, x2 = positions
    share1 = total * (x2 - x_cg) / (x2 - x1)
    share2 = total * (x_cg - x1) / (x2 - x1)
    return share1 * OMEGA0**2, share2 * OMEGA0**2


def _config(name: str) -> dict:
    """Reference problem data for the three platforms, built without the library."""
    if name == "paper":
        positions, dampers = (0.0, LENGTH), ()
    elif name == "tmd":
        positions = (0.0, LENGTH)
        dampers = ((0.0, TMD_MASS), (LENGTH, TMD_MASS))
    elif name == "offset":
        positions, dampers = OFF_POSITIONS, ()
    else:  # pragma: no cover - test bug
        raise KeyError(name)
    k_l = _lever_k_l(positions, dampers)
    return dict(
        mass=MASS,
        length=LENGTH,
        bending_stiffness=_ei0(),
        loss_factor=ETA,
        isolators=tuple((p, k, R_ISO, TAU) for p, k in zip(positions, k_l, strict=True)),
        dampers=tuple((x, m, TMD_FREQ, TMD_ETA) for x, m in dampers),
    )


CONFIGS = ("paper", "tmd", "offset")


@functools.cache
def _ref(name: str, excitation: str, at: float, derivative: int, xs: tuple) -> np.ndarray:
    return mpref.mp_response(
        FREQS, xs, excitation=excitation, at=at, derivative=derivative, dps=30, **_config(name)
    )


def _platform(name: str):
    # Imported here, not at module level, so the reference's own tests run even while the
    # library is still being written; the library tests then fail (not skip) on import.
    import isoplat as ip

    iso = ip.PneumaticIsolator(f0=F0, R=R_ISO, tau=TAU)
    beam = ip.Beam(mass=MASS, length=LENGTH, f1=F1, loss_factor=ETA)
    if name == "paper":
        return ip.Platform(beam, iso)
    if name == "tmd":
        dampers = [
            ip.TunedMassDamper(mass=TMD_MASS, frequency=TMD_FREQ, loss_factor=TMD_ETA, at=0.0),
            ip.TunedMassDamper(mass=TMD_MASS, frequency=TMD_FREQ, loss_factor=TMD_ETA, at=LENGTH),
        ]
        return ip.Platform(beam, iso, dampers=dampers)
    if name == "offset":
        return ip.Platform(beam, iso, isolator_positions=OFF_POSITIONS)
    raise KeyError(name)  # pragma: no cover


def _rel_err(got, ref, *, scale: str = "entry", floor=None) -> np.ndarray:
    """|got - ref| / denominator, per entry.

    ``scale="entry"``: denominator |ref| (entry-wise relative error).
    ``scale="row"``: denominator max_x |ref| at the same frequency, for fields that can have a
    legitimate zero at some x (see the callers). ``floor`` (per frequency) bounds the
    denominator from below for fields that vanish identically at some frequency.
    """
    got = np.asarray(got, dtype=complex)
    ref = np.asarray(ref, dtype=complex)
    assert got.shape == ref.shape, (got.shape, ref.shape)
    if scale == "entry":
        den = np.abs(ref)
    else:
        den = np.broadcast_to(np.abs(ref).max(axis=1, keepdims=True), ref.shape)
    if floor is not None:
        den = np.maximum(den, np.asarray(floor, dtype=float)[:, None])
    den = np.maximum(den, np.finfo(float).tiny)
    return np.abs(got - ref) / den


def _assert_close(got, ref, xs, what, **kw):
    err = _rel_err(got, ref, **kw)
    if np.all(err <= LIB_RTOL):
        return
    lines = [f"{what}: max rel err {err.max():.3e} > {LIB_RTOL:g}"]
    for i, j in zip(*np.nonzero(err > LIB_RTOL), strict=True):
        lines.append(
            f"  f={FREQS[i]:g} Hz x={xs[j]:.6g} m  lib={complex(got[i, j]):.16e}  "
            f"ref={complex(ref[i, j]):.16e}  err={err[i, j]:.2e}"
        )
        if len(lines) > 25:
            lines.append("  ...")
            break
    pytest.fail("\n".join(lines))


# ---------------------------------------------------------------------------------------------
# internal consistency of the reference
# ---------------------------------------------------------------------------------------------


def test_free_free_roots_known_values():
    roots = mpref.mp_free_free_roots(3)
    for got, want in zip(roots, FREE_FREE_ROOTS, strict=True):
        assert abs(float(got) - want) <= 1e-14 * want
    with mp.workdps(60):
        for b in mpref.mp_free_free_roots(5, dps=60):
            assert abs(mp.cosh(b) * mp.cos(b) - 1) < mp.mpf(10) ** -50
    # subsequent roots approach (2n + 1) pi / 2 (paper, after eq. 20)
    b5 = mpref.mp_free_free_roots(5)[-1]
    assert abs(float(b5) - 11 * math.pi / 2) < 1e-6


@functools.lru_cache(maxsize=1)
def _exact_paper_data():
    """EI0 and K_L carried at 60 digits so the two routes see identical input."""
    with mp.workdps(60):
        beta1 = mpref.mp_free_free_roots(1, dps=60)[0]
        m, length = mp.mpf(MASS), mp.mpf(LENGTH)
        ei0 = m * length**3 * (2 * mp.pi * F1) ** 2 / beta1**4
        k_l = m * (2 * mp.pi * F0) ** 2 / 2
    return ei0, k_l


def test_transfer_matrix_equals_paper_eq_27_28():
    """Two methods, one problem: the general transfer-matrix solve and the paper's eq. 28."""
    ei0, k_l = _exact_paper_data()
    isolators = ((0.0, k_l, R_ISO, TAU), (LENGTH, k_l, R_ISO, TAU))
    freqs = [f for f in FREQS if f > 0]  # eq. 28 is singular at beta = 0
    tm = mpref.mp_response_mp(
        freqs, XS, mass=MASS, length=LENGTH, bending_stiffness=ei0, loss_factor=ETA,
        isolators=isolators, dps=40,
    )  # fmt: skip
    paper = mpref._paper_transmissibility_mp(
        freqs, XS, f0=F0, R=R_ISO, tau=TAU, f1=F1, eta=ETA, length=LENGTH, dps=40
    )
    for i, f in enumerate(freqs):
        for j, x in enumerate(XS):
            rel = abs(tm[i][j] - paper[i][j]) / abs(paper[i][j])
            assert rel < mp.mpf(10) ** -30, (f, x, rel)
    # the float wrapper is the same numbers
    arr = mpref.mp_paper_transmissibility(freqs[:3], XS, f0=F0, R=R_ISO, tau=TAU, f1=F1,
                                          eta=ETA, length=LENGTH)  # fmt: skip
    assert np.allclose(arr, np.array(paper[:3], dtype=complex), rtol=1e-15, atol=0)


@pytest.mark.parametrize("name", CONFIGS)
def test_static_floor_response_is_rigid_translation(name):
    """At f = 0 a floor displacement lifts the whole platform: u = u0, u' = 0."""
    cfg = _config(name)
    u = mpref.mp_response_mp([0.0], XS, dps=50, **cfg)[0]
    du = mpref.mp_response_mp([0.0], XS, derivative=1, dps=50, **cfg)[0]
    for v, s in zip(u, du, strict=True):
        assert abs(v - 1) < mp.mpf(10) ** -40
        assert abs(s) < mp.mpf(10) ** -40


def test_precision_is_self_consistent_at_high_beta():
    """Raising dps changes nothing in the first ~dps digits, even at beta ~ 75."""
    cfg = _config("tmd")
    for kw in (dict(excitation="floor"), dict(excitation="force", at=FORCE_AT, derivative=2)):
        lo = mpref.mp_response_mp([1e-3, 1081.0, 50000.0], XS, dps=40, **cfg, **kw)
        hi = mpref.mp_response_mp([1e-3, 1081.0, 50000.0], XS, dps=70, **cfg, **kw)
        for rlo, rhi in zip(lo, hi, strict=True):
            scale = max(abs(v) for v in rhi)
            for a, b in zip(rlo, rhi, strict=True):
                assert abs(a - b) <= mp.mpf(10) ** -38 * scale


def test_symmetry_and_reciprocity():
    cfg = _config("tmd")
    xs = (0.0, 0.3, 0.7, LENGTH - 0.7, LENGTH - 0.3, LENGTH)
    freqs = (0.5, 180.0, 551.0, 3000.0)
    # symmetric platform, symmetric floor input -> u(x) = u(L - x); only to ~1e-13 because the
    # float mirror points L - x are themselves rounded
    t = mpref.mp_response(freqs, xs, **cfg)
    assert np.allclose(t, t[:, ::-1], rtol=1e-13, atol=0)
    # Maxwell-Betti: u(a) due to F at b equals u(b) due to F at a, for any support layout
    cfg = _config("offset")
    g_a = mpref.mp_response(freqs, (0.3,), excitation="force", at=1.9, **cfg)
    g_b = mpref.mp_response(freqs, (1.9,), excitation="force", at=0.3, **cfg)
    assert np.allclose(g_a, g_b, rtol=1e-25, atol=0)


def test_low_frequency_matches_rigid_body_transmissibility():
    """Below the flexural range the beam moves as the rigid body of paper eq. (5)."""
    f = np.array([0.3, 1.0, 1.7, 5.0])
    w = 2 * np.pi * f
    rigid = 1.0 / (1.0 - (w / OMEGA0) ** 2 * (1 + 1j * w * TAU) / (1 + 1j * R_ISO * w * TAU))
    t = mpref.mp_response(f, XS, **_config("paper"))
    # flexibility corrections are O((f/f1)^2 ...) and O(k_r), well under 1e-2 here
    assert np.allclose(t, rigid[:, None], rtol=1e-2, atol=0)


def test_free_free_natural_frequency_is_exact():
    """No supports: f_n sqrt(1 + i eta) exactly, since only omega^2 / (1 + i eta) enters."""
    ei0, _ = _exact_paper_data()
    for n, beta in enumerate(mpref.mp_free_free_roots(3, dps=60), start=1):
        with mp.workdps(60):
            f_n = mp.mpf(F1) * (beta / mpref.mp_free_free_roots(1, dps=60)[0]) ** 2
        guess = complex(f_n) * 1.001
        fr = mpref.mp_natural_frequency(
            guess, mass=MASS, length=LENGTH, bending_stiffness=ei0, loss_factor=ETA,
            isolators=(), dps=40,
        )  # fmt: skip
        with mp.workdps(40):
            want = f_n * mp.sqrt(1 + mp.mpc(0, ETA))
            assert abs(fr - want) / abs(want) < mp.mpf(10) ** -30, n
    # the paper's 200 / 551 / 1081 Hz
    assert [round(float(F1 * (b / FREE_FREE_ROOTS[0]) ** 2)) for b in FREE_FREE_ROOTS] == [
        200, 551, 1081,
    ]  # fmt: skip


def test_supported_natural_frequencies_match_paper_statements():
    """Eq. 25 with the static stiffness K_L: roots within ~0.01 Hz of free-free; bounce and
    rocking roots near f0 and sqrt(3) f0 (rigid beam, eqs. 7-9)."""
    cfg = _config("paper")
    cfg["isolators"] = tuple((p, k, 1.0, 0.0) for p, k, _, _ in cfg["isolators"])
    cfg["loss_factor"] = 0.0
    for guess, want in ((200.0, 200.0), (551.0, F1 * (FREE_FREE_ROOTS[1] / FREE_FREE_ROOTS[0])
                                          ** 2)):  # fmt: skip
        fr = complex(mpref.mp_natural_frequency(guess, dps=30, **cfg))
        assert abs(fr.imag) < 1e-20
        assert 0.0 < fr.real - want < 0.02
    bounce = complex(mpref.mp_natural_frequency(1.05, dps=30, **cfg))
    rocking = complex(mpref.mp_natural_frequency(1.8, dps=30, **cfg))
    assert abs(bounce - F0) < 1e-4 * F0
    assert abs(rocking - math.sqrt(3.0) * F0) < 1e-3 * F0


def test_bad_input_raises():
    cfg = _config("paper")
    with pytest.raises(ValueError):
        mpref.mp_response([-1.0], XS, **cfg)
    with pytest.raises(ValueError):
        mpref.mp_response([1.0], XS, excitation="wind", **cfg)
    with pytest.raises(ValueError):
        mpref.mp_response([1.0], XS, derivative=4, **cfg)
    with pytest.raises(ValueError):
        mpref.mp_response([1.0], [LENGTH * 1.01], **cfg)
    with pytest.raises(ValueError):
        mpref.mp_response([1.0], XS, excitation="force", at=-0.1, **cfg)
    with pytest.raises(ValueError):
        mpref.mp_paper_transmissibility([-2.0], [0.0], f0=1, R=16, tau=0.02, f1=200, eta=0.01)
    with pytest.raises(ValueError):
        mpref.mp_free_free_roots(0)


# ---------------------------------------------------------------------------------------------
# the library against the reference
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("name", CONFIGS)
def test_library_derived_parameters(name):
    plat = _platform(name)
    cfg = _config(name)
    assert math.isclose(plat.beam.bending_stiffness, cfg["bending_stiffness"], rel_tol=1e-12)
    assert tuple(plat.isolator_positions) == tuple(p for p, *_ in cfg["isolators"])
    for (k_l, ratio, tau), (_, k_ref, r_ref, tau_ref) in zip(
        plat.isolator_parameters, cfg["isolators"], strict=True
    ):
        assert math.isclose(k_l, k_ref, rel_tol=1e-12)
        assert (ratio, tau) == (r_ref, tau_ref)
    # the glue reads these attributes and must reproduce the first-principles reference
    glue = mpref.mp_platform_response(plat, [1.0, 551.0], XS, dps=30)
    direct = mpref.mp_response([1.0, 551.0], XS, dps=30, **cfg)
    assert np.allclose(glue, direct, rtol=1e-11, atol=0)


@pytest.mark.parametrize("name", CONFIGS)
def test_library_transmissibility(name):
    plat = _platform(name)
    got = plat.transmissibility(np.array(FREQS), np.array(XS))
    # Entry-wise: under floor input no entry is near zero here (|u| >= 4e-3 max_x |u|).
    _assert_close(got, _ref(name, "floor", 0.0, 0, XS), XS, f"{name} transmissibility")


@pytest.mark.parametrize("name", CONFIGS)
def test_library_floor_slope(name):
    plat = _platform(name)
    got = plat.floor_response(np.array(FREQS)).slope(np.array(XS))
    ref = _ref(name, "floor", 0.0, 1, XS)
    # The slope is legitimately zero at mid-span of the symmetric platforms and everywhere at
    # f = 0 (rigid translation), and tiny (~ (f/f1)^2 / L) at low f. Measure it against the
    # natural slope scale at that frequency: max_x |u'|, but at least max_x |u| / L.
    disp = _ref(name, "floor", 0.0, 0, XS)
    floor = np.abs(disp).max(axis=1) / LENGTH
    _assert_close(got, ref, XS, f"{name} floor slope", scale="row", floor=floor)


@pytest.mark.parametrize("name", CONFIGS)
def test_library_compliance_at_end(name):
    plat = _platform(name)
    got = plat.compliance(np.array(FREQS), np.array(XS_FORCE), at=0.0)
    # Row-relative: with the force on top of the isolator at x = 0 the far end is a static
    # node (u(L) = 0 exactly at f = 0, ~3e-7 of max at 1 mHz), a legitimate near-zero.
    ref = _ref(name, "force", 0.0, 0, XS_FORCE)
    _assert_close(got, ref, XS_FORCE, f"{name} compliance at=0", scale="row")


@pytest.mark.parametrize("name", CONFIGS)
def test_library_compliance_at_interior_point(name):
    plat = _platform(name)
    got = plat.compliance(np.array(FREQS), np.array(XS_FORCE), at=FORCE_AT)
    # Entry-wise: no entry drops below ~7e-3 of the row maximum for this force position.
    ref = _ref(name, "force", FORCE_AT, 0, XS_FORCE)
    _assert_close(got, ref, XS_FORCE, f"{name} compliance at={FORCE_AT}")
    got2 = plat.force_response(np.array(FREQS), FORCE_AT).displacement(np.array(XS_FORCE))
    _assert_close(got2, ref, XS_FORCE, f"{name} force_response at={FORCE_AT}")


@functools.cache
def _ref_roots(name: str) -> tuple:
    cfg = _config(name)
    cfg.pop("dampers")
    return tuple(
        complex(mpref.mp_natural_frequency(g, dps=30, **cfg)) for g in (200.0, 551.0, 1081.0)
    )


@pytest.mark.parametrize("name", ["paper", "offset"])
def test_library_natural_frequencies(name):
    ref = _ref_roots(name)
    # Independent sanity: decaying (Im > 0), close to the free-free 200 / 551 / 1081 Hz.
    for r, f_n in zip(ref, (200.0, 551.3, 1080.8), strict=True):
        assert r.imag > 0 and abs(r.real - f_n) < 1.0
    got = np.asarray(_platform(name).natural_frequencies(3), dtype=complex)
    assert got.shape == (3,)
    got = got[np.argsort(got.real)]
    for g, r in zip(got, ref, strict=True):
        assert abs(g - r) <= LIB_RTOL * abs(r), (g, r)


@pytest.mark.parametrize("at, x", [(2.0, 0.3), (1.0 / 3.0, 1.7), (2.4 * 0.7, 1.1)])
def test_library_exact_contact_positions_at_resonance(at, x):
    # Contacts at positions that are not short binary fractions (2.0/2.4, 1/3 ...) must be
    # used where they are: moving one by 1e-13 L costs ~1e-10 of accuracy at a resonance.
    plat = ip.Platform(ip.Beam(mass=300.0, length=2.4, f1=200.0, loss_factor=0.01),
                       ip.PneumaticIsolator(1.0, 16.0, 0.02))
    f = np.array([plat.natural_frequencies(2)[1].real, 372.0, 199.95])
    got = plat.compliance(f, [x], at=at)[:, 0]
    ref = mpref.mp_platform_response(plat, f, [x], excitation="force", at=at, dps=40)[:, 0]
    assert np.max(np.abs(got / ref - 1.0)) < 1e-12
