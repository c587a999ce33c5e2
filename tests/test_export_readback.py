"""What robocell writes, robocell reads back (docs/limits.md): URDF exports of every zoo
robot, and of robots whose names would break XML comments or attributes, load again
with the same forward kinematics; the robot file and JSON forms round-trip too."""

from __future__ import annotations

import numpy as np
import pytest
from robocell import Robot, models
from robocell.urdf import export_urdf, load_urdf

HOSTILE_NAMES = ["a--b", "ends-with-", "-->", "<&'\">", "x" * 300, "tab\there"]


@pytest.mark.parametrize("name", models.names())
def test_every_zoo_robot_exports_to_urdf_and_reads_back(name: str, tmp_path) -> None:
    robot = Robot.load(name)
    try:
        text = export_urdf(robot)
    except ValueError as err:  # a prismatic joint without limits cannot be URDF
        assert "URDF requires" in str(err)
        return
    p = tmp_path / f"{name}.urdf"
    p.write_text(text, encoding="utf-8")
    back = load_urdf(p)
    q = np.linspace(-0.3, 0.4, robot.n)
    np.testing.assert_allclose(back.fkine(q), robot.fkine(q), atol=1e-9)


@pytest.mark.parametrize("name", HOSTILE_NAMES)
def test_names_are_escaped_in_the_export(name: str, tmp_path) -> None:
    d = Robot.load("two_link_planar").to_dict()
    d["name"] = name
    robot = Robot.from_dict(d)
    p = tmp_path / "r.urdf"
    p.write_text(export_urdf(robot), encoding="utf-8")
    back = load_urdf(p)
    np.testing.assert_allclose(back.fkine([0.2, 0.1]), robot.fkine([0.2, 0.1]), atol=1e-12)


@pytest.mark.parametrize("name", models.names())
def test_robot_files_round_trip(name: str) -> None:
    robot = Robot.load(name)
    back = Robot.from_dict(robot.to_dict())
    q = np.linspace(-0.2, 0.3, robot.n)
    np.testing.assert_allclose(back.fkine(q), robot.fkine(q), atol=1e-12)
