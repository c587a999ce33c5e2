"""URDF trees: the chain between two links (tip/base), side subtrees held at q = 0 and
lumped exactly, notes for what was held or dropped, mimic and floating joints,
package:// lookup, xacro, the robot file that names a URDF."""

from __future__ import annotations

import math
import warnings
from pathlib import Path

import numpy as np
import pytest
import robocell
from robocell.cli import main
from robocell.errors import InputError, ModelError, ModelWarning
from robocell.urdf.package import find_package, resolve_uri

# base ─j1(rev z)─ l1 ─j2(rev y)─ l2 ─flange(fixed)─ flange ─tcp_joint(fixed)─ tcp
#   │              └─sensor(fixed)─ sensor        ├─cover(fixed)─ cover
#   ├─pedestal(fixed)─ pedestal                   └─hand_joint(fixed, yaw 90°)─ hand
#   └─camera_joint(rev)─ camera                         ├─finger_a(prismatic y)─ fa
#                                                        └─finger_b(prismatic y, mimic)─ fb
TREE = """<?xml version="1.0"?>
<robot name="tree">
  <link name="base"/>
  <link name="pedestal"><inertial><mass value="50"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="camera"><inertial><mass value="0.3"/>
    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <link name="l1"><inertial><origin xyz="0 0 0.1"/><mass value="3"/>
    <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/></inertial></link>
  <link name="sensor"><inertial><mass value="0.2"/>
    <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <link name="l2"><inertial><origin xyz="0.1 0 0"/><mass value="2"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/></inertial></link>
  <link name="flange"/>
  <link name="tcp"/>
  <link name="cover"><inertial><mass value="1"/>
    <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <link name="hand"><inertial><mass value="0.5"/>
    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.003"/></inertial></link>
  <link name="fa"><inertial><mass value="0.1"/>
    <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <link name="fb"><inertial><mass value="0.1"/>
    <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <joint name="pedestal" type="fixed"><parent link="base"/><child link="pedestal"/></joint>
  <joint name="camera_joint" type="revolute"><parent link="base"/><child link="camera"/>
    <origin xyz="0.5 0 1"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.5"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="50" velocity="2"/></joint>
  <joint name="sensor" type="fixed"><parent link="l1"/><child link="sensor"/>
    <origin xyz="0 0.1 0"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="0 0 0.2"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="50" velocity="2"/></joint>
  <joint name="flange" type="fixed"><parent link="l2"/><child link="flange"/>
    <origin xyz="0.4 0 0"/></joint>
  <joint name="tcp_joint" type="fixed"><parent link="flange"/><child link="tcp"/>
    <origin xyz="0 0 0.05"/></joint>
  <joint name="cover" type="fixed"><parent link="l2"/><child link="cover"/>
    <origin xyz="0 0.2 0"/></joint>
  <joint name="hand_joint" type="fixed"><parent link="l2"/><child link="hand"/>
    <origin xyz="0.3 0 0" rpy="0 0 1.5707963267948966"/></joint>
  <joint name="finger_a" type="prismatic"><parent link="hand"/><child link="fa"/>
    <origin xyz="0 0.05 0"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="10" velocity="0.1"/></joint>
  <joint name="finger_b" type="prismatic"><parent link="hand"/><child link="fb"/>
    <origin xyz="0 -0.05 0"/><axis xyz="0 -1 0"/><limit lower="0" upper="0.04" effort="10" velocity="0.1"/>
    <mimic joint="finger_a"/></joint>
</robot>
"""


@pytest.fixture
def tree(tmp_path: Path) -> Path:
    p = tmp_path / "tree.urdf"
    p.write_text(TREE)
    return p


def load(path: Path, **kw: str) -> tuple[robocell.Robot, list[str]]:
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        robot = robocell.Robot.load(path, **kw)
    messages = [str(w.message) for w in caught if issubclass(w.category, ModelWarning)]
    assert messages == robot.notes
    return robot, messages


def inertia(link: dict) -> np.ndarray:
    ixx, iyy, izz, ixy, iyz, ixz = link["inertia"]
    return np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])


def about_origin_then_com(
    bodies: list[tuple[float, np.ndarray, np.ndarray]],
) -> tuple[float, np.ndarray, np.ndarray]:
    """(mass, COM, inertia about the COM) of rigidly joined bodies (m, position, inertia
    about own COM on the common axes): the inertia is summed about the frame origin
    (I_o = Σ I_k + m_k(|p_k|² 1 − p_k p_kᵀ)) and moved to the COM once — the other way
    round from the importer, which merges body by body about the running COM."""
    m = sum(b[0] for b in bodies)
    c = sum(b[0] * b[1] for b in bodies) / m
    i_o = sum(ik + mk * (pk @ pk * np.eye(3) - np.outer(pk, pk)) for mk, pk, ik in bodies)
    return m, c, i_o - m * (c @ c * np.eye(3) - np.outer(c, c))


