r"""Rigid platform on two isolators (paper section B, eqs 5-10), and the free rigid body.

Two degrees of freedom: the displacement :math:`u_c` of the beam's centre and the rotation
:math:`\theta` about it, :math:`u(x) = u_c + (x - L/2)\theta` (eq. 6). For the paper's case
(isolators at the ends, force at :math:`x = 0`) eqs (7)-(8) decouple and give, with
:math:`k = m\omega_0^2/2` (eq. 3), :math:`J = mL^2/12` (eq. 9) and
:math:`\hat K = (1 + iR\omega\tau)/(1 + i\omega\tau)`,

.. math:: \frac{u(x)}{F} = \frac{1}{k}\left[\frac{1}{2(\hat K - \omega^2/\omega_0^2)}
          + \frac{3(1/2 - x/L)}{3\hat K - \omega^2/\omega_0^2}\right].

This is what eq. (10) should read; the printed version is garbled (see the errata appendix).
The general case (any isolator and damper positions, force anywhere) is solved as a 2x2 system.
"""

from __future__ import annotations

import numpy as np

from . import _checks
from ._base import PlatformBase
from .isolator import normalised_stiffness
from .platform import _secant

__all__ = ["RigidPlatform", "RigidResponse", "end_force_compliance", "free_body_compliance"]


def end_force_compliance(f, x, *, f0, R, tau, length, static_stiffness):
    """Derived eq. (10): compliance u(x)/F of the symmetric rigid platform, force at x = 0, m/N."""
    f = _checks.frequencies(f)
    length = _checks.positive("length (m)", length)
    x = np.atleast_1d(_checks.positions("x", x, length))
    k = _checks.positive("static_stiffness (N/m)", static_stiffness)
    kh = normalised_stiffness(f, R, tau)[:, None]
    w2 = ((f / f0) ** 2)[:, None]
    xi = x[None, :] / length
    return (1.0 / (2.0 * (kh - w2)) + 3.0 * (0.5 - xi) / (3.0 * kh - w2)) / k


def free_body_compliance(beam, f, x, at=0.0):
    r"""The "rigid body line": compliance of the free (unsupported) rigid beam, m/N.

    :math:`u(x)/F = -1/(m\omega^2) - (x - L/2)(x_F - L/2)/(J\omega^2)`: Newton's second law,
    falling as :math:`1/f^2`. Frequencies must be > 0.
    """
    f = _checks.frequencies(f)
    if np.any(f <= 0):
        raise ValueError("f (frequency, Hz) must be > 0 for the free rigid body (1/f^2 line)")
    L = beam.length
    x = np.atleast_1d(_checks.positions("x", x, L))
    at = _checks.position("at (force position, m)", at, L)
    w2 = ((2 * np.pi * f) ** 2)[:, None]
    return -1.0 / (beam.mass * w2) - (x[None, :] - L / 2) * (at - L / 2) / (
        beam.moment_of_inertia * w2
    )


def _refined_isolation_roots(platform, det):
    """Cubic roots per undamped rigid mode, refined on ``det``; (2, 3) complex Hz."""
    _, R, tau = platform.isolator_parameters[0]
    out = np.empty((2, 3), dtype=complex)
    for j, om in enumerate(2 * np.pi * platform.nominal_rigid_body_frequencies()):
        if tau == 0.0:
            # K = K_L at every frequency: a pair, and the chamber-relaxation root i/tau has
            # gone to infinity. The pair is mirrored (-conj) rather than refined at -f, where
            # the beam's constant loss factor would act with the wrong sign.
            g = om / (2 * np.pi)
            r = _secant(det, complex(g), complex(g) * (1 + 1e-6) + 1e-9j)
            out[j] = [-r.conjugate(), r, complex(0.0, np.inf)]
            continue
        w = np.roots([1j * tau, 1.0, -1j * R * tau * om**2, -(om**2)]) / (2 * np.pi)
        w = sorted(w, key=lambda z: (abs(z), z.real))
        out[j] = [_secant(det, complex(g), complex(g) * (1 + 1e-6) + 1e-9j) for g in w]
    return out


