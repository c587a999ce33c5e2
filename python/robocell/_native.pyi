# Type stubs of the compiled module robocell._native (checked by mypy.stubtest in `make lint`).
# One section per capability, in the order of crates/robocell-py/src/lib.rs.

__version__: str

# ---- motion ----
# Motion laws and splines (crates/robocell-py/src/motion.rs); wrapped by robocell.motion.
import numpy as _np_motion
import numpy.typing as _npt_motion
from typing import Any as _AnyMotion
from typing import final as _final_motion

_F64Motion = _npt_motion.NDArray[_np_motion.float64]
_SamplesMotion = tuple[_F64Motion, _F64Motion, _F64Motion, _F64Motion]

@_final_motion
class MotionSpline:
    @staticmethod
    def from_family(
        family: str,
        times: _F64Motion,
        points: _F64Motion,
        start_qd: list[float] | None = None,
        start_qdd: list[float] | None = None,
        end_qd: list[float] | None = None,
        end_qdd: list[float] | None = None,
    ) -> MotionSpline: ...
    @staticmethod
    def general(
        degrees: list[int],
        times: list[float],
        knots: list[list[float] | None],
        start_qd: list[float] | None,
        start_qdd: list[float] | None,
        end_qd: list[float] | None,
        end_qdd: list[float] | None,
        via_times: list[float],
        via_q: list[list[float]],
    ) -> MotionSpline: ...
    def counts(self) -> tuple[int, int]: ...
    @property
    def duration(self) -> float: ...
    @property
    def times(self) -> list[float]: ...
    @property
    def degrees(self) -> list[int]: ...
    @property
    def n_joints(self) -> int: ...
    def knot_values(self) -> _F64Motion: ...
    def knot_prescribed(self) -> list[bool]: ...
    def sample(self, t: _F64Motion, jerk: bool = False) -> list[_F64Motion]: ...
    def coefficients(self, normalised: bool = False) -> list[_F64Motion]: ...
    def extrema(self) -> list[tuple[int, int, str, float, float, float, float]]: ...
    def max_abs(self, order: int) -> list[float]: ...
    def check(
        self,
        q_min: list[float] | None = None,
        q_max: list[float] | None = None,
        qd_max: list[float] | None = None,
        qdd_max: list[float] | None = None,
        jerk_max: list[float] | None = None,
    ) -> list[tuple[int, int, str, float, float, float]]: ...
    def limit_ratio(self, vmax: list[float], amax: list[float]) -> float: ...
    def scale_to_limits(
        self, vmax: list[float], amax: list[float], mode: str = "uniform"
    ) -> MotionSpline: ...
    def boundary(
        self,
    ) -> tuple[list[float] | None, list[float] | None, list[float] | None, list[float] | None]: ...

@_final_motion
class MotionPtp:
    @staticmethod
    def new(
        law: str, q0: list[float], q1: list[float], duration: float, tp: list[float], tt: list[float]
    ) -> MotionPtp: ...
    @staticmethod
    def minimal_time(
        law: str, q0: list[float], q1: list[float], vmax: list[float], amax: list[float]
    ) -> MotionPtp: ...
    @property
    def duration(self) -> float: ...
    @property
    def law(self) -> str: ...
    def intervals(self) -> list[tuple[float, float, float]]: ...
    def cruise_velocities(self) -> list[float]: ...
    def peak_accelerations(self) -> list[tuple[float, float]]: ...
    def sample(self, t: _F64Motion) -> _SamplesMotion: ...

@_final_motion
class MotionDoubleS:
    @staticmethod
    def minimal_time(
        q0: list[float], q1: list[float], vmax: list[float], amax: list[float], jmax: list[float]
    ) -> MotionDoubleS: ...
    @property
    def duration(self) -> float: ...
    def phases(self) -> list[tuple[float, float, float, float]]: ...
    def sample(self, t: _F64Motion) -> _SamplesMotion: ...

