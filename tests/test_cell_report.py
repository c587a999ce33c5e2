"""The cell report: files written, refusal to overwrite, every section
present (or "not available"), values shown in the page's units, the page self-contained,
and rendered by headless Chromium without errors and not blank."""

from __future__ import annotations

import json
import math
import re
from html.parser import HTMLParser

import pytest
from browser import colours
from cell_report_fixture import synthetic_result
from robocell.cell.report import SECTIONS, render_html, write_report
from robocell.errors import InputError


class _Sections(HTMLParser):
    """Collects each <section id>'s <h2> text and its whole text, plus every URL attribute."""

    def __init__(self) -> None:
        super().__init__()
        self.sections: dict[str, dict[str, str]] = {}
        self.current: str | None = None
        self.in_h2 = False
        self.urls: list[str] = []
        self.tags: list[str] = []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        self.tags.append(tag)
        for k in ("src", "href", "xlink:href", "action"):
            if a.get(k):
                self.urls.append(a[k])
        if tag == "section":
            self.current = a.get("id")
            self.sections[self.current] = {"h2": "", "text": ""}
        if tag == "h2":
            self.in_h2 = True

    def handle_endtag(self, tag):
        if tag == "h2":
            self.in_h2 = False
        if tag == "section":
            self.current = None

    def handle_data(self, data):
        if self.current is not None:
            s = self.sections[self.current]
            s["text"] += data
            if self.in_h2:
                s["h2"] += data


def _parse(page: str) -> _Sections:
    p = _Sections()
    p.feed(page)
    return p


@pytest.fixture(scope="module")
def result():
    return synthetic_result()


@pytest.fixture(scope="module")
def written(tmp_path_factory, result):
    """The synthetic report written once for the module: (directory, index.html)."""
    out = tmp_path_factory.mktemp("cell_report") / "report"
    return out, write_report(result, out)


@pytest.fixture(scope="module")
def page(written):
    return written[1].read_text(encoding="utf-8")


def test_writes_index_and_result_json(written, result):
    out, index = written
    assert index == out / "index.html"
    assert index.read_text(encoding="utf-8").startswith("<!DOCTYPE html>")
    back = json.loads((out / "result.json").read_text(encoding="utf-8"))
    assert back == json.loads(json.dumps(result))
    assert sorted(p.name for p in out.iterdir()) == ["index.html", "result.json"]


def test_result_json_is_strict_json_for_numpy_and_nan(tmp_path):
    np = pytest.importorskip("numpy")
    r = {
        "timing": {"cycle_time": float("nan"), "idle": {"robot": np.float64(1.5)}},
        "moves": [{"index": 1, "samples": {"t": np.linspace(0, 1, 3)}}],
    }
    write_report(r, tmp_path / "r")
    text = (tmp_path / "r" / "result.json").read_text(encoding="utf-8")
    back = json.loads(text, parse_constant=lambda c: pytest.fail(f"non-JSON constant {c}"))
    assert back["timing"] == {"cycle_time": None, "idle": {"robot": 1.5}}
    assert back["moves"][0]["samples"]["t"] == [0.0, 0.5, 1.0]


def test_numpy_values_render_like_lists():
    np = pytest.importorskip("numpy")
    r = synthetic_result()
    m = r["moves"][0]
    for p in m["points"]:
        p["xyz"], p["q"] = np.array(p["xyz"]), np.array(p["q"])
    m["samples"] = {k: np.asarray(v) for k, v in m["samples"].items()}
    sub = {"moves": [m], "joint_names": r["joint_names"], "prismatic": r["prismatic"]}
    as_lists = {
        "moves": [synthetic_result()["moves"][0]],
        "joint_names": r["joint_names"],
        "prismatic": r["prismatic"],
    }
    a, b = _parse(render_html(sub)), _parse(render_html(as_lists))
    assert a.sections["moves"]["text"] == b.sections["moves"]["text"]
    assert "not available" not in a.sections["joints"]["text"]


