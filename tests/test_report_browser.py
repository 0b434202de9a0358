"""The browsable report in a real browser: every figure renders, grouped as it should be,
and the page raises no console error (headless Chromium, Debian's `chromium` package)."""

import shutil

import pytest
from conftest import snakemake

pytestmark = pytest.mark.workflow
CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync"]


@pytest.fixture(scope="module")
def report(tiny_run):
    snakemake(tiny_run, "--report", "results/report.html")
    return tiny_run / "results/report.html"


def _shown(page, names):
    """The figures among `names` that the page shows as rendered images."""
    out = set()
    for src, width in page.evaluate("[...document.querySelectorAll('img')].map("
                                    "i => [i.src.slice(0, 200), i.naturalWidth])"):
        name = next((f for f in names if f.endswith(".png")
                     and f"filename={f.rsplit('/', 1)[-1]}" in src), None)
        if name and width > 0:
            out.add(name)
    return out


def _open(browser, report, errors):
    page = browser.new_page()
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(report.as_uri())
    return page


def test_every_figure_renders_in_chromium(report):
    sync_api = pytest.importorskip("playwright.sync_api")
    if not shutil.which(CHROMIUM):
        pytest.skip("Debian's chromium is not installed (.ci/run installs it)")
    errors, shown = [], set()
    with sync_api.sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=ARGS)
        page = _open(browser, report, errors)
        categories = page.evaluate("window.categories")
        results = page.evaluate("Object.keys(window.results)")
        figures = {r for r in results if r.endswith(".png")}
        assert {"Paper figures", "Extensions", "Validation"} <= set(categories)
        grouped = {r for c in ("Paper figures", "Extensions") for sub in categories[c].values()
                   for r in sub}
        assert figures <= grouped and len(figures) >= 19  # 12 figures, 7 scenes
        for category in ("Paper figures", "Extensions"):
            for sub, items in categories[category].items():
                page = _open(browser, report, errors)
                page.get_by_role("link", name=category, exact=True).click()
                page.get_by_role("link", name=sub, exact=True).click()
                rows = page.locator("tr:has(a[iconname=eye])")  # the results, one a row
                assert rows.count() == len(items)
                for k in range(rows.count()):
                    rows.nth(k).locator("a[iconname=eye]").click()
                    page.wait_for_timeout(150)
                    shown |= _shown(page, items)
        # the landing page's outcome table links each figure: following one opens its page
        page = _open(browser, report, errors)
        page.get_by_role("link", name="fig1_density.png", exact=True).click()
        page.wait_for_timeout(300)
        text = page.locator("body").inner_text()
        assert "results/figures/fig1_density.png" in text and "Fig. 1." in text
        assert "claims pass (results/reports/fig1_density.json)" in text
        browser.close()
    assert shown == figures, sorted(figures - shown)
    assert errors == []