@_final_motion
class MotionCartesianPath:
    @staticmethod
    def line(start: _F64Motion, end: _F64Motion) -> MotionCartesianPath: ...
    @staticmethod
    def arc(start: _F64Motion, via: list[float], end: _F64Motion) -> MotionCartesianPath: ...
    @property
    def length(self) -> float: ...
    def poses(self, s: _F64Motion) -> _F64Motion: ...
    def tangents(self, s: _F64Motion) -> _F64Motion: ...

def motion_plan_read(path: str) -> dict[str, _AnyMotion]: ...

# ---- end motion ----

# ---- parallel ----
# n-pod platforms (crates/robocell-py/src/parallel.rs); wrapped by robocell.parallel.NPod.
import numpy as _np_parallel
import numpy.typing as _npt_parallel
from typing import Any as _AnyParallel
from typing import final as _final_parallel

_ConeTuple = tuple[
    float | None,
    float | None,
    list[float] | tuple[float, float, float],
    list[float] | tuple[float, float, float],
]

@_final_parallel
class ParallelNPod:
    @staticmethod
    def load(path: str) -> ParallelNPod: ...
    @staticmethod
    def parse(text: str, file: str) -> ParallelNPod: ...
    @staticmethod
    def generate(
        kind: str,
        base_radius: float,
        platform_radius: float,
        height: float,
        limits: tuple[float, float],
        base_spacing_deg: float = 20.0,
        platform_spacing_deg: float = 20.0,
        legs: int = 6,
        twist_deg: float = 20.0,
    ) -> ParallelNPod: ...
    @staticmethod
    def from_arrays(
        name: str,
        base: _npt_parallel.NDArray[_np_parallel.float64],
        platform: _npt_parallel.NDArray[_np_parallel.float64],
        limits: _npt_parallel.NDArray[_np_parallel.float64],
        home_position: _npt_parallel.NDArray[_np_parallel.float64],
        home_rotation: _npt_parallel.NDArray[_np_parallel.float64],
        cone: _ConeTuple | None = None,
    ) -> ParallelNPod: ...
    @property
    def name(self) -> str: ...
    @property
    def legs(self) -> int: ...
    @property
    def base(self) -> _npt_parallel.NDArray[_np_parallel.float64]: ...
    @property
    def platform(self) -> _npt_parallel.NDArray[_np_parallel.float64]: ...
    @property
    def limits(self) -> _npt_parallel.NDArray[_np_parallel.float64]: ...
    @property
    def home_position(self) -> _npt_parallel.NDArray[_np_parallel.float64]: ...
    @property
    def home_rotation(self) -> _npt_parallel.NDArray[_np_parallel.float64]: ...
    @property
    def char_length(self) -> float: ...
    @property
    def cone(self) -> tuple[float | None, float | None, list[float], list[float]] | None: ...
    def ik(
        self, poses: _npt_parallel.NDArray[_np_parallel.float64], form: str
    ) -> tuple[_npt_parallel.NDArray[_np_parallel.float64], _npt_parallel.NDArray[_np_parallel.uint8]]: ...
    def explain(self, row: list[float], form: str) -> str: ...
    def textbook_joints(
        self, position: list[float], triple: list[float]
    ) -> tuple[_npt_parallel.NDArray[_np_parallel.float64], list[float]]: ...
    def joint_positions(
        self,
        position: _npt_parallel.NDArray[_np_parallel.float64],
        rotation: _npt_parallel.NDArray[_np_parallel.float64],
    ) -> _npt_parallel.NDArray[_np_parallel.float64]: ...
    def cone_angles(
        self,
        position: _npt_parallel.NDArray[_np_parallel.float64],
        rotation: _npt_parallel.NDArray[_np_parallel.float64],
    ) -> _npt_parallel.NDArray[_np_parallel.float64]: ...
    def jacobian(
        self,
        position: _npt_parallel.NDArray[_np_parallel.float64],
        rotation: _npt_parallel.NDArray[_np_parallel.float64],
    ) -> tuple[
        _npt_parallel.NDArray[_np_parallel.float64],
        _npt_parallel.NDArray[_np_parallel.float64] | None,
        float,
        float,
    ]: ...
    def leg_forces(
        self,
        position: _npt_parallel.NDArray[_np_parallel.float64],
        rotation: _npt_parallel.NDArray[_np_parallel.float64],
        wrench: _npt_parallel.NDArray[_np_parallel.float64],
    ) -> _npt_parallel.NDArray[_np_parallel.float64]: ...
    def fk(
        self,
        lengths: _npt_parallel.NDArray[_np_parallel.float64],
        guess_position: _npt_parallel.NDArray[_np_parallel.float64] | None = None,
        guess_rotation: _npt_parallel.NDArray[_np_parallel.float64] | None = None,
        tolerance: float = 1e-12,
        max_iterations: int = 60,
        condition_warning: float = 1e6,
    ) -> dict[str, _AnyParallel]: ...
    def fk_track(
        self,
        lengths: _npt_parallel.NDArray[_np_parallel.float64],
        start_position: _npt_parallel.NDArray[_np_parallel.float64],
        start_rotation: _npt_parallel.NDArray[_np_parallel.float64],
        tolerance: float = 1e-12,
        max_iterations: int = 60,
        condition_warning: float = 1e6,
    ) -> dict[str, _AnyParallel]: ...
    def motion(
        self,
        t: _npt_parallel.NDArray[_np_parallel.float64],
        poses: _npt_parallel.NDArray[_np_parallel.float64],
        form: str,
        condition_warning: float,
    ) -> dict[str, _AnyParallel]: ...
    def motion_file(self, path: str, condition_warning: float) -> dict[str, _AnyParallel]: ...
    def workspace(
        self,
        rotation: _npt_parallel.NDArray[_np_parallel.float64],
        x: tuple[float, float, int],
        y: tuple[float, float, int],
        z: tuple[float, float, int],
    ) -> _npt_parallel.NDArray[_np_parallel.uint8]: ...

