"""One headless Chromium for the page tests and the view benchmark, driven by Playwright.

The tests of the report (tests/test_cell_report.py) and of the 3D view
(tests/test_view.py) and bench/view_bench.py render robocell's pages in the machine's own
Chromium with software WebGL (SwiftShader). This module is the one place that knows how:
it finds the Chromium executable, launches it once (the ``browser`` fixture in
tests/conftest.py keeps one per pytest worker process for the whole session), opens a
fresh page in a fresh browser context per use with a given viewport, collects what the
page writes on its console and its uncaught exceptions, takes screenshots, and reads the
JSON that the page's hash-driven test hook (``selfTest`` in robocell/view/viewer.js)
writes into ``#robocell-test``.

Playwright drives the system Chromium (``launch(executable_path=...)``); it never
downloads a browser of its own, so ``playwright install`` is not needed. Without the
``playwright`` package (requirements-peers.txt) or without Chromium, :func:`unavailable`
says what to install and the tests skip.

Why here, in tests/, and not in the ``robocell`` package: it is test machinery, not
robocell's API, and must not ship in the wheel or make Playwright look like a dependency
of robocell. pytest already puts tests/ on ``sys.path`` (the test files import their
neighbours by name), and the bench runs from a checkout, where tests/ is always there, so
bench/view_bench.py inserts tests/ into ``sys.path`` and imports this module. It imports
neither pytest nor robocell, so the bench can use it outside pytest.
"""

from __future__ import annotations

import io
import json
import os
import shutil
import tempfile
from pathlib import Path
from typing import Any

#: Where Chromium is looked for, in this order.
CHROMIUM_CANDIDATES = ("/usr/bin/chromium", "chromium", "chromium-browser", "google-chrome")

#: Chromium's command-line flags: software WebGL for the 3D view (SwiftShader; without
#: these Chromium warns on the page's console) and no background work.
CHROMIUM_FLAGS = (
    "--no-sandbox",
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
    "--disable-extensions",
    "--hide-scrollbars",
)

#: Chromium's headless window when no size is given (what --dump-dom used to lay out in).
DEFAULT_VIEWPORT = (800, 600)

#: Seconds to wait for a page to load or for its test hook to answer before failing.
TIMEOUT_S = 120.0

INSTALL_PLAYWRIGHT = "pip install -r requirements-peers.txt, or pip install playwright==1.65.2"
INSTALL_CHROMIUM = "apt-get install chromium"


class PageTimeout(AssertionError):
    """A page did not reach the awaited state in time (a failed test, with the reason)."""


def find_chromium() -> str | None:
    """The Chromium executable to use, or None."""
    for c in CHROMIUM_CANDIDATES:
        path = shutil.which(c)
        if path:
            return path
    return None


def unavailable() -> str | None:
    """Why pages cannot be rendered here (what to install), or None if they can."""
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        return (
            f"Playwright not installed ({INSTALL_PLAYWRIGHT}; it drives the system Chromium, "
            "no `playwright install`); pages are not rendered"
        )
    if find_chromium() is None:
        return f"headless Chromium not installed ({INSTALL_CHROMIUM}); pages are not rendered"
    return None


def _uri(target: Path | str, fragment: str = "") -> str:
    uri = target.resolve().as_uri() if isinstance(target, Path) else str(target)
    return uri + ("#" + fragment if fragment else "")


def decode_png(png: bytes) -> Any:
    """A PNG as a float RGB array in [0, 1], shape (height, width, 3) (as matplotlib reads it)."""
    import matplotlib.image

    return matplotlib.image.imread(io.BytesIO(png), format="png")[..., :3]


def colours(img: Any) -> int:
    """The number of distinct colours of an RGB image in [0, 1]."""
    import numpy as np

    rgb = np.round(np.asarray(img)[..., :3] * 255).astype(np.uint32)
    return len(np.unique((rgb[..., 0] << 16) | (rgb[..., 1] << 8) | rgb[..., 2]))


