"""URDF import/export: round trips on the zoo, a hand-checked URDF, the bad corpus."""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np
import pytest
import robocell
from hypothesis import given, settings
from hypothesis import strategies as st
from robocell import models
from robocell.errors import ModelError
from robocell.urdf import export_urdf, load_urdf, urdf_to_dict
from robocell.urdf.export import _joint_rows, _motion

BAD = Path(__file__).parent / "bad" / "robot"
ZOO = models.names()


def random_q(robot: robocell.Robot, rng: np.random.Generator, count: int) -> np.ndarray:
    lo, hi = robot.qlim.T
    lo = np.where(np.isfinite(lo), lo, -math.pi)
    hi = np.where(np.isfinite(hi), hi, math.pi)
    return rng.uniform(lo, hi, size=(count, robot.n))


def roundtrip(robot: robocell.Robot, tmp_path: Path) -> robocell.Robot:
    p = tmp_path / f"{robot.name}.urdf"
    p.write_text(export_urdf(robot))
    return robocell.Robot.load(p)


def inertia_matrix(link: dict) -> np.ndarray:
    a = np.asarray(link.get("inertia", np.zeros(6)), float)
    if a.shape == (3, 3):
        return a
    ixx, iyy, izz, ixy, iyz, ixz = a
    return np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])


def world_bodies(robot: robocell.Robot, q: np.ndarray) -> list[tuple[float, np.ndarray, np.ndarray]]:
    """(mass, world COM, world inertia about COM) per link, independent of the link frames."""
    d = robot.to_dict()
    lu = {"m": 1.0, "cm": 0.01, "mm": 0.001}[d.get("units", {}).get("length", "m")]
    frames = robot.fkine_all(q)
    out = []
    for i, row in enumerate(d["joints"]):
        link = row.get("link", {"mass": 0.0})
        t = frames[i + 1]
        com = t[:3, :3] @ (np.asarray(link.get("com", [0, 0, 0]), float) * lu) + t[:3, 3]
        out.append((link["mass"], com, t[:3, :3] @ inertia_matrix(link) @ t[:3, :3].T))
    return out


@pytest.mark.parametrize("name", ZOO)
def test_export_import_same_fk(name: str, tmp_path: Path) -> None:
    robot = models.load(name)
    back = roundtrip(robot, tmp_path)
    assert back.convention == "general"
    assert back.n == robot.n
    assert back.prismatic == robot.prismatic
    assert back.joint_names == robot.joint_names
    rng = np.random.default_rng(7)
    for q in random_q(robot, rng, 25):
        np.testing.assert_allclose(back.fkine(q), robot.fkine(q), rtol=0, atol=1e-12)


@pytest.mark.parametrize("name", ZOO)
def test_export_keeps_limits_and_inertia(name: str, tmp_path: Path) -> None:
    robot = models.load(name)
    back = roundtrip(robot, tmp_path)
    np.testing.assert_allclose(back.qlim, robot.qlim, rtol=0, atol=1e-15)
    np.testing.assert_allclose(back.velocity_limits, robot.velocity_limits, rtol=1e-15)
    np.testing.assert_allclose(back.effort_limits, robot.effort_limits, rtol=1e-15)
    q = random_q(robot, np.random.default_rng(3), 1)[0]
    for (m0, c0, i0), (m1, c1, i1) in zip(world_bodies(robot, q), world_bodies(back, q), strict=True):
        assert m1 == pytest.approx(m0, abs=1e-15)
        if m0 > 0:  # a massless link's COM is arbitrary
            np.testing.assert_allclose(c1, c0, atol=1e-12)
        np.testing.assert_allclose(i1, i0, atol=1e-12)


@pytest.mark.parametrize("name", ["puma560", "panda", "stanford"])
def test_joint_rows_reproduce_the_link_frames(name: str) -> None:
    """The per-joint decomposition export uses is the core model's own chain."""
    robot = models.load(name)
    rows = _joint_rows(robot)
    offsets = robot._native.offsets
    for q in random_q(robot, np.random.default_rng(11), 5):
        frames = robot.fkine_all(q)
        t = frames[0]
        for i, row in enumerate(rows):
            t = t @ row.before @ _motion(row.axis, q[i] + offsets[i], robot.prismatic[i]) @ row.after
            np.testing.assert_allclose(t, frames[i + 1], atol=1e-12)