def parallel_rotation(form: str, values: list[float]) -> _npt_parallel.NDArray[_np_parallel.float64]: ...
def parallel_rotation_to_triple(rotation: _npt_parallel.NDArray[_np_parallel.float64]) -> list[float]: ...
def parallel_virtual_angles(triple: list[float]) -> list[float]: ...
def parallel_platform_schema() -> str: ...
def parallel_motion_schema() -> str: ...

# ---- end parallel ----

# ---- petri ----
import os as _os_petri
from collections.abc import Callable as _PetriCallable
from typing import final as _final_petri

@_final_petri
class PetriNet:
    @staticmethod
    def load(path: _os_petri.PathLike[str] | str) -> PetriNet: ...
    @staticmethod
    def from_text(text: str, source: str = "<net>") -> PetriNet: ...
    @staticmethod
    def from_json(text: str, source: str = "<dict>") -> PetriNet: ...
    @staticmethod
    def from_pnml(text: str, source: str = "<pnml>") -> PetriNet: ...
    @staticmethod
    def classic(
        kind: str, n: int, load_s: float = 1.0, process_s: float = 5.0, unload_s: float = 1.0
    ) -> PetriNet: ...
    def to_json(self) -> str: ...
    def to_pnml(self) -> str: ...
    def to_dot(self) -> str: ...
    @property
    def name(self) -> str: ...
    def initial_marking(self) -> list[int]: ...
    def enabled(self, marking: list[int]) -> list[int]: ...
    def fire(self, marking: list[int], t: int) -> list[int]: ...
    def transition_index(self, id: str) -> int: ...
    def matrices(self) -> tuple[list[list[int]], list[list[int]], list[list[int]]]: ...
    def is_marked_graph(self) -> bool: ...
    def reachability(
        self,
        max_states: int = 10_000_000,
        max_seconds: float | None = None,
        max_bytes: int | None = None,
        strategy: str = "bfs",
        progress: _PetriCallable[[dict[str, float]], object] | None = None,
        threads: int = 1,
    ) -> PetriGraph: ...
    def analyze(
        self,
        max_states: int = 10_000_000,
        max_seconds: float | None = None,
        max_bytes: int | None = None,
        strategy: str = "bfs",
        progress: _PetriCallable[[dict[str, float]], object] | None = None,
        threads: int = 1,
        semiflows: bool = False,
        max_semiflow_rows: int = 10_000,
    ) -> tuple[PetriGraph, str]: ...
    def p_invariants(self, max_rows: int = 200_000, max_seconds: float | None = None) -> list[list[int]]: ...
    def t_invariants(self, max_rows: int = 200_000, max_seconds: float | None = None) -> list[list[int]]: ...
    def p_invariant_basis(self) -> list[list[int]]: ...
    def t_invariant_basis(self) -> list[list[int]]: ...
    def coverability(self, max_nodes: int = 1_000_000) -> str: ...
    def simulate_timed(
        self,
        horizon: float | None = None,
        max_firings: int = 100_000,
        stop_when_periodic: bool = False,
        delays: str = "nominal",
    ) -> str: ...
    def maximal_siphon(self, places: list[int], trap: bool = False) -> list[int]: ...
    def event_graph_cycle_time(self, delays: str = "nominal") -> float: ...
    def marking_table(self, steps: list[list[str]]) -> list[tuple[list[str], list[int]]]: ...
    def render_marking_table(self, steps: list[list[str]]) -> str: ...