def test_default_chain_stops_where_the_fingers_branch(tree: Path) -> None:
    robot, notes = load(tree)
    assert robot.joint_names == ["j1", "j2"]
    assert robot.to_dict()["description"].endswith("base → hand")
    d = robot.to_dict()
    np.testing.assert_allclose(d["tool"]["xyz"], [0.3, 0, 0], atol=1e-15)
    np.testing.assert_allclose(d["tool"]["rpy"], [0, 0, math.pi / 2], atol=1e-15)
    assert any("default chain ends at link `hand`" in n and "`fa`, `fb`" in n for n in notes)
    held = next(n for n in notes if "off the chain at link `hand`" in n)
    assert "finger_a, finger_b (mimics finger_a)" in held and "robot link 2" in held
    dropped = next(n for n in notes if "not part of the chain" in n)
    assert "camera_joint" in dropped and "finger" not in dropped


def test_lumped_mass_com_and_inertia_are_exact(tree: Path) -> None:
    """Link 2 carries l2, the cover, the hand and both fingers at q = 0 (and flange and tcp,
    massless); link 1 carries l1 and the sensor. Same numbers whichever end is the tip."""
    r = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])  # the hand's yaw 90°
    link2 = [
        (2.0, np.array([0.1, 0, 0]), np.diag([0.01, 0.02, 0.03])),
        (1.0, np.array([0, 0.2, 0]), np.zeros((3, 3))),
        (0.5, np.array([0.3, 0, 0]), r @ np.diag([0.001, 0.002, 0.003]) @ r.T),
        (0.1, np.array([0.3, 0, 0]) + r @ [0, 0.05, 0], np.zeros((3, 3))),
        (0.1, np.array([0.3, 0, 0]) + r @ [0, -0.05, 0], np.zeros((3, 3))),
    ]
    link1 = [
        (3.0, np.array([0, 0, 0.1]), np.diag([0.02, 0.02, 0.01])),
        (0.2, np.array([0, 0.1, 0]), np.zeros((3, 3))),
    ]
    for tip in (None, "tcp", "flange"):
        robot, _ = load(tree, **({"tip": tip} if tip else {}))
        rows = robot.to_dict()["joints"]
        for row, bodies in ((rows[0], link1), (rows[1], link2)):
            m, c, i = about_origin_then_com(bodies)
            assert row["link"]["mass"] == pytest.approx(m, abs=1e-15)
            np.testing.assert_allclose(row["link"]["com"], c, atol=1e-15)
            np.testing.assert_allclose(inertia(row["link"]), i, atol=1e-15)
    assert sum(b[0] for b in link2) == pytest.approx(3.7)


def test_tip_is_the_tool_frame(tree: Path) -> None:
    robot, notes = load(tree, tip="tcp")
    assert robot.to_dict()["description"].endswith("base → tcp")
    np.testing.assert_allclose(robot.to_dict()["tool"]["xyz"], [0.4, 0, 0.05])
    assert not any("default chain" in n for n in notes)
    q = [0.3, -0.4]
    # closed form: base z 0.5, rotate about z by q1, up 0.2, pitch about y by q2, out 0.4 along x, up 0.05
    c1, s1, c2, s2 = math.cos(q[0]), math.sin(q[0]), math.cos(q[1]), math.sin(q[1])
    reach = np.array([0.4 * c2 + 0.05 * s2, 0, -0.4 * s2 + 0.05 * c2])
    p = np.array([c1 * reach[0], s1 * reach[0], 0.7 + reach[2]])
    np.testing.assert_allclose(robot.fkine(q)[:3, 3], p, atol=1e-14)


def test_base_below_the_root_holds_the_joints_above_at_zero(tree: Path) -> None:
    full, _ = load(tree, tip="tcp")
    arm, notes = load(tree, tip="tcp", base="l1")
    assert arm.joint_names == ["j2"]
    assert any("not part of the chain `l1` → `tcp`" in n and "j1" in n for n in notes)
    for q2 in (-1.0, 0.2, 1.5):
        np.testing.assert_allclose(arm.fkine([q2]), full.fkine([0.0, q2]), atol=1e-14)
        np.testing.assert_allclose(arm.gravload([q2]), full.gravload([0.0, q2])[1:], atol=1e-12)


def test_mimic_joint_on_the_chain_is_refused_with_the_reason(tree: Path) -> None:
    with pytest.raises(ModelError) as info:
        robocell.Robot.load(tree, tip="fb")
    e = info.value
    assert "joint `finger_b` on the chain `base` → `fb` mimics joint `finger_a`" in str(e)
    assert "tip=`hand`" in str(e)
    assert e.line == TREE.splitlines().index('    <mimic joint="finger_a"/></joint>') + 1


