r"""Two-chamber pneumatic vibration isolator (paper section A, eqs 1-4).

The chamber stiffness is :math:`K_c = \gamma p_0 A^2 / V` (eq. 1). Two chambers joined by a
laminar orifice and a rolling diaphragm give the mechanical model of Fig. 2(b): the upper chamber
:math:`K_1` in series with the lower chamber :math:`K_2` in parallel with the orifice dashpot
:math:`C_{12}`, and the diaphragm :math:`K_d` in parallel with all of it (eq. 2):

.. math:: K(\omega) = \left(\frac{1}{K_1} + \frac{1}{K_2 + i\omega C_{12}}\right)^{-1} + K_d .

With :math:`K_L = K_1K_2/(K_1+K_2) + K_d`, :math:`K_H = K_1 + K_d`, :math:`R = K_H/K_L` and
:math:`\tau = C_{12}/(K_1+K_2)` this is *exactly* (not approximately) eq. (4):

.. math:: K(\omega) = K_L \frac{1 + i R\omega\tau}{1 + i\omega\tau}.

Every isolator here is *load-following*: its stiffness is a function of the mass it carries.
:class:`PneumaticIsolator` is the paper's normalised description, whose leveling valve sets the
pressure so that the bounce frequency stays ``f0`` for any load; :class:`ChamberIsolator` is the
same device described by its chamber physics, whose ``f0`` drifts slightly with load (eq. 1,
the pressure is the absolute pressure :math:`p_{atm} + m g / A`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import _checks

__all__ = [
    "PneumaticIsolator",
    "ChamberIsolator",
    "TwoChamberModel",
    "chamber_stiffness",
    "normalised_stiffness",
    "STANDARD_GRAVITY",
    "ATMOSPHERIC_PRESSURE",
    "GAMMA_AIR",
]

STANDARD_GRAVITY = 9.80665  # m/s^2
ATMOSPHERIC_PRESSURE = 101_325.0  # Pa
GAMMA_AIR = 1.41  # the paper's adiabatic constant for air


def chamber_stiffness(pressure, area, volume, gamma=GAMMA_AIR):
    r"""Linear stiffness of a pneumatic chamber, eq. (1): :math:`K_c = \gamma p_0 A^2 / V`.

    Parameters
    ----------
    pressure : float
        Absolute (total) pressure :math:`p_0`, Pa.
    area : float
        Effective piston area :math:`A` (to the half-span of the diaphragm), m^2.
    volume : float
        Chamber volume :math:`V`, m^3.
    gamma : float
        Adiabatic constant (1.41 for air, as in the paper).

    Returns
    -------
    float
        Stiffness, N/m.
    """
    p = _checks.positive("pressure", pressure)
    a = _checks.positive("area", area)
    v = _checks.positive("volume", volume)
    g = _checks.positive("gamma", gamma)
    return g * p * a * a / v


def normalised_stiffness(f, R, tau):
    r"""Dimensionless dynamic stiffness :math:`K(\omega)/K_L = (1+iR\omega\tau)/(1+i\omega\tau)`.

    Eq. (4) divided by :math:`K_L`. ``f`` in Hz, complex frequencies allowed (root finding).
    """
    wt = 2j * np.pi * np.asarray(f) * tau
    return (1.0 + R * wt) / (1.0 + wt)


@dataclass(frozen=True)
class TwoChamberModel:
    r"""Mechanical model of Fig. 2(b): :math:`K_1`, :math:`K_2`, :math:`C_{12}`, :math:`K_d`.

    Parameters
    ----------
    K1 : float
        Stiffness of the upper (compliance) chamber, N/m.
    K2 : float
        Stiffness of the lower (damping, surge) chamber, N/m.
    C12 : float
        Orifice damping coefficient, N s/m.
    Kd : float
        Diaphragm stiffness in parallel, N/m (default 0).
    """

    K1: float
    K2: float
    C12: float
    Kd: float = 0.0

    def __post_init__(self):
        _checks.positive("K1 (upper chamber stiffness, N/m)", self.K1)
        _checks.positive("K2 (lower chamber stiffness, N/m)", self.K2)
        _checks.nonnegative("C12 (orifice damping, N s/m)", self.C12)
        _checks.nonnegative("Kd (diaphragm stiffness, N/m)", self.Kd)

    @property
    def K_L(self) -> float:
        """Low-frequency (static) stiffness: both chambers act as one, N/m."""
        return self.K1 * self.K2 / (self.K1 + self.K2) + self.Kd

    @property
    def K_H(self) -> float:
        """High-frequency stiffness: the upper chamber alone, N/m."""
        return self.K1 + self.Kd

    @property
    def R(self) -> float:
        """Stiffness ratio :math:`K_H/K_L`."""
        return self.K_H / self.K_L

    @property
    def tau(self) -> float:
        r"""Pressure-equalisation time constant :math:`\tau = C_{12}/(K_1+K_2)`, s."""
        return self.C12 / (self.K1 + self.K2)

    def stiffness(self, f):
        """Complex dynamic stiffness, eq. (2), N/m; ``f`` in Hz (array)."""
        iwc = 2j * np.pi * np.asarray(f) * self.C12
        return 1.0 / (1.0 / self.K1 + 1.0 / (self.K2 + iwc)) + self.Kd

    @classmethod
    def from_normalised(cls, K_L, R, tau, Kd=0.0) -> TwoChamberModel:
        """Invert eq. (4) to eq. (2): the chamber model with the given K_L, R, tau and K_d."""
        K_L = _checks.positive("K_L (static stiffness, N/m)", K_L)
        R = _checks.greater_than("R (stiffness ratio K_H/K_L)", R, 1.0)
        tau = _checks.nonnegative("tau (time constant, s)", tau)
        Kd = _checks.nonnegative("Kd (diaphragm stiffness, N/m)", Kd)
        if not Kd < K_L:
            raise ValueError(f"Kd must be < K_L = {K_L:g} N/m, got {Kd:g}")
        K1 = R * K_L - Kd
        series = K_L - Kd  # K1 K2 / (K1 + K2)
        K2 = K1 * series / (K1 - series)
        return cls(K1=K1, K2=K2, C12=tau * (K1 + K2), Kd=Kd)


@dataclass(frozen=True)
class PneumaticIsolator:
    r"""Load-following two-chamber pneumatic isolator in the paper's normalised form (eq. 4).

    The leveling valve sets the pressure to the load, so an isolator carrying the mass
    :math:`m_i` has :math:`K_L = m_i (2\pi f_0)^2` whatever :math:`m_i` is. With two
    isolators under a symmetric platform of mass m this is eq. (3), :math:`k = K_L = m\omega_0^2/2`.

    Parameters
    ----------
    f0 : float
        Nominal bounce (natural) frequency of the mass it carries, Hz. Paper: 1 Hz.
    R : float
        Stiffness ratio :math:`K_H/K_L > 1`. Paper: 16.
    tau : float
        Time constant of pressure equalisation between the chambers, s. Paper: 0.02 s.
    """

    f0: float = 1.0
    R: float = 16.0
    tau: float = 0.02

    def __post_init__(self):
        _checks.positive("f0 (isolator natural frequency, Hz)", self.f0)
        _checks.greater_than("R (stiffness ratio K_H/K_L)", self.R, 1.0)
        _checks.nonnegative("tau (time constant, s)", self.tau)

    def parameters(self, load):
        """``(K_L, R, tau)`` of this isolator under a carried mass ``load`` (kg)."""
        load = _checks.positive("load (carried mass, kg)", load)
        return (load * (2 * math.pi * self.f0) ** 2, self.R, self.tau)

    def static_stiffness(self, load) -> float:
        """:math:`K_L` under the carried mass ``load`` (kg), N/m."""
        return self.parameters(load)[0]

    def natural_frequency(self, load) -> float:
        """Bounce frequency of the carried mass on this isolator, Hz (``f0`` by construction)."""
        K_L = self.static_stiffness(load)
        return math.sqrt(K_L / load) / (2 * math.pi)

    def stiffness(self, f, load):
        """Complex dynamic stiffness :math:`K(\\omega)` of eq. (4), N/m, for ``f`` in Hz."""
        K_L, R, tau = self.parameters(load)
        return K_L * normalised_stiffness(_checks.frequencies(f), R, tau)

    def loss_factor(self, f):
        r"""Loss factor :math:`\mathrm{Im}\,K/\mathrm{Re}\,K`, independent of the load.

        Peaks at :math:`\omega\tau = 1/\sqrt{R}` with the value :math:`(R-1)/(2\sqrt{R})`.
        """
        k = normalised_stiffness(_checks.frequencies(f), self.R, self.tau)
        return k.imag / k.real

    def transmissibility(self, f):
        r"""Transmissibility of a rigid mass on this isolator (eqs 4, 5):

        .. math:: \frac{u}{u_0} = \left[1 - \frac{\omega^2}{\omega_0^2}
                  \frac{1 + i\omega\tau}{1 + iR\omega\tau}\right]^{-1}
        """
        f = _checks.frequencies(f)
        return 1.0 / (1.0 - (f / self.f0) ** 2 / normalised_stiffness(f, self.R, self.tau))

    def chambers(self, load, Kd=0.0) -> TwoChamberModel:
        """The equivalent chamber model (eq. 2) under the carried mass ``load``."""
        return TwoChamberModel.from_normalised(*self.parameters(load), Kd=Kd)

    @staticmethod
    def from_chambers(
        piston_area,
        upper_volume,
        lower_volume,
        orifice_resistance,
        diaphragm_stiffness=0.0,
        atmospheric_pressure=ATMOSPHERIC_PRESSURE,
        gamma=GAMMA_AIR,
    ) -> ChamberIsolator:
        """A :class:`ChamberIsolator` built from chamber physics (see its docstring)."""
        return ChamberIsolator(
            piston_area=piston_area,
            upper_volume=upper_volume,
            lower_volume=lower_volume,
            orifice_resistance=orifice_resistance,
            diaphragm_stiffness=diaphragm_stiffness,
            atmospheric_pressure=atmospheric_pressure,
            gamma=gamma,
        )


@dataclass(frozen=True)
class ChamberIsolator:
    r"""Pneumatic isolator described by its chambers (eqs 1, 2).

    Under a carried mass :math:`m_i` the absolute pressure is
    :math:`p_0 = p_{atm} + m_i g / A`, so :math:`K_j = \gamma p_0 A^2 / V_j` (eq. 1) and
    :math:`C_{12} = R_o A^2` for an orifice of laminar flow resistance :math:`R_o`
    (pressure drop per volume flow). Hence

    .. math:: f_0 = \frac{1}{2\pi}\sqrt{\frac{\gamma g A}{V_1+V_2}
              \left(1 + \frac{p_{atm}A}{m_i g}\right)}

    tends to a constant as the load grows: the stiffness follows the load (eq. 1).
    ``R = (V_1+V_2)/V_1`` (for :math:`K_d = 0`) does not depend on the load; ``tau`` does.

    Parameters
    ----------
    piston_area : float
        Effective piston area, m^2.
    upper_volume, lower_volume : float
        Compliance chamber :math:`V_1` and damping chamber :math:`V_2`, m^3.
    orifice_resistance : float
        Laminar flow resistance of the orifice, Pa s / m^3.
    diaphragm_stiffness : float
        :math:`K_d`, N/m (default 0).
    atmospheric_pressure : float
        Pa (default 101325).
    gamma : float
        Adiabatic constant (default 1.41).
    """

    piston_area: float
    upper_volume: float
    lower_volume: float
    orifice_resistance: float
    diaphragm_stiffness: float = 0.0
    atmospheric_pressure: float = ATMOSPHERIC_PRESSURE
    gamma: float = GAMMA_AIR

    def __post_init__(self):
        _checks.positive("piston_area (m^2)", self.piston_area)
        _checks.positive("upper_volume (m^3)", self.upper_volume)
        _checks.positive("lower_volume (m^3)", self.lower_volume)
        _checks.nonnegative("orifice_resistance (Pa s/m^3)", self.orifice_resistance)
        _checks.nonnegative("diaphragm_stiffness (N/m)", self.diaphragm_stiffness)
        _checks.positive("atmospheric_pressure (Pa)", self.atmospheric_pressure)
        _checks.positive("gamma (adiabatic constant)", self.gamma)

    def pressure(self, load) -> float:
        """Absolute chamber pressure under the carried mass ``load`` (kg), Pa."""
        load = _checks.positive("load (carried mass, kg)", load)
        return self.atmospheric_pressure + load * STANDARD_GRAVITY / self.piston_area

    def chambers(self, load) -> TwoChamberModel:
        """The mechanical model of Fig. 2(b) under the carried mass ``load`` (kg)."""
        p0 = self.pressure(load)
        a = self.piston_area
        return TwoChamberModel(
            K1=chamber_stiffness(p0, a, self.upper_volume, self.gamma),
            K2=chamber_stiffness(p0, a, self.lower_volume, self.gamma),
            C12=self.orifice_resistance * a * a,
            Kd=self.diaphragm_stiffness,
        )

    def parameters(self, load):
        """``(K_L, R, tau)`` under the carried mass ``load`` (kg)."""
        c = self.chambers(load)
        return (c.K_L, c.R, c.tau)

    def static_stiffness(self, load) -> float:
        return self.parameters(load)[0]

    def natural_frequency(self, load) -> float:
        """Bounce frequency of the carried mass, Hz: varies (slightly) with ``load``."""
        return math.sqrt(self.static_stiffness(load) / load) / (2 * math.pi)

    def stiffness(self, f, load):
        """Complex dynamic stiffness, eq. (2), N/m."""
        return self.chambers(load).stiffness(_checks.frequencies(f))

    def normalised(self, load) -> PneumaticIsolator:
        """The paper's (f0, R, tau) description of this isolator at one load."""
        K_L, R, tau = self.parameters(load)
        return PneumaticIsolator(f0=math.sqrt(K_L / load) / (2 * math.pi), R=R, tau=tau)