@_final_petri
class PetriGraph:
    @property
    def num_states(self) -> int: ...
    @property
    def num_edges(self) -> int: ...
    @property
    def complete(self) -> bool: ...
    @property
    def stopped_by(self) -> str | None: ...
    @property
    def seconds(self) -> float: ...
    @property
    def bytes(self) -> int: ...
    def marking(self, i: int) -> list[int]: ...
    def successors(self, i: int) -> list[tuple[int, int]]: ...
    def find(self, marking: list[int]) -> int | None: ...
    def properties(self) -> str: ...
    def to_table(self) -> str: ...
    def to_dot(self) -> str: ...
    def to_json(self) -> str: ...

def petri_net_schema() -> str: ...
def petri_isomorphic(
    a: PetriNet, b: PetriNet, max_states: int = 1_000_000, budget: int = 100_000
) -> str | None: ...

# ---- end petri ----

# ---- schedule ----
# Robotic-cell scheduling (crates/robocell-py/src/schedule.rs); wrapped by robocell.schedule.
from typing import Any as _AnySchedule

def schedule_optimal(
    processing: list[float],
    travel_empty: list[list[float]],
    travel_loaded: _AnySchedule,
    pick: list[float],
    place: list[float],
    grippers: int = 1,
    storage: int = 0,
    k: int = 1,
    top: int = 10,
    no_wait: list[bool] | None = None,
    swap: float = 0.0,
    max_seconds: float = 60.0,
    max_nodes: int = 50_000_000,
    seed: int = 0,
) -> str: ...
def schedule_evaluate(
    order: list[int] | None,
    operations: list[tuple[str, int, int]] | None,
    processing: list[float],
    travel_empty: list[list[float]],
    travel_loaded: _AnySchedule,
    pick: list[float],
    place: list[float],
    grippers: int = 1,
    storage: int = 0,
    no_wait: list[bool] | None = None,
    swap: float = 0.0,
) -> str: ...
def schedule_textbook(
    m: int, grippers: int = 1, storage: int = 0
) -> list[tuple[str, list[tuple[str, int, int]]]]: ...

# ---- end schedule ----

