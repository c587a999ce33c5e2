"""Vendor URDFs as shipped: the arms of `example-robot-data` and `pybullet_data` load with at
most a `tip=`, and agree with Pinocchio's model of the whole file.

Pinocchio builds the whole tree (side masses included); the joints robocell holds at q = 0
are held at q = 0 there too, so the chain's rows and columns of its FK, Jacobian, mass
matrix, gravity and RNEA must match robocell's model of the chain (lumped side masses).
Skipped cleanly when the collections or `pin` are not installed.
"""

from __future__ import annotations

import importlib.metadata
import math
import warnings
from pathlib import Path

import numpy as np
import pytest
import robocell
from robocell.errors import ModelError, ModelWarning


def _erd() -> Path | None:
    try:
        dist = importlib.metadata.distribution("example-robot-data")
    except importlib.metadata.PackageNotFoundError:
        return None
    root = Path(str(dist.locate_file("cmeel.prefix/share/example-robot-data/robots")))
    return root if root.is_dir() else None


def _pybullet() -> Path | None:
    try:
        import pybullet_data
    except ImportError:
        return None
    return Path(pybullet_data.getDataPath())


COLLECTIONS = {"erd": _erd, "pybullet": _pybullet}

# Every arm file tried: (collection, file, tip, number of joints, first and last joint).
# tip None: the default chain (the longest actuated chain from the root; it stops where
# two fingers or two arms branch).
ARMS = [
    ("erd", "ur_description/urdf/ur3_robot.urdf", None, 6, "shoulder_pan_joint", "wrist_3_joint"),
    ("erd", "ur_description/urdf/ur5_robot.urdf", "tool0", 6, "shoulder_pan_joint", "wrist_3_joint"),
    ("erd", "ur_description/urdf/ur10_robot.urdf", None, 6, "shoulder_pan_joint", "wrist_3_joint"),
    (
        "erd",
        "ur_description/urdf/ur5_joint_limited_robot.urdf",
        None,
        6,
        "shoulder_pan_joint",
        "wrist_3_joint",
    ),
    ("erd", "ur_description/urdf/ur3_gripper.urdf", None, 6, "shoulder_pan_joint", "wrist_3_joint"),
    ("erd", "ur_description/urdf/ur5_gripper.urdf", None, 6, "shoulder_pan_joint", "wrist_3_joint"),
    ("erd", "panda_description/urdf/panda.urdf", None, 7, "panda_joint1", "panda_joint7"),
    ("erd", "kinova_description/robots/kinova.urdf", None, 6, "j2s6s200_joint_1", "j2s6s200_joint_6"),
    ("erd", "xarm_description/urdf/xarm7.urdf", None, 7, "joint1", "joint7"),
    ("erd", "z1_description/urdf/z1.urdf", None, 7, "joint1", "jointGripper"),
    ("erd", "so_arm_description/urdf/so100.urdf", None, 6, "shoulder_pan", "gripper"),
    ("erd", "baxter_description/urdf/baxter.urdf", "left_gripper", 7, "left_s0", "left_w2"),
    # the file starts at arm_left_1_link; by default the chain runs on into the gripper's drive
    ("erd", "talos_data/robots/talos_left_arm.urdf", None, 7, "arm_left_2_joint", "gripper_left_joint"),
    (
        "erd",
        "talos_data/robots/talos_left_arm.urdf",
        "arm_left_7_link",
        6,
        "arm_left_2_joint",
        "arm_left_7_joint",
    ),
    (
        "erd",
        "talos_data/robots/talos_reduced.urdf",
        "arm_left_7_link",
        9,
        "torso_1_joint",
        "arm_left_7_joint",
    ),
    (
        "erd",
        "talos_data/robots/talos_full_v2.urdf",
        "arm_right_7_link",
        9,
        "torso_1_joint",
        "arm_right_7_joint",
    ),
    ("erd", "tiago_description/robots/tiago.urdf", None, 8, "torso_lift_joint", "arm_7_joint"),
    ("erd", "tiago_description/robots/tiago_no_hand.urdf", None, 8, "torso_lift_joint", "arm_7_joint"),
    (
        "erd",
        "tiago_description/robots/tiago_dual.urdf",
        "arm_left_7_link",
        8,
        "torso_lift_joint",
        "arm_left_7_joint",
    ),
    (
        "erd",
        "pr2_description/urdf/pr2.urdf",
        "l_gripper_palm_link",
        8,
        "torso_lift_joint",
        "l_wrist_roll_joint",
    ),
    (
        "erd",
        "anymal_b_simple_description/robots/anymal-kinova.urdf",
        None,
        6,
        "j2s6s200_joint_1",
        "j2s6s200_joint_6",
    ),
    ("erd", "b1_description/urdf/b1-z1.urdf", None, 7, "joint1", "jointGripper"),
    ("erd", "double_pendulum_description/urdf/double_pendulum_continuous.urdf", None, 2, "joint1", "joint2"),
    ("pybullet", "xarm/xarm6_robot.urdf", None, 6, "joint1", "joint6"),
    ("pybullet", "xarm/xarm6_with_gripper.urdf", None, 6, "joint1", "joint6"),
    ("pybullet", "franka_panda/panda.urdf", None, 7, "panda_joint1", "panda_joint7"),
    ("pybullet", "kuka_iiwa/model.urdf", None, 7, "lbr_iiwa_joint_1", "lbr_iiwa_joint_7"),
]