def test_every_figure_is_well_formed_svg(page):
    import xml.etree.ElementTree as ET

    svgs = re.findall(r"<svg\b.*?</svg>", page, flags=re.S)
    assert len(svgs) == 6  # plan and side views, joints, forces, petri, timing
    for svg in svgs:
        root = ET.fromstring(svg)
        assert root.tag.endswith("svg") and root.get("viewBox")


def test_refuses_non_empty_directory_without_force(tmp_path):
    result = {"cell": {"name": "tiny"}}
    out = tmp_path / "mine"
    out.mkdir()
    (out / "notes.txt").write_text("my own notes", encoding="utf-8")
    with pytest.raises(InputError, match=r"not empty \(1 entries: notes\.txt\).*force=True \(--force\)"):
        write_report(result, out)
    assert sorted(p.name for p in out.iterdir()) == ["notes.txt"]
    write_report(result, out, force=True)
    assert (out / "notes.txt").read_text(encoding="utf-8") == "my own notes"
    assert (out / "index.html").is_file() and (out / "result.json").is_file()
    # A second run into its own report directory also needs force.
    with pytest.raises(InputError, match="not empty"):
        write_report(result, out)


def test_empty_existing_directory_is_fine_and_a_file_is_refused(tmp_path):
    result = {"cell": {"name": "tiny"}}
    empty = tmp_path / "empty"
    empty.mkdir()
    assert write_report(result, empty).is_file()
    f = tmp_path / "file"
    f.write_text("x", encoding="utf-8")
    with pytest.raises(InputError, match="is not a directory"):
        write_report(result, f, force=True)
    with pytest.raises(InputError, match="result dict"):
        write_report([1, 2], tmp_path / "x")  # type: ignore[arg-type]


def test_every_section_present_with_heading(page):
    p = _parse(page)
    assert list(p.sections) == list(SECTIONS)
    for sid, s in p.sections.items():
        assert s["h2"].strip(), sid
        assert "could not be drawn" not in s["text"], (sid, s["text"][:300])
    for sid in ("layout", "joints", "forces", "petri", "timing"):
        body = page.split(f'<section id="{sid}">', 1)[1].split("</section>", 1)[0]
        assert body.count("<svg") >= 1, sid


def test_missing_data_says_not_available(tmp_path):
    p = _parse(render_html({}))
    assert list(p.sections) == list(SECTIONS)
    for sid in SECTIONS[:-1]:
        assert "not available" in p.sections[sid]["text"], sid
    assert "No warnings and no failures" in p.sections["warnings"]["text"]
    # Partial data: a cell with moves but no samples, no net, no timing.
    r = synthetic_result()
    for m in r["moves"]:
        m.pop("samples")
        m.pop("variants")
    for k in ("petri", "timing", "layout"):
        r.pop(k)
    p = _parse(render_html(r))
    for sid in ("layout", "joints", "variants", "petri", "timing"):
        assert "not available" in p.sections[sid]["text"], sid
    assert "not available" not in p.sections["moves"]["text"]
    assert "not available" not in p.sections["forces"]["text"]  # the peak/RMS table stays


def test_malformed_part_is_reported_not_fatal():
    full = synthetic_result()
    r = {"timing": full["timing"], "layout": full["layout"]}
    r["timing"]["gantt"] = [{"resource": "robot", "kind": "moving_empty", "start": "soon", "end": 1.0}]
    r["layout"]["robot"]["reach"] = "far"
    p = _parse(render_html(r))
    assert list(p.sections) == list(SECTIONS)
    assert "could not be drawn" in p.sections["layout"]["text"]
    assert "report section `layout` could not be drawn" in p.sections["warnings"]["text"]
    assert "cycle time" in p.sections["timing"]["text"]


def test_equipment_with_a_failure_is_ringed_in_the_plan(page):
    layout = page.split('<section id="layout">', 1)[1].split("</section>", 1)[0]
    assert "failure here" in layout  # the fixture's failure is at "equipment H1, point A_Y"
    r = synthetic_result()
    r["failures"] = [{"what": "move", "where": "move 1 loaded TO2→H2", "reason": "not planned"}]
    other = render_html({"layout": r["layout"], "failures": r["failures"]})
    assert "failure here" not in other.split('<section id="layout">', 1)[1].split("</section>", 1)[0]


