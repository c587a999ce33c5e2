"""The Python API's one contract (docs/limits.md): every public entry point, given bad
input, raises a RobocellError that is also a ValueError or a TypeError — never an
OverflowError, IndexError, AttributeError, a bare TypeError, or a Rust panic.

The entry points are enumerated, not listed: every function in each package's
``__all__`` and every public method of its classes (instances are built from bundled
examples). hypothesis draws the bad arguments — negative and fractional counts,
complex arrays, wrong types, NaN, empty and ragged lists — with a fixed seed."""

from __future__ import annotations

import importlib
import inspect
import math
from collections.abc import Callable, Iterator
from typing import Any

import numpy as np
import pytest
import robocell
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from robocell.errors import RobocellError

from tests.conftest import ROOT

PACKAGES = (
    "robocell",
    "robocell.motion",
    "robocell.petri",
    "robocell.parallel",
    "robocell.dynamics",
    "robocell.ik",
    "robocell.spatial",
    "robocell.urdf",
    "robocell.export",
)
#: Entry points that take no input worth fuzzing or that write files/plots.
SKIP = {
    "plot",
    "show",
    "save",
    "write_csv",
    "animate",
    "to_svg",
    "write_report",
    "render_html",
    "write_program",
    "write_joint_targets",
    "export_cell",
}


def _instances() -> dict[type, Any]:
    from robocell.motion import read_plan
    from robocell.parallel import NPod
    from robocell.petri import Net

    robot = robocell.Robot.load("puma560")
    net = Net.classic("mutex", 2)
    plan = read_plan(ROOT / "examples/plans/pick_434.yaml")
    pod = NPod.load(ROOT / "examples/platforms/hexapod.yaml")
    pose = robocell.Pose.RPY([0.1, 0.2, 0.3], t=[0.4, 0.0, 0.5])
    objs = [robot, net, net.reachability(), plan, plan.spline, pod, pose]
    return {type(o): o for o in objs}


def entry_points() -> Iterator[tuple[str, Callable[..., Any]]]:
    instances = _instances()
    seen: set[int] = set()
    for pkg in PACKAGES:
        mod = importlib.import_module(pkg)
        for name in getattr(mod, "__all__", []):
            obj = getattr(mod, name, None)
            if inspect.isfunction(obj) and id(obj) not in seen and name not in SKIP:
                seen.add(id(obj))
                yield f"{pkg}.{name}", obj
            elif inspect.isclass(obj) and not issubclass(obj, BaseException):
                inst = next((o for o in instances.values() if isinstance(o, obj)), None)
                for mname, attr in vars(obj).items():
                    if mname.startswith("_") or mname in SKIP or isinstance(attr, property):
                        continue
                    if isinstance(attr, (staticmethod, classmethod)):
                        yield f"{pkg}.{name}.{mname}", getattr(obj, mname)
                    elif inspect.isfunction(attr) and inst is not None:
                        yield f"{pkg}.{name}.{mname}", getattr(inst, mname)


ENTRY_POINTS = sorted(entry_points(), key=lambda e: e[0])

bad_values = st.one_of(
    st.integers(-(2**70), -1),
    st.just(2.5),
    st.just(math.nan),
    st.just(math.inf),
    st.just(1 + 2j),
    st.just(np.ones(6, dtype=complex)),
    st.just(np.ones((4, 4), dtype=complex)),
    st.just(np.eye(4) * 2.0),
    st.just("x" * 50),
    st.just(None),
    st.just([]),
    st.just([[1.0, 2.0], [3.0]]),
    st.just({"a": object()}),
    st.just(object()),
)


def _required(fn: Callable[..., Any]) -> list[inspect.Parameter]:
    try:
        sig = inspect.signature(fn)
    except (TypeError, ValueError):
        return []
    return [
        p
        for p in sig.parameters.values()
        if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD, p.KEYWORD_ONLY)
        and p.name not in ("self", "cls")
    ]


def _call(fn: Callable[..., Any], params: list[inspect.Parameter], value: Any, index: int) -> None:
    """``fn`` with ``value`` for parameter ``index``; the others keep their defaults or get 0."""
    args: dict[str, Any] = {}
    for k, p in enumerate(params):
        if k == index:
            args[p.name] = value
        elif p.default is inspect.Parameter.empty:
            args[p.name] = value
    try:
        fn(**args)
    except RobocellError as err:
        assert isinstance(err, (ValueError, TypeError)), f"{type(err).__name__}: {err}"
        assert len(str(err)) < 2000
    except (ValueError, TypeError) as err:  # pragma: no cover - a failure
        raise AssertionError(f"not a robocell error: {type(err).__name__}: {err}") from err


@pytest.mark.parametrize(("name", "fn"), ENTRY_POINTS, ids=[e[0] for e in ENTRY_POINTS])
@settings(max_examples=12, derandomize=True, deadline=None, suppress_health_check=list(HealthCheck))
@given(value=bad_values, which=st.integers(0, 7))
def test_bad_input_raises_a_robocell_value_or_type_error(
    name: str, fn: Callable[..., Any], value: Any, which: int
) -> None:
    params = _required(fn)
    if not params:
        return
    _call(fn, params, value, which % len(params))


def test_enough_entry_points_are_enumerated() -> None:
    names = {n for n, _ in ENTRY_POINTS}
    assert len(names) > 100
    for must in (
        "robocell.Robot.fkine",
        "robocell.ik.IKMethods.ikine_LM",
        "robocell.petri.Net.isomorphic",
        "robocell.motion.Spline.check",
        "robocell.parallel.NPod.ik",
        "robocell.Pose.interp",
        "robocell.Robot.from_dh",
        "robocell.Robot.fkine_pose",
        "robocell.Robot.with_base",
        "robocell.motion.jtraj",
        "robocell.motion.ctraj",
        "robocell.ik.branch_bits",
        "robocell.spatial.pose_array",
    ):
        assert any(n == must or n.startswith(must) for n in names), must


def test_negative_counts_are_value_errors_naming_the_parameter() -> None:
    from robocell.petri import Net

    net = Net.classic("mutex", 2)
    with pytest.raises(robocell.InputError, match="max_states"):
        net.reachability(max_states=-1)
    with pytest.raises(robocell.InputError, match="must be ≥ 0"):
        Net.classic("cell", -1)


def test_complex_arrays_are_refused_not_truncated() -> None:
    puma = robocell.Robot.load("puma560")
    for call in (
        lambda: puma.fkine(np.zeros(6) + 1j),
        lambda: puma.jacob0(np.zeros(6, complex)),
        lambda: puma.rne(np.zeros(6), np.zeros(6), np.zeros(6) * 1j),
    ):
        with pytest.raises(robocell.InputError, match="complex"):
            call()


def test_ik_entry_points_refuse_a_non_rigid_target_the_same_way() -> None:
    puma = robocell.Robot.load("puma560")
    T = puma.fkine(np.full(6, 0.3))
    T[:3, :3] *= 2.0
    messages = set()
    for call in (puma.ikine_a, puma.ikine_LM):
        with pytest.raises(robocell.InputError) as e:
            call(T)
        messages.add(str(e.value))
    assert len(messages) == 1, messages
    assert "T is not a rigid transform" in messages.pop()


def test_wrong_types_are_type_errors() -> None:
    from robocell.petri import Net

    with pytest.raises(robocell.ArgumentTypeError):
        Net.classic("mutex", 2).isomorphic("x")  # type: ignore[arg-type]