def test_a_finger_as_tip_holds_the_other(tree: Path) -> None:
    robot, notes = load(tree, tip="fa")
    assert robot.joint_names == ["j1", "j2", "finger_a"] and robot.scheme == "RRP"
    assert any("off the chain at link `hand`" in n and "finger_b (mimics finger_a)" in n for n in notes)


@pytest.mark.parametrize(
    ("kw", "phrase"),
    [
        ({"tip": "nowhere"}, "tip=`nowhere` is not a link of the URDF; its links: `base`"),
        ({"base": "nowhere"}, "base=`nowhere` is not a link"),
        ({"base": "l2", "tip": "l1"}, "tip link `l1` is not below base link `l2`"),
        ({"tip": "pedestal"}, "the chain `base` → `pedestal` has no movable joint"),
    ],
)
def test_bad_chain_ends(tree: Path, kw: dict[str, str], phrase: str) -> None:
    with pytest.raises(ModelError, match=None) as info:
        robocell.Robot.load(tree, **kw)
    assert phrase in str(info.value) and info.value.file == str(tree)


def test_floating_root_is_refused_and_a_base_below_it_loads(tmp_path: Path) -> None:
    text = TREE.replace('<link name="base"/>', '<link name="world"/><link name="base"/>').replace(
        '<joint name="pedestal"',
        '<joint name="free" type="floating"><parent link="world"/><child link="base"/>'
        '<origin xyz="1 2 3"/></joint><joint name="pedestal"',
    )
    p = tmp_path / "floating.urdf"
    p.write_text(text)
    with pytest.raises(ModelError, match="is floating: floating and planar joints are not rows") as info:
        robocell.Robot.load(p)
    assert "pass base=`base`" in str(info.value)
    robot, notes = load(p, base="base", tip="tcp")
    assert robot.joint_names == ["j1", "j2"]
    np.testing.assert_allclose(robot.base[:3, 3], [1, 2, 3])  # held at its origin
    assert any("free (floating)" in n for n in notes)


def test_planar_joint_ends_the_default_chain_and_is_refused_on_it(tmp_path: Path) -> None:
    text = TREE.replace('name="finger_a" type="prismatic"', 'name="finger_a" type="planar"').replace(
        'name="finger_b" type="prismatic"', 'name="finger_b" type="planar"'
    )
    p = tmp_path / "planar.urdf"
    p.write_text(text)
    robot, _ = load(p)
    assert robot.joint_names == ["j1", "j2"]
    with pytest.raises(ModelError, match="`finger_a` on the chain `base` → `fa` is planar"):
        robocell.Robot.load(p, tip="fa")


def test_continuous_joint_has_no_limits(tmp_path: Path) -> None:
    p = tmp_path / "cont.urdf"
    p.write_text(TREE.replace('<joint name="j1" type="revolute">', '<joint name="j1" type="continuous">'))
    robot, _ = load(p, tip="tcp")
    np.testing.assert_array_equal(robot.qlim[0], [-np.inf, np.inf])


def test_tip_on_a_table_robot_file_is_an_input_error() -> None:
    with pytest.raises(InputError, match="tip=/base= choose the chain of a URDF"):
        robocell.Robot.load("puma560", tip="link6")


def test_notes_survive_conversion_and_cell_placement(tree: Path) -> None:
    robot, notes = load(tree, tip="tcp")
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a derived robot does not warn again
        assert robot._derived(robot.to_dict(), "placed").notes == notes