# ---- robot ----
# Robot model, FK, Jacobians, structure (crates/robocell-py/src/robot.rs); wrapped by robocell.Robot.
import numpy as _np_robot
import numpy.typing as _npt_robot
from typing import Any as _AnyRobot
from typing import final as _final_robot

_F64Robot = _npt_robot.NDArray[_np_robot.float64]

@_final_robot
class Robot:
    @staticmethod
    def load(path: str, inertia_check: str | None = None) -> Robot: ...
    @staticmethod
    def parse(text: str, file: str, inertia_check: str | None = None) -> Robot: ...
    def to_json(self) -> str: ...
    def convert(self, to: str) -> str: ...
    @property
    def n(self) -> int: ...
    @property
    def name(self) -> str: ...
    @property
    def description(self) -> str: ...
    @property
    def source(self) -> str | None: ...
    @property
    def convention(self) -> str: ...
    @property
    def notes(self) -> list[str]: ...
    @property
    def scheme(self) -> str: ...
    @property
    def joint_names(self) -> list[str]: ...
    @property
    def qlim(self) -> _F64Robot: ...
    @property
    def drive_limits(self) -> _F64Robot: ...
    @property
    def prismatic(self) -> list[bool]: ...
    @property
    def offsets(self) -> list[float]: ...
    @property
    def gravity(self) -> list[float]: ...
    @property
    def base(self) -> _F64Robot: ...
    @property
    def tool(self) -> _F64Robot: ...
    def dh_rows(self) -> list[list[float] | None]: ...
    def fkine(self, q: _F64Robot) -> _F64Robot: ...
    def fkine_batch(self, qs: _F64Robot) -> _F64Robot: ...
    def fkine_all(self, q: _F64Robot) -> _F64Robot: ...
    def joint_frames(self, q: _F64Robot) -> _F64Robot: ...
    def link_transform(self, q: _F64Robot, k: int, m: int) -> _F64Robot: ...
    def point_on_link(self, q: _F64Robot, link: int, point: list[float]) -> list[float]: ...
    def jacob0(self, q: _F64Robot) -> _F64Robot: ...
    def jacobe(self, q: _F64Robot) -> _F64Robot: ...
    def jacob0_batch(self, qs: _F64Robot) -> _F64Robot: ...
    def manipulability(self, q: _F64Robot) -> float: ...
    def point_velocity(
        self, q: _F64Robot, qd: _F64Robot, link: int, point: list[float]
    ) -> tuple[list[float], list[float]]: ...
    def tdot(self, q: _F64Robot, qd: _F64Robot) -> tuple[_F64Robot, float]: ...
    def structure(self) -> _AnyRobot: ...

def euler_from_matrix(m: _F64Robot, convention: str) -> tuple[list[float], bool]: ...
def euler_to_matrix(angles: list[float], convention: str) -> _F64Robot: ...
def direction_angles_of(m: _F64Robot) -> list[float]: ...
def robot_schema() -> str: ...
def parse_document(text: str, file: str) -> str: ...
def parse_document_located(text: str, file: str) -> tuple[str, dict[str, tuple[int, int]]]: ...

# ---- end robot ----

# ---- ik ----
# Inverse kinematics (crates/robocell-py/src/ik.rs); wrapped by robocell.ik and robocell.ik.api.IKMethods.
import numpy as _np_ik
import numpy.typing as _npt_ik

_F64Ik = _npt_ik.NDArray[_np_ik.float64]

