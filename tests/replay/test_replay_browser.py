"""The replay page in a real browser: Debian's chromium, headless, driven over the DevTools
protocol (browser.py).

A short evolution writes replay.html. The page must load with no console message, no exception
and no request but its own file; play to its end; keep its scripting contract (window.gnplabReplay,
body[data-state]); and draw the robot and the ball where the OSMesa trace picture of the same step
draws them: centroids within PIXEL_TOLERANCE pixels, on a pitch of the same size in pixels.
"""
import os
import shutil
import subprocess
from pathlib import Path

import pytest

from browser import CHROMIUM, Browser

if CHROMIUM is None:
    pytest.skip("chromium not found: the replay page's browser tests are skipped (apt install chromium)", allow_module_level=True)

import matplotlib.image  # noqa: E402  (reads PNG; shares no code with gnplab)
import numpy  # noqa: E402

GNPLAB = os.environ["GNPLAB_EXE"]
SOURCE = Path(os.environ["GNPLAB_SOURCE_DIR"])
PIXEL_TOLERANCE = 1.5  # px, at the pictures' 4 px/cm: under half a centimetre


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("replay") / "run"
    subprocess.run([GNPLAB, "run", str(SOURCE / "python/tests/data/short_evolution.yaml"), "--out", str(out), "--quiet"], check=True)
    assert (out / "replay.html").is_file()
    return out


@pytest.fixture(scope="module")
def browser():
    b = Browser()
    yield b
    b.close()


def rows_of(path):
    return [line.split(",") for line in Path(path).read_text().strip().splitlines()[1:]]


def test_the_harness_sees_a_request_a_message_and_an_exception(tmp_path, browser):
    # The checks below can fail: a page that fetches, logs and throws is caught.
    leaky = tmp_path / "leaky.html"
    leaky.write_text('<html><body><script>console.log("hi"); fetch("http://example.invalid/x.js").catch(() => {});'
                     'document.body.dataset.state = "ready"; setTimeout(() => { throw new Error("late"); }, 0);</script></body></html>')
    page = browser.open(leaky.as_uri())
    page.wait_for("document.body && document.body.dataset.state === 'ready'")
    page.wait_for("new Promise((r) => setTimeout(() => r(true), 200))")
    assert any("example.invalid" in url for url in page.requests())
    assert any("hi" in m for m in page.messages()) and any("late" in m for m in page.messages())


def test_page_loads_and_plays_to_the_end_with_no_request_and_no_message(run, browser):
    url = (run / "replay.html").as_uri()
    page = browser.open(url + "#autoplay&speed=max")
    page.wait_for("document.body && document.body.dataset.state === 'ended'")
    assert page.requests() == [url + "#autoplay&speed=max"] or page.requests() == [url]
    assert page.messages() == []
    assert page.evaluate("document.body.dataset.errors") is None
    # The end is the first test's last step, and the node in charge is shown.
    last = int(rows_of(run / "test_trace_near_wall1.csv")[-1][0])
    assert page.evaluate("window.gnplabReplay.state.step") == last == page.evaluate("window.gnplabReplay.steps")
    assert page.evaluate("document.getElementById('nodeNow').textContent").startswith("P")
    assert page.evaluate("document.querySelectorAll('#graph g.node').length") > 3
    assert page.evaluate("document.querySelectorAll('#graph g.incharge').length") == 1
    # The timeline's nodes are named, each with the steps the node log has it in charge.
    legend = page.evaluate("[...document.querySelectorAll('#nodeLegend > span')].map((e) => e.textContent)")
    log = rows_of(run / "test_nodes_near_wall1.csv")
    expected = {}
    for row in log:
        if int(row[1]) >= 0:
            expected[row[2]] = expected.get(row[2], 0) + 1
    assert {item.rsplit(" (", 1)[0]: int(item.rsplit(" (", 1)[1].split()[0]) for item in legend} == expected


def test_page_keeps_its_contract(run, browser):
    page = browser.open((run / "replay.html").as_uri())
    page.wait_for("document.body && document.body.dataset.state === 'ready'")
    r = "window.gnplabReplay"
    labels = page.evaluate(f"{r}.traces")
    assert labels[:2] == ["near_wall1", "near_wall2"] and "training wall1" in labels
    assert page.evaluate(f"{r}.seek(120)") == 120
    state = page.evaluate(f"{r}.state")
    assert state["step"] == 120 and not state["playing"]
    row = next(r_ for r_ in rows_of(run / "test_trace_near_wall1.csv") if int(r_[0]) == 120)
    t = state["traces"][0]
    assert abs(t["robot"]["x"] - float(row[1])) < 0.01 and abs(t["robot"]["y"] - float(row[2])) < 0.01
    assert abs(t["ball"]["x"] - float(row[7])) < 0.01 and abs(t["ball"]["y"] - float(row[8])) < 0.01
    # The node in charge at step 120 is the node log's.
    log = rows_of(run / "test_nodes_near_wall1.csv")
    assert t["node"] == int(next(x for x in log if int(x[0]) == 120)[1])
    # Keys: a step on, ten back, play and pause.
    for key in ("ArrowRight", "ArrowLeft"):
        page.evaluate(f"document.dispatchEvent(new KeyboardEvent('keydown', {{key: '{key}', shiftKey: {str(key == 'ArrowLeft').lower()}}}))")
    assert page.evaluate(f"{r}.state.step") == 111
    page.evaluate(f"{r}.show(['near_wall2'])")
    assert [x["label"] for x in page.evaluate(f"{r}.state.traces")] == ["near_wall2"]
    assert page.evaluate(f"{r}.seek(1e9)") == page.evaluate(f"{r}.steps")
    page.evaluate(f"{r}.seek({r}.steps - 20); {r}.play()")  # 20 steps at 1x: a third of a second
    assert page.evaluate("document.body.dataset.state") == "playing"
    page.wait_for("document.body.dataset.state === 'ended'")
    assert page.messages() == []


