"""Live explorers: sliders that move the book's figures (ipywidgets).

An :class:`Explorer` couples a figure made by one of the :mod:`isoplat.figures` functions
(which store their curves in ``fig.isoplat_lines``) with the matching ``*_curves`` function:
moving a control recomputes the curves with the library and updates the lines' data in
place -- the figure is never rebuilt -- then re-renders it. The paper's base case stays on
the figure as light grey lines, so every change is seen against it.

ipywidgets is imported only when a widget is actually shown: the explorers' computation (and
the rest of isoplat) works without it, which is also how the tests drive them
(:meth:`Explorer.set`).

In the static HTML book there is no kernel: the explorer then shows one line naming itself
and how to run it (see :data:`STATIC_NOTE`); its starting figure is the chapter's own.
"""

from __future__ import annotations

import base64
import io
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from . import plotting, studies

#: Resolution of the live view (the book's static figures use plotting.DPI).
LIVE_DPI = 100

__all__ = [
    "Control",
    "Explorer",
    "STATIC_NOTE",
    "isolator_explorer",
    "rigid_explorer",
    "beam_explorer",
    "mass_stiffness_explorer",
    "damper_explorer",
]

#: What a reader of the static HTML book sees in place of an explorer.
STATIC_NOTE = (
    "Live explorer (needs a running kernel: bash tools/lab.sh for the notebooks, "
    "bash tools/explorer.sh for the app); it starts from the paper's base case."
)

@dataclass(frozen=True)
class Control:
    """One slider, dropdown or toggle of an explorer.

    Parameters
    ----------
    name : str
        Keyword the explorer's update function receives.
    label : str
        Text shown next to the control (with the unit).
    value : float or str
        Initial value: the paper's base case.
    low, high : float, optional
        Range of a slider.
    log : bool
        Logarithmic slider (for quantities spanning decades: R, tau, stiffness ratios).
    step : float, optional
        Slider step (linear sliders).
    options : sequence, optional
        Choices of a dropdown / toggle; then ``low``/``high`` are ignored.
    """

    name: str
    label: str
    value: float | str
    low: float | None = None
    high: float | None = None
    log: bool = False
    step: float | None = None
    options: Sequence | None = None

    def check(self, value):
        """Validate a value for this control; return it (float for sliders)."""
        if self.options is not None:
            if value not in self.options:
                raise ValueError(f"{self.name} must be one of {list(self.options)}, got {value!r}")
            return value
        v = float(value)
        if not (self.low <= v <= self.high):
            raise ValueError(
                f"{self.name} must lie in [{self.low:g}, {self.high:g}], got {value!r}"
            )
        return v

    def widget(self):
        import ipywidgets as w

        style = {"description_width": "initial"}
        layout = w.Layout(width="100%")
        if self.options is not None:
            if len(self.options) <= 3:
                return w.ToggleButtons(options=list(self.options), value=self.value,
                                       description=self.label, style=style)
            return w.Dropdown(options=list(self.options), value=self.value,
                              description=self.label, style=style, layout=layout)
        if self.log:
            return w.FloatLogSlider(value=self.value, min=np.log10(self.low),
                                    max=np.log10(self.high), step=0.01, base=10,
                                    description=self.label, readout_format=".3g",
                                    continuous_update=False, style=style, layout=layout)
        step = self.step if self.step is not None else (self.high - self.low) / 200
        return w.FloatSlider(value=self.value, min=self.low, max=self.high, step=step,
                             description=self.label, readout_format=".3g",
                             continuous_update=False, style=style, layout=layout)