def ik_lm(
    robot: Robot,
    targets: _F64Ik,
    q0: _F64Ik | None = None,
    *,
    tol_position: float = 1e-9,
    tol_angle: float = 1e-9,
    max_iterations: int = 30,
    max_searches: int = 100,
    mask: str | None = None,
    weights: list[float] | None = None,
    axis: list[float] | None = None,
    seed: int = 0,
    respect_limits: bool = True,
    posture: list[float] | None = None,
    posture_gain: float = 0.0,
    diagnose: bool = True,
) -> tuple[_F64Ik, list[bool], list[str], list[int], list[int], _F64Ik]: ...
def ik_lm_one(
    robot: Robot,
    target: _F64Ik,
    q0: list[float] | None = None,
    *,
    tol_position: float = 1e-9,
    tol_angle: float = 1e-9,
    max_iterations: int = 30,
    max_searches: int = 100,
    mask: str | None = None,
    weights: list[float] | None = None,
    axis: list[float] | None = None,
    seed: int = 0,
    respect_limits: bool = True,
    posture: list[float] | None = None,
    posture_gain: float = 0.0,
    diagnose: bool = True,
) -> tuple[list[float], bool, str, int, int, list[float]]: ...
def ik_near(
    robot: Robot,
    target: _F64Ik,
    q_ref: list[float] | None = None,
    branch: int | None = None,
    *,
    tol_position: float = 1e-9,
    tol_angle: float = 1e-9,
    max_iterations: int = 30,
    max_searches: int = 100,
    mask: str | None = None,
    weights: list[float] | None = None,
    axis: list[float] | None = None,
    seed: int = 0,
) -> tuple[list[float], bool, str, int, int, list[float]]: ...
def ik_analytic_method(robot: Robot) -> tuple[str, bool]: ...
def ik_analytic(robot: Robot, target: _F64Ik) -> str: ...
def ik_penalty(
    robot: Robot,
    target: _F64Ik,
    q0: list[float],
    *,
    h: list[float] = ...,
    dq: list[float] = ...,
    delta: list[float] = ...,
    w1: list[float] = ...,
    w2: list[float] = ...,
    max_iterations: int = 20000,
    step: str = "backtracking",
    difference: str = "forward",
    tolerance: float = 1e-6,
) -> str: ...
def ik_track(
    robot: Robot,
    t: list[float],
    poses: _F64Ik,
    q0: list[float] | None = None,
    *,
    jump_threshold: float = 0.5,
    tol_position: float = 1e-9,
    tol_angle: float = 1e-9,
    max_iterations: int = 30,
    max_searches: int = 100,
    mask: str | None = None,
    weights: list[float] | None = None,
    axis: list[float] | None = None,
    seed: int = 0,
    posture: list[float] | None = None,
    posture_gain: float = 0.0,
    solutions: bool = True,
) -> tuple[tuple[_F64Ik, _F64Ik, _F64Ik, _F64Ik, _F64Ik], str]: ...
def ik_line(
    a: _F64Ik, b: _F64Ik, duration: float, samples: int, law: str = "cosine"
) -> tuple[list[float], _F64Ik]: ...
def ik_arc(
    a: _F64Ik, via: list[float], b: _F64Ik, duration: float, samples: int, law: str = "cosine"
) -> tuple[list[float], _F64Ik]: ...
def ik_path_deviation(
    robot: Robot, t: list[float], q: _F64Ik, points: _F64Ik, law: str = "linear", samples: int = 50
) -> str: ...
def ik_central_differences(t: list[float], q: _F64Ik) -> tuple[_F64Ik, _F64Ik]: ...
def ik_lagrange(ts: list[float], ys: list[float], at: list[float]) -> list[float]: ...
def ik_lagrange_polynomial(ts: list[float], ys: list[float]) -> list[float]: ...
def ik_spline(
    ts: list[float], ys: list[float], at: list[float]
) -> tuple[list[float], list[float], list[float]]: ...
def ik_rates(
    robot: Robot,
    q: list[float],
    xd: list[float],
    rows: list[int] | None = None,
    damping: float = 0.01,
    singular_threshold: float = 0.001,
) -> str: ...
def ik_jacobian_inverse(robot: Robot, q: list[float], rows: list[int] | None = None) -> _F64Ik: ...
def ik_resolved_rate(
    robot: Robot,
    q0: list[float],
    t: list[float],
    xd: _F64Ik,
    rows: list[int] | None = None,
    damping: float = 0.01,
    singular_threshold: float = 0.001,
) -> str: ...
def ik_zyz(r: _F64Ik) -> list[tuple[float, float, float]]: ...
def ik_zxz(r: _F64Ik) -> list[tuple[float, float, float]]: ...

