"""The 3-D page of `throwcam view` in a real browser: headless Chromium (Debian's) loads
view.html from file:// and the test checks, against plan.yaml and the study files themselves,
that the page has no error, that its canvas draws, that it holds one object per camera, box and
frame where the files put them, and that a click on a camera or a frame opens its panel. Each
check is also shown to fail on a page that breaks it."""
import json
import os
import pathlib
import re
import shutil
import subprocess
import sys

import pytest
import yaml

sys.path.insert(0, str(pathlib.Path(__file__).parent))
from cdp import Browser, chromium_path  # noqa: E402

SOURCE = pathlib.Path(os.environ.get("THROWCAM_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
EXE = os.environ.get("THROWCAM_EXE", str(SOURCE / "build/release/app/throwcam"))
SCENE = SOURCE / "studies/paper/scene.yaml"
PLANT = SOURCE / "studies/plant/cell.yaml"
MM = 1e-3

pytestmark = pytest.mark.skipif(chromium_path() is None, reason="no chromium (scripts/setup.sh)")


def run(*args):
    subprocess.run([EXE, *map(str, args), "--quiet"], check=True)


@pytest.fixture(scope="module")
def pages(tmp_path_factory):
    """The quick start's path: a plan of the paper's scene, then its page; and the plant's."""
    root = tmp_path_factory.mktemp("view")
    run("plan", SCENE, "--cameras", 3, "--aim", "free", "--strategy", "greedy",
        "--global-evaluations", 60, "--local-evaluations", 30, "--validate-throws", 0,
        "--out", root / "plan")
    run("view", SCENE, "--plan", root / "plan", "--out", root / "paper")
    run("view", PLANT, "--out", root / "plant")
    return root


@pytest.fixture(scope="module")
def browser():
    with Browser() as b:
        yield b


def open_page(browser, folder):
    page = browser.open((folder / "view.html").resolve().as_uri())
    page.load_s = page.wait_for("window.throwcamView && window.throwcamView.ready === true")
    return page


def study_cameras(study_file):
    return {c["name"]: c["position_m"] for c in yaml.safe_load(study_file.read_text())["cameras"]}


def study_boxes(study_file):
    study = yaml.safe_load(study_file.read_text())
    plant = study.get("plant")
    if plant is None and "plant_file" in study:
        plant = yaml.safe_load((study_file.parent / study["plant_file"]).read_text())
    return [b["center_m"] for b in (plant or {}).get("boxes", [])]


# --- the checks, each a list of what is wrong ---------------------------------------------

def errors_of(page):
    return page.errors + page.evaluate("window.throwcamView.errors")


# The canvas as the test sees it (its own code, not the page's): drawn onto a 2-D canvas, the
# share of pixels that differ from the clear colour, and how many colours there are.
CANVAS_STATS = """(() => {
  const gl = document.querySelector('#viewport canvas');
  const c = document.createElement('canvas');
  c.width = gl.width; c.height = gl.height;
  const g = c.getContext('2d');
  g.drawImage(gl, 0, 0);
  const d = g.getImageData(0, 0, c.width, c.height).data;
  const bg = [d[0], d[1], d[2]];
  let differ = 0; const colours = new Set();
  for (let i = 0; i < d.length; i += 4 * 7) {
    if (Math.abs(d[i] - bg[0]) + Math.abs(d[i + 1] - bg[1]) + Math.abs(d[i + 2] - bg[2]) > 12) differ++;
    colours.add((d[i] >> 4) * 256 + (d[i + 1] >> 4) * 16 + (d[i + 2] >> 4));
  }
  return {share: differ / (d.length / 28), colours: colours.size, width: c.width};
})()"""


def canvas_problems(page):
    stats = page.evaluate(CANVAS_STATS)
    if stats["width"] == 0 or stats["share"] < 0.05 or stats["colours"] < 20:
        return ["the canvas is empty: %s" % stats]
    return []


def camera_problems(page, expected):
    """`expected`: name -> position (m) from the study and plan files."""
    shown = {c["name"]: c["position"] for c in page.evaluate("throwcamView.objects()")["cameras"]}
    problems = []
    if sorted(shown) != sorted(expected):
        problems.append("cameras on the page %s, in the files %s" % (sorted(shown), sorted(expected)))
    for name, p in expected.items():
        if name in shown:
            d = max(abs(a - b) for a, b in zip(shown[name], p))
            if d > 1 * MM:
                problems.append("%s is %.4f m from its file's position" % (name, d))
    return problems


def panel_problems(page, name):
    at = page.evaluate("throwcamView.screenOf(%s)" % json.dumps(name))
    page.click(at["x"], at["y"])
    title = page.evaluate("document.querySelector('#panel h2') && document.querySelector('#panel h2').textContent")
    hidden = page.evaluate("document.getElementById('panel').hidden")
    if hidden or title != name:
        return ["a click on %s at (%.0f, %.0f) opened %r (panel hidden: %s)" % (name, at["x"], at["y"], title, hidden)]
    return []


# --- the page of the quick start ----------------------------------------------------------

def test_the_paper_scene_with_its_plan_loads_draws_and_holds_every_object(pages, browser):
    page = open_page(browser, pages / "paper")
    print("paper scene: ready %.2f s after navigation (page's own clock %.0f ms)"
          % (page.load_s, page.evaluate("throwcamView.loadMs")))
    assert errors_of(page) == []
    assert canvas_problems(page) == []

    expected = study_cameras(SCENE)
    plan = yaml.safe_load((pages / "plan" / "plan.yaml").read_text())["cameras"]
    expected.update({c["name"]: c["position_m"] for c in plan})
    assert len(expected) == 7  # C1-C4 and P1-P3
    assert camera_problems(page, expected) == []
    groups = {c["name"]: c["group"] for c in page.evaluate("throwcamView.objects()")["cameras"]}
    assert groups == {**{n: "study" for n in study_cameras(SCENE)}, **{c["name"]: "plan" for c in plan}}

    objects = page.evaluate("throwcamView.objects()")
    boxes = study_boxes(SCENE)
    assert len(objects["boxes"]) == len(boxes) > 0
    for shown, given in zip(objects["boxes"], boxes):
        assert max(abs(a - b) for a, b in zip(shown["center"], given)) < 1 * MM

    study = yaml.safe_load(SCENE.read_text())
    frames = objects["frames"]
    assert len(frames) == study["capture"]["frames"]
    assert max(abs(a - b) for a, b in zip(frames[0], study["launch"]["position_m"])) < 1 * MM
    ys = [f[1] for f in frames]
    assert ys == sorted(ys) and ys[-1] < study["capture"]["catch_plane_y_m"]

    assert panel_problems(page, "P1") == []
    assert panel_problems(page, "C3") == []
    # The camera panel shows its rendered image, which is beside the page.
    image = page.evaluate("document.querySelector('#panel img').getAttribute('src')")
    assert (pages / "paper" / image).is_file()
    assert page.evaluate("document.querySelector('#panel img').naturalWidth") == 752

    # A frame's panel: its error and which cameras reconstruct it.
    page.evaluate("throwcamView.view('top')")
    frame = page.evaluate("throwcamView.screenOfFrame(8)")
    page.click(frame["x"], frame["y"])
    assert page.evaluate("document.querySelector('#panel h2').textContent") == "Frame 8"
    assert "reconstructed by" in page.evaluate("document.getElementById('panel-body').textContent")
    assert errors_of(page) == []


def test_the_plant_study_shows_its_plant(pages, browser):
    page = open_page(browser, pages / "plant")
    assert errors_of(page) == []
    assert canvas_problems(page) == []
    assert camera_problems(page, study_cameras(PLANT)) == []
    boxes = study_boxes(PLANT)
    shown = page.evaluate("throwcamView.objects()")["boxes"]
    assert len(shown) == len(boxes) > 3
    for s, given in zip(shown, boxes):
        assert max(abs(a - b) for a, b in zip(s["center"], given)) < 1 * MM
    assert panel_problems(page, "aisle") == []


def test_a_part_is_drawn_at_each_frame_turned_as_it_flies(browser, tmp_path):
    """The cylinder of studies/parts: its page draws it at every frame, its axis across the
    flight (along x) at the launch as the study's attitude puts it, turning after; a frame's
    panel gives its pose's error in millimetres and degrees."""
    study = SOURCE / "studies/parts/cylinder.yaml"
    run("view", study, "--cloud-throws", 3, "--out", tmp_path / "view")
    page = open_page(browser, tmp_path / "view")
    assert errors_of(page) == []
    assert canvas_problems(page) == []
    assert camera_problems(page, study_cameras(study)) == []
    objects = page.evaluate("throwcamView.objects()")
    spec = yaml.safe_load(study.read_text())
    assert len(objects["frames"]) == spec["capture"]["frames"]
    assert max(abs(a - b) for a, b in zip(objects["frames"][0], spec["launch"]["position_m"])) < 1 * MM
    first = objects["frameAxes"][0]
    assert abs(abs(first[0]) - 1) < 1e-6, first
    last = objects["frameAxes"][-1]
    assert abs(abs(last[0]) - 1) > 1e-3, last  # it has turned
    page.evaluate("throwcamView.view('top')")
    frame = page.evaluate("throwcamView.screenOfFrame(8)")
    page.click(frame["x"], frame["y"])
    assert page.evaluate("document.querySelector('#panel h2').textContent") == "Frame 8"
    body = page.evaluate("document.getElementById('panel-body').textContent")
    assert " deg, reconstructed by " in body, body
    assert errors_of(page) == []


def test_a_calibrated_camera_shows_its_sigma_before_and_after(browser, tmp_path):
    """calibrate-rig on three throws rendered by a true rig, then view --calibration: C2's panel
    holds a row per refined value, its sigma as declared above its sigma as refined for the
    clock (which the throws determine)."""
    study = SOURCE / "studies/calibration/self-calibration.yaml"
    dirs = []
    for t in range(3):
        run("render", study, "--cameras", "C1,C2,C3", "--rig", 1, "--throw", t, "--out",
            tmp_path / f"throw{t}")
        dirs.append(tmp_path / f"throw{t}")
    run("calibrate-rig", study, "--images", *dirs, "--out", tmp_path / "cal")
    run("view", study, "--calibration", tmp_path / "cal", "--out", tmp_path / "view")
    page = open_page(browser, tmp_path / "view")
    assert errors_of(page) == []
    assert panel_problems(page, "C2") == []
    body = page.evaluate("document.getElementById('panel-body').textContent")
    assert "Refined from throws" in body
    rows = page.evaluate("""Array.from(document.querySelectorAll('#panel-body h3'))
        .find(function (h) { return h.textContent.startsWith('Refined from throws'); })
        .nextElementSibling.querySelectorAll('tr').length""")
    summary = json.loads((tmp_path / "cal" / "summary.json").read_text())
    c2 = next(c for c in summary["cameras"] if c["camera"] == "C2")
    assert rows == 1 + len(c2["values"])
    clock = c2["values"]["clock_s"]
    assert clock["sigma"] < 0.2 * clock["prior_sigma"]
    assert "%.1f µs" % (1e6 * clock["sigma"]) in body
    # The three cameras the run calibrated carry it; the study's fourth, C4, does not.
    assert (tmp_path / "view" / "view.html").read_text().count('"calibration":[') == 3


def test_a_network_page_shows_each_placed_network_one_at_a_time(browser, tmp_path):
    """throwcam network writes view/: every network it placed (the chosen, then the front's) is
    a camera set of the page; the chosen shows at first, a set's choice shows its cameras alone,
    each where summary.json puts it."""
    study = SOURCE / "studies/paper/network-small.yaml"
    out = tmp_path / "net"
    subprocess.run([EXE, "network", str(study), "--max-cameras", "2", "--global-evaluations", "20",
                    "--local-evaluations", "10", "--validate-throws", "0", "--validate-points", "3",
                    "--target-mm", "5", "--quiet", "--out", str(out)], check=True)
    summary = json.loads((out / "summary.json").read_text())
    placed = summary["networks"]
    assert len(placed) >= 3 and placed[0]["role"] == "target"
    page = open_page(browser, out / "view")
    assert errors_of(page) == []
    assert canvas_problems(page) == []
    sets = page.evaluate(
        "Array.from(document.querySelectorAll('#set option')).map(function (o) { return o.value; })")
    assert len(sets) == len(placed)
    assert sets[0].startswith("target %d EUR" % round(placed[0]["price"]))
    for k, n in enumerate(placed):
        prefix = "" if k == 0 else "F%d-" % (k + 1)
        page.evaluate("throwcamView.selectSet(%s)" % json.dumps(sets[k]))
        shown = [c for c in page.evaluate("throwcamView.objects()")["cameras"] if c["visible"]]
        assert sorted(c["name"] for c in shown) == sorted(prefix + c["name"] for c in n["cameras"])
        for c in n["cameras"]:
            at = next(s for s in shown if s["name"] == prefix + c["name"])
            assert max(abs(a - b) for a, b in zip(at["position"], c["position_m"])) < 1 * MM
            assert at["network"] == sets[k]
        # Its camera buttons alone, and its panel opens.
        buttons = page.evaluate("""Array.from(document.querySelectorAll('#camera-views button'))
            .filter(function (b) { return !b.hidden; }).map(function (b) { return b.textContent; })""")
        assert sorted(buttons) == sorted(prefix + c["name"] for c in n["cameras"])
    assert errors_of(page) == []


def slab_blocks(lo, hi, origin, to):
    """Whether the segment origin -> to meets the axis-aligned box [lo, hi] (no Embree)."""
    enter, leave = 0.0, 1.0
    for k in range(3):
        d = to[k] - origin[k]
        if d == 0:
            if not lo[k] <= origin[k] <= hi[k]:
                return False
            continue
        a, b = (lo[k] - origin[k]) / d, (hi[k] - origin[k]) / d
        enter, leave = max(enter, min(a, b)), min(leave, max(a, b))
    return enter < leave


def test_a_camera_hidden_by_the_plant_has_its_lines_of_sight_in_red(browser, tmp_path):
    """A box between a camera and the middle of the flight (as in the occlusion test): the page
    draws a red line from the camera to every frame in its image that a slab test says the box
    hides, and to no other."""
    study = yaml.safe_load(SCENE.read_text())
    study.pop("plant_file")
    study["plant"] = {"boxes": [{"name": "screen", "center_m": [0.4, 1.55, 0.1], "size_m": [0.1, 0.6, 0.8]}]}
    study["cameras"] = [{"name": "side", "position_m": [2.5, 1.5, 0.25], "look_at_m": [0.0, 1.5, 0.1]}]
    study["launch"]["throws"] = 3
    path = tmp_path / "hidden.yaml"
    path.write_text(yaml.safe_dump(study))
    run("view", path, "--out", tmp_path / "view")
    page = open_page(browser, tmp_path / "view")
    assert errors_of(page) == []
    objects = page.evaluate("throwcamView.objects()")
    lo, hi = [0.35, 1.25, -0.3], [0.45, 1.85, 0.5]
    camera = study["cameras"][0]["position_m"]
    data = json.loads(re.search(r'<script id="scene-data" type="application/json">(.*?)</script>',
                                (tmp_path / "view" / "view.html").read_text(), re.S).group(1))
    in_image = [k for k, f in enumerate(data["cameras"][0]["frames"]) if f["visibility"] == "in_image"]
    blocked = [k for k in in_image if slab_blocks(lo, hi, camera, objects["frames"][k])]
    assert len(blocked) >= 4
    drawn = objects["hidden"]
    assert all(line["camera"] == "side" for line in drawn)
    assert all(max(abs(a - b) for a, b in zip(line["from"], camera)) < 1 * MM for line in drawn)
    ends = sorted(min(range(len(objects["frames"])), key=lambda k: sum(
        (a - b) ** 2 for a, b in zip(line["to"], objects["frames"][k]))) for line in drawn)
    assert set(blocked) <= set(ends), (blocked, ends)
    # Only frames the box hides (the ball's outline, not just its centre, counts: a grazing
    # frame next to the blocked stretch may be drawn too).
    assert all(min(abs(k - b) for b in blocked) <= 1 for k in ends), (blocked, ends)


def test_the_page_is_small_and_needs_no_network(pages):
    for name in ("paper", "plant"):
        folder = pages / name
        size = sum(f.stat().st_size for f in folder.rglob("*") if f.is_file())
        assert size < 5e6, "%s: %d bytes" % (name, size)
        html = (folder / "view.html").read_text()
        # Only files beside the page: no http(s) URL is loaded.
        assert re.findall(r'<script[^>]+src="(https?:)', html) == []
        assert not re.search(r'(src|href)="https?://', html)
        assert (folder / "three/three.min.js").is_file()


# --- each check fails on a page that breaks it --------------------------------------------

def broken_copy(pages, tmp_path, edit):
    folder = tmp_path / "broken"
    shutil.copytree(pages / "paper", folder)
    html = folder / "view.html"
    html.write_text(edit(html.read_text()))
    return folder


def test_the_checks_fail_on_a_javascript_error(pages, browser, tmp_path):
    folder = broken_copy(pages, tmp_path, lambda t: t.replace(
        "<script>", "<script>setTimeout(function () { undefinedFunction(); }, 0);\n", 1))
    page = open_page(browser, folder)
    browser.pump(0.3)
    page.evaluate("1")
    assert any("undefinedFunction" in e for e in errors_of(page))


def test_the_checks_fail_on_an_empty_canvas(pages, browser, tmp_path):
    folder = broken_copy(pages, tmp_path, lambda t: t.replace(
        "renderer.render(scene, eye);\n  page.loadMs", "page.loadMs"))
    folder_html = (folder / "view.html").read_text()
    # The page draws only on demand: without its first render the canvas stays clear.
    folder_html = folder_html.replace("function draw() {", "function draw() { return;")
    (folder / "view.html").write_text(folder_html)
    page = open_page(browser, folder)
    assert canvas_problems(page) != []


def test_the_checks_fail_on_a_camera_moved_by_2_mm(pages, browser, tmp_path):
    plan = yaml.safe_load((pages / "plan" / "plan.yaml").read_text())["cameras"]
    p1 = plan[0]["position_m"]

    def move(text):
        data = re.search(r'<script id="scene-data" type="application/json">(.*?)</script>', text, re.S)
        scene = json.loads(data.group(1))
        for c in scene["cameras"]:
            if c["name"] == "P1":
                c["position_m"][0] += 0.002
        return text[:data.start(1)] + json.dumps(scene) + text[data.end(1):]

    page = open_page(browser, broken_copy(pages, tmp_path, move))
    expected = study_cameras(SCENE)
    expected.update({c["name"]: c["position_m"] for c in plan})
    problems = camera_problems(page, expected)
    assert problems and "P1" in problems[0]
    assert p1 == plan[0]["position_m"]