def test_values_in_page_units(page, result):
    p = _parse(page)
    moves = p.sections["moves"]["text"]
    m = result["moves"][0]
    a_h = m["points"][0]
    # Cell-frame mm and joint degrees (revolute) / mm (prismatic lift).
    x_mm = f"{a_h['xyz'][0] * 1000:.2f}"
    waist_deg = f"{math.degrees(a_h['q'][0]):.2f}"
    lift_mm = f"{a_h['q'][2] * 1000:.2f}"
    assert "-600.00" in x_mm or x_mm in moves
    assert x_mm in moves and waist_deg in moves and lift_mm in moves
    assert "lift [mm]" in moves and "waist [deg]" in moves
    assert "TO2 → H2" in moves and "loaded" in moves and "empty" in moves
    assert "Total moving time 8.700 s" in moves  # 1.2 + 1.3 + … + 1.7
    summary = p.sections["summary"]["text"]
    assert f"{result['timing']['cycle_time']:.2f}" in summary
    assert "two-machine cell (fig. 16.9)" in summary and "one_gripper" in summary


def test_variants_best_marked_and_forces_table(page):
    body = page.split('<section id="variants">', 1)[1].split("</section>", 1)[0]
    assert body.count('<tr class="best">') == 6
    assert body.count("★ entry +X, 4-3-4") == 6 and "★ entry -Y" not in body
    assert "1100.0" in body  # path length 1.1 m in mm
    forces = _parse(page).sections["forces"]["text"]
    assert "waist [N·m]" in forces and "lift [N]" in forces and "effort limit" in forces
    m = synthetic_result()["moves"][0]
    assert f"{m['peak_tau'][0]:.2f} / {m['rms_tau'][0]:.2f}" in forces


def test_force_over_the_effort_limit_is_red():
    r = synthetic_result()
    r["moves"][0]["limits"]["tau_max"][0] = 10.0  # the waist peaks at ~75 N·m
    body = render_html(
        {"moves": r["moves"][:1], "joint_names": r["joint_names"], "prismatic": r["prismatic"]}
    )
    forces = body.split('<section id="forces">', 1)[1].split("</section>", 1)[0]
    peak = r["moves"][0]["peak_tau"][0]
    assert f'<span class="bad">{peak:.2f} / ' in forces
    assert forces.count('<span class="bad">') == 1


def test_petri_ring_is_the_robot_cycle():
    from robocell.cell.report_plots import ring_layout

    net = synthetic_result()["petri"]
    nodes = [p["id"] for p in net["places"]] + [t["id"] for t in net["transitions"]]
    arcs = [(a["source"], a["target"]) for a in net["arcs"]]
    pos, ring, radius = ring_layout(nodes, arcs, ["P_free", "TO1_busy", "TO2_busy"])
    # The longest cycle through P_free: the robot's whole cycle t1 … t6 with its four places.
    assert ring[0] == "P_free" and len(ring) == 12
    assert [v for v in ring if v.startswith("t")] == ["t1", "t2", "t3", "t4", "t5", "t6"]
    assert set(pos) == set(nodes)
    for v in ring:
        assert math.isclose(math.hypot(*pos[v]), radius)
    pts = list(pos.values())
    assert min(math.dist(a, b) for i, a in enumerate(pts) for b in pts[i + 1 :]) > 0.5


