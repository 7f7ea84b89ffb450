"""tyrekit studio in a real browser: headless Chromium (Debian's ``chromium``, which ``scripts/test`` installs)
driven by Playwright against the server on 127.0.0.1.

One server and one page go through what a user does: open the page with a rig-like pair loaded, read the
channels refused, run a short fit and read the RMS table, edit a parameter and see the curve move, leave blocks
out and refit, download the .tir and read it back, open a broken file and see the message. Each panel is saved
as a screenshot in build/studio/ (docs/studio.md#screenshots).
"""

from __future__ import annotations

import re
import shutil
from pathlib import Path
from typing import Any, Dict, Iterator, Tuple

import pytest

import tyrekit

pytest.importorskip("scipy")
pytest.importorskip("panel")
playwright = pytest.importorskip("playwright.sync_api")
from tyrekit.io import write_ttc_dat, write_ttc_mat  # noqa: E402
from tyrekit.studio.server import read_files, start  # noqa: E402
from tyrekit.synthetic import (  # noqa: E402
    fs_tyre,  # noqa: E402
    rig_cornering,
    rig_drive_brake,
)

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
SHOTS = Path(__file__).resolve().parent.parent / "build" / "studio"
TIMEOUT = 180_000  # ms: a fit on a slow, busy machine
SHOT_NAMES = ("data", "fit", "explore", "broken", "blocks", "check")
"""The screenshots the tests take (SHOTS / f"{name}.png"), which docs/guide.md shows from docs/guide/
(``bash scripts/guide-screenshots`` takes and copies them)."""
GUIDE = Path(__file__).resolve().parent.parent / "docs" / "guide"


@pytest.fixture(scope="module")
def studio(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Tuple[str, Path]]:
    """The server's address, with a rig-like pair opened in every tab, and a folder of files to upload."""
    if CHROMIUM is None:
        pytest.skip("no chromium on PATH (scripts/test installs Debian's)")
    folder = tmp_path_factory.mktemp("studio_browser")
    truth = fs_tyre()
    write_ttc_mat(rig_cornering(truth, seed=7, scale=0.1), folder / "corner.mat")
    write_ttc_dat(rig_drive_brake(truth, seed=8, scale=0.1), folder / "drive.dat")
    (folder / "broken.mat").write_bytes(b"MATLAB 5.0 MAT-file" + bytes(200))
    url, server = start(read_files([folder / "corner.mat", folder / "drive.dat"]))
    try:
        yield url, folder
    finally:
        server.stop()


@pytest.fixture(scope="module")
def page(studio: Tuple[str, Path]) -> Iterator[Any]:
    url, _ = studio
    SHOTS.mkdir(parents=True, exist_ok=True)
    with playwright.sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=["--no-sandbox"])
        tab = browser.new_page(viewport={"width": 1400, "height": 1000}, accept_downloads=True)
        tab.set_default_timeout(60_000)
        tab.goto(url)
        tab.get_by_text("Channels refused", exact=True).wait_for()
        yield tab
        browser.close()


def test_0_the_guide_shows_every_screenshot_the_tests_take() -> None:
    assert sorted(p.stem for p in GUIDE.glob("*.png")) == sorted(SHOT_NAMES)
    guide = (GUIDE.parent / "guide.md").read_text(encoding="utf-8")
    assert all(f"(guide/{name}.png)" in guide for name in SHOT_NAMES)


def tab_of(page: Any, name: str) -> None:
    page.locator(".bk-tab", has_text=re.compile(f"^{name}$")).click()


def rms_rows(page: Any) -> Dict[Tuple[str, str], Tuple[int, float]]:
    """(sweeps, channel) -> (samples, RMS) of the Fit panel's table."""
    rows = {}
    for row in page.locator(".tabulator-row").all():
        cells = [c.inner_text().strip() for c in row.locator(".tabulator-cell").all()]
        kinds = [i for i, c in enumerate(cells) if c in ("side-slip", "slip-ratio")]
        if kinds and len(cells) >= kinds[0] + 4:
            kind, channel, samples, rms = cells[kinds[0] : kinds[0] + 4]
            rows[kind, channel] = (int(samples.replace(",", "")), float(rms))
    return rows


