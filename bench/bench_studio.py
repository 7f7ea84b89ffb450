"""Speed of tyrekit studio as a user meets it, in headless Chromium (not a test).

Run: python bench/bench_studio.py [--scale S]

Starts the studio's server on 127.0.0.1 with the example tyre and a rig-like Calspan pair (``--scale`` of the
full-size runs, default 1: about 135k samples), and prints, against the targets of docs/studio.md#speed:

- opening the page until its first panel is drawn (target 2 s), and the Explore panel after it;
- a parameter edit until the page shows it: the ten curves of 200 points worked out on the server (timed there
  alone too) and sent (target 100 ms);
- the same edit while a fit of the whole pair runs in the background.
"""

from __future__ import annotations

import argparse
import re
import shutil
import statistics
import tempfile
import time
from pathlib import Path
from typing import Any, List, Tuple

from tyrekit.io import write_ttc_mat
from tyrekit.studio.app import Studio
from tyrekit.studio.server import read_files, start
from tyrekit.studio.session import Session
from tyrekit.synthetic import fs_tyre, rig_cornering, rig_drive_brake

LISTEN = """() => {
    window.tyrekitChanges = [];
    document.addEventListener("click", () => { window.tyrekitClick = performance.now(); window.tyrekitChanges = []; },
                              true);
    Bokeh.documents[0].on_change(() => window.tyrekitChanges.push(performance.now() - window.tyrekitClick), true);
}"""
"""Records, in the page, the time of every change of the Bokeh document after the last click [ms]."""
FROM_SERVER_MS = 5.0
"""A document change later than this after the click came from the server (the click's own change is at once)."""


def edit(page: Any, count: int, value: float) -> Tuple[float, float, float]:
    """Seconds from clicking Set to the server's first change reaching the page (the curves, in one message), to
    its last change, and to the page showing the edit."""
    page.get_by_label("value", exact=True).fill(f"{value}")
    clock = time.perf_counter()
    page.get_by_role("button", name="Set", exact=True).click()
    page.get_by_text(re.compile(rf" {count} edit\(s\)$")).wait_for(timeout=120_000)
    shown = time.perf_counter() - clock
    time.sleep(0.3)
    changes = [t for t in page.evaluate("window.tyrekitChanges") if t > FROM_SERVER_MS]
    return 1e-3 * min(changes), 1e-3 * max(changes), shown


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scale", type=float, default=1.0, help="fraction of the full-size rig-like runs")
    args = parser.parse_args()
    from playwright.sync_api import sync_playwright

    chromium = shutil.which("chromium")
    if chromium is None:
        raise SystemExit("bench_studio.py needs chromium on PATH")
    session = Session()
    studio = Studio(session)
    server_side: List[float] = []
    for i in range(20):
        session.tyre.params["PDY1"] = 1.0 + 0.01 * i
        clock = time.perf_counter()
        studio.refresh_tyre()
        server_side.append(time.perf_counter() - clock)
    print(f"server: the Explore views redrawn after an edit in {1e3 * statistics.median(server_side):.1f} ms")
    with tempfile.TemporaryDirectory() as folder:
        truth = fs_tyre()
        files = [Path(folder) / "cornering.mat", Path(folder) / "drive_brake.mat"]
        write_ttc_mat(rig_cornering(truth, seed=1, scale=args.scale), files[0])
        write_ttc_mat(rig_drive_brake(truth, seed=2, scale=args.scale), files[1])
        for label, opened in (("the example tyre only", []), (f"and the pair (scale {args.scale:g})", files)):
            url, server = start(read_files(opened))
            with sync_playwright() as p:
                browser = p.chromium.launch(executable_path=chromium, args=["--no-sandbox"])
                page = browser.new_page(viewport={"width": 1400, "height": 1000})
                clock = time.perf_counter()
                page.goto(url)
                page.get_by_text("Channels refused", exact=True).wait_for(timeout=60_000)
                opened_in = time.perf_counter() - clock
                page.locator(".bk-tab", has_text=re.compile("^Explore$")).click()
                page.get_by_text(re.compile(r" 0 edit\(s\)$")).wait_for(timeout=60_000)
                print(
                    f"page open with {label}: {opened_in:.2f} s (target 2 s); the Explore panel drawn "
                    f"{time.perf_counter() - clock - opened_in:.2f} s after"
                )
                page.evaluate(LISTEN)
                page.get_by_label("parameter").fill("PDY1")
                page.get_by_label("parameter").press("Enter")
                times = [edit(page, i + 1, 1.0 + 0.01 * i) for i in range(10)]
                first, last, shown = (1e3 * statistics.median(t[k] for t in times) for k in range(3))
                print(
                    f"  an edit: the new curves in the page {first:.0f} ms after the click (target 100 ms), the "
                    f"last change {last:.0f} ms, shown {shown:.0f} ms (medians of 10)"
                )
                if opened:
                    page.locator(".bk-tab", has_text=re.compile("^Fit$")).click()
                    page.get_by_role("button", name="Run fit").click()
                    page.locator(".bk-tab", has_text=re.compile("^Explore$")).click()
                    time.sleep(2.0)
                    times = [edit(page, i + 11, 1.2 + 0.01 * i) for i in range(3)]
                    print(
                        "  during the fit: the new curves in the page after "
                        f"{[round(1e3 * t[0]) for t in times]} ms, shown after {[round(1e3 * t[2]) for t in times]} ms"
                    )
                    page.locator(".bk-tab", has_text=re.compile("^Fit$")).click()
                    page.get_by_role("button", name="Cancel").click()
                browser.close()
            server.stop()


if __name__ == "__main__":
    main()