def test_modified_dh_link_frames_are_kept(tmp_path: Path) -> None:
    """Panda's modified-DH frames already have the axis through the origin: URDF link i = frame i."""
    robot = models.load("panda")
    back = roundtrip(robot, tmp_path)
    q = random_q(robot, np.random.default_rng(5), 1)[0]
    np.testing.assert_allclose(back.fkine_all(q), robot.fkine_all(q), atol=1e-12)


def test_general_robot_reexports_to_the_same_urdf_frames(tmp_path: Path) -> None:
    once = roundtrip(models.load("ur5"), tmp_path)
    twice = roundtrip(once, tmp_path / ".." / tmp_path.name)
    q = random_q(once, np.random.default_rng(2), 1)[0]
    np.testing.assert_allclose(twice.fkine_all(q), once.fkine_all(q), atol=1e-12)


HAND = """<?xml version="1.0"?>
<robot name="hand">
  <link name="world"/>
  <link name="base"/>
  <link name="l1">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 1.5707963267948966"/>
      <mass value="2"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/>
    </inertial>
  </link>
  <link name="l1_flange">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <link name="l2"/>
  <link name="tcp"/>
  <joint name="mount" type="fixed">
    <parent link="world"/><child link="base"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/>
  </joint>
  <joint name="j1" type="continuous">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.2"/>
    <axis xyz="0 0 1"/>
    <dynamics damping="0.5" friction="1.5"/>
  </joint>
  <joint name="flange" type="fixed">
    <parent link="l1"/><child link="l1_flange"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="j2" type="prismatic">
    <parent link="l1_flange"/><child link="l2"/>
    <origin xyz="0.1 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 2"/>
    <limit lower="0" upper="0.4" effort="100" velocity="0.25"/>
  </joint>
  <joint name="tip" type="fixed">
    <parent link="l2"/><child link="tcp"/>
    <origin xyz="0 0 0.05"/>
  </joint>
</robot>
"""


def hand_fk(q1: float, q2: float) -> np.ndarray:
    """Closed form of HAND: base at z 0.7, arm 0.4 m along x1, slide along −y1... rotated."""
    c, s = math.cos(q1), math.sin(q1)
    # After Rx(90°) the slide axis z maps to −y of l1's frame; length q2 + tool 0.05.
    along = q2 + 0.05
    p = np.array([0.4 * c + along * s, 0.4 * s - along * c, 0.7])
    r = np.array([[c, 0, s], [s, 0, -c], [0, 1, 0]])
    t = np.eye(4)
    t[:3, :3], t[:3, 3] = r, p
    return t


def test_hand_written_urdf(tmp_path: Path) -> None:
    p = tmp_path / "hand.urdf"
    p.write_text(HAND)
    robot = load_urdf(p)
    assert robot.scheme == "RP"
    assert robot.joint_names == ["j1", "j2"]
    for q in ([0.0, 0.0], [0.7, 0.3], [-2.5, 0.1]):
        np.testing.assert_allclose(robot.fkine(q), hand_fk(*q), atol=1e-12)
    np.testing.assert_array_equal(robot.qlim[0], [-np.inf, np.inf])  # continuous
    np.testing.assert_array_equal(robot.qlim[1], [0.0, 0.4])
    assert robot.velocity_limits[1] == 0.25 and robot.effort_limits[1] == 100
    assert math.isnan(robot.velocity_limits[0])
    d = robot.to_dict()
    np.testing.assert_allclose(d["base"]["xyz"], [0, 0, 0.5])
    np.testing.assert_allclose(d["tool"]["xyz"], [0, 0, 0.05])
    assert d["joints"][0]["friction"] == {"viscous": 0.5, "coulomb": 1.5}
    np.testing.assert_allclose(d["joints"][1]["axis"], [0, 0, 1])
    # Link 1 lumps l1 (2 kg at x = 0.1, principal axes turned 90° about z) and the flange
    # (1 kg point mass at x = 0.3): 3 kg at x = 1/6; parallel axis about the common COM.
    link = d["joints"][0]["link"]
    assert link["mass"] == pytest.approx(3.0)
    np.testing.assert_allclose(link["com"], [1 / 6, 0, 0], atol=1e-15)
    d1, d2 = 0.1 - 1 / 6, 0.3 - 1 / 6
    shift = 2 * d1**2 + 1 * d2**2
    ixx, iyy, izz, ixy, iyz, ixz = link["inertia"]
    assert (ixx, iyy) == pytest.approx((0.02, 0.01 + shift))
    assert izz == pytest.approx(0.03 + shift)
    assert (ixy, iyz, ixz) == pytest.approx((0, 0, 0), abs=1e-15)