def run_fit(page: Any) -> Dict[Tuple[str, str], Tuple[int, float]]:
    tab_of(page, "Fit")
    button = page.get_by_role("button", name="Run fit")
    button.click()
    playwright.expect(button).to_be_disabled()
    playwright.expect(button).to_be_enabled(timeout=TIMEOUT)
    page.get_by_text(re.compile("^done$")).wait_for()
    page.locator(".tabulator-row", has_text="side-slip").first.wait_for()
    return rms_rows(page)


def test_1_data_panel_shows_what_was_read_and_refused(page: Any) -> None:
    tab_of(page, "Data")
    for text in ("corner.mat", "drive.dat", "100 % of the rolling samples outside 0.1-2 m"):
        page.get_by_text(text).first.wait_for()
    assert page.locator(".tabulator-row", has_text="SR").count() >= 1
    page.screenshot(path=str(SHOTS / "data.png"), full_page=True)


def test_2_a_short_fit_fills_the_rms_table(page: Any) -> None:
    tab_of(page, "Fit")
    for stage in ("fx0", "fx", "fy", "mz", "mx", "my"):  # leave fy0 and mz0
        page.get_by_role("button", name=stage, exact=True).click()
    rows = run_fit(page)
    samples, rms = rows["side-slip", "fy"]
    assert samples > 1000 and 0 < rms < 400, rows
    page.screenshot(path=str(SHOTS / "fit.png"), full_page=True)


def test_3_an_edit_moves_the_curve_and_undo_takes_it_back(page: Any) -> None:
    tab_of(page, "Explore")
    page.get_by_text(re.compile(r"^fitted .*0 edit\(s\)$")).wait_for()
    page.get_by_text(re.compile("Magic Formula condition")).first.wait_for()
    page.get_by_label("parameter").fill("PDY1")
    page.get_by_label("parameter").press("Enter")
    page.get_by_label("value", exact=True).fill("2.5")
    page.get_by_role("button", name="Set", exact=True).click()
    page.get_by_text(re.compile(r"1 edit\(s\)$")).wait_for()
    row = page.locator(".tabulator-row:visible", has_text="PDY1").first
    assert "2.5" in [c.inner_text().strip() for c in row.locator(".tabulator-cell").all()]
    page.screenshot(path=str(SHOTS / "explore.png"), full_page=True)
    page.get_by_label("value", exact=True).fill("-1")
    page.get_by_role("button", name="Set", exact=True).click()
    page.get_by_text(re.compile(r"mu_y > 0 \(4.E22, 4.E23\): fails")).first.wait_for()
    page.get_by_role("button", name="Undo", exact=True).click()
    page.get_by_role("button", name="Undo", exact=True).click()
    page.get_by_text(re.compile(r"0 edit\(s\)$")).wait_for()


def test_4_the_downloaded_tir_reads_back(page: Any, tmp_path: Path) -> None:
    tab_of(page, "Explore")
    page.get_by_label("value", exact=True).fill("2.25")
    page.get_by_role("button", name="Set", exact=True).click()
    page.get_by_text(re.compile(r"1 edit\(s\)$")).wait_for()
    with page.expect_download() as download:
        page.get_by_role("button", name=re.compile("Download .tir")).click()
    path = tmp_path / "downloaded.tir"
    download.value.save_as(path)
    assert tyrekit.read_tir(path).params["PDY1"] == 2.25


def test_5_leaving_blocks_out_and_refitting_uses_fewer_samples(page: Any) -> None:
    before = run_fit(page)
    tab_of(page, "Data")
    choice = page.locator("input.choices__input--cloned:visible")  # the text field of the blocks' MultiChoice
    for block in ("1", "2"):
        choice.click()
        choice.fill(block)
        choice.press("Enter")
    page.locator(".choices__item--selectable", has_text=re.compile("^2")).first.wait_for()
    after = run_fit(page)
    assert after["side-slip", "fy"][0] < before["side-slip", "fy"][0], (before, after)