# ---- package:// and xacro ---------------------------------------------------------------
def test_package_uris_resolve_against_ancestors_and_ros_package_path(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    (tmp_path / "ws" / "src" / "my_arm" / "urdf").mkdir(parents=True)
    (tmp_path / "ws" / "src" / "my_arm" / "meshes").mkdir()
    (tmp_path / "ws" / "src" / "my_arm" / "meshes" / "l1.stl").write_bytes(b"solid\n")
    (tmp_path / "elsewhere" / "tools_pkg").mkdir(parents=True)
    urdf = tmp_path / "ws" / "src" / "my_arm" / "urdf" / "arm.urdf"
    urdf.write_text(TREE)
    monkeypatch.delenv("ROS_PACKAGE_PATH", raising=False)
    assert find_package("my_arm", urdf) == (tmp_path / "ws" / "src" / "my_arm").resolve()
    assert resolve_uri("package://my_arm/meshes/l1.stl", urdf).is_file()
    assert resolve_uri("package://my_arm/meshes/none.stl", urdf) is None
    assert find_package("tools_pkg", urdf) is None
    monkeypatch.setenv("ROS_PACKAGE_PATH", str(tmp_path / "elsewhere"))
    assert find_package("tools_pkg", urdf) == tmp_path / "elsewhere" / "tools_pkg"
    # a URDF whose meshes are missing still loads: kinematics never needs them
    urdf.write_text(
        TREE.replace(
            '<link name="l2">',
            '<link name="l2"><visual><geometry><mesh filename="package://gone/m.stl"/></geometry></visual>',
        )
    )
    assert load(urdf, tip="tcp")[0].n == 2


XACRO = """<?xml version="1.0"?>
<robot name="xarm" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="len" value="0.3"/>
  <xacro:include filename="$(find parts)/link.xacro"/>
  <link name="base"/>
  <xacro:arm_link name="l1" mass="2"/>
  <xacro:arm_link name="l2" mass="1"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="${len} 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
</robot>
"""
PART = """<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="arm_link" params="name mass">
    <link name="${name}"><inertial><mass value="${mass}"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  </xacro:macro>
</robot>
"""


def test_xacro_expands_with_find_from_the_ancestors(tmp_path: Path) -> None:
    pytest.importorskip("xacro")
    (tmp_path / "parts").mkdir()
    (tmp_path / "parts" / "link.xacro").write_text(PART)
    (tmp_path / "desc").mkdir()
    p = tmp_path / "desc" / "arm.urdf.xacro"
    p.write_text(XACRO)
    robot, _ = load(p)
    assert robot.joint_names == ["j1", "j2"]
    assert [r["link"]["mass"] for r in robot.to_dict()["joints"]] == [2.0, 1.0]
    np.testing.assert_allclose(robot.fkine([0.0, 0.0])[:3, 3], [0.3, 0, 0])


def test_xacro_errors_name_the_file(tmp_path: Path) -> None:
    pytest.importorskip("xacro")
    p = tmp_path / "arm.xacro"
    p.write_text(XACRO)  # no `parts` package anywhere above
    with pytest.raises(ModelError, match=r"\$\(find parts\): no folder `parts`") as info:
        robocell.Robot.load(p)
    assert info.value.file == str(p)


def test_xacro_macro_in_a_urdf_file_says_to_name_it_xacro(tmp_path: Path) -> None:
    p = tmp_path / "arm.urdf"
    p.write_text(XACRO)
    with pytest.raises(ModelError, match="name the file .xacro to have it expanded"):
        robocell.Robot.load(p)


# ---- a robot file naming a URDF; the CLI ------------------------------------------------
def test_robot_file_names_a_urdf_and_its_chain(tree: Path) -> None:
    ref = tree.parent / "arm.yaml"
    ref.write_text("urdf: tree.urdf\ntip: tcp\n")
    robot, _ = load(ref)
    assert robot.to_dict()["description"].endswith("base → tcp")
    arm, _ = load(ref, base="l1")  # arguments add to (and replace) the file's choice
    assert arm.joint_names == ["j2"]


def test_cli_tip_and_one_line_warnings(tree: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["fk", str(tree), "--tip", "tcp", "--q", "0,0"]) == 0
    out = capsys.readouterr()
    assert "position: x = 400.000 mm, y = 0.000 mm, z = 750.000 mm" in out.out
    warned = [line for line in out.err.splitlines() if line]
    assert warned and all(line.startswith("robocell: warning: ") for line in warned)
    assert main(["describe", "puma560", "--tip", "x"]) == 2
    assert "tip=/base= choose the chain of a URDF" in capsys.readouterr().err


def test_a_cell_takes_the_urdf_chain_its_robot_names(tmp_path: Path) -> None:
    from robocell.cell.description import load_cell
    from robocell.cell.planner import cell_robot

    (tmp_path / "gripper_arm.urdf").write_text(TREE)
    text = (Path(__file__).parents[1] / "examples/cells/two_machine_cell.yaml").read_text()
    assert "  model: ur5\n" in text
    cell = tmp_path / "cell.yaml"
    cell.write_text(
        text.replace(
            "  model: ur5\n", "  model: gripper_arm.urdf\n  tip_link: tcp\n  inertia_check: strict\n"
        )
    )
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ModelWarning)
        robot = cell_robot(load_cell(cell))
    assert robot.joint_names == ["j1", "j2"]
    np.testing.assert_allclose(robot.tool[:3, 3], [0.4, 0, 0.05 + 0.12])  # the tcp, then the cell tool
    assert any("finger_a" in n for n in robot.notes)
    cell.write_text(text.replace("  model: ur5\n", "  model: gripper_arm.urdf\n  tip_link: nowhere\n"))
    with pytest.raises(ModelError, match="tip=`nowhere` is not a link of the URDF"):
        cell_robot(load_cell(cell))