def test_petri_verdicts_and_deadlock_witness():
    ok = _parse(render_html({"petri": synthetic_result()["petri"]}))
    assert "✓ deadlock-free" in ok.sections["petri"]["text"]
    assert "✓ live" in ok.sections["petri"]["text"] and "✓ reversible" in ok.sections["petri"]["text"]
    bad = _parse(render_html({"petri": synthetic_result(deadlock=True)["petri"]}))
    petri = bad.sections["petri"]["text"]
    assert "✗ deadlock-free" in petri and "✗ live" in petri and "✗ verified" in petri
    witness = "robot holds the part from TO1 while TO2 is occupied"
    assert witness in petri and witness in bad.sections["warnings"]["text"]
    assert "Deadlock 1: how the cell gets there" in petri
    assert "unload TO1: grip the part from TO1" in petri and "The dead state:" in petri
    assert "the cycle works" in ok.sections["petri"]["text"]
    # The dead state is drawn too (tokens in red), before the net at μ0.
    raw = render_html({"petri": synthetic_result(deadlock=True)["petri"]})
    body = raw.split('<section id="petri">', 1)[1].split("</section>", 1)[0]
    assert body.count("<svg") == 2 and "first dead state" in body
    dead_svg = body.split("<svg", 2)[1]
    assert "#c92a2a" in dead_svg and "#c92a2a" not in body.split("<svg", 2)[2]
    # Incidence matrix: t2 (load TO1) takes the blank and the free machine, frees the robot.
    assert "Incidence matrix" in petri


def test_incidence_matrix_entries(page):
    body = page.split('<section id="petri">', 1)[1].split("</section>", 1)[0]
    table = body.split("Incidence matrix", 1)[1]
    row = re.search(r"<tr><td><b>P_free</b></td>(.*?)</tr>", table)
    assert row is not None
    cells = re.findall(r"<td[^>]*>(.*?)</td>", row.group(1))
    assert cells == ["-1", "+1", "-1", "+1", "-1", "+1"]


def test_warnings_and_failures_with_location(page):
    text = _parse(page).sections["warnings"]["text"]
    assert (
        "point unreachable" in text
        and "equipment H1, point A_Y" in text
        and "12.5 mm beyond the reach" in text
    )
    assert "move 3 (TO1 → TO2)" in text and "2.10 rad/s > 2.00 rad/s" in text
    assert "TO2: entry direction defaulted to +X <test>" in text  # escaped, shown as text
    assert "payload 3.0 kg" in text


def test_scenes_table_marks_best_ok_scene(page):
    body = page.split('<section id="timing">', 1)[1].split("</section>", 1)[0]
    best = re.findall(r'<tr class="best"><td>(.*?)</td>', body)
    assert best == ["★ one_gripper_storage"]
    assert "one_gripper (this cell)" in body and "the cell has one gripper" in body


def test_page_is_self_contained(page):
    p = _parse(page)
    assert "link" not in p.tags and "img" not in p.tags and "iframe" not in p.tags
    external = [u for u in p.urls if not u.startswith("#")]
    assert external == []
    assert "@import" not in page and not re.search(r"url\(\s*['\"]?(https?:)?//", page)
    assert "<script src" not in page
    # The only http(s) strings are XML namespace names inside the inline SVG.
    others = set(re.findall(r"https?://[^\s\"'<>]+", page)) - {
        "http://www.w3.org/2000/svg",
        "http://www.w3.org/1999/xlink",
    }
    assert others == set()


def test_html_escapes_user_text():
    r = {"cell": {"name": "<script>alert(1)</script>"}}
    page = render_html(r)
    assert "<script>alert(1)</script>" not in page
    assert "&lt;script&gt;alert(1)&lt;/script&gt;" in page


def test_progress_messages(tmp_path):
    seen: list[str] = []
    write_report({}, tmp_path / "p", progress=seen.append)
    assert [s for s in seen if s.removeprefix("report: ") in SECTIONS] == [f"report: {s}" for s in SECTIONS]


# ---------------------------------------------------------------------------- headless Chromium


# One Chromium per pytest worker (the `browser` fixture, tests/browser.py); a fresh page each.
REPORT_VIEWPORT = (1280, 4000)