# Files that are not one arm and are refused without a tip (legged robots: the chain from
# the trunk branches at once into equal legs), with the phrase of the error.
REFUSED = [
    ("erd", "solo_description/robots/solo12.urdf", "say which chain with tip="),
    ("erd", "anymal_c_simple_description/urdf/anymal.urdf", "say which chain with tip="),
    ("erd", "go2_description/urdf/go2.urdf", "say which chain with tip="),
    # shipped empty (a xacro stub without links)
    ("erd", "ur_description/urdf/ur3.urdf", "no <link> elements"),
]


def _file(collection: str, name: str) -> Path:
    root = COLLECTIONS[collection]()
    if root is None:
        pytest.skip(f"the {collection} URDF collection is not installed")
    path = root / name
    if not path.is_file():
        pytest.skip(f"{name} is not in this version of the {collection} collection")
    return path


def _load(path: Path, tip: str | None) -> robocell.Robot:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ModelWarning)
        return robocell.Robot.load(path, tip=tip)


def _ids(row: tuple) -> str:  # type: ignore[type-arg]
    return f"{row[0]}:{row[1]}" + (f"@{row[2]}" if row[2] else "")


@pytest.mark.parametrize("row", ARMS, ids=_ids)
def test_arm_loads_with_at_most_a_tip(row: tuple) -> None:  # type: ignore[type-arg]
    collection, name, tip, n, first, last = row
    robot = _load(_file(collection, name), tip)
    assert robot.n == n
    assert robot.joint_names[0] == first and robot.joint_names[-1] == last
    assert robot.convention == "general"
    # the whole robot's mass below the first joint moves: some link carries mass
    d = robot.to_dict()
    assert sum(r["link"]["mass"] for r in d["joints"]) > 0


@pytest.mark.parametrize("row", REFUSED, ids=lambda r: f"{r[0]}:{r[1]}")
def test_non_arms_are_refused_with_the_reason(row: tuple) -> None:  # type: ignore[type-arg]
    collection, name, phrase = row
    path = _file(collection, name)
    with pytest.raises(ModelError, match=None) as info:
        _load(path, None)
    assert phrase in str(info.value) and str(path) in str(info.value)


