"""'Checks against the paper' tables: every row computed, asserted, and shown.

Each chapter of the book ends with such a table. A row pairs what the paper states with what
the model computes and with an *independent expectation* the computed value must meet (the
paper's value within its printed rounding when the model reproduces it; otherwise an
independent computation, e.g. a closed form). :func:`checks_table` asserts every row, so a
regression fails the book build and nbval, and returns the table for display.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

__all__ = ["Check", "checks_table", "glue", "scientific"]

_VERDICTS = {
    True: "reproduces",
    False: "does not reproduce",
    "partly": "reproduces in part",
    "not comparable": "not comparable",
}


@dataclass(frozen=True)
class Check:
    """One row of a 'Checks against the paper' table.

    Parameters
    ----------
    statement : str
        What the paper says (short).
    paper : str
        The paper's value as printed (text: it may be "~1.4 f0" or "almost 20 times").
    computed : float
        The model's value.
    expected : float
        Independent expectation ``computed`` must equal within ``rtol``/``atol``.
    reproduces : bool or str
        Verdict: does the model reproduce the paper's statement? The string ``"partly"``
        when it holds in one reading or range and not in another; ``"not comparable"`` when
        the paper's value cannot be computed (a measurement).
    reason : str
        Why (required for every verdict but ``True``); where the expectation comes from.
    rtol, atol : float
        Tolerances of the assertion.
    fmt : str
        Format of the computed value in the table.
    """

    statement: str
    paper: str
    computed: float
    expected: float
    reproduces: bool | str
    reason: str = ""
    rtol: float = 0.0
    atol: float = 0.0
    fmt: str = ".4g"

    def __post_init__(self):
        if self.reproduces not in _VERDICTS:
            raise ValueError(
                f"reproduces must be True, False, 'partly' or 'not comparable', "
                f"got {self.reproduces!r}"
            )

    @property
    def verdict(self) -> str:
        return _VERDICTS[self.reproduces]

    def ok(self) -> bool:
        c, e = float(self.computed), float(self.expected)
        return math.isfinite(c) and abs(c - e) <= self.atol + self.rtol * abs(e)


def _markdown(checks) -> str:
    rows = [
        "| statement | paper | computed | verdict |",
        "| --- | --- | --- | --- |",
    ]
    for c in checks:
        verdict = c.verdict
        if c.reason:
            verdict += f": {c.reason}"
        rows.append(
            f"| {c.statement} | {c.paper} | {format(float(c.computed), c.fmt)} | {verdict} |"
        )
    return "\n".join(rows)


def checks_table(checks):
    """Assert every :class:`Check` and return the table (Markdown display object if IPython).

    Raises
    ------
    AssertionError
        Listing every row whose computed value misses its expectation.
    """
    checks = list(checks)
    failed = [c for c in checks if not c.ok()]
    if failed:
        lines = [
            f"{c.statement}: computed {c.computed!r}, expected {c.expected!r} "
            f"(rtol {c.rtol}, atol {c.atol})"
            for c in failed
        ]
        raise AssertionError("checks against the paper failed:\n" + "\n".join(lines))
    for c in checks:
        if c.reproduces is not True and not c.reason:
            raise AssertionError(f"{c.statement}: a '{c.verdict}' verdict needs a reason")
    text = _markdown(checks)
    try:
        from IPython.display import Markdown
    except ImportError:  # plain Python: the text is the table
        return text
    return Markdown(text)


#: MIME prefix myst-nb reads glued values under (``myst_nb.glue(..., display=False)``).
GLUE_PREFIX = "application/papermill.record/"


_SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def scientific(x, digits=2):
    """``x`` as ``"6.26 × 10⁻³"`` (``digits`` after the point), for text and tables.

    The spaces around the × do not break, so a number never wraps across lines.
    """
    mantissa, exponent = format(float(x), f".{int(digits)}e").split("e")
    return f"{mantissa}\u00a0\u00d7\u00a010{str(int(exponent)).translate(_SUPERSCRIPT)}"


def glue(key, value, fmt=None):
    """Make a computed number available to the book's text as ``{glue:md}`key```.

    Emits what ``myst_nb.glue(key, Markdown(text), display=False)`` emits (a hidden
    ``text/markdown`` output tagged with the key), without importing myst-nb, nbformat and
    jsonschema into the kernel (about a second per notebook). ``value`` is formatted with
    ``fmt`` (e.g. ``".3g"``; an exponent format such as ``".2e"`` is written as
    :func:`scientific`), or used as it is if it is a string. Returns nothing, so a call can
    end a notebook cell without printing.
    """
    if not isinstance(key, str) or not key.replace("_", "").replace("-", "").isalnum():
        raise ValueError(f"key must be letters, digits, '_' or '-', got {key!r}")
    if isinstance(value, str):
        text = value
    elif fmt and fmt.endswith("e"):
        text = scientific(value, int(fmt[1:-1] or 6))
    else:
        text = format(value, fmt or "")
    try:
        from IPython.display import display
    except ImportError:  # plain Python: nothing to glue into
        return
    display({GLUE_PREFIX + "text/markdown": text}, raw=True,
            metadata={"scrapbook": {"name": key, "mime_prefix": GLUE_PREFIX}})