class Explorer:
    """A figure whose curves follow a set of controls.

    Parameters
    ----------
    figure : matplotlib.figure.Figure
        Made by an :mod:`isoplat.figures` function; ``figure.isoplat_lines`` maps curve keys
        to the line artists to update.
    update : callable
        ``update(**values) -> {key: (x, y)}``: the library computation for the current
        control values (complex ``y`` is plotted as its magnitude, like the figure functions).
    controls : sequence of Control
    title : str
        Heading shown above the controls.
    labels : mapping, optional
        New legend labels for curve keys whose static label quotes the base-case parameter
        values (they would be wrong once a slider moves); the current values are shown by the
        sliders themselves.
    """

    def __init__(self, figure, update: Callable[..., Mapping], controls: Sequence[Control],
                 title: str = "", labels: Mapping[str, str] | None = None):
        self.figure = figure
        self._update = update
        self.controls = tuple(controls)
        self.title = title
        self.values = {c.name: c.value for c in self.controls}
        self.timings: list[float] = []  # seconds per update (compute + redraw)
        self._widgets = None
        self._image = None
        self._syncing = False
        self._background = None
        for key, text in (labels or {}).items():
            self._relabel(self.figure.isoplat_lines[key], text)
        self._base_lines = self._draw_base_case()

    @staticmethod
    def _relabel(line, text):
        old = line.get_label()
        line.set_label(text)
        legend = line.axes.get_legend()
        if legend is not None:
            for t in legend.texts:
                if t.get_text() == old:
                    t.set_text(text)

    # -- the base case stays visible -------------------------------------------------------
    def _draw_base_case(self):
        ghosts = {}
        for key, line in self.figure.isoplat_lines.items():
            ax = line.axes
            (g,) = ax.plot(line.get_xdata(), line.get_ydata(), color="0.72",
                           lw=max(line.get_linewidth(), 1.0), ls=line.get_linestyle(),
                           zorder=line.get_zorder() - 0.5, label="_nolegend_")
            ghosts[key] = g
        return ghosts

    # -- programmatic use (tests, Voilà callbacks) ------------------------------------------
    def set(self, **values):
        """Set control values (validated) and update the figure; returns the new curves."""
        names = {c.name: c for c in self.controls}
        for k, v in values.items():
            if k not in names:
                raise ValueError(f"unknown control {k!r}; controls are {sorted(names)}")
            self.values[k] = names[k].check(v)
        if self._widgets is not None:
            self._syncing = True
            try:
                for c, wdg in zip(self.controls, self._widgets, strict=True):
                    wdg.value = self.values[c.name]
            finally:
                self._syncing = False
        return self.refresh()

    def refresh(self):
        """Recompute the curves for the current values and update the lines in place."""
        t0 = time.perf_counter()
        curves = self._update(**self.values)
        for key, (x, y) in curves.items():
            y = np.asarray(y)
            self.figure.isoplat_lines[key].set_data(np.asarray(x), np.abs(y) if np.iscomplexobj(y)
                                                    else y)
        # Axes keep the limits the figure function chose (as the paper's figures do), so the
        # frame, grid and base case are drawn once and only the moving lines are redrawn.
        if self._image is not None:
            frame = self._live_frame()
            if self._image.format != "jpeg":
                self._image.format = "jpeg"
            self._image.value = frame
        self.timings.append(time.perf_counter() - t0)
        return curves

    def _live_frame(self):
        """Blit: restore the cached frame, draw the moving lines, encode as JPEG."""
        from PIL import Image

        canvas = self.figure.canvas
        lines = list(self.figure.isoplat_lines.values())
        if self._background is None:
            self.figure.set_dpi(LIVE_DPI)  # fewer pixels to blit and encode than the book's
            for line in lines:
                line.set_animated(True)  # left out of the full draw: they go on top by blitting
            canvas.draw()
            self.figure.set_layout_engine("none")  # freeze the layout of the cached frame
            self._background = canvas.copy_from_bbox(self.figure.bbox)
        canvas.restore_region(self._background)
        for line in lines:
            line.axes.draw_artist(line)
        # The live frame is a transient preview: JPEG (quality 92) encodes in a fraction of the
        # time of PNG, which matters at every slider move; the static view stays PNG.
        buf = io.BytesIO()
        Image.fromarray(np.asarray(canvas.buffer_rgba())[..., :3]).save(
            buf, format="jpeg", quality=92)
        return buf.getvalue()

    def static_png(self):
        """The figure as the book shows it (full draw, book resolution)."""
        lines = list(self.figure.isoplat_lines.values())
        animated = [line.get_animated() for line in lines]
        for line in lines:
            line.set_animated(False)
        dpi = self.figure.get_dpi()
        try:
            return plotting.png_bytes(self.figure, dpi=plotting.DPI)
        finally:
            for line, a in zip(lines, animated, strict=True):
                line.set_animated(a)
            self.figure.set_dpi(dpi)
            self._background = None  # the full draw replaced the cached frame

    def plotted(self, key):
        """(x, y) currently drawn for curve ``key`` (what the reader sees)."""
        line = self.figure.isoplat_lines[key]
        return np.asarray(line.get_xdata()), np.asarray(line.get_ydata())

    # -- widgets ------------------------------------------------------------------------------
    def widget(self, _initial_png=None):
        """The ipywidgets view: controls above the live figure (built on first use).

        The image starts as the book-resolution figure; the first slider move switches to the
        fast live rendering.
        """
        import ipywidgets as w

        if self._widgets is None:
            self._widgets = [c.widget() for c in self.controls]
            for c, wdg in zip(self.controls, self._widgets, strict=True):
                wdg.observe(self._on_change(c.name), names="value")
            first = self.static_png() if _initial_png is None else _initial_png
            # PNG first (the book-resolution figure); live frames switch it to JPEG
            self._image = w.Image(value=first, format="png", layout=w.Layout(width="100%"))
            reset = w.Button(description="paper's base case")
            reset.on_click(lambda _b: self.set(**{c.name: c.value for c in self.controls}))
            head = w.HTML(f"<b>{self.title}</b>") if self.title else w.HTML("")
            self._view = w.VBox([head, w.VBox(self._widgets), reset, self._image])
        return self._view

    def _on_change(self, name):
        def handler(change):
            if not self._syncing:
                self.set(**{name: change["new"]})

        return handler

    def static_note(self):
        """What a page without a kernel shows in place of the widget (Markdown)."""
        what = f" *{self.title}*." if self.title else ""
        return f"*{STATIC_NOTE}*{what}"

    def _ipython_display_(self):
        from IPython.display import display

        display(self._repr_mimebundle_(), raw=True)

    def _repr_mimebundle_(self, include=None, exclude=None):
        # Live Jupyter shows the widget. A page without a kernel (the HTML book, which does
        # not render widget views, or a saved notebook) shows one line of text instead: the
        # figure the explorer starts from is already on the page, drawn by the chapter.
        # Without ipywidgets there is no widget to show, so the figure itself is the output.
        try:
            view = self.widget()
        except ImportError:
            png = base64.b64encode(self.static_png()).decode("ascii")
            return {"image/png": png, "text/plain": STATIC_NOTE}
        data = view._repr_mimebundle_(include=include, exclude=exclude)
        if isinstance(data, tuple):
            data = data[0]
        bundle = {"text/plain": STATIC_NOTE, "text/markdown": self.static_note()}
        bundle.update({k: v for k, v in data.items() if k not in ("text/plain", "text/html")})
        return bundle