def test_6_a_broken_file_is_a_message_and_the_page_goes_on(page: Any, studio: Tuple[str, Path]) -> None:
    _, folder = studio
    tab_of(page, "Data")
    page.locator("input[type=file]").set_input_files(str(folder / "broken.mat"))
    page.get_by_text(re.compile("broken.mat: not a readable MAT")).wait_for()
    page.screenshot(path=str(SHOTS / "broken.png"), full_page=True)
    page.get_by_text("corner.mat").first.wait_for()


def test_7_a_block_is_drawn_against_the_model_and_the_filters_narrow_the_list(page: Any) -> None:
    tab_of(page, "Blocks")
    page.get_by_text(re.compile(r"^block \d+, (alpha|kappa) sweep, \d+ samples: fx RMS")).wait_for()
    blocks = page.get_by_label("block", exact=True)
    every = blocks.locator("option").count()
    loads = page.get_by_label("load [N]", exact=True)
    loads.select_option(index=1)
    playwright.expect(blocks.locator("option")).not_to_have_count(every)
    assert 0 < blocks.locator("option").count() < every
    page.screenshot(path=str(SHOTS / "blocks.png"), full_page=True)


def test_8_the_check_panel_names_each_tyre(page: Any) -> None:
    tab_of(page, "Check")
    page.locator(".tabulator-row", has_text="(edited)").first.wait_for()
    page.screenshot(path=str(SHOTS / "check.png"), full_page=True)


def test_9_the_report_and_the_datasheet_download_as_pdf(page: Any, tmp_path: Path) -> None:
    for panel, label in (("Fit", "Download the report (PDF)"), ("Explore", "Download the datasheet (PDF)")):
        tab_of(page, panel)
        with page.expect_download(timeout=TIMEOUT) as download:
            page.get_by_role("button", name=label).click()
        path = tmp_path / "file.pdf"
        download.value.save_as(path)
        assert path.read_bytes().startswith(b"%PDF"), label


def test_10_a_click_in_the_time_view_leaves_a_block_out_and_another_takes_it_back(page: Any) -> None:
    tab_of(page, "Data")
    page.get_by_text(re.compile("^Conditions against time")).wait_for()
    page.get_by_text("blocks left out of the fit and the views").wait_for()
    page.wait_for_timeout(500)  # the blocks test 5 left out drawn in their field
    chosen = page.locator(".choices__list--multiple .choices__item:visible")
    before = chosen.count()
    canvas = page.locator(".bk-Figure:visible").first
    canvas.scroll_into_view_if_needed()
    canvas.click(position={"x": 400, "y": 60})
    playwright.expect(chosen).to_have_count(before + 1)
    canvas.click(position={"x": 400, "y": 60})
    playwright.expect(chosen).to_have_count(before)


def test_11_a_second_tab_keeps_its_own_session(page: Any, studio: Tuple[str, Path]) -> None:
    url, _ = studio
    tab_of(page, "Explore")
    title = page.get_by_text(re.compile(r" edit\(s\)$")).first
    title.wait_for()
    first = title.inner_text()
    other = page.context.browser.new_page(viewport={"width": 1400, "height": 1000})
    try:
        other.goto(url)
        other.get_by_text("Channels refused", exact=True).wait_for()
        tab_of(other, "Explore")
        # the other tab has the example tyre, not the first tab's fitted and edited one
        other.get_by_text(re.compile(r"^example \(MagicFormula61_Parameters.tir\).* 0 edit\(s\)$")).wait_for()
        other.get_by_label("parameter").fill("PDY1")
        other.get_by_label("parameter").press("Enter")
        other.get_by_label("value", exact=True).fill("3.0")
        other.get_by_role("button", name="Set", exact=True).click()
        other.get_by_text(re.compile(r" 1 edit\(s\)$")).wait_for()
    finally:
        other.close()
    assert page.get_by_text(re.compile(r" edit\(s\)$")).first.inner_text() == first
