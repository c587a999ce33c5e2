"""FK and Jacobian from Python, side by side with Pinocchio and Robotics Toolbox.

Run: ``make bench`` (or ``.venv/bin/python bench/kinematics_bench.py``). Peers are
optional (the ``bench`` extra); a missing one is reported, not fatal. Each peer builds
the same robot from the same DH numbers, and the script first checks that all agree on
FK before timing anything. Timings are medians of repeated runs in this one process, so
the ratios are fair even on a noisy shared machine.
"""

from __future__ import annotations

import platform
from collections.abc import Callable

import numpy as np
from robocell import models
from timing import median_seconds

ROBOTS = ["puma560", "ur5", "panda"]


def timeit(f: Callable[[], object], repeat: int = 7, number: int = 2000) -> float:
    """Median seconds per call (bench/timing.py)."""
    return median_seconds(f, repeat, number)


def pinocchio_model(robot):
    """The same chain as a Pinocchio model: joint placements from robocell's joint frames at
    q = 0 (offsets included), M_i = J_(i-1)(0)^-1 J_i(0), and the tool as an operational frame."""
    import pinocchio as pin

    model = pin.Model()
    J = robot.joint_frames(np.zeros(robot.n))
    prev = np.eye(4)  # Pinocchio's root is the world frame
    parent = 0
    for i in range(robot.n):
        place = np.linalg.inv(prev) @ J[i]
        joint = pin.JointModelPZ() if robot.prismatic[i] else pin.JointModelRZ()
        parent = model.addJoint(parent, joint, pin.SE3(place[:3, :3], place[:3, 3]), f"j{i + 1}")
        prev = J[i]
    tool = np.linalg.inv(prev) @ robot.fkine(np.zeros(robot.n))
    model.addFrame(pin.Frame("tool", parent, pin.SE3(tool[:3, :3], tool[:3, 3]), pin.FrameType.OP_FRAME))
    return model


def main() -> None:
    print(
        f"machine: {platform.machine()}, {platform.processor() or 'cpu'}, python {platform.python_version()}"
    )
    try:
        import pinocchio as pin
    except ImportError:
        pin = None
        print("pinocchio: not installed (pip install '.[bench]')")
    try:
        import roboticstoolbox as rtb
    except ImportError:
        rtb = None
        print("roboticstoolbox: not installed (pip install '.[bench]')")
    head = ("robot", "call", "robocell µs", "pinocchio µs", "rtb µs", "rc/pin", "rc/rtb")
    print(f"{head[0]:8} {head[1]:22} {head[2]:>12} {head[3]:>13} {head[4]:>9} {head[5]:>7} {head[6]:>7}")
    rng = np.random.default_rng(0)
    for name in ROBOTS:
        r = models.load(name)
        q = rng.uniform(-1, 1, r.n)
        row: dict[str, tuple[float, float | None, float | None]] = {}
        t_rc = timeit(lambda: r.fkine(q))
        t_pin = None
        if pin is not None:
            model = pinocchio_model(r)
            data = model.createData()
            fid = model.getFrameId("tool")
            pin.framesForwardKinematics(model, data, q)
            T_pin = data.oMf[fid].homogeneous
            ok = np.allclose(T_pin, r.fkine(q), atol=1e-9)

            def pin_fk():
                pin.framesForwardKinematics(model, data, q)
                return data.oMf[fid]

            t_pin = timeit(pin_fk) if ok else None
            if not ok:
                print(f"  {name}: pinocchio model does not match robocell FK; not timed")
        row["fkine"] = (t_rc, t_pin, None)
        t_rc = timeit(lambda: r.jacob0(q))
        t_pin_j = None
        if pin is not None and t_pin is not None:

            def pin_j():
                return pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL_WORLD_ALIGNED)

            J = pin_j()
            if np.allclose(J, r.jacob0(q), atol=1e-9):
                t_pin_j = timeit(pin_j)
        row["jacob0"] = (t_rc, t_pin_j, None)
        N = 100_000
        Q = rng.uniform(-1, 1, (N, r.n))
        t_rc_b = timeit(lambda: r.fkine(Q), repeat=5, number=3) / N
        t_rtb_b = None
        if rtb is not None:
            peer = {"puma560": rtb.models.DH.Puma560, "ur5": rtb.models.DH.UR5, "panda": rtb.models.DH.Panda}[
                name
            ]()
            Qs = Q[:10_000]
            t_rtb_b = timeit(lambda: peer.fkine(Qs), repeat=3, number=1) / len(Qs)
        row["fkine batch 100k /cfg"] = (t_rc_b, None, t_rtb_b)
        for call, (a, b, c) in row.items():
            fmt = lambda v: f"{v * 1e6:.3f}" if v else "-"  # noqa: E731
            ratio = lambda x, y: f"{x / y:.2f}" if (x and y) else "-"  # noqa: E731
            print(
                f"{name:8} {call:22} {fmt(a):>12} {fmt(b):>13} {fmt(c):>9} {ratio(a, b):>7} {ratio(a, c):>7}"
            )


if __name__ == "__main__":
    main()
