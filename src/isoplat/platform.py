r"""Flexible platform: a Bernoulli-Euler beam on two pneumatic isolators (eqs 21-31).

The closed-form solution of the paper (Krylov functions, eqs 22-29) generalised to contacts
anywhere on the beam and solved in a form that is exact at every frequency (see
:mod:`isoplat._solver`): :math:`f = 0` gives the static solution, and 50 kHz is as accurate as
1 Hz.

Data flows one way: parameters -> :class:`Platform` -> :class:`Response` -> numbers and figures.
"""

from __future__ import annotations

import cmath

import numpy as np
from scipy.optimize import newton

from . import _checks, _solver
from ._base import PlatformBase
from .motion import curve_diameter

__all__ = ["Platform", "Response"]


def _secant(func, x0, x1, tol=1e-14, maxiter=100):
    """Complex root by scipy's secant method; the determinant is analytic in f."""
    root = newton(func, x0, x1=x1, tol=1e-300, rtol=tol, maxiter=maxiter)
    if not np.isfinite(root):
        raise RuntimeError(f"root search did not converge near {x0}")
    return complex(root)


class Platform(PlatformBase):
    r"""Flexible beam on two load-following isolators, with optional tuned mass dampers.

    Parameters
    ----------
    beam : Beam
        The platform (mass, length, bending stiffness, loss factor).
    isolator : PneumaticIsolator or ChamberIsolator
        Isolator model; both isolators are of this model, each tuned to the load it carries.
    dampers : sequence of TunedMassDamper
        Dampers at any positions (default none).
    isolator_positions : pair of float
        Positions of the two isolators, m (default ``(0, L)``, the paper's case).

    Notes
    -----
    The paper's case is ``Platform(Beam(m, L, f1=200, loss_factor=0.01),
    PneumaticIsolator(1.0, 16.0, 0.02))`` with the force at ``x = 0``.
    """

    def __init__(self, beam, isolator, dampers=(), isolator_positions=None):
        super().__init__(beam, isolator, dampers, isolator_positions)
        self._roots = {}

    # -- building blocks ---------------------------------------------------------------------
    def _lam(self, f):
        b = self.beam
        return b.mass * (2 * np.pi * np.asarray(f, dtype=complex)) ** 2 * b.length**3 / (
            b.complex_bending_stiffness
        )

    def _breaks(self, extra=()):
        L = self.beam.length
        pts = [0.0, 1.0, *(x / L for x in self.isolator_positions)]
        pts += [d.at / L for d in self.dampers] + [x / L for x in extra]
        # Keep each contact at its exact position (rounding would move e.g. 2.0/2.4 by 1e-13
        # and cost digits near resonances); merge only points that coincide to 1e-13.
        pts = np.sort(np.clip(np.asarray(pts, dtype=float), 0.0, 1.0))
        keep = np.concatenate(([True], np.diff(pts) > 1e-13))
        pts = pts[keep]
        pts[-1] = 1.0
        return pts

    def _contacts(self, f, breaks, kind, at, damper_scale=1.0):
        """Point stiffness k_hat and load g_hat at each cut point (non-dimensional, eq. 24)."""
        L, EI = self.beam.length, self.beam.complex_bending_stiffness
        nf = np.asarray(f).size
        k_hat = np.zeros((nf, breaks.size), dtype=complex)
        g_hat = np.zeros((nf, breaks.size), dtype=complex)
        scale = L**3 / EI
        K = self.isolator_stiffness(f) * scale
        for i, x in enumerate(self.isolator_positions):
            p = int(np.argmin(np.abs(breaks - x / L)))
            k_hat[:, p] += K[:, i]
            if kind == "floor":
                g_hat[:, p] += K[:, i]
        Ka = self.damper_stiffness(f) * (scale * damper_scale)
        for i, d in enumerate(self.dampers):
            p = int(np.argmin(np.abs(breaks - d.at / L)))
            k_hat[:, p] += Ka[:, i]
        if kind == "force":
            p = int(np.argmin(np.abs(breaks - at / L)))
            g_hat[:, p] += scale
        return k_hat, g_hat

    def _solve(self, f, kind, at=0.0):
        extra = (at,) if kind == "force" else ()
        breaks = self._breaks(extra)
        seg = _solver.Segments(breaks, self._lam(f))
        k_hat, g_hat = self._contacts(f, breaks, kind, at)
        A, b = _solver.assemble(seg, k_hat, g_hat)
        coef = np.linalg.solve(A, b[..., None])[..., 0].reshape(f.size, seg.n, 4)
        return seg, coef

    # -- forced response ---------------------------------------------------------------------
    def floor_response(self, f):
        """Response to harmonic floor motion of unit amplitude :math:`u_0` (eqs 26-28).

        Parameters
        ----------
        f : array_like
            Frequencies, Hz (>= 0).
        """
        f = _checks.frequencies(f)
        seg, coef = self._solve(f, "floor")
        return Response(self, f, seg, coef, "floor", None)

    def force_response(self, f, at=0.0):
        """Response to a unit harmonic force (1 N) at ``x = at`` (eq. 29); per newton."""
        f = _checks.frequencies(f)
        at = _checks.position("at (force position, m)", at, self.beam.length)
        seg, coef = self._solve(f, "force", at)
        return Response(self, f, seg, coef, "force", at)

    def rigid(self):
        """The same platform with an absolutely rigid beam (same isolators and dampers)."""
        from .rigid import RigidPlatform

        return RigidPlatform(self.beam, self.isolator, self.dampers, self.isolator_positions)

    def relative_stiffness(self, f):
        r"""Isolator stiffness relative to the beam, :math:`k_r = K(\omega)L^3/EI` (eq. 24).

        Uses the real :math:`EI` (as the paper does); shape (f.size, 2).
        """
        f = _checks.frequencies(f)
        return self.isolator_stiffness(f) * self.beam.length**3 / self.beam.bending_stiffness

    # -- natural frequencies and modes ---------------------------------------------------------
    def _det_function(self, guess, damper_scale=1.0):
        """Characteristic function det A(f), analytic near ``guess`` (fixed basis choice).

        Multiplied by the denominators of the isolator and damper stiffnesses, so the poles of
        K(omega) and K_a(omega) do not mislead the root search.
        """
        breaks = self._breaks()
        lam0 = self._lam(np.array([guess]))
        ref = _solver.Segments(breaks, lam0)
        series, anchor = ref.series.copy(), ref.anchor_right.copy()
        taus = [p[2] for p in self.isolator_parameters]

        def det(fc):
            fa = np.array([fc], dtype=complex)
            seg = _solver.Segments(breaks, self._lam(fa), series, anchor)
            k_hat, g_hat = self._contacts(fa, breaks, "homogeneous", 0.0, damper_scale)
            A, _ = _solver.assemble(seg, k_hat, g_hat)
            clear = 1.0 + 0j
            for tau in taus:
                clear *= 1.0 + 2j * np.pi * fc * tau
            for d in self.dampers:
                clear *= 1.0 - (fc / d.frequency) ** 2 / (1.0 + 1j * d.loss_factor)
            return complex(np.linalg.det(A[0])) * clear

        return det

    def _root(self, guess):
        """Root continued from ``guess``; with dampers, by continuation in their mass.

        The dampers' coupling is switched on in steps from zero, following the root from the
        platform without them, so a strongly coupled damper (the paper's tuned ones) does not
        throw the search onto another branch.
        """
        key = complex(round(guess.real, 9), round(guess.imag, 9))
        if key not in self._roots:
            root = guess
            steps = np.linspace(0.0, 1.0, 21) if self.dampers else [1.0]
            for s in steps:
                det = self._det_function(root, damper_scale=s)
                root = _secant(det, root, root * (1 + 1e-4))
            self._roots[key] = root
        return self._roots[key]

    def natural_frequencies(self, n):
        r"""First ``n`` flexural natural frequencies, complex Hz.

        Roots of the characteristic equation (eq. 25, generalised) found by a secant search
        started from the free-free frequencies :math:`f_n\sqrt{1+i\eta}`. With the
        :math:`e^{+i\omega t}` convention :math:`\mathrm{Im}\,f > 0` is a decaying mode;
        :math:`\mathrm{Re}\,f` is the damped natural frequency and
        :math:`2\,\mathrm{Im}f/\mathrm{Re}f` the modal loss factor. With dampers attached each
        search follows the root that continues the free-free mode; the dampers add roots of
        their own. See :meth:`rigid_body_frequencies` for the isolation modes.
        """
        n = self._check_n(n)
        guesses = self.beam.free_free_frequencies(n) * cmath.sqrt(1 + 1j * self.beam.loss_factor)
        return np.array([self._root(complex(g)) for g in guesses])

    def rigid_body_frequencies(self):
        r"""Isolation ("rigid body") roots of the flexible platform, complex Hz, shape (2, 3).

        The roots of :meth:`RigidPlatform.rigid_body_frequencies` refined on the flexible
        model's characteristic equation: the paper's "two additional complex roots". With the
        paper's isolators bounce is overdamped and rocking a heavily damped 6.6 Hz pair; see
        that method.
        """
        from .rigid import _refined_isolation_roots

        guess = complex(self.nominal_rigid_body_frequencies()[0])
        return _refined_isolation_roots(self, self._det_function(guess))

    def mode_shape(self, frequency, x):
        """Mode shape at a complex natural frequency (Hz), normalised to ``max |shape| = 1``.

        The phase is chosen so that the largest deflection is real and positive.
        """
        x = np.atleast_1d(self._position("x", x))
        evaluate, seg = self._mode(frequency)
        grid = np.linspace(0.0, 1.0, 401)
        g = evaluate(grid, 0)
        k = int(np.argmax(np.abs(g)))
        norm = g[k]
        return evaluate(x / self.beam.length, 0) / norm

    def _mode(self, frequency):
        frequency = complex(frequency)
        breaks = self._breaks()
        fa = np.array([frequency])
        seg = _solver.Segments(breaks, self._lam(fa))
        k_hat, g_hat = self._contacts(fa, breaks, "homogeneous", 0.0)
        A, _ = _solver.assemble(seg, k_hat, g_hat)
        _, s, vh = np.linalg.svd(A[0])
        if s[-1] > 1e-6 * s[0]:
            raise ValueError(f"{frequency} Hz is not a natural frequency of this platform")
        coef = vh[-1].conj().reshape(1, seg.n, 4)

        def evaluate(xi, d):
            return _solver.evaluate(seg, coef, np.asarray(xi, dtype=float), d)[0]

        return evaluate, seg

    def modal_mass(self, mode, at=0.0):
        r"""Effective modal mass of flexural mode ``mode`` at ``x = at``, kg.

        .. math:: m_k(x_a) = \frac{\int_0^L \rho A |\phi(x)|^2 dx}{|\phi(x_a)|^2}

        the mass that, placed at :math:`x_a` on a spring, has the mode's kinetic energy for the
        same motion at :math:`x_a` (the paper's "effective modal mass", section D).
        """
        mode = self._check_n(mode)
        at = _checks.position("at (position, m)", at, self.beam.length)
        f_r = self.natural_frequencies(mode)[mode - 1]
        evaluate, seg = self._mode(f_r)
        nodes, weights = _solver.gauss_points(seg)
        energy = np.sum(weights * np.abs(evaluate(nodes, 0)) ** 2)
        return float(self.beam.mass * energy / abs(evaluate(np.array([at / self.beam.length]),
                                                             0)[0]) ** 2)


