"""Every picture a run draws is also written as SVG, with the same content as its PNG: each SVG
parses, has its PNG's size, and holds the same series — a plot's lines are its CSV's points, a
trace image's trail dots are the trace's rows, a graph's nodes are the DOT's — read here with
the standard library's XML parser, sharing no code with gnplab."""
import csv
import os
import struct
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

GNPLAB = os.environ["GNPLAB_EXE"]
SOURCE = Path(os.environ["GNPLAB_SOURCE_DIR"])
SVG = "{http://www.w3.org/2000/svg}"


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("figures") / "run"
    subprocess.run([GNPLAB, "run", str(SOURCE / "python/tests/data/short_evolution.yaml"), "--out", str(out), "--quiet"], check=True)
    return out


def png_size(path):
    with open(path, "rb") as f:
        header = f.read(24)
    assert header[:8] == b"\x89PNG\r\n\x1a\n"
    return struct.unpack(">II", header[16:24])


def groups(svg, prefix):
    return {g.get("data-group")[len(prefix):]: g for g in svg.iter(SVG + "g") if (g.get("data-group") or "").startswith(prefix)}


def affine_residual(pairs):
    """Largest distance of points (value, pixel) from their least-squares line."""
    n = len(pairs)
    mx = sum(v for v, _ in pairs) / n
    my = sum(p for _, p in pairs) / n
    sxx = sum((v - mx) ** 2 for v, _ in pairs)
    slope = sum((v - mx) * (p - my) for v, p in pairs) / sxx if sxx else 0.0
    return max(abs(p - (my + slope * (v - mx))) for v, p in pairs), slope


def test_every_png_has_an_svg_twin_that_parses_at_its_size(run):
    pngs = sorted(run.rglob("*.png"))
    assert len(pngs) >= 4  # trace, test_traces, fitness, individual
    for png in pngs:
        svg = png.with_suffix(".svg")
        assert svg.is_file(), svg
        root = ET.parse(svg).getroot()
        assert root.tag == SVG + "svg"
        width, height = png_size(png)
        assert (float(root.get("width").removesuffix("pt")), float(root.get("height").removesuffix("pt"))) == pytest.approx(
            (width, height), rel=0.35 if png.name.startswith("individual") else 0), png  # Graphviz: points against pixels


def test_the_fitness_plot_holds_the_csv_series(run):
    root = ET.parse(run / "fitness.svg").getroot()
    rows = list(csv.DictReader(open(run / "fitness.csv")))
    series = groups(root, "series: ")
    names = [r["series"] for r in rows if not r["series"].startswith("marker:")]
    assert set(series) == set(names) == {"1st", "2nd", "3rd"}
    for name, g in series.items():
        data = [(float(r["x"]), float(r["y"])) for r in rows if r["series"] == name]
        lines = g.findall(SVG + "polyline")
        assert len(lines) == 1
        points = [tuple(map(float, p.split(","))) for p in lines[0].get("points").split()]
        assert len(points) == len(data)
        # Pixels are an increasing affine map of x and a decreasing one of y (to the SVG's 0.01 px).
        rx, sx = affine_residual([(d[0], p[0]) for d, p in zip(data, points)])
        ry, sy = affine_residual([(d[1], p[1]) for d, p in zip(data, points)])
        assert rx < 0.02 and sx > 0 and ry < 0.02 and sy < 0, (name, rx, ry)
    assert "top 3 fitness" in "".join(t.text or "" for t in root.iter(SVG + "text"))


def test_a_trace_image_holds_the_trace(run):
    root = ET.parse(run / "test_traces.svg").getroot()
    for env in ("near_wall1", "near_wall2"):
        rows = list(csv.DictReader(open(run / f"test_trace_{env}.csv")))
        robot = groups(root, "robot: ")[env].findall(SVG + "circle")
        ball = groups(root, "ball: ")[env].findall(SVG + "circle")
        assert len(robot) == len(ball) == len(rows)
        for dots, (kx, ky) in ((robot, ("robot_x", "robot_y")), (ball, ("ball_x", "ball_y"))):
            # 4 px a cm, y up: the pixel of a coordinate c is offset + 4 c (or − 4 c).
            for key, attribute, sign in ((kx, "cx", 1), (ky, "cy", -1)):
                values = [float(r[key]) for r in rows]
                pixels = [float(c.get(attribute)) for c in dots]
                assert max(abs(p - sign * 4.0 * v - (pixels[0] - sign * 4.0 * values[0])) for v, p in zip(values, pixels)) < 0.02


def test_the_graph_svg_has_the_dot_nodes(run):
    root = ET.parse(run / "individual.svg").getroot()
    titles = {t.text for g in root.iter(SVG + "g") if g.get("class") == "node" for t in g.findall(SVG + "title")}
    dot = (run / "individual.dot").read_text()
    declared = {line.split()[0] for line in dot.splitlines() if line.strip()[:1] == "n" and line.strip()[1:2].isdigit() and "->" not in line}
    assert titles == declared and len(titles) > 3


def test_format_png_writes_no_svg_and_svg_no_png(tmp_path):
    for fmt, present, absent in (("png", ".png", ".svg"), ("svg", ".svg", ".png")):
        out = tmp_path / fmt
        subprocess.run([GNPLAB, "run", str(SOURCE / "scenarios/fig3_6_fuzzy_pursuit.yaml"), "--format", fmt, "--out", str(out), "--quiet"], check=True)
        assert (out / ("trace" + present)).is_file()
        assert not list(out.glob("*" + absent)), fmt
