"""The 3D view (docs/view.md): the chain data against the native FK, the scene of a
planned cell, the time rule, the CLI and Jupyter hooks, the report's new parts — and, in
headless Chromium with SwiftShader WebGL, the page itself: link poses read back from the
scene graph equal robocell's FK of the planned joint values (1e-9), the canvas is not
blank, two times differ where the robot is, a Gantt click moves the scene, the
several-robot net's labels do not overlap, the demo report is small and quick."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest
from browser import colours
from robocell import Robot
from robocell.cell.report import render_html, write_report
from robocell.view import (
    ViewDisplay,
    cell_scene,
    chain_dict,
    chain_fk,
    horizontal_reach,
    pose_at,
    robot_scene,
)
from robocell.view.html import meshcat_bundle, view_page


@pytest.fixture(scope="module")
def demo(root):
    from robocell.cell import plan_cell

    return plan_cell(root / "examples" / "cells" / "two_machine_cell.yaml")


@pytest.fixture(scope="module")
def demo_dict(demo):
    return demo.to_dict()


@pytest.fixture(scope="module")
def two(root):
    from robocell.cell import plan_cell

    return plan_cell(root / "examples" / "cells" / "two_robot_cell.yaml")


# ---------------------------------------------------------------------------- chain and scene


@pytest.mark.parametrize("name", ["ur5", "puma560", "irb140", "textbook_rpr"])
def test_chain_reproduces_the_native_fk(name):
    robot = Robot.load(name)
    chain = chain_dict(robot)
    rng = np.random.default_rng(7)
    for q in rng.uniform(-2.5, 2.5, size=(40, robot.n)):
        T = chain_fk(chain, q)
        np.testing.assert_allclose(T[:-1], robot.fkine_all(q), atol=1e-12)
        np.testing.assert_allclose(T[-1], robot.fkine(q), atol=1e-12)
    json.dumps(chain)  # plain data


def test_horizontal_reach_of_the_demo_arm(demo, demo_dict):
    robot = demo.plan.robot
    r = horizontal_reach(robot)
    # The UR5 with the cell's 120 mm tool: about 1045 mm around its base axis, less than
    # the 3D reach from the base origin, and at least as far as any planned tool point.
    assert 1.03 < r < 1.07
    assert r < demo_dict["layout"]["robot"]["reach"]
    base = np.asarray(demo_dict["layout"]["robot"]["base"])[:3, 3]
    for m in demo_dict["moves"]:
        xy = np.asarray(m["samples"]["tool_xyz"])[:, :2] - base[:2]
        assert np.linalg.norm(xy, axis=1).max() <= r
    assert demo_dict["layout"]["robot"]["horizontal_reach"] == pytest.approx(r)


def test_cell_scene_of_the_demo(demo_dict):
    s = cell_scene(demo_dict)
    assert [rb["id"] for rb in s["robots"]] == ["R1"]
    assert len(s["robots"][0]["links"]) == 6 + 2  # frames 0 … 6 and the tool
    texts = [lb["text"] for lb in s["labels"]]
    for eq in ("H1", "TO1", "TO2", "H2"):
        assert eq in texts
    assert "A_К TO2" in texts and "A_Н H1" in texts and "A_У TO1" in texts
    numbers = [lb["text"] for lb in s["labels"] if lb["kind"] in ("loaded", "empty")]
    assert numbers == [str(k) for k in range(1, 7)]  # moves 1 … n as the summary counts them
    # Every robot-row moving segment of the Gantt chart plays its move's samples.
    gantt = [
        g
        for g in demo_dict["timing"]["gantt"]
        if g["resource"] == "robot R1" and g["kind"].startswith("moving")
    ]
    segs = s["tracks"]["R1"]
    assert len(segs) == len(gantt) == 12  # two cycles shown
    for seg, g in zip(segs, gantt, strict=True):
        assert seg["start"] == g["start"] and seg["end"] == pytest.approx(g["start"] + seg["t"][-1])
    assert s["duration"] == pytest.approx(max(g["end"] for g in demo_dict["timing"]["gantt"]))
    json.dumps(s)


def test_pose_at_follows_the_samples_and_holds_between_moves(demo_dict):
    s = cell_scene(demo_dict)
    seg = s["tracks"]["R1"][1]
    Q, tt = np.asarray(seg["q"]), np.asarray(seg["t"])
    # (start + t) − start is t within one rounding
    np.testing.assert_allclose(pose_at(s, "R1", seg["start"] + tt[7]), Q[7], atol=1e-12)
    mid = seg["start"] + 0.5 * (tt[7] + tt[8])
    np.testing.assert_allclose(pose_at(s, "R1", mid), 0.5 * (Q[7] + Q[8]), atol=1e-12)
    # Between this move's end and the next one's start the robot holds the end pose.
    nxt = s["tracks"]["R1"][2]
    np.testing.assert_array_equal(pose_at(s, "R1", 0.5 * (seg["end"] + nxt["start"])), Q[-1])
    # Before the first move: its start.
    np.testing.assert_array_equal(pose_at(s, "R1", 0.0), np.asarray(s["tracks"]["R1"][0]["q"][0]))


def test_several_robots_move_at_once(two):
    s = cell_scene(two.to_dict())
    assert [rb["id"] for rb in s["robots"]] == ["R1", "R2"]
    r1, r2 = s["tracks"]["R1"], s["tracks"]["R2"]
    assert r1 and r2
    overlap = [(a, b) for a in r1 for b in r2 if a["start"] < b["end"] and b["start"] < a["end"]]
    assert overlap, "the two robots' moves should overlap in time somewhere"
    # Each robot's base is its own.
    b1, b2 = (np.asarray(rb["chain"]["base"]) for rb in s["robots"])
    assert np.linalg.norm(b1[:3, 3] - b2[:3, 3]) == pytest.approx(1.2)


def test_obstacle_boxes_stand_on_their_footprints(root):
    from robocell.cell import plan_cell

    d = plan_cell(root / "examples" / "cells" / "group_cell.yaml").to_dict()
    s = cell_scene(d)
    boxes = [o["object"] for o in s["objects"] if o["path"].startswith("/cell/obstacles/")]
    assert len(boxes) == len(d["layout"]["obstacles"]) > 0
    for ob, obj in zip(d["layout"]["obstacles"], boxes, strict=True):
        T = np.asarray(obj["object"]["matrix"]).reshape(4, 4).T
        g = obj["geometries"][0]
        assert np.linalg.det(T[:3, :3]) == pytest.approx(1.0)  # right-handed: the box is not mirrored
        ring, (z0, z1) = np.asarray(ob["footprint"]), ob["z"]
        np.testing.assert_allclose(T[:3, 3], [*ring.mean(axis=0), (z0 + z1) / 2], atol=1e-9)
        assert g["depth"] == pytest.approx(z1 - z0)
        corners = [
            T[:3, :3] @ np.array([sx * g["width"], sy * g["height"], -g["depth"]]) / 2 + T[:3, 3]
            for sx in (-1, 1)
            for sy in (-1, 1)
        ]
        for c in corners:  # every bottom corner is a footprint corner
            assert min(np.linalg.norm(ring - c[:2], axis=1)) < 1e-9 and c[2] == pytest.approx(z0)


def _collision_result():
    return {
        "layout": {"robot": {"name": "ur5", "chain": chain_dict(Robot.load("ur5"))}, "equipment": []},
        "moves": [
            {
                "index": 1,
                "source": "A",
                "target": "B",
                "samples": {
                    "t": [0.0, 3.0],
                    "q": [[0.0] * 6, [0.1] * 6],
                    "tool_xyz": [[0.3, 0, 0.5], [0.4, 0, 0.5]],
                },
                "violations": [
                    "collision: the arm comes 28.3 mm inside the clearance of M2 table at t = 0.500 s "
                    "(point [350.0, 0.0, 480.0] mm)"
                ],
            }
        ],
    }


def test_collision_words_become_events():
    s = cell_scene(_collision_result())
    assert len(s["events"]) == 1
    ev = s["events"][0]
    assert ev["time"] == pytest.approx(0.5) and ev["xyz"] == pytest.approx([0.35, 0.0, 0.48])
    assert any(o["path"].startswith("/cell/events/") for o in s["objects"])


def test_robot_scene_and_bad_q():
    from robocell.errors import InputError

    robot = Robot.load("puma560")
    s = robot_scene(robot, np.radians([0, -30, 30, 0, 45, 0]))
    assert s["rest"]["robot"] == pytest.approx(np.radians([0, -30, 30, 0, 45, 0]).tolist())
    assert s["duration"] == 0.0
    with pytest.raises(InputError, match="has 2 values"):
        robot_scene(robot, [0.0, 1.0])


def test_page_is_self_contained_and_jupyter_hooks(demo):
    page = view_page(robot_scene(Robot.load("ur5")))
    assert meshcat_bundle()[:200] in page
    assert "<script src" not in page and "<link" not in page
    d = Robot.load("ur5").view(np.zeros(6))
    assert isinstance(d, ViewDisplay)
    html_ = d._repr_html_()
    assert html_.startswith("<iframe srcdoc=") and "robocellStartView" in html_
    cell_html = demo._repr_html_()
    assert "<iframe srcdoc=" in cell_html and "two-machine cell" in cell_html


# ---------------------------------------------------------------------------- the report


def test_report_reasons_reach_numbers_and_side_view(demo_dict):
    page = render_html(demo_dict)
    variants = page.split('<section id="variants">', 1)[1].split("</section>", 1)[0]
    # Every rejected variant says why. The straight departure/approach is slowed where the
    # joints cannot follow the cartesian law, so it never leaves a limit; on the demo it is
    # slower than the chosen spline in every move.
    straight = [v for m in demo_dict["moves"] for v in m["variants"] if v["label"].startswith("straight")]
    assert len(straight) == len(demo_dict["moves"])
    assert all(v["rejected"].startswith("worse by the criterion: duration") for v in straight)
    assert all(f"{v['duration']:.3f} s vs" in variants for v in straight)
    assert variants.count("worse by the criterion: duration") >= 6
    # The moves are numbered 1 … n here too (the summary's count), not by cycle step.
    assert re.findall(r"<h3>move (\d+) ", variants) == [str(k) for k in range(1, 7)]
    n_rejected = sum(1 for m in demo_dict["moves"] for v in m["variants"] if not v["chosen"])
    assert n_rejected == sum(1 for m in demo_dict["moves"] for v in m["variants"] if v["rejected"])
    layout = page.split('<section id="layout">', 1)[1].split("</section>", 1)[0]
    hr = demo_dict["layout"]["robot"]["horizontal_reach"] * 1000
    assert f"horizontal reach {hr:.0f} mm with its tool" in layout
    assert "Side view (elevation" in layout and layout.count("<svg") == 2
    assert "Tool paths numbered 1 … 6" in layout and "A<sub>К</sub> (the part point at the target)" in layout
    moves = page.split('<section id="moves">', 1)[1].split("</section>", 1)[0]
    assert re.search(r"<td[^>]*>6 <small>\(step 11\)</small></td>", moves)
    view = page.split('<section id="view">', 1)[1].split("</section>", 1)[0]
    assert 'id="cell-view"' in view and "robocellStartView" in page.split("</main>", 1)[1]


def test_report_without_chain_says_not_available():
    page = render_html({"layout": {"robot": {"name": "x", "base": np.eye(4).tolist()}, "equipment": []}})
    view = page.split('<section id="view">', 1)[1].split("</section>", 1)[0]
    assert "not available" in view and "robocellStartView" not in page


def test_cli_view_robot_and_cell(cli, root, tmp_path):
    run_cli = cli
    out = tmp_path / "ur5.html"
    r = run_cli("view", "ur5", "--q", "0,-60,60,-90,-90,0", "--deg", "-o", str(out), "--no-open")
    assert r.returncode == 0, r.stderr
    assert out.is_file() and "robocellStartView" in out.read_text(encoding="utf-8")
    again = run_cli("view", "ur5", "-o", str(out), "--no-open")
    assert again.returncode == 2 and "--force" in again.stderr
    cell = tmp_path / "cell.html"
    r = run_cli("view", str(root / "examples/cells/two_robot_cell.yaml"), "-o", str(cell), "--no-open")
    assert r.returncode == 0, r.stderr
    data = re.search(r'id="rc-view-data">(.*?)</script>', cell.read_text(encoding="utf-8"), flags=re.S)
    assert data and [rb["id"] for rb in json.loads(data.group(1))["robots"]] == ["R1", "R2"]
    bad = run_cli("view", "ur5", "--q", "1,2", "-o", str(tmp_path / "x.html"), "--no-open")
    assert bad.returncode == 2 and "--q has 2 values, ur5 has 6 joints" in bad.stderr


# ---------------------------------------------------------------------------- headless Chromium

# One Chromium per pytest worker (the `browser` fixture, tests/browser.py). The demo report
# is loaded once per module (and worker): each test drives that page through its test hook
# by changing the address fragment, which the page answers without reloading, and sets
# the time it looks at itself, so the tests do not depend on one another's order.

WINDOW = (1280, 2000)


@pytest.fixture(scope="module")
def demo_page(tmp_path_factory, demo_dict):
    out = tmp_path_factory.mktemp("view") / "demo"
    return write_report(demo_dict, out)


@pytest.fixture(scope="module")
def demo_loaded(browser, demo_page):
    """The demo report, loaded once, its 3D view ready, without console errors."""
    with browser.open(demo_page, viewport=WINDOW, wait_for='[data-view-ready="yes"]') as page:
        assert page.problems() == []
        yield page


@pytest.fixture
def demo_view(demo_loaded):
    """The shared demo page for one test; what the page logs meanwhile fails the test."""
    mark = demo_loaded.mark()
    yield demo_loaded
    assert demo_loaded.problems(since=mark) == []


def _page_test(browser, page: Path, fragment: str) -> dict:
    """Open ``page#fragment`` in a fresh page, return the JSON of its hash-driven test hook;
    the page must log no console error."""
    with browser.open(page, fragment) as p:
        out = p.test_result()
        assert p.problems() == []
    return out


def test_page_poses_equal_fk_of_the_planned_joint_values(demo_view, demo, demo_dict):
    scene = cell_scene(demo_dict)
    seg = scene["tracks"]["R1"][3]
    times = [
        0.0,
        seg["start"] + seg["t"][10],  # a sample of the planned motion
        seg["start"] + 0.37 * seg["t"][-1],  # between two samples
        0.5 * (seg["end"] + scene["tracks"]["R1"][4]["start"]),  # at rest between moves
        scene["duration"] - 1.0,
    ]
    out = demo_view.hook("test=poses:" + ",".join(repr(t) for t in times))
    robot = demo.plan.robot
    assert len(out["poses"]) == len(times)
    for item in out["poses"]:
        q = pose_at(scene, "R1", item["t"])
        got = np.asarray(item["poses"]["R1"])
        assert got.shape == (robot.n + 2, 4, 4)
        np.testing.assert_allclose(got[:-1], robot.fkine_all(q), atol=1e-9, rtol=0)
        np.testing.assert_allclose(got[-1], robot.fkine(q), atol=1e-9, rtol=0)
    # At a sample time the shown joint values are the planned ones exactly.
    k = next(i for i, m in enumerate(demo_dict["moves"]) if m["index"] == 7)
    sample_q = np.asarray(demo_dict["moves"][k]["samples"]["q"][10])
    np.testing.assert_allclose(
        np.asarray(out["poses"][1]["poses"]["R1"][-1]), robot.fkine(sample_q), atol=1e-9
    )


def _shot(view, t: float) -> np.ndarray:
    """The viewport (WINDOW) showing time t: the hook sets the time and renders the frame
    before it answers."""
    assert view.hook(f"t={t}&test=screen")["screen"]["time"] == pytest.approx(t)
    return view.screenshot()


def test_canvas_not_blank_and_moves_where_the_robot_is(demo_view, demo_dict):
    scene = cell_scene(demo_dict)
    t1 = scene["tracks"]["R1"][0]["start"] + 1.0
    t2 = scene["tracks"]["R1"][3]["start"] + 3.0
    a = _shot(demo_view, t1)
    b = _shot(demo_view, t2)
    info = demo_view.hook(f"test=screen;screenat:{t1},{t2}")
    x0, y0, x1, y1 = (round(v) for v in info["screen"]["canvas"])
    assert x1 - x0 > 600 and y1 - y0 > 400 and y1 <= a.shape[0], info
    canvas = a[y0:y1, x0:x1]
    n = colours(canvas)
    assert n > 300, f"the 3D canvas looks blank: {n} colours"
    # The robot's orange links cover part of the canvas.
    orange = (
        (canvas[..., 0] > 0.75) & (canvas[..., 1] > 0.35) & (canvas[..., 1] < 0.7) & (canvas[..., 2] < 0.3)
    )
    assert orange.sum() > 500
    # Two times differ, and where they differ is where the robot is at one time or the other.
    diff = np.abs(a[y0:y1, x0:x1] - b[y0:y1, x0:x1]).max(axis=2) > 0.1
    assert diff.sum() > 500
    ys, xs = np.nonzero(diff)
    pad = 80  # link radius and the tool beyond the frame origins, in px
    inside = np.zeros(len(xs), bool)
    for at in info["screenat"]:
        bx0, by0, bx1, by1 = at["robot"]
        inside |= (
            (xs + x0 >= bx0 - pad) & (xs + x0 <= bx1 + pad) & (ys + y0 >= by0 - pad) & (ys + y0 <= by1 + pad)
        )
    assert inside.mean() > 0.9, f"only {inside.mean():.0%} of the changed pixels are near the robot"


def test_gantt_click_moves_the_scene(demo_view, demo_dict):
    gantt = demo_dict["timing"]["gantt"]
    k = next(
        i
        for i, g in enumerate(gantt)
        if g["resource"] == "robot R1" and g["kind"] == "moving_loaded" and i > 4
    )
    out = demo_view.hook(f"t=1.0&test=click:gantt-bar-{k}")
    assert out["click"]["found"]
    assert out["click"]["time"] == pytest.approx(gantt[k]["start"], abs=1e-9)
    assert out["click"]["slider"] == pytest.approx(gantt[k]["start"], abs=0.01)
    # The red line on the chart stands at the shown time.
    g = out["gantt"]
    assert out["click"]["cursor_x"] == pytest.approx(g["x0"] + g["scale"] * gantt[k]["start"], abs=1e-6)
    assert g["scale"] > 0


def test_several_robot_net_labels_do_not_overlap(browser, tmp_path, two):
    index = write_report(two.to_dict(), tmp_path / "two")
    out = _page_test(browser, index, 'test=boxes:[id^="petri-label-"]')
    boxes = out["boxes"]
    net = two.to_dict()["petri"]
    assert len(boxes) == len(net["places"]) + len(net["transitions"])
    overlaps = []
    for i, a in enumerate(boxes):
        for b in boxes[i + 1 :]:
            ax0, ay0, ax1, ay1 = a["box"]
            bx0, by0, bx1, by1 = b["box"]
            if ax0 < bx1 and bx0 < ax1 and ay0 < by1 and by0 < ay1:
                overlaps.append((a["text"], b["text"]))
    assert overlaps == []
    assert all(a["box"][2] > a["box"][0] for a in boxes)


def test_demo_report_is_self_contained(demo_page):
    from test_cell_report import _parse

    page = demo_page.read_text(encoding="utf-8")
    p = _parse(page)
    assert "link" not in p.tags and "img" not in p.tags and "iframe" not in p.tags
    assert [u for u in p.urls if not u.startswith("#")] == []
    assert "<script src" not in page and meshcat_bundle()[-300:] in page


def test_demo_report_is_small_and_renders(demo_view, demo_page):
    """Size and a first 3D frame; how fast it renders is measured in bench/view_bench.py
    (speed belongs in benchmarks, not in tests)."""
    assert demo_page.stat().st_size < 5 * 2**20
    ready = demo_view.hook("test=screen")["ready_ms"]
    assert ready is not None and ready > 0


def test_robot_page_renders(browser, tmp_path):
    page = ViewDisplay(robot_scene(Robot.load("puma560"), np.radians([0, -30, 30, 0, 45, 0]))).save(
        tmp_path / "puma.html"
    )
    with browser.open(page, "test=poses:0") as p:
        out = p.test_result()
        dom = p.dom()
        assert p.problems() == []
    got = np.asarray(out["poses"][0]["poses"]["robot"])
    robot = Robot.load("puma560")
    q = np.radians([0, -30, 30, 0, 45, 0])
    np.testing.assert_allclose(got[:-1], robot.fkine_all(q), atol=1e-9)
    assert 'data-view-ready="yes"' in dom


# ---------------------------------------------------------------------------- URDF visuals


def _write_box_stl(path: Path, size: tuple[float, float, float]) -> None:
    """A box [0, size] as a binary STL (12 triangles with outward normals)."""
    import struct

    v = np.array([[x, y, z] for x in (0, size[0]) for y in (0, size[1]) for z in (0, size[2])], float)
    faces = [(0, 1, 3), (0, 3, 2), (4, 6, 7), (4, 7, 5), (0, 4, 5), (0, 5, 1)]
    faces += [(2, 3, 7), (2, 7, 6), (0, 2, 6), (0, 6, 4), (1, 5, 7), (1, 7, 3)]
    centre = v.mean(axis=0)
    with open(path, "wb") as f:
        f.write(b"\0" * 80 + struct.pack("<I", len(faces)))
        for a, b, c in faces:
            n = np.cross(v[b] - v[a], v[c] - v[a])
            n /= np.linalg.norm(n)
            if n @ (v[a] - centre) < 0:  # outward, in the winding's order
                b, c, n = c, b, -n
            f.write(struct.pack("<3f", *n))
            for k in (a, b, c):
                f.write(struct.pack("<3f", *v[k]))
            f.write(b"\0\0")


URDF = """<?xml version="1.0"?>
<robot name="arm">
  <link name="world"><visual><origin xyz="0 0 0.05"/>
    <geometry><box size="0.3 0.3 0.1"/></geometry></visual></link>
  <link name="base"/>
  <joint name="mount" type="fixed"><parent link="world"/><child link="base"/><origin xyz="0 0 0.5"/></joint>
  <link name="l1"><visual><origin xyz="0 0 0.2"/><geometry><cylinder radius="0.05" length="0.4"/></geometry>
    <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material></visual></link>
  <link name="l2"><visual><origin xyz="0 -0.03 -0.03"/>
    <geometry><mesh filename="package://my_arm/meshes/upper.stl"/></geometry></visual>
    <visual><geometry><mesh filename="../meshes/missing.stl"/></geometry></visual></link>
  <link name="tip"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="10" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0.4"/>
    <axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="10" velocity="1"/></joint>
  <joint name="tipj" type="fixed"><parent link="l2"/><child link="tip"/><origin xyz="0.4 0 0"/></joint>