# ------------------------------------------------------------------------------------------
# The chapters' explorers
# ------------------------------------------------------------------------------------------
#: Frequency points of every live curve (the issue's latency goal is set at 2000).
N_LIVE = 2000
#: Of those, points in the cluster around each flexural resonance below 2 kHz (five or six
#: clusters): a plain log grid of 2000 points misses the 200 Hz peak by 7 %.
PER_PEAK = 31


def _grid(p, n, f_max=2000.0):
    """About ``n`` points on 0.1 Hz .. ``f_max``: log grid plus clusters at ``p``'s peaks."""
    return studies.frequency_grid(p, 0.1, f_max, n=max(n - 6 * PER_PEAK, 50), per_peak=PER_PEAK)


def _paper():
    from . import Beam, Platform, PneumaticIsolator

    return Platform(Beam(300.0, 2.4, f1=200.0, loss_factor=0.01), PneumaticIsolator())


def isolator_explorer(n=N_LIVE):
    """Chapter 1: f0, R and tau of the isolator; Fig. 3 (transmissibility, asymptotes)."""
    from . import PneumaticIsolator
    from .figures import isolator as fi

    f = np.geomspace(0.1, 100.0, n)
    fig = fi.fig3(fi.paper_isolator(), f)

    def update(f0, R, tau):
        return fi.fig3_curves(PneumaticIsolator(f0=f0, R=R, tau=tau), f)

    controls = [
        Control("f0", "f0 (Hz)", 1.0, 0.3, 3.0, step=0.01),
        Control("R", "R = K_H/K_L", 16.0, 1.5, 60.0, log=True),
        Control("tau", "tau (s)", 0.02, 1e-3, 0.3, log=True),
    ]
    labels = {"isolator": "isolator, eq. (4)", "low": r"undamped on $K_L$ (chambers as one)",
              "high": r"undamped on $K_H$ (upper chamber)"}
    return Explorer(fig, update, controls, "Pneumatic isolator: transmissibility (Fig. 3)",
                    labels)