def test_export_of_hand_urdf_round_trips(tmp_path: Path) -> None:
    p = tmp_path / "hand.urdf"
    p.write_text(HAND)
    robot = load_urdf(p)
    back = roundtrip(robot, tmp_path)
    for q in ([0.3, 0.2], [-1.0, 0.35]):
        np.testing.assert_allclose(back.fkine(q), robot.fkine(q), atol=1e-12)
    text = export_urdf(robot)
    assert 'type="continuous"' in text and 'damping="0.5"' in text


def test_rpy_near_gimbal_lock_is_exact(tmp_path: Path) -> None:
    """An origin with pitch = 90° survives merging and re-export to 1e-12."""
    text = HAND.replace(
        '<origin xyz="0.3 0 0" rpy="0 0 0"/>', '<origin xyz="0.3 0 0" rpy="0.3 1.5707963267948966 -0.4"/>'
    )
    p = tmp_path / "gimbal.urdf"
    p.write_text(text)
    robot = load_urdf(p)
    back = roundtrip(robot, tmp_path)
    for q in ([0.3, 0.2], [-1.0, 0.35]):
        np.testing.assert_allclose(back.fkine(q), robot.fkine(q), atol=1e-12)


# ---- bad input ----------------------------------------------------------------------------
def corpus() -> list[dict[str, str]]:
    with open(BAD / "EXPECTED.tsv", newline="") as f:
        rows = list(csv.DictReader(f, delimiter="\t"))
    return [r for r in rows if r["file"].endswith(".urdf")]


@pytest.mark.parametrize("row", corpus(), ids=lambda r: r["file"])
def test_bad_corpus(row: dict[str, str]) -> None:
    path = BAD / row["file"]
    with pytest.raises(ModelError) as info:
        robocell.Robot.load(path)
    e = info.value
    assert row["phrase"] in str(e)
    assert str(path) in str(e) and e.file == str(path)
    if row["line"] != "-":
        assert e.line == int(row["line"])
        assert f":{row['line']}:" in str(e)


