"""The built HTML book and the Voilà explorer app, opened in a real (headless) browser.

Debian's Chromium (``/usr/bin/chromium``) driven by Playwright; no browser download. Every
page of ``_build/html`` is served on 127.0.0.1 and must load with HTTP 200 for every resource,
no request to any other host, no console error, every image decoded and the math typeset by
the local MathJax. Screenshots land in ``_build/screenshots/``.

Set ``ISOPLAT_SKIP_BROWSER=1`` to skip these tests on a machine without Chromium; CI installs
it (``.ci/run``) and runs them.
"""

from __future__ import annotations

import functools
import http.server
import os
import socket
import subprocess
import sys
import threading
import time
import urllib.parse
import urllib.request
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
HTML = ROOT / "_build" / "html"
SHOTS = ROOT / "_build" / "screenshots"
CHROMIUM = os.environ.get("ISOPLAT_CHROMIUM", "/usr/bin/chromium")
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-background-networking",
        "--disable-component-update", "--disable-sync", "--no-first-run"]

if os.environ.get("ISOPLAT_SKIP_BROWSER"):
    pytest.skip("ISOPLAT_SKIP_BROWSER is set", allow_module_level=True)


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def browser():
    from playwright.sync_api import sync_playwright

    if not Path(CHROMIUM).exists():
        pytest.fail(f"Chromium not found at {CHROMIUM} (apt-get install -y chromium)")
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=ARGS, headless=True)
        yield b
        b.close()


@pytest.fixture(scope="module")
def book_server():
    if not (HTML / "index.html").exists():
        subprocess.run(["bash", str(ROOT / "tools" / "book.sh")], check=True)
    port = _free_port()
    handler = functools.partial(http.server.SimpleHTTPRequestHandler, directory=str(HTML))

    class Quiet(handler.func):
        def log_message(self, *args):
            pass

    server = http.server.ThreadingHTTPServer(("127.0.0.1", port),
                                             functools.partial(Quiet, directory=str(HTML)))
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{port}"
    server.shutdown()


def _pages():
    return sorted(p.relative_to(HTML).as_posix() for p in HTML.rglob("*.html")
                  if "_static" not in p.parts and "_sources" not in p.parts)


class PageLog:
    """Every request, failed response and console error of one page."""

    def __init__(self, page):
        self.requests, self.bad, self.errors = [], [], []
        page.on("request", lambda r: self.requests.append(r.url))
        page.on("response", lambda r: r.status != 200 and self.bad.append((r.status, r.url)))
        page.on("requestfailed", lambda r: self.bad.append(("failed", r.url)))
        page.on("console", lambda m: m.type == "error" and self.errors.append(m.text))
        page.on("pageerror", lambda e: self.errors.append(str(e)))

    def foreign(self):
        hosts = {urllib.parse.urlsplit(u).hostname for u in self.requests
                 if not u.startswith(("data:", "blob:", "about:"))}
        return sorted(h for h in hosts if h != "127.0.0.1")


def test_every_book_page_loads_offline_and_typeset(browser, book_server):
    if not (HTML / "index.html").exists():
        pytest.fail("no built book")
    SHOTS.mkdir(parents=True, exist_ok=True)
    pages = _pages()
    assert any(p.endswith("03-beam.html") for p in pages)
    problems = []
    for rel in pages:
        page = browser.new_page(viewport={"width": 1280, "height": 900})
        log = PageLog(page)
        page.goto(f"{book_server}/{rel}", wait_until="networkidle")
        # MathJax 3 typesets asynchronously; wait for it where the page has math
        has_math = page.evaluate("() => !!window.MathJax")
        if has_math:
            page.wait_for_function(
                "() => window.MathJax && MathJax.startup && MathJax.startup.promise "
                "&& (MathJax.startup.promise.then(() => window.__typeset = true), "
                "window.__typeset === true)", timeout=60_000)
        images = page.evaluate(
            "() => Array.from(document.images).map(i => [i.currentSrc, i.complete, "
            "i.naturalWidth])")
        broken = [src for src, done, w in images if not (done and w > 0)]
        text = page.inner_text("article") if page.query_selector("article") else ""
        raw_math = "$$" in text or "\\begin{" in text
        name = rel.replace("/", "_").replace(".html", ".png")
        page.screenshot(path=str(SHOTS / name), full_page=True)
        for label, bad in (("non-200", log.bad), ("foreign hosts", log.foreign()),
                           ("console errors", log.errors), ("broken images", broken)):
            if bad:
                problems.append(f"{rel}: {label}: {bad[:5]}")
        if raw_math:
            problems.append(f"{rel}: untypeset math left in the page")
        page.close()
    assert not problems, "\n".join(problems)


def _serve(cmd, env, ready_url, name, value):
    """Start a server process, wait until ``ready_url`` answers, yield ``value``, stop it."""
    proc = subprocess.Popen(cmd, cwd=ROOT, env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT)
    deadline = time.time() + 90
    while time.time() < deadline and proc.poll() is None:
        try:
            urllib.request.urlopen(ready_url, timeout=2)
            break
        except OSError:
            time.sleep(0.5)
    else:
        proc.kill()
        pytest.fail(f"{name} did not start:\n" + proc.stdout.read().decode(errors="replace"))
    yield value
    proc.terminate()
    try:
        proc.wait(timeout=10)
    except subprocess.TimeoutExpired:
        proc.kill()


