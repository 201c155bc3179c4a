"""The 'Checks against the paper' tables must be able to fail."""

import pytest

from isoplat.report import Check, checks_table


def _row(**kw):
    base = dict(statement="s", paper="1", computed=1.0, expected=1.0, reproduces=True)
    base.update(kw)
    return Check(**base)


def test_a_wrong_value_fails_the_table():
    with pytest.raises(AssertionError, match="computed 1.1"):
        checks_table([_row(), _row(computed=1.1, rtol=0.05)])


def test_tolerances_are_respected():
    checks_table([_row(computed=1.04, rtol=0.05), _row(computed=1e-9, expected=0.0, atol=1e-8)])


def test_nan_never_passes():
    with pytest.raises(AssertionError):
        checks_table([_row(computed=float("nan"), atol=1e300)])


@pytest.mark.parametrize("verdict", [False, "partly", "not comparable"])
def test_every_verdict_but_reproduces_needs_a_reason(verdict):
    with pytest.raises(AssertionError, match="needs a reason"):
        checks_table([_row(reproduces=verdict)])
    text = str(getattr(checks_table([_row(reproduces=verdict, reason="why")]), "data", ""))
    assert _row(reproduces=verdict).verdict + ": why" in text


def test_unknown_verdict_is_a_value_error():
    with pytest.raises(ValueError, match="reproduces must be"):
        _row(reproduces="maybe")


def test_glue_emits_what_myst_nb_reads(monkeypatch):
    import IPython.display

    shown = []
    monkeypatch.setattr(IPython.display, "display",
                        lambda data, raw, metadata: shown.append((data, metadata)))
    from isoplat.report import GLUE_PREFIX, glue

    assert glue("ch1_onset", 1.9036, ".2f") is None  # nothing printed at the end of a cell
    data, meta = shown[0]
    assert data == {GLUE_PREFIX + "text/markdown": "1.90"}
    assert meta == {"scrapbook": {"name": "ch1_onset", "mime_prefix": GLUE_PREFIX}}
    # the markdown entry and the key metadata of myst-nb's own glue of a Markdown object
    # (which also carries a text/plain repr that {glue:md} does not read)
    from IPython.display import Markdown
    from myst_nb import glue as mystnb_glue

    mystnb_glue("ch1_onset", Markdown("1.90"), display=False)
    md = GLUE_PREFIX + "text/markdown"
    assert shown[1][0][md] == data[md] and shown[1][1]["scrapbook"] == meta["scrapbook"]
    with pytest.raises(ValueError, match="key"):
        glue("bad key", 1.0)


def test_scientific_text_does_not_break(monkeypatch):
    import IPython.display

    from isoplat.report import GLUE_PREFIX, glue, scientific

    assert scientific(6.257e-3, 3) == "6.257\u00a0\u00d7\u00a010\u207b\u00b3"
    assert scientific(2.5e12, 1) == "2.5\u00a0\u00d7\u00a010\u00b9\u00b2"
    shown = []
    monkeypatch.setattr(IPython.display, "display",
                        lambda data, raw, metadata: shown.append(data))
    glue("kr0", 6.257e-3, ".3e")
    glue("text", "as is", ".3e")
    assert [d[GLUE_PREFIX + "text/markdown"] for d in shown] == [scientific(6.257e-3, 3), "as is"]