# ---- end ik ----

# ---- dynamics ----
# Rigid-body dynamics (crates/robocell-py/src/dynamics.rs); wrapped by robocell.dynamics.api.
# q-like arguments: (n,) or (N, n) C-contiguous float64; payload: (mass, com[3], inertia row-major[9]).
import numpy as _np_dyn
import numpy.typing as _npt_dyn
from typing import Any as _AnyDyn

_F64Dyn = _npt_dyn.NDArray[_np_dyn.float64]
_PayloadDyn = tuple[float, list[float], list[float]] | None

def dyn_rne(
    robot: Robot,
    q: _F64Dyn,
    qd: _F64Dyn,
    qdd: _F64Dyn,
    gravity: list[float] | None = None,
    payload: _PayloadDyn = None,
    wrench: list[float] | None = None,
    friction: bool = True,
    motor_inertia: bool = True,
) -> _F64Dyn: ...
def dyn_gravload(
    robot: Robot, q: _F64Dyn, gravity: list[float] | None = None, payload: _PayloadDyn = None
) -> _F64Dyn: ...
def dyn_inertia(
    robot: Robot, q: _F64Dyn, payload: _PayloadDyn = None, motor_inertia: bool = True
) -> _F64Dyn: ...
def dyn_coriolis(robot: Robot, q: _F64Dyn, qd: _F64Dyn, payload: _PayloadDyn = None) -> _F64Dyn: ...
def dyn_accel(
    robot: Robot,
    q: _F64Dyn,
    qd: _F64Dyn,
    tau: _F64Dyn,
    gravity: list[float] | None = None,
    payload: _PayloadDyn = None,
    wrench: list[float] | None = None,
    friction: bool = True,
    motor_inertia: bool = True,
) -> _F64Dyn: ...
def dyn_energy(
    robot: Robot,
    q: _F64Dyn,
    qd: _F64Dyn,
    gravity: list[float] | None = None,
    payload: _PayloadDyn = None,
    motor_inertia: bool = True,
) -> tuple[_F64Dyn, _F64Dyn]: ...
def dyn_drive_forces(
    robot: Robot,
    t: _F64Dyn,
    q: _F64Dyn,
    qd: _F64Dyn,
    qdd: _F64Dyn,
    gravity: list[float] | None = None,
    payload: _PayloadDyn = None,
    wrench: list[float] | None = None,
    friction: bool = True,
    motor_inertia: bool = True,
) -> dict[str, _AnyDyn]: ...
def dyn_fdyn(
    robot: Robot,
    q0: list[float],
    qd0: list[float],
    t1: float,
    *,
    t0: float = 0.0,
    method: str = "dopri5",
    dt: float = 0.001,
    rtol: float = 1e-08,
    atol: float = 1e-10,
    max_step: float = ...,
    max_steps: int = 1000000,
    source: str = "zero",
    function: _AnyDyn = None,
    table_t: list[float] | None = None,
    table_tau: _F64Dyn | None = None,
    ref_t: list[float] | None = None,
    ref_q: _F64Dyn | None = None,
    ref_qd: _F64Dyn | None = None,
    ref_qdd: _F64Dyn | None = None,
    kp: list[float] | None = None,
    kd: list[float] | None = None,
    gravity_compensation: bool = True,
    on_limit: str = "report",
    saturate: bool = False,
    coulomb_velocity: float = 0.001,
    gravity: list[float] | None = None,
    payload: _PayloadDyn = None,
    wrench: list[float] | None = None,
    friction: bool = True,
    motor_inertia: bool = True,
) -> dict[str, _AnyDyn]: ...

# ---- end dynamics ----