def centroids(image, box):
    """Centroids of the robot's white and the ball's red pixels inside the pitch, as (x, y) pixels."""
    left, top, right, bottom = box
    area = image[top:bottom, left:right, :3]
    found = {}
    for name, mask in (("robot", (area > 0.92).all(axis=2)),
                       ("ball", (area[:, :, 0] > 0.75) & (area[:, :, 1] < 0.35) & (area[:, :, 2] < 0.35))):
        ys, xs = numpy.nonzero(mask)
        assert len(xs) > 20, f"no {name} pixels"
        found[name] = (left + xs.mean(), top + ys.mean())
    return found


def pitch_box(image):
    """The pitch's dark green (24, 70, 38) rectangle: (left, top, right, bottom)."""
    ys, xs = numpy.nonzero((numpy.abs(image[:, :, :3] - numpy.array([24, 70, 38]) / 255) < 0.02).all(axis=2))
    return xs.min(), ys.min(), xs.max() + 1, ys.max() + 1


@pytest.mark.parametrize("trace,step", [("near_wall1", 150), ("near_wall2", 299)])
def test_screenshot_puts_robot_and_ball_where_the_trace_picture_does(run, browser, tmp_path, trace, step):
    page = browser.open((run / "replay.html").as_uri() + f"#trace={trace}&step={step}&trail=off")
    page.wait_for("document.body && document.body.dataset.state === 'ready'")
    shot = tmp_path / "page.png"
    page.screenshot(shot)
    picture = tmp_path / "osmesa.png"
    subprocess.run([GNPLAB, "render", str(run / f"test_trace_{trace}.csv"), "--from", str(step), "--to", str(step),
                    "--scenario", str(run / "scenario.resolved.yaml"), "--out", str(picture)], check=True, capture_output=True)
    shown, drawn = matplotlib.image.imread(shot), matplotlib.image.imread(picture)
    box_page, box_png = pitch_box(shown), pitch_box(drawn)
    # The same pitch: the same size in pixels.
    assert abs((box_page[2] - box_page[0]) - (box_png[2] - box_png[0])) <= 1
    assert abs((box_page[3] - box_page[1]) - (box_png[3] - box_png[1])) <= 1
    a, b = centroids(shown, box_page), centroids(drawn, box_png)
    for name in ("robot", "ball"):
        dx = (a[name][0] - box_page[0]) - (b[name][0] - box_png[0])
        dy = (a[name][1] - box_page[1]) - (b[name][1] - box_png[1])
        print(f"{trace} step {step} {name}: page minus picture {dx:+.2f}, {dy:+.2f} px")
        assert abs(dx) <= PIXEL_TOLERANCE and abs(dy) <= PIXEL_TOLERANCE, (name, dx, dy)


def test_replay_command_overlays_traces_and_refuses_a_bad_log(run, tmp_path, browser):
    out = tmp_path / "two.html"
    # Labels and a title that would end the page's script element early stay text.
    hostile = ["<!--<script>", "</script><b>x</b>"]
    subprocess.run([GNPLAB, "replay", str(run / "test_trace_near_wall1.csv"), str(run / "test_trace_near_wall2.csv"),
                    "--overlay", "--label", hostile[0], "--label", hostile[1], "--title", "<b>t</b></script>", "--out", str(out)],
                   check=True, capture_output=True)
    page = browser.open(out.as_uri() + "#autoplay&speed=max")
    page.wait_for("document.body && document.body.dataset.state === 'ended'")
    assert [t["label"] for t in page.evaluate("window.gnplabReplay.state.traces")] == hostile
    assert page.evaluate("document.getElementById('title').textContent") == "<b>t</b></script>"
    assert page.evaluate("document.querySelectorAll('b').length") == 0
    assert page.messages() == []
    # A node log with a broken row: exit 2, the file and line named, nothing written.
    bad = tmp_path / "bad"
    bad.mkdir()
    shutil.copy(run / "test_trace_near_wall1.csv", bad / "test_trace_x.csv")
    (bad / "test_nodes_x.csv").write_text("step,node,function,kind\n1,3,P3 a,processing\n2,three,P3 a,processing\n")
    done = subprocess.run([GNPLAB, "replay", str(bad / "test_trace_x.csv"), "--out", str(bad / "r.html")], capture_output=True, text=True)
    assert done.returncode == 2, done.stderr
    assert "test_nodes_x.csv:3:" in done.stderr
    assert not (bad / "r.html").exists()