def _pin_q(pin, model, robot: robocell.Robot, q: np.ndarray) -> tuple[np.ndarray, list[int]]:  # type: ignore[no-untyped-def]
    """Pinocchio's configuration with the chain at q and every other joint at 0, and the
    velocity index of each chain joint."""
    qp = pin.neutral(model)
    cols = []
    for name, v in zip(robot.joint_names, q, strict=True):
        joint = model.joints[model.getJointId(name)]
        if joint.nq == 2:  # continuous: (cos, sin)
            qp[joint.idx_q : joint.idx_q + 2] = [math.cos(v), math.sin(v)]
        else:
            qp[joint.idx_q] = v
        cols.append(joint.idx_v)
    return qp, cols


def _close(a: np.ndarray, b: np.ndarray, what: str) -> None:
    scale = max(1.0, float(np.abs(b).max()))
    np.testing.assert_allclose(a, b, rtol=0, atol=1e-9 * scale, err_msg=what)


@pytest.mark.parametrize("row", ARMS, ids=_ids)
def test_arm_agrees_with_pinocchio(row: tuple) -> None:  # type: ignore[type-arg]
    collection, name, tip, *_ = row
    path = _file(collection, name)
    pin = pytest.importorskip("pinocchio")
    robot = _load(path, tip)
    model = pin.buildModelFromUrdf(str(path))
    data = model.createData()
    frame = model.getFrameId(robot.to_dict()["description"].rsplit("→ ", 1)[1])
    rng = np.random.default_rng(7)
    lo, hi = robot.qlim.T
    lo, hi = np.where(np.isfinite(lo), lo, -math.pi), np.where(np.isfinite(hi), hi, math.pi)
    for _ in range(3):
        q, qd, qdd = rng.uniform(lo, hi), rng.normal(size=robot.n), rng.normal(size=robot.n)
        qp, cols = _pin_q(pin, model, robot, q)
        v, a = np.zeros(model.nv), np.zeros(model.nv)
        v[cols], a[cols] = qd, qdd
        pin.framesForwardKinematics(model, data, qp)
        _close(robot.fkine(q), data.oMf[frame].homogeneous, "FK of the tip")
        pin.computeJointJacobians(model, data, qp)
        jac = pin.getFrameJacobian(model, data, frame, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
        _close(robot.jacob0(q), jac[:, cols], "Jacobian")
        m = pin.crba(model, data, qp)
        m = np.triu(m) + np.triu(m, 1).T
        _close(robot.inertia(q, motor_inertia=False), m[np.ix_(cols, cols)], "mass matrix")
        _close(robot.gravload(q), pin.computeGeneralizedGravity(model, data, qp)[cols], "gravity")
        tau = pin.rnea(model, data, qp, v, a)[cols]
        _close(robot.rne(q, qd, qdd, friction=False, motor_inertia=False), tau, "RNEA")


def test_pybullet_xarm6_published_inertias_load_with_a_warning() -> None:
    """pybullet's xArm6 links 2 and 3 break I1 + I2 ≥ I3 (Pinocchio loads them as they are):
    a warning names each link's <inertial> with its line and numbers; strict refuses."""
    path = _file("pybullet", "xarm/xarm6_robot.urdf")
    with pytest.warns(ModelWarning) as caught:
        robot = robocell.Robot.load(path)
    messages = [str(w.message) for w in caught]
    assert len(messages) == 2 and messages == robot.notes
    for message, link in zip(messages, ("link2", "link3"), strict=True):
        assert f"at `robot[@name='xarm6']/link[@name='{link}']/inertial`: link `{link}`" in message
        assert "violates the triangle inequality of principal moments: principal moments" in message
    assert "I1 + I2 = 0.0267015 < I3 = 0.0268997" in messages[0]
    with pytest.raises(ModelError, match='inertia_check="strict" refuses it') as info:
        robocell.Robot.load(path, inertia_check="strict")
    assert info.value.line == int(messages[0].split(":")[1]) and "link2" in str(info.value)
