"""The robot's kinematic chain as plain data for the 3D viewer, and its horizontal reach.

robocell's one chain model (README, "One chain model for every convention"): joint i is
``pre_i · Motion(q_i) · post_i`` with Motion = Rz(q) (revolute) or Tz(q) (prismatic), so

    world_from_frame_0 = base,   world_from_frame_i = world_from_frame_{i-1} · pre_i · Motion(q_i) · post_i,

and the tool centre is ``world_from_frame_n · tool``. The viewer's JavaScript evaluates
exactly this product in float64 (``viewer.js``, ``fk``), so the page needs only the
constant ``pre_i``, ``post_i``, ``base`` and ``tool``. They are read back from the
native model's own frames at q = 0, where Motion(0) = I:

    pre_i  = (world_from_frame_{i-1})⁻¹ · world_from_axis_i,
    post_i = (world_from_axis_i)⁻¹ · world_from_frame_i,

with ``world_from_axis_i`` = :meth:`Robot.joint_frames` (the axis frame after the motion).
:func:`chain_fk` is the same product in Python; the tests check it against
:meth:`Robot.fkine_all` at random q.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from robocell.robot import Robot

Array = np.ndarray


def _inv(T: Array) -> Array:
    """Inverse of a rigid transform (4, 4)."""
    R, p = T[:3, :3], T[:3, 3]
    out = np.eye(4)
    out[:3, :3] = R.T
    out[:3, 3] = -R.T @ p
    return out


def chain_dict(robot: Robot) -> dict[str, Any]:
    """The chain as JSON-able data: ``{"name", "n", "prismatic": [bool], "base": 4x4,
    "tool": 4x4, "pre": [4x4] * n, "post": [4x4] * n, "qlim": [[lo, hi]] * n}`` (SI,
    poses as nested lists, rows first; ``base`` is world_from_frame_0 including the cell's
    placement, ``tool`` is frame_n_from_tool)."""
    q0 = np.zeros(robot.n)
    frames = robot.fkine_all(q0)  # (n+1, 4, 4): world_from_frame_i
    axes = robot.joint_frames(q0)  # (n, 4, 4): world_from_axis_i after Motion(0) = I
    pre = [_inv(frames[i]) @ axes[i] for i in range(robot.n)]
    post = [_inv(axes[i]) @ frames[i + 1] for i in range(robot.n)]
    qlim = np.asarray(robot.qlim, dtype=float)
    return {
        "name": robot.name,
        "n": robot.n,
        "prismatic": list(robot.prismatic),
        "joint_names": list(robot.joint_names),
        "base": frames[0].tolist(),
        "tool": np.asarray(robot.tool).tolist(),
        "pre": [p.tolist() for p in pre],
        "post": [p.tolist() for p in post],
        "qlim": [[float(a) if np.isfinite(a) else None for a in row] for row in qlim],
    }


def _motion(prismatic: bool, q: float) -> Array:
    M = np.eye(4)
    if prismatic:
        M[2, 3] = q
    else:
        c, s = np.cos(q), np.sin(q)
        M[:2, :2] = [[c, -s], [s, c]]
    return M


def chain_fk(chain: dict[str, Any], q: Any) -> Array:
    """world_from_frame_i, i = 0 … n, then world_from_tool: shape (n+2, 4, 4) — the
    product the page evaluates (module docstring)."""
    q = np.asarray(q, dtype=float)
    T = np.asarray(chain["base"], dtype=float)
    out = [T]
    for i in range(int(chain["n"])):
        T = (
            T
            @ np.asarray(chain["pre"][i])
            @ _motion(chain["prismatic"][i], q[i])
            @ np.asarray(chain["post"][i])
        )
        out.append(T)
    out.append(T @ np.asarray(chain["tool"], dtype=float))
    return np.array(out)


def horizontal_reach(robot: Robot, samples: int = 20_000, refine: int = 400) -> float:
    """The largest horizontal distance (m) of the tool centre from the base's vertical
    axis over the joint ranges — the radius of the circle the arm sweeps in a plan view.

    Sampled: ``samples`` random configurations inside the joint limits (±π where a
    joint has none; fixed seed), then ``refine`` rounds of random steps around the best
    one, each kept when it reaches farther (a lower bound of the true reach, within a
    millimetre of it for these counts on the zoo's arms). The base axis is the base
    frame's z axis through its origin."""
    rng = np.random.default_rng(0)
    lim = np.where(np.isfinite(robot.qlim), robot.qlim, np.array([-np.pi, np.pi]))
    lo, hi = lim[:, 0], lim[:, 1]
    base = np.asarray(robot.base, dtype=float)
    axis, origin = base[:3, 2], base[:3, 3]

    def radius(Q: Array) -> Array:
        p = robot.fkine(Q)[:, :3, 3] - origin
        along = p @ axis
        return np.linalg.norm(p - along[:, None] * axis, axis=1)

    Q = rng.uniform(lo, hi, size=(samples, robot.n))
    r = radius(Q)
    best_q, best = Q[int(np.argmax(r))], float(r.max())
    step = 0.2 * (hi - lo) / 2
    for _ in range(refine):
        cand = np.clip(best_q + rng.normal(size=(16, robot.n)) * step, lo, hi)
        rc = radius(cand)
        k = int(np.argmax(rc))
        if rc[k] > best:
            best_q, best = cand[k], float(rc[k])
        else:
            step *= 0.97
    return best


def view_robot(robot: Robot, urdf: Any = None) -> dict[str, Any]:
    """The keys a cell result's ``layout.robot`` gets for the viewer and the plan view:
    ``chain`` (:func:`chain_dict`) and ``horizontal_reach`` (m, :func:`horizontal_reach`);
    with ``urdf`` (the path of the URDF the robot came from) also ``visuals``, its visual
    meshes per frame 0 … n (:func:`robocell.view.urdf_meshes.urdf_visuals`)."""
    out: dict[str, Any] = {"horizontal_reach": horizontal_reach(robot), "chain": chain_dict(robot)}
    if urdf is not None:
        from robocell.view.urdf_meshes import urdf_visuals

        out["visuals"] = urdf_visuals(urdf, robot.n, robot.joint_names).frames
    return out


__all__ = ["chain_dict", "chain_fk", "horizontal_reach", "view_robot"]