@pytest.mark.parametrize(
    ("change", "line", "phrase"),
    [
        (('<axis xyz="0 0 2"/>', '<axis xyz="0 0 0"/>'), 38, "non-zero vector"),
        (('lower="0" upper="0.4"', 'lower="0.5" upper="0.4"'), 39, "lower 0.5 > upper 0.4"),
        (('type="prismatic"', 'type="screw"'), 35, "valid types are revolute, continuous, prismatic, fixed"),
        (('<mass value="2"/>', '<mass value="-2"/>'), 8, "mass must be ≥ 0 kg"),
        (('xyz="0.1 0 0" rpy="1.57', 'xyz="0.1 0" rpy="1.57'), 37, "must be 3 finite numbers"),
        (('<child link="l2"/>', '<child link="l1"/>'), 35, "child of two joints"),
        (('<link name="tcp"/>', '<link name="tcp"/><link name="stray"/>'), 2, "all have no parent joint"),
        (('<link name="l2"/>', '<link name="l2"/><xacro:include filename="x"/>'), 19, "expand it first"),
        (('<axis xyz="0 0 2"/>', '<axis xyz="0 0 2"/><mimic joint="j1"/>'), 38, "coupled (mimic) joints"),
        (('<axis xyz="0 0 2"/>', '<axis xyz="0 0 2"/><mimic joint="j1"/>'), 38, "tip=`l1_flange`"),
        (
            (
                '<inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02"',
                '<inertia ixx="0.01" ixy="0" ixz="0" iyy="-0.5"',
            ),
            6,
            "link `l1`: the inertia has a negative principal moment: principal moments -0.5, 0.01, 0.03",
        ),
    ],
)
def test_bad_variants(tmp_path: Path, change: tuple[str, str], line: int, phrase: str) -> None:
    old, new = change
    assert old in HAND
    p = tmp_path / "bad.urdf"
    p.write_text(HAND.replace(old, new, 1))
    with pytest.raises(ModelError) as info:
        load_urdf(p)
    assert phrase in str(info.value)
    assert info.value.line == line


def test_export_refuses_unlimited_prismatic() -> None:
    d = models.load("rp_arm").to_dict()
    for row in d["joints"]:
        row.pop("limits", None)
    with pytest.raises(ModelError, match="prismatic without limits"):
        export_urdf(robocell.Robot.from_dict(d))


def mass_matrix_from_links(robot: robocell.Robot, q: np.ndarray) -> np.ndarray:
    """M(q) = Σ m Jvᵀ Jv + Jωᵀ I Jω over the links, from the file's link data and robocell's
    point velocities (an assembly independent of the URDF)."""
    n = robot.n
    m_total = np.zeros((n, n))
    d = robot.to_dict()
    lu = {"m": 1.0, "cm": 0.01, "mm": 0.001}[d.get("units", {}).get("length", "m")]
    for i, (mass, _com, inertia) in enumerate(world_bodies(robot, q)):
        com_local = np.asarray(d["joints"][i].get("link", {}).get("com", [0, 0, 0]), float) * lu
        jv, jw = np.zeros((3, n)), np.zeros((3, n))
        for j in range(n):
            v, w = robot.point_velocity(q, np.eye(n)[j], i + 1, com_local)
            jv[:, j], jw[:, j] = v, w
        m_total += mass * jv.T @ jv + jw.T @ inertia @ jw
    return m_total


@pytest.mark.parametrize("name", ZOO)
def test_export_agrees_with_pinocchio(name: str) -> None:
    """Pinocchio's URDF parser, FK and CRBA on the exported file (independent implementation)."""
    pin = pytest.importorskip("pinocchio")
    robot = models.load(name)
    model = pin.buildModelFromXML(export_urdf(robot))
    data = model.createData()
    tool = model.getFrameId("tool")
    for q in random_q(robot, np.random.default_rng(13), 4):
        qp = pin.neutral(model)
        for k in range(1, model.njoints):
            joint, v = model.joints[k], q[k - 1]
            if joint.nq == 2:  # continuous: (cos, sin)
                qp[joint.idx_q : joint.idx_q + 2] = [math.cos(v), math.sin(v)]
            else:
                qp[joint.idx_q] = v
        pin.framesForwardKinematics(model, data, qp)
        np.testing.assert_allclose(data.oMf[tool].homogeneous, robot.fkine(q), atol=1e-12)
        m_pin = pin.crba(model, data, qp)  # upper triangle; nv = n also for continuous joints
        m_pin = np.triu(m_pin) + np.triu(m_pin, 1).T
        np.testing.assert_allclose(m_pin, mass_matrix_from_links(robot, q), atol=1e-10)


angles = st.one_of(
    st.floats(-math.pi, math.pi),
    st.sampled_from([0.0, math.pi / 2, -math.pi / 2, math.pi, -math.pi]),  # gimbal-lock pitches
)


