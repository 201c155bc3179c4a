"""Source hygiene: no control characters in the library or the notebooks.

A docstring or an f-string written without ``r`` turns ``\\frac``, ``\\tau`` or ``\\to`` into a
form feed or a tab, which Sphinx then renders as "rac" or "au" in the API page and the book.
"""

import json
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f]|\t")
FILES = sorted((ROOT / "src").rglob("*.py")) + sorted((ROOT / "book").glob("*.ipynb"))


def _texts(path):
    if path.suffix == ".ipynb":
        for i, cell in enumerate(json.loads(path.read_text())["cells"]):
            yield f"cell {i}", "".join(cell["source"])
    else:
        yield "file", path.read_text()


@pytest.mark.parametrize("path", FILES, ids=lambda p: str(p.relative_to(ROOT)))
def test_no_control_characters(path):
    bad = [(where, hex(ord(m.group()))) for where, text in _texts(path)
           for m in CONTROL.finditer(text)]
    assert not bad, f"{path.name}: control characters {bad[:5]}"


def test_the_check_can_fail():
    assert CONTROL.search("\\frac".replace("\\f", "\f"))
    assert CONTROL.search("$\tau$")