@pytest.fixture(scope="module")
def voila_app():
    port = _free_port()
    env = dict(os.environ, MPLBACKEND="Agg",
               JUPYTER_PATH=str(ROOT / "share" / "jupyter"))
    voila = Path(sys.executable).with_name("voila")
    url = f"http://127.0.0.1:{port}/"
    yield from _serve(
        [str(voila), str(ROOT / "book" / "explorer.ipynb"), "--template=isoplat",
         "--no-browser", f"--port={port}", "--Voila.ip=127.0.0.1"],
        env, url, "Voila", url)


def test_voila_app_slider_changes_the_plot(browser, voila_app):
    SHOTS.mkdir(parents=True, exist_ok=True)
    page = browser.new_page(viewport={"width": 1280, "height": 1100})
    log = PageLog(page)
    page.goto(voila_app, wait_until="networkidle", timeout=120_000)
    image = page.locator(".widget-image").first
    image.wait_for(state="visible", timeout=120_000)
    before = image.get_attribute("src")
    page.screenshot(path=str(SHOTS / "voila-before.png"), full_page=True)
    slider = page.locator(".widget-slider .ui-slider-handle, .widget-slider .noUi-handle").first
    slider.focus()
    for _ in range(15):
        page.keyboard.press("ArrowRight")
    page.wait_for_function(
        "(b) => { const i = document.querySelector('.widget-image'); return i && i.src !== b; }",
        arg=before, timeout=30_000)
    after = image.get_attribute("src")
    page.wait_for_timeout(3000)  # let the last of the queued updates arrive
    page.screenshot(path=str(SHOTS / "voila-after.png"), full_page=True)
    assert after != before
    assert not log.foreign(), log.foreign()
    assert not [b for b in log.bad if b[0] != 404 or "favicon" not in b[1]], log.bad
    page.close()


@pytest.fixture(scope="module")
def jupyterlab():
    """JupyterLab as tools/lab.sh starts it (same offline flags), on a free port."""
    port = _free_port()
    token = "isoplat-test"
    lab_sh = (ROOT / "tools" / "lab.sh").read_text()
    flags = [line.strip().rstrip("\\").strip().replace("${ROOT}", str(ROOT)).replace('"', "")
             for line in lab_sh.splitlines() if line.strip().startswith("--LabApp.")]
    assert len(flags) == 4, flags  # the flags that keep JupyterLab off the web
    jupyter = Path(sys.executable).with_name("jupyter")
    base = f"http://127.0.0.1:{port}"
    yield from _serve(
        [str(jupyter), "lab", "--no-browser", f"--port={port}", "--ServerApp.ip=127.0.0.1",
         f"--ServerApp.root_dir={ROOT}", f"--IdentityProvider.token={token}",
         "--LabApp.expose_app_in_browser=True", *flags,
         *(["--allow-root"] if os.geteuid() == 0 else [])],
        dict(os.environ), f"{base}/api/status?token={token}", "JupyterLab", (base, token))


def test_chapter_notebook_runs_live_in_jupyterlab(browser, jupyterlab):
    """A reader opens chapter 1 in JupyterLab, runs it, and moves the explorer's slider."""
    base, token = jupyterlab
    SHOTS.mkdir(parents=True, exist_ok=True)
    page = browser.new_page(viewport={"width": 1280, "height": 1000})
    log = PageLog(page)
    page.goto(f"{base}/lab/tree/book/01-isolator.ipynb?token={token}",
              wait_until="networkidle", timeout=120_000)
    page.wait_for_function(
        "() => window.jupyterapp && window.jupyterapp.shell.currentWidget "
        "&& window.jupyterapp.shell.currentWidget.sessionContext "
        "&& window.jupyterapp.shell.currentWidget.sessionContext.session "
        "&& window.jupyterapp.shell.currentWidget.sessionContext.session.kernel",
        timeout=120_000)
    page.evaluate("() => window.jupyterapp.commands.execute('notebook:run-all-cells')")
    image = page.locator(".jp-OutputArea .widget-image").first
    image.wait_for(state="attached", timeout=180_000)
    image.scroll_into_view_if_needed()
    before = image.get_attribute("src")
    slider = page.locator(".jp-OutputArea .widget-slider .noUi-handle, "
                          ".jp-OutputArea .widget-slider .ui-slider-handle").first
    slider.focus()
    for _ in range(10):
        page.keyboard.press("ArrowRight")
    page.wait_for_function(
        "(b) => { const i = document.querySelector('.jp-OutputArea .widget-image');"
        " return i && i.src !== b; }", arg=before, timeout=60_000)
    page.screenshot(path=str(SHOTS / "jupyterlab-ch1.png"))
    # the settings override keeps the news and update notifications from asking to go online
    assert page.get_by_text("Jupyter news").count() == 0
    errors = page.locator(".jp-OutputArea-output[data-mime-type='application/vnd.jupyter.stderr']"
                          " .jp-RenderedText:has-text('Error')")
    assert errors.count() == 0
    assert not log.foreign(), log.foreign()
    page.close()