</robot>
"""


@pytest.fixture
def urdf_arm(tmp_path):
    """A ROS-style package: my_arm/urdf/arm.urdf naming package://my_arm/meshes/upper.stl."""
    (tmp_path / "my_arm" / "urdf").mkdir(parents=True)
    (tmp_path / "my_arm" / "meshes").mkdir()
    _write_box_stl(tmp_path / "my_arm" / "meshes" / "upper.stl", (0.4, 0.06, 0.06))
    path = tmp_path / "my_arm" / "urdf" / "arm.urdf"
    path.write_text(URDF, encoding="utf-8")
    return path


def test_urdf_visuals_hang_on_their_frames(urdf_arm):
    from robocell.view.urdf_meshes import resolve_mesh

    robot = Robot.load(urdf_arm)
    s = robot_scene(robot, [0.5, -0.7], urdf=urdf_arm)
    by_frame: dict[str, list[dict]] = {}
    for o in s["objects"]:
        parts = o["path"].split("/")
        if parts[1] == "robots":
            by_frame.setdefault(parts[3], []).append(o["object"])

    def origin(obj):
        return np.asarray(obj["object"]["matrix"]).reshape(4, 4).T[:3, 3]

    # The root link's box hangs on frame 0 through the inverse of the base (the fixed
    # mount Tz(0.5)): 0.05 above the root is 0.45 below frame 0.
    (box,) = by_frame["frame_0"]
    assert box["geometries"][0]["type"] == "BoxGeometry"
    np.testing.assert_allclose(origin(box), [0, 0, -0.45], atol=1e-12)
    np.testing.assert_allclose(robot.base[:3, 3], [0, 0, 0.5], atol=1e-12)
    (cyl,) = by_frame["frame_1"]
    assert cyl["geometries"][0]["type"] == "CylinderGeometry" and cyl["materials"][0]["color"] == 0x7F7F7F
    (mesh,) = by_frame["frame_2"]
    g = mesh["geometries"][0]
    assert g["type"] == "_meshfile_geometry" and g["format"] == "stl" and g["encoding"] == "base64"
    np.testing.assert_allclose(origin(mesh), [0, -0.03, -0.03], atol=1e-12)
    assert s["skipped"] == ["mesh ../meshes/missing.stl: file not found"]
    assert (
        resolve_mesh("package://my_arm/meshes/upper.stl", urdf_arm)
        == urdf_arm.parent.parent / "meshes" / "upper.stl"
    )
    assert resolve_mesh("../meshes/upper.stl", urdf_arm).is_file()


