"""ROS ``trajectory_msgs/msg/JointTrajectory`` messages, one file per planned move, in the
YAML that ``ros2 topic echo`` prints, ending with its ``---`` (header with
``stamp: {sec, nanosec}`` and an empty ``frame_id``, ``joint_names``, ``points`` with
``positions``, ``velocities``, ``accelerations``, an empty ``effort`` and
``time_from_start: {sec, nanosec}``). Such a file
is what ``ros2 topic pub --once /joint_trajectory_controller/joint_trajectory
trajectory_msgs/msg/JointTrajectory "$(cat FILE)"`` sends, or a FollowJointTrajectory goal's
``trajectory``.

Points: the move's law sampled at the rate from 0, plus its exact end (time from the
move's start; rad, rad/s, rad/s² — m for prismatic joints). A message is one move: the
waits and gripper actions between moves are the cell controller's (the robot programs'),
not a trajectory's.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from robocell.errors import InputError
from robocell.export.law import MoveLaw
from robocell.export.result import station


def _block(key: str, v: Any) -> list[str]:
    """A list field of a point, one item a line, as the echo prints it."""
    return [f"  {key}:"] + [f"  - {float(x)!r}" for x in v]


def _time(t: float) -> tuple[int, int]:
    ns = int(round(t * 1e9))
    return ns // 1_000_000_000, ns % 1_000_000_000


def joint_trajectory(move: dict[str, Any], joint_names: list[str], rate: float) -> str:
    """One move as a JointTrajectory message (ROS 2 echo YAML)."""
    if rate <= 0:
        raise InputError(f"rate {rate} Hz: give a rate above 0")
    law = MoveLaw.from_move(move, f"move {move.get('index')}")
    t = np.arange(int(np.floor(law.duration * rate + 1e-9)) + 1) / rate
    t = np.unique(np.append(t[t < law.duration - 1e-9], law.duration))
    q, qd, qdd = law.sample(t)
    lines = ["header:", "  stamp:", "    sec: 0", "    nanosec: 0", "  frame_id: ''", "joint_names:"]
    lines += [f"- {n}" for n in joint_names]
    lines.append("points:")
    for i, ti in enumerate(t):
        sec, nsec = _time(float(ti))
        lines += ["- positions:"] + _block("positions", q[i])[1:]
        lines += _block("velocities", qd[i]) + _block("accelerations", qdd[i])
        lines += [
            "  effort: []",
            "  time_from_start:",
            f"    sec: {sec}",
            f"    nanosec: {nsec}",
        ]
    return "\n".join(lines) + "\n---\n"


def trajectories(d: dict[str, Any], rid: str, rate: float) -> dict[str, str]:
    """File name → message of every move of robot ``rid``, in cycle order."""
    names = station(d, rid)["joint_names"]
    out = {}
    for m in d["moves"]:
        if m.get("robot", "R1") != rid:
            continue
        out[f"{rid}_move{m['index']:02d}_{m['source']}_{m['target']}.yaml"] = joint_trajectory(m, names, rate)
    return out


__all__ = ["joint_trajectory", "trajectories"]