def rigid_explorer(n=N_LIVE):
    """Chapter 2: isolator parameters; Fig. 6 (rigid platform compliance, rigid-body line)."""
    from . import Platform, PneumaticIsolator
    from .figures import rigid as fr

    base = _paper()
    f = np.geomspace(0.1, 1000.0, n)
    fig = fr.fig6(base, f)

    def update(f0, R, tau):
        return fr.fig6_curves(Platform(base.beam, PneumaticIsolator(f0=f0, R=R, tau=tau)), f)

    controls = [
        Control("f0", "f0 (Hz)", 1.0, 0.3, 3.0, step=0.01),
        Control("R", "R = K_H/K_L", 16.0, 1.5, 60.0, log=True),
        Control("tau", "tau (s)", 0.02, 1e-3, 0.3, log=True),
    ]
    return Explorer(fig, update, controls, "Rigid platform: dynamic compliance (Fig. 6)")


def _point_response_figure(curves):
    fig, ax = plotting.new_figure(height=3.4)
    lines = {
        "flexible": plotting.plot_flexible(ax, *curves["flexible"], label="flexible beam"),
        "rigid": plotting.plot_rigid(ax, *curves["rigid"], label="rigid beam"),
    }
    f = curves["flexible"][0]
    plotting.loglog_axes(ax, xlim=(f[0], f[-1]),
                         ylabel=r"$|u(x)/u_0|$ (floor) or $k\,|u(x)/F|$ (force)")
    plotting.legend(ax, loc="lower left")
    fig.isoplat_lines = lines
    return fig


def beam_explorer(n=N_LIVE):
    """Chapter 3: f1, loss factor, excitation, response and force positions (Figs 10, 13)."""
    from . import Platform

    base = _paper()
    L = base.beam.length

    def update(f1, eta, excitation, x, at):
        p = Platform(base.beam.scaled(stiffness=(f1 / 200.0) ** 2), base.isolator)
        p = Platform(type(base.beam)(base.beam.mass, L, bending_stiffness=p.beam.bending_stiffness,
                                     loss_factor=eta), base.isolator)
        f = _grid(p, n)
        if excitation == "floor":
            flex = p.transmissibility(f, [x * L])[:, 0]
            rig = p.rigid().transmissibility(f, [x * L])[:, 0]
        else:
            k = base.static_stiffness
            flex = k * p.compliance(f, [x * L], at=at * L)[:, 0]
            rig = k * p.rigid().compliance(f, [x * L], at=at * L)[:, 0]
        return {"flexible": (f, np.abs(flex)), "rigid": (f, np.abs(rig))}

    controls = [
        Control("f1", "f1 (Hz)", 200.0, 50.0, 1000.0, log=True),
        Control("eta", "loss factor eta", 0.01, 1e-3, 0.2, log=True),
        Control("excitation", "excitation", "floor", options=("floor", "force")),
        Control("x", "response point x/L", 0.0, 0.0, 1.0, step=0.01),
        Control("at", "force position x/L", 0.0, 0.0, 1.0, step=0.01),
    ]
    fig = _point_response_figure(update(200.0, 0.01, "floor", 0.0, 0.0))
    return Explorer(fig, update, controls, "Flexible beam on isolators (Figs 10, 13)")