def test_renders_in_headless_chromium(browser, written):
    """One load: the screenshot (not blank), no console errors, the DOM after the page's
    scripts ran."""
    index = written[1]
    with browser.open(index, viewport=REPORT_VIEWPORT) as page:
        shot = page.screenshot()
        dom = page.dom()
        assert page.problems() == []
    h, w = shot.shape[:2]
    assert (w, h) == REPORT_VIEWPORT
    n = colours(shot)
    assert n > 200, f"screenshot looks blank: {n} distinct colours"
    assert 'data-report-loaded="yes"' in dom  # the page's one-line script ran
    for sid in SECTIONS:
        assert f'<section id="{sid}">' in dom, sid
    assert dom.count("<svg") >= 5


def test_console_error_detection_works(browser, tmp_path):
    """The check above would see a script error: a broken page is caught."""
    bad = tmp_path / "bad.html"
    bad.write_text(
        "<!DOCTYPE html><html><body><script>undefinedFunction();</script></body></html>", encoding="utf-8"
    )
    with browser.open(bad) as page:
        problems = page.problems()
    assert any("undefinedFunction" in ln for ln in problems), problems
    empty = tmp_path / "empty.html"
    empty.write_text("<!DOCTYPE html><html><body></body></html>", encoding="utf-8")
    with browser.open(empty, viewport=(400, 300)) as page:
        assert colours(page.screenshot()) <= 2
        assert page.problems() == []


# ---------------------------------------------------------------------------- the real demo cell


def test_report_of_the_demo_cell(root, tmp_path):
    """The lead's pipeline on the bundled two-machine cell: every section drawn."""
    try:
        from robocell.cell.run import plan_cell
    except ImportError as e:
        pytest.skip(f"the cell pipeline is not available: {e}")
    result = plan_cell(root / "examples" / "cells" / "two_machine_cell.yaml").to_dict()
    index = write_report(result, tmp_path / "demo")
    page = index.read_text(encoding="utf-8")
    p = _parse(page)
    assert list(p.sections) == list(SECTIONS)
    for sid in SECTIONS:
        assert "could not be drawn" not in p.sections[sid]["text"], sid
    for sid in ("summary", "layout", "moves", "joints", "forces", "variants", "petri", "timing"):
        assert "not available" not in p.sections[sid]["text"], sid
    assert "✓ deadlock-free" in p.sections["petri"]["text"]
    assert f"{result['timing']['cycle_time']:.2f}" in p.sections["summary"]["text"]
    timing = p.sections["timing"]["text"]
    for key in ("method", "bottleneck"):
        if result["timing"].get(key):
            assert str(result["timing"][key]) in timing, key
    # The drawing's ring is the robot's cycle: every robot place, and only those.
    from robocell.cell.report_plots import ring_layout

    net = result["petri"]
    robot = [q["id"] for q in net["places"] if q.get("module") == "robot"]
    tids = [t["id"] for t in net["transitions"]]
    _, ring, _ = ring_layout(
        [q["id"] for q in net["places"]] + tids,
        [(a["source"], a["target"]) for a in net["arcs"]],
        [q["id"] for q in net["places"] if q["tokens"]],
        prefer=robot + tids,
    )
    assert robot and sorted(v for v in ring if v not in tids) == sorted(robot)
    # The report's points agree with the planner's: A_H of the first move in mm.
    x_mm = result["moves"][0]["points"][0]["xyz"][1] * 1000.0
    assert f"{x_mm:.2f}" in p.sections["moves"]["text"]


def test_two_robot_report_renders_in_headless_chromium(browser, root, tmp_path):
    """The several-robot report (per-robot sections, joined net, stations table) renders."""
    from robocell.cell.run import plan_cell

    result = plan_cell(root / "examples" / "cells" / "two_robot_cell.yaml").to_dict()
    index = write_report(result, tmp_path / "two")
    with browser.open(index, viewport=REPORT_VIEWPORT) as page:
        shot = page.screenshot()
        dom = page.dom()
        assert page.problems() == []
    assert colours(shot) > 200
    for sid in SECTIONS:
        assert f'<section id="{sid}">' in dom, sid
    assert dom.count("<h3>Robot R2</h3>") == 4
    assert "could not be drawn" not in dom