class Response:
    """Forced response of a flexible platform at a set of frequencies.

    Made by :meth:`Platform.floor_response` (per unit floor amplitude) or
    :meth:`Platform.force_response` (per newton). All methods return arrays with one row per
    frequency.
    """

    def __init__(self, platform, f, seg, coef, kind, at):
        self.platform = platform
        self.f = f
        self.kind = kind
        self.at = at
        self._seg = seg
        self._coef = coef
        self._rigid = None

    def _eval(self, xi, d, rows=None):
        return _solver.evaluate(self._seg, self._coef, xi, d, rows)

    def _x(self, x):
        x = self.platform._position("x", x)
        return np.atleast_1d(x) / self.platform.beam.length

    def derivative(self, x, order):
        """d^order u / dx^order at ``x`` (order 0..3), shape (f.size, x.size)."""
        if order not in (0, 1, 2, 3):
            raise ValueError(f"order must be 0, 1, 2 or 3, got {order!r}")
        return self._eval(self._x(x), order) / self.platform.beam.length**order

    def displacement(self, x):
        """Complex displacement amplitude u(x): per unit u0 (floor) or in m/N (force)."""
        return self.derivative(x, 0)

    def slope(self, x):
        """Complex slope du/dx: 1/m (rad per metre of floor amplitude u0), or rad/N (force)."""
        return self.derivative(x, 1)

    def rigid_body_motion(self):
        r"""Mass-weighted rigid-body part: translation of the centre and rotation, (f.size,) each.

        :math:`u_c = \frac{1}{m}\int\rho A u\,dx`,
        :math:`\theta = \frac{1}{J}\int\rho A u (x - L/2)\,dx`, computed in closed form.
        """
        if self._rigid is None:
            i0, i1 = _solver.integrals(self._seg, self._coef)
            self._rigid = (i0, 12.0 * i1 / self.platform.beam.length)
        return self._rigid

    def flexural_displacement(self, x):
        """u(x) minus its rigid-body part: the deformation of the beam."""
        uc, theta = self.rigid_body_motion()
        x = np.atleast_1d(self.platform._position("x", x))
        L = self.platform.beam.length
        return self.displacement(x) - uc[:, None] - theta[:, None] * (x[None, :] - L / 2)

    def _relative_function(self):
        """g(xi) whose diameter is the relative displacement, and its xi-derivatives."""
        L = self.platform.beam.length
        if self.kind == "force":
            uc, theta = self.rigid_body_motion()
            tl = theta * L

            def g(xi, d, rows=None):
                v = self._eval(xi, d, rows)
                u0, t0 = (uc, tl) if rows is None else (uc[rows], tl[rows])
                if d == 0:
                    return v - u0[:, None] - t0[:, None] * (xi - 0.5)
                if d == 1:
                    return v - t0[:, None]
                return v

            return g
        return self._eval

    def relative_displacement(self, return_positions=False, refine=True):
        r"""Maximum relative displacement :math:`\Delta u = \max_{x_1,x_2}|w(x_1) - w(x_2)|`.

        Complex amplitudes; under floor motion :math:`w = u`, under a force :math:`w` is
        :math:`u` without its rigid-body part (:meth:`rigid_body_motion`). The maximum is found
        on a grid and refined by Newton's method to rounding accuracy.

        ``refine=False`` skips the Newton refinement (grid maximum, ~1e-3 relative): for live
        plots only.

        Returns
        -------
        du : (f.size,) array, per unit u0 (floor) or m/N (force)
        x1, x2 : (f.size,) arrays, m -- only if ``return_positions``
        """
        return self._diameter(self._relative_function(), 1.0, return_positions, refine)

    def misalignment(self, return_positions=False, refine=True):
        r"""Maximum misalignment :math:`\alpha = \max_{x_1,x_2}|u'(x_1) - u'(x_2)|`.

        Rigid rotation adds the same slope everywhere, so it cancels. Units: rad per metre of
        floor amplitude u0, i.e. 1/m, for floor motion; rad/N for a force.
        """

        def g(xi, d, rows=None):
            return self._eval(xi, d + 1, rows)

        return self._diameter(g, 1.0 / self.platform.beam.length, return_positions, refine)

    def _diameter(self, g, scale, return_positions, refine=True):
        # ~8 grid points per flexural wavelength (2 pi / beta in xi) before refinement; rows
        # are grouped by the grid they need, so low frequencies do not pay for high ones
        need = 25 + 8 * np.ceil(1.5 * np.abs(self._seg.beta) / 8).astype(int)
        d = np.empty(self.f.size)
        p = np.empty(self.f.size)
        q = np.empty(self.f.size)
        for n_grid in np.unique(need):
            rows = np.nonzero(need == n_grid)[0]
            d[rows], p[rows], q[rows] = curve_diameter(
                _subset(g, rows), rows.size, int(n_grid), refine=refine
            )
        d = d * scale
        if return_positions:
            L = self.platform.beam.length
            return d, p * L, q * L
        return d


def _subset(g, rows):
    """The curve function ``g`` restricted to the frequency rows ``rows``."""

    def sub(xi, d, rows=None, _base=rows):
        return g(xi, d, rows=_base if rows is None else _base[rows])

    return sub