def test_urdf_page_renders_with_its_meshes(browser, tmp_path, urdf_arm, cli):
    out = tmp_path / "arm.html"
    r = cli("view", str(urdf_arm), "--q", "30,-40", "--deg", "-o", str(out), "--no-open")
    assert r.returncode == 0 and "not drawn: mesh ../meshes/missing.stl" in r.stderr
    res = _page_test(browser, out, "test=poses:0;screen")
    robot = Robot.load(urdf_arm)
    q = np.radians([30, -40])
    np.testing.assert_allclose(
        np.asarray(res["poses"][0]["poses"]["robot"])[:-1], robot.fkine_all(q), atol=1e-9
    )


def test_a_cell_robot_from_urdf_keeps_its_meshes(urdf_arm):
    from robocell.view.chain import view_robot

    robot = Robot.load(urdf_arm)
    layout_robot = {"name": "arm", "base": robot.base.tolist(), **view_robot(robot, urdf=urdf_arm)}
    s = cell_scene({"layout": {"robot": layout_robot, "equipment": []}})
    kinds = [o["object"]["geometries"][0]["type"] for o in s["objects"] if "/frame_2/" in o["path"]]
    assert kinds == ["_meshfile_geometry"]
    json.dumps(layout_robot)  # result.json can hold it


def test_collision_is_highlighted_at_its_time(browser, tmp_path):
    from robocell.view import write_view

    page = write_view(cell_scene(_collision_result()), tmp_path / "hit.html")
    with browser.open(page, "t=0.5&test=screen") as p:
        at = p.test_result()["screen"]
        away = p.hook("t=2.0&test=screen")["screen"]  # the same page, later
        assert p.problems() == []
    assert at["alarm"].startswith("move 1: collision: the arm comes 28.3 mm inside the clearance of M2 table")
    assert away["alarm"] == ""