def mass_stiffness_explorer(n=N_LIVE, n_relative=N_LIVE):
    """Chapter 4: mass and bending-stiffness factors against the base case (Figs 15-18)."""
    from . import Platform
    from .figures import parameters as fp

    base = _paper()
    k = base.static_stiffness

    def curves(p, tag):
        # live view: grid maxima for the relative displacement (~1e-3); the book's figures
        # and numbers are refined
        f, f_rel = _grid(p, n), _grid(p, n_relative)
        return {
            f"a_{tag}": (f, np.abs(p.transmissibility(f, [0.0])[:, 0])),
            f"b_{tag}": (f_rel, p.floor_response(f_rel).relative_displacement(refine=False)),
            f"c_{tag}": (f, k * np.abs(p.compliance(f, [0.0], at=0.0)[:, 0])),
            f"d_{tag}": (f_rel, k * p.force_response(f_rel, 0.0).relative_displacement(
                refine=False)),
            f"c_rigid_{tag}": (f, k * np.abs(p.rigid().compliance(f, [0.0], at=0.0)[:, 0])),
        }

    fixed = curves(base, "base")
    fixed.update({key.replace("base", "modified"): v for key, v in fixed.items()})
    f = fixed["a_base"][0]
    fixed["a_rigid"] = (f, np.abs(base.rigid().transmissibility(f, [0.0])[:, 0]))
    fig = fp.scenario_figure(fixed, "modified", plotting.COLORS[1])

    def update(mass, stiffness):
        return curves(Platform(base.beam.scaled(mass=mass, stiffness=stiffness), base.isolator),
                      "modified")

    controls = [
        Control("mass", "mass factor", 1.0, 0.25, 8.0, log=True),
        Control("stiffness", "bending-stiffness factor", 1.0, 0.25, 16.0, log=True),
    ]
    return Explorer(fig, update, controls, "Mass and bending stiffness (Figs 15-18)")


def damper_explorer(n=N_LIVE):
    """Chapter 5: damper mass, tuning, loss factor, position and target modes (Figs 21, 22)."""
    from . import Platform, TunedMassDamper, optimal_absorber
    from .figures import dampers as fd

    base = _paper()
    L, m = base.beam.length, base.beam.mass
    f = _grid(base, n)  # resolves the undamped peaks; the damped ones are broad
    modes = {"both on mode 1": (1, 1), "mode 1 and mode 2": (1, 2)}
    roots = base.natural_frequencies(2).real

    def damped(mass_percent, tuning, eta, x, layout):
        ma = mass_percent / 100.0 * m
        out = []
        for at, mode in zip((x * L, (1.0 - x) * L), modes[layout], strict=True):
            mu = ma / base.modal_mass(mode, at=at)
            ratio, _ = optimal_absorber(mu)
            out.append(TunedMassDamper(ma, tuning * ratio * roots[mode - 1], eta, at))
        return Platform(base.beam, base.isolator, dampers=out)

    def update(mass_percent, tuning, eta, x, layout):
        return fd.fig21_curves(base, damped(mass_percent, tuning, eta, x, layout), f)

    # the paper's dampers: 2.5 % of the mass, loss factor of eq. (32) on the computed modal mass
    eta0 = optimal_absorber(0.025 * m / base.modal_mass(1, at=0.0))[1]

    controls = [
        Control("mass_percent", "damper mass (% of m)", 2.5, 0.25, 10.0, log=True),
        Control("tuning", "tuning x eq. (32)", 1.0, 0.7, 1.3, step=0.005),
        Control("eta", "damper loss factor", eta0, 0.02, 1.5, log=True),
        Control("x", "damper position x/L (mirrored)", 0.0, 0.0, 0.5, step=0.01),
        Control("layout", "target modes", "both on mode 1", options=tuple(modes)),
    ]
    fig = fd.fig21(base, damped(2.5, 1.0, eta0, 0.0, "both on mode 1"), f)
    return Explorer(fig, update, controls, "Tuned mass dampers (Figs 21, 22)")