class RigidPlatform(PlatformBase):
    """The platform with an absolutely rigid beam: same isolators, dampers and methods.

    Usually obtained with :meth:`Platform.rigid`.
    """

    def _matrix(self, f):
        f = np.asarray(f)
        L = self.beam.length
        d_iso = np.array(self.isolator_positions) - L / 2
        K_iso = self.isolator_stiffness(f)
        K_all = K_iso
        d_all = d_iso
        if self.dampers:
            K_all = np.concatenate([K_iso, self.damper_stiffness(f)], axis=-1)
            d_all = np.concatenate([d_iso, [d.at - L / 2 for d in self.dampers]])
        w2 = (2 * np.pi * f) ** 2
        a11 = -w2 * self.beam.mass + K_all.sum(-1)
        a12 = (K_all * d_all).sum(-1)
        a22 = -w2 * self.beam.moment_of_inertia + (K_all * d_all**2).sum(-1)
        return a11, a12, a22, K_iso, d_iso

    def _solve(self, f, kind, at):
        a11, a12, a22, K_iso, d_iso = self._matrix(f)
        if kind == "floor":
            b1, b2 = K_iso.sum(-1), (K_iso * d_iso).sum(-1)
        else:
            b1 = np.ones(f.size)
            b2 = np.full(f.size, at - self.beam.length / 2)
        det = a11 * a22 - a12**2
        return (a22 * b1 - a12 * b2) / det, (a11 * b2 - a12 * b1) / det

    def floor_response(self, f):
        """Rigid response to unit floor motion."""
        f = _checks.frequencies(f)
        return RigidResponse(self, f, *self._solve(f, "floor", None), "floor", None)

    def force_response(self, f, at=0.0):
        """Rigid response to a unit force at ``at`` (per newton)."""
        f = _checks.frequencies(f)
        at = _checks.position("at (force position, m)", at, self.beam.length)
        return RigidResponse(self, f, *self._solve(f, "force", at), "force", at)

    def rigid(self):
        return self

    def rigid_body_frequencies(self):
        r"""Isolation roots of the rigid platform, complex Hz, shape (2, 3).

        Row j holds the three roots that belong to undamped mode j (bounce, then rocking for
        the symmetric platform; see :meth:`nominal_rigid_body_frequencies`): on the isolators
        of eq. (4) each mode obeys the cubic
        :math:`i\tau\omega^3 + \omega^2 - iR\tau\Omega_j^2\omega - \Omega_j^2 = 0`. With the
        paper's R = 16, tau = 0.02 s the bounce roots are all purely imaginary (overdamped:
        the loss factor is ~1.5 at 1 Hz) and rocking has one decay root plus a heavily damped
        oscillating pair near 6.6 Hz (rocking on the stiff K_H springs, damping ratio ~0.56):
        nothing resonates at f0 or sqrt(3) f0, which shows as a shallow transmissibility peak
        and a compliance without a peak. Each root is refined on the full characteristic
        equation det A(f) = 0 (dampers included). Im f > 0 decays (e^{+i omega t}). With
        tau = 0 each mode is an undamped pair :math:`\pm\Omega_j/2\pi` and the third root,
        :math:`i/(2\pi\tau)`, is returned as ``inf * 1j``.
        """
        def det(fc):
            a11, a12, a22, _, _ = self._matrix(np.array([fc], dtype=complex))
            return complex((a11 * a22 - a12**2)[0])

        return _refined_isolation_roots(self, det)

    def natural_frequencies(self, n):
        raise ValueError(
            "a rigid platform has no flexural modes; use rigid_body_frequencies() for its "
            "isolation modes"
        )


class RigidResponse:
    """Forced response of a rigid platform: same methods as :class:`Response`."""

    def __init__(self, platform, f, uc, theta, kind, at):
        self.platform = platform
        self.f = f
        self.kind = kind
        self.at = at
        self._uc, self._theta = uc, theta

    def _x(self, x):
        return np.atleast_1d(self.platform._position("x", x))

    def derivative(self, x, order):
        x = self._x(x)
        L = self.platform.beam.length
        if order == 0:
            return self._uc[:, None] + self._theta[:, None] * (x[None, :] - L / 2)
        if order == 1:
            return np.broadcast_to(self._theta[:, None], (self.f.size, x.size)).copy()
        if order in (2, 3):
            return np.zeros((self.f.size, x.size), dtype=complex)
        raise ValueError(f"order must be 0, 1, 2 or 3, got {order!r}")

    def displacement(self, x):
        return self.derivative(x, 0)

    def slope(self, x):
        return self.derivative(x, 1)

    def rigid_body_motion(self):
        return self._uc, self._theta

    def flexural_displacement(self, x):
        return np.zeros((self.f.size, self._x(x).size), dtype=complex)

    def relative_displacement(self, return_positions=False, refine=True):
        """Floor: ``|theta| L`` between the ends (0 for the symmetric platform); force: 0."""
        L = self.platform.beam.length
        d = np.abs(self._theta) * L if self.kind == "floor" else np.zeros(self.f.size)
        if return_positions:
            return d, np.zeros(self.f.size), np.full(self.f.size, L)
        return d

    def misalignment(self, return_positions=False, refine=True):
        """A rigid body does not bend: zero."""
        d = np.zeros(self.f.size)
        if return_positions:
            return d, np.zeros(self.f.size), np.zeros(self.f.size)
        return d
