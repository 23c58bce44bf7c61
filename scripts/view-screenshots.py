#!/usr/bin/env python3
"""Screenshots of a `throwcam view` page in headless Chromium, for the docs (docs/images/):
    scripts/view-screenshots.py [results/view/paper-scene/view.html] [docs/images] [--camera P1]
writes <out>/view-top.png (the top view) and <out>/view-camera.png (one camera's own view, with
its panel open beside it), 1280x800, and prints how long the page took to be ready."""
import argparse
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "browser"))
from cdp import Browser  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("page", nargs="?", default=str(ROOT / "results/view/paper-scene/view.html"))
    parser.add_argument("out", nargs="?", default=str(ROOT / "docs/images"))
    parser.add_argument("--camera", default="C3", help="the camera whose view is shot")
    a = parser.parse_args()
    page_path = pathlib.Path(a.page).resolve()
    if not page_path.is_file():
        sys.exit("view-screenshots: no page at %s (throwcam view or throwcam report writes one)" % page_path)
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    with Browser() as browser:
        page = browser.open(page_path.as_uri(), width=1280, height=800)
        ready_s = page.wait_for("window.throwcamView && window.throwcamView.ready === true")
        page.evaluate("throwcamView.view('top')")
        browser.pump(0.3)
        (out / "view-top.png").write_bytes(page.screenshot())
        at = page.evaluate("throwcamView.screenOf(%r)" % a.camera)
        page.click(at["x"], at["y"])
        page.evaluate("throwcamView.view(%r)" % a.camera)
        browser.pump(0.5)
        (out / "view-camera.png").write_bytes(page.screenshot())
        errors = page.errors + page.evaluate("throwcamView.errors")
    if errors:
        sys.exit("view-screenshots: the page reported errors: %s" % errors)
    print("ready %.2f s after navigation; wrote %s and %s" % (ready_s, out / "view-top.png", out / "view-camera.png"))


if __name__ == "__main__":
    main()
