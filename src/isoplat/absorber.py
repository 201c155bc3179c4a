r"""Tuned mass dampers (dynamic vibration absorbers), paper section D, eqs 30-32.

A damper is a mass :math:`m_a` on a spring of complex stiffness
:math:`k_a(1 + i\eta_a)`, :math:`k_a = m_a\omega_a^2`. The force needed to move its attachment
point by :math:`u` is :math:`K_a u` with the dynamic stiffness

.. math:: K_a(\omega) = \frac{-m_a\omega^2}{1 - \omega^2/(\omega_a^2(1 + i\eta_a))},

so the damper pushes on the beam with :math:`-K_a(\omega) u(x_a)`. (Eq. 30 as printed couples
:math:`K_a` to the floor amplitude :math:`u_0`; the damper rides on the beam, so the physics has
:math:`u(x_a)` there. See the errata appendix.)

Eq. (32) is the fixed-point optimum of a hysteretic damper on an undamped one-degree-of-freedom
structure: :func:`single_dof_compliance`, :func:`fixed_points` and
:func:`fixed_point_loss_factors` are that system, for checking it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import _checks

__all__ = [
    "TunedMassDamper",
    "optimal_absorber",
    "tune_absorber",
    "single_dof_compliance",
    "fixed_points",
    "fixed_point_loss_factors",
]


@dataclass(frozen=True)
class TunedMassDamper:
    """A tuned mass damper attached to the beam at ``at``.

    Parameters
    ----------
    mass : float
        Damper mass :math:`m_a`, kg.
    frequency : float
        Partial (tuning) frequency :math:`f_a = \\omega_a/2\\pi`, Hz.
    loss_factor : float
        Loss factor :math:`\\eta_a` of the damper's spring.
    at : float
        Attachment position on the beam, m (checked against the beam by the platform).
    """

    mass: float
    frequency: float
    loss_factor: float = 0.0
    at: float = 0.0

    def __post_init__(self):
        _checks.positive("mass (damper mass, kg)", self.mass)
        _checks.positive("frequency (damper tuning frequency, Hz)", self.frequency)
        _checks.nonnegative("loss_factor (damper loss factor)", self.loss_factor)
        _checks._scalar("at (damper position, m)", self.at)

    def dynamic_stiffness(self, f):
        """:math:`K_a(\\omega)`, N/m, for ``f`` in Hz (complex ``f`` allowed for root finding)."""
        f = np.asarray(f)
        w2 = (2 * np.pi * f) ** 2
        r2 = (f / self.frequency) ** 2 / (1.0 + 1j * self.loss_factor)
        return -self.mass * w2 / (1.0 - r2)


def optimal_absorber(mass_ratio):
    r"""Optimum tuning of a damper of mass ratio :math:`\mu`, eq. (32).

    .. math:: \frac{\omega_a}{\omega_k} = \frac{1}{1 + \mu}, \qquad
              \eta_a = \sqrt{\frac{(3 + 2\mu)\mu}{2 + \mu}}

    Parameters
    ----------
    mass_ratio : float or array_like
        :math:`\mu = m_a / m_k`, damper mass over the effective modal mass at its point.

    Returns
    -------
    frequency_ratio, loss_factor
    """
    mu = np.asarray(mass_ratio, dtype=float)
    if not np.all(np.isfinite(mu)) or np.any(mu <= 0):
        raise ValueError(f"mass_ratio (damper mass / modal mass) must be > 0, got {mass_ratio!r}")
    ratio = 1.0 / (1.0 + mu)
    eta = np.sqrt((3.0 + 2.0 * mu) * mu / (2.0 + mu))
    if ratio.ndim == 0:
        return float(ratio), float(eta)
    return ratio, eta


def single_dof_compliance(g, mass_ratio, frequency_ratio, loss_factor, primary_loss_factor=0.0):
    r"""Compliance of a one-degree-of-freedom structure carrying a hysteretic damper.

    The structure is a mass :math:`M` on a spring :math:`K(1 + i\eta_p)`
    (:math:`\omega_p^2 = K/M`), the damper a mass :math:`\mu M` on a spring of loss factor
    :math:`\eta_a` tuned to :math:`\omega_a`. With :math:`g = \omega/\omega_p`,
    :math:`r = \omega_a/\omega_p` and the damper's dynamic stiffness :math:`K_a` of this module,

    .. math:: \frac{K X}{F} = \frac{1}{1 + i\eta_p - g^2 + K_a/K}, \qquad
              \frac{K_a}{K} = \frac{-\mu g^2}{1 - g^2/(r^2(1 + i\eta_a))}:

    the system eq. (32) is derived for.

    Parameters
    ----------
    g : array_like
        Frequency over the structure's natural frequency, :math:`\omega/\omega_p`.
    mass_ratio, frequency_ratio, loss_factor : float
        :math:`\mu`, :math:`r = \omega_a/\omega_p`, :math:`\eta_a`.
    primary_loss_factor : float
        :math:`\eta_p` of the structure (default 0: the classical undamped primary).

    Returns
    -------
    complex array, same shape as ``g``: :math:`X/(F/K)`.
    """
    mass_ratio = _checks.positive("mass_ratio", mass_ratio)
    frequency_ratio = _checks.positive("frequency_ratio", frequency_ratio)
    loss_factor = _checks.nonnegative("loss_factor", loss_factor)
    primary_loss_factor = _checks.nonnegative("primary_loss_factor", primary_loss_factor)
    g = np.asarray(g, dtype=float)
    if not np.all(np.isfinite(g) & (g >= 0)):
        raise ValueError("g (frequency over the structure's natural frequency) must be finite "
                         "and >= 0")
    g2 = g**2
    ka = -mass_ratio * g2 / (1.0 - g2 / (frequency_ratio**2 * (1.0 + 1j * loss_factor)))
    return 1.0 / (1.0 + 1j * primary_loss_factor - g2 + ka)


def fixed_points(mass_ratio, frequency_ratio):
    r"""The two frequencies where :func:`single_dof_compliance` does not depend on :math:`\eta_a`.

    Undamped structure, hysteretic damper. Writing :math:`|KX/F|^2 = (A + \eta_a^2 B)/(C +
    \eta_a^2 D)`, the curves for all :math:`\eta_a` cross where :math:`A/C = B/D`; with
    :math:`s = g^2` that is :math:`(2+\mu)s^2 - 2(1 + r^2(1+\mu))s + 2r^2 = 0`, and there
    :math:`|KX/F| = 1/|1 - (1+\mu)s|`. The two heights are equal for :math:`r = 1/(1+\mu)`
    (the tuning of eq. 32, as for a viscous damper).

    Returns
    -------
    g : (2,) array
        :math:`\omega/\omega_p` of the fixed points, ascending.
    height : (2,) array
        :math:`|KX/F|` there.
    """
    mu = _checks.positive("mass_ratio", mass_ratio)
    r2 = _checks.positive("frequency_ratio", frequency_ratio) ** 2
    s = np.sort(np.roots([2.0 + mu, -2.0 * (1.0 + r2 * (1.0 + mu)), 2.0 * r2]).real)
    return np.sqrt(s), 1.0 / np.abs(1.0 - (1.0 + mu) * s)


def fixed_point_loss_factors(mass_ratio):
    r"""Loss factors that make :func:`single_dof_compliance` flat at each fixed point.

    For the tuning :math:`r = 1/(1+\mu)` of eq. (32), undamped structure: the curve has a
    horizontal tangent at the lower / upper fixed point of :func:`fixed_points` for

    .. math::

        \eta_{1,2}^2 = \frac{(1+\mu)(3+\mu)\mu}{2+\mu} - \mu^2
        \mp 2\mu\sqrt{\frac{\mu}{2+\mu}},

    whose mean square is eq. (32)'s :math:`\eta_a^2 = (3+2\mu)\mu/(2+\mu)`.

    Returns
    -------
    eta_lower, eta_upper : float
    """
    mu = float(mass_ratio)
    if not math.isfinite(mu) or mu <= 0:
        raise ValueError(f"mass_ratio (damper mass / modal mass) must be > 0, got {mass_ratio!r}")
    mean = (1 + mu) * (3 + mu) * mu / (2 + mu) - mu**2
    split = 2 * mu * math.sqrt(mu / (2 + mu))
    return math.sqrt(mean - split), math.sqrt(mean + split)


def tune_absorber(platform, mass, mode=1, at=0.0) -> TunedMassDamper:
    """A damper of given ``mass`` tuned to flexural mode ``mode`` of ``platform`` by eq. (32).

    The target frequency is the real part of the platform's complex natural frequency of that
    mode and the mass ratio uses the effective modal mass at ``at`` computed from the mode shape
    (:meth:`Platform.modal_mass`); nothing is typed in.

    Parameters
    ----------
    platform : Platform
        The platform *without* this damper (the paper tunes to the bare platform's modes).
    mass : float
        Damper mass, kg.
    mode : int
        Flexural mode number, 1 = first.
    at : float
        Attachment position, m.
    """
    mass = _checks.positive("mass (damper mass, kg)", mass)
    f_k = float(platform.natural_frequencies(mode)[mode - 1].real)
    m_k = platform.modal_mass(mode, at=at)
    ratio, eta = optimal_absorber(mass / m_k)
    if not math.isfinite(f_k):
        raise ValueError(f"mode {mode} frequency could not be found")
    return TunedMassDamper(mass=mass, frequency=ratio * f_k, loss_factor=eta, at=at)