def _not_nearly_z(a: list[float]) -> bool:
    """Axes within 1e-3 rad of ±z (but not on it) hit an ill-conditioned acos in the core's
    axis alignment (see test_axis_nearly_along_z below); keep them out of the round trip."""
    v = np.asarray(a) / np.linalg.norm(a)
    off = math.hypot(v[0], v[1])
    return off == 0.0 or off > 1e-3


axes = st.one_of(
    st.sampled_from([[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, -2.0]]),
    st.lists(st.floats(-1, 1), min_size=3, max_size=3).filter(lambda a: np.linalg.norm(a) > 0.1),
).filter(_not_nearly_z)
rows = st.fixed_dictionaries(
    {
        "type": st.sampled_from(["revolute", "prismatic"]),
        "xyz": st.lists(st.floats(-1, 1), min_size=3, max_size=3),
        "rpy": st.lists(angles, min_size=3, max_size=3),
        "axis": axes,
    }
)


@settings(derandomize=True, max_examples=40, deadline=None)
@given(
    chain=st.lists(rows, min_size=1, max_size=5),
    base_rpy=st.lists(angles, min_size=3, max_size=3),
    tool_rpy=st.lists(angles, min_size=3, max_size=3),
)
def test_random_general_chains_round_trip(
    chain: list[dict], base_rpy: list[float], tool_rpy: list[float]
) -> None:
    for row in chain:
        row["limits"] = [-1.0, 1.0]
    d = {
        "name": "random",
        "convention": "general",
        "base": {"xyz": [0.1, -0.2, 0.3], "rpy": base_rpy},
        "tool": {"xyz": [0.0, 0.05, 0.1], "rpy": tool_rpy},
        "joints": chain,
    }
    robot = robocell.Robot.from_dict(d)
    text = export_urdf(robot)
    back_dict, _ = urdf_to_dict(text, "random.urdf")
    back = robocell.Robot.from_dict(back_dict)
    for q in random_q(robot, np.random.default_rng(0), 3):
        np.testing.assert_allclose(back.fkine(q), robot.fkine(q), atol=1e-12)
        np.testing.assert_allclose(back.fkine_all(q)[1:], robot.fkine_all(q)[1:], atol=1e-12)


def test_axis_nearly_along_z() -> None:
    """A general joint about an axis 1.4e-7 rad off z rotates as Rodrigues' formula says."""
    axis = np.array([0.0, 5.960464477539063e-08, 0.427734375])
    robot = robocell.Robot.from_dict(
        {"name": "x", "convention": "general", "joints": [{"type": "revolute", "axis": list(axis)}]}
    )
    np.testing.assert_allclose(
        robot.fkine([1.0]), _motion(axis / np.linalg.norm(axis), 1.0, False), atol=1e-13
    )


def test_rotated_mount_gives_base_and_gravity_in_frame_0(tmp_path: Path) -> None:
    """A ceiling mount (fixed joint rotated 180° about x): gravity +z in frame 0."""
    p = tmp_path / "ceiling.urdf"
    p.write_text(
        HAND.replace(
            '<origin xyz="0 0 0.5" rpy="0 0 0"/>', '<origin xyz="0 0 2.5" rpy="3.141592653589793 0 0"/>'
        )
    )
    robot = load_urdf(p)
    np.testing.assert_allclose(robot.gravity, [0, 0, 9.81], atol=1e-12)
    np.testing.assert_allclose(robot.base[:3, 3], [0, 0, 2.5])
    np.testing.assert_allclose(robot.base[:3, :3], np.diag([1.0, -1.0, -1.0]), atol=1e-15)
    # The tool hangs below the mount: z = 2.5 − 0.2 at q = 0.
    assert robot.fkine([0.0, 0.0])[2, 3] == pytest.approx(2.3)


def test_example_urdf() -> None:
    """examples/robots/polar_rp.urdf (the docs' example) is the hand-checked arm."""
    robot = robocell.Robot.load(Path(__file__).parents[1] / "examples" / "robots" / "polar_rp.urdf")
    q = [math.radians(30), 0.2]
    np.testing.assert_allclose(robot.fkine(q), hand_fk(*q), atol=1e-12)