class Browser:
    """One Chromium process (with Playwright's driver); pages are opened with :meth:`open`."""

    def __init__(self, executable: str | None = None) -> None:
        from playwright.sync_api import sync_playwright

        exe = executable or find_chromium()
        if exe is None:
            raise RuntimeError(f"no Chromium found ({INSTALL_CHROMIUM})")
        self.executable = exe
        # Chromium's profile files and caches go to a home of its own, not the user's.
        self._home = tempfile.mkdtemp(prefix="robocell-chromium-")
        self._pw = sync_playwright().start()
        try:
            self._browser = self._pw.chromium.launch(
                executable_path=exe,
                headless=True,
                args=list(CHROMIUM_FLAGS),
                env={**os.environ, "HOME": self._home},
                timeout=TIMEOUT_S * 1000,
            )
        except Exception:
            self._pw.stop()
            shutil.rmtree(self._home, ignore_errors=True)
            raise

    @property
    def version(self) -> str:
        return self._browser.version

    def open(
        self,
        target: Path | str,
        fragment: str = "",
        *,
        viewport: tuple[int, int] = DEFAULT_VIEWPORT,
        wait_for: str | None = None,
        timeout: float = TIMEOUT_S,
    ) -> Page:
        """Load ``target`` (a file or a URI) with ``#fragment`` in a fresh context whose
        viewport is ``viewport`` (CSS px, scale 1), wait for its load event and, if given,
        for the CSS selector ``wait_for`` to be in the DOM. Use as a context manager or
        :meth:`Page.close` it."""
        context = self._browser.new_context(
            viewport={"width": viewport[0], "height": viewport[1]}, device_scale_factor=1
        )
        page = Page(context, timeout)
        try:
            page.goto(_uri(target, fragment), wait_for=wait_for)
        except BaseException:
            page.close()
            raise
        return page

    def close(self) -> None:
        try:
            self._browser.close()
        finally:
            self._pw.stop()
            shutil.rmtree(self._home, ignore_errors=True)

    def __enter__(self) -> Browser:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class Page:
    """One loaded page: its problems (console messages, uncaught errors), DOM,
    screenshots and test hook. ``.page`` is Playwright's page for anything else."""

    def __init__(self, context: Any, timeout: float) -> None:
        self.context = context
        self.page = context.new_page()
        self.timeout_ms = timeout * 1000
        self.page.set_default_timeout(self.timeout_ms)
        self._problems: list[str] = []
        self.page.on("console", self._on_console)
        self.page.on("pageerror", self._on_error)

    def _on_console(self, msg: Any) -> None:
        loc = msg.location or {}
        where = f" ({loc.get('url', '')}:{loc.get('lineNumber', '')})" if loc.get("url") else ""
        self._problems.append(f"console.{msg.type}: {msg.text}{where}")

    def _on_error(self, err: Any) -> None:
        self._problems.append(f"Uncaught {getattr(err, 'name', 'Error')}: {getattr(err, 'message', err)}")

    # ------------------------------------------------------------------ loading and state

    def goto(self, uri: str, *, wait_for: str | None = None) -> None:
        from playwright.sync_api import TimeoutError as PlaywrightTimeout

        self.uri = uri
        try:
            self.page.goto(uri, wait_until="load")
        except PlaywrightTimeout as e:
            raise PageTimeout(f"{uri[:200]} did not load within {self.timeout_ms / 1000:.0f} s") from e
        if wait_for is not None:
            try:
                self.page.wait_for_selector(wait_for, state="attached")
            except PlaywrightTimeout as e:
                raise PageTimeout(
                    f"{wait_for} did not appear within {self.timeout_ms / 1000:.0f} s on {uri[:200]}; "
                    f"page problems: {self.problems()}"
                ) from e

    def mark(self) -> int:
        """A position in the problem list: ``problems(since=mark)`` tells what came after."""
        return len(self._problems)

    def problems(self, since: int = 0) -> list[str]:
        """Everything the page wrote on its console (any level) and its uncaught
        exceptions, in order. The browser's own log is not seen here."""
        return self._problems[since:]

    def dom(self) -> str:
        """The page's DOM as HTML (what --dump-dom printed)."""
        return self.page.content()

    def evaluate(self, expression: str, arg: Any = None) -> Any:
        return self.page.evaluate(expression, arg)

    # ------------------------------------------------------------------ screenshots

    def screenshot(self, path: Path | None = None, *, full_page: bool = False) -> Any:
        """The viewport (or the whole page) as a float RGB array in [0, 1]; also written
        to ``path`` as a PNG if given."""
        png = self.page.screenshot(full_page=full_page)
        if path is not None:
            Path(path).write_bytes(png)
        return decode_png(png)

    # ------------------------------------------------------------------ the test hook

    def test_result(self) -> dict:
        """The JSON that the page's test hook wrote into #robocell-test (waits for it)."""
        from playwright.sync_api import TimeoutError as PlaywrightTimeout

        try:
            self.page.wait_for_function(
                "() => { const e = document.getElementById('robocell-test'); return !!(e && e.textContent); }"
            )
        except PlaywrightTimeout as e:
            raise PageTimeout(
                f"the page's test hook wrote nothing into #robocell-test within "
                f"{self.timeout_ms / 1000:.0f} s ({self.page.url[:200]}); page problems: {self.problems()}"
            ) from e
        return json.loads(self.page.text_content("#robocell-test") or "")

    def hook(self, fragment: str) -> dict:
        """Set the address fragment to ``fragment`` on the loaded page (the view runs its
        test hook again on the change, no reload) and return the hook's JSON."""
        self.page.evaluate(
            """(frag) => {
                const pre = document.getElementById('robocell-test');
                if (pre) pre.remove();
                if (location.hash === '#' + frag) location.hash = '';  // so that it changes
                location.hash = frag;
            }""",
            fragment,
        )
        return self.test_result()

    # ------------------------------------------------------------------ closing

    def close(self) -> None:
        self.context.close()

    def __enter__(self) -> Page:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
