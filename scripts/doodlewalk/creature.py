"""The creature: a skeleton made physical, its controller network, and how well it walks.

One module serves the evolution (``evolve_controller``) and every later replay, so that a
genome moves the same way wherever it is simulated.

Body
    Each bone becomes one rigid Box2D body: a convex octagon approximating a capsule that
    is exactly as long as the bone (joint to joint, in metres = pixels / pixels_per_metre)
    and as wide as the drawing is there (the bone's ``width``), with rounded ends. Lengths and
    widths below ``physics.min_part_m`` are raised to it (Box2D cannot simulate slivers).
    Every part keeps its mass (area x density), but its rotational inertia is raised to at
    least ``physics.min_inertia_fraction`` times the largest part's: pipeline skeletons have
    16-30 bones with tips of 3 cm x 2 cm on a torso of 25 cm, inertias 1000:1 apart, and
    Box2D's iterative solver does not converge on such a jointed tree (its manual asks for
    mass ratios under ~10:1): a tip then spins at 50-100 rad/s while every motor holds
    still. The floor bounds the ratio at 10:1 without changing the shapes, masses, contacts
    or the cost of a step (more solver iterations also converge, but cost Box2D time).
    Density, friction and restitution come from ``physics``. The image's y axis points down;
    the world's points up, so y is flipped. The creature starts as drawn, its lowest point
    touching the flat ground (y = 0), its centre of mass at x = 0, under gravity, stepped
    ``physics.steps_per_second`` times per second.

    Parts of one creature never collide with each other (all their fixtures share a
    negative Box2D ``groupIndex``), only with the ground: a drawing's limbs overlap at the
    joints and often cross each other in the picture, so self-collision would make most
    drawings explode at the first step (``physics.self_collision`` turns it on for
    experiments; then only bones not sharing a joint collide).

Joints
    Every non-root bone hangs on its parent by a revolute joint at its proximal joint. The
    joint angle is 0 as drawn and limited to +-``joint_range_rad``. Its motor drives the
    child relative to the parent at the speed the controller asks, up to
    ``motor_max_speed_rad_s``, with a maximum torque proportional to the child bone's length:
    ``motor_torque`` x (the creature's weight in newtons) x (bone length in metres), so every
    drawing, heavy or light, gets motors of the same relative strength. All other constants
    are the same for every joint, as in the paper.

Blob
    A one-bone creature has no joint. It gets one *virtual* joint instead: a motor between the
    body and a virtual pivot fixed in the world (implemented as a torque on the body,
    ``tau = clip(gain * (omega_wanted - omega), +-tau_max)`` with ``tau_max`` as for a joint
    of that bone's length), so it can roll and rock along the ground. The flip rule does
    not apply to a blob (rolling is its way of walking); the pose term uses its root angle
    wrapped to [-pi, pi].

Controller (the paper's network)
    A feed-forward network evaluated every ``control_every`` physics steps (1: every step).
    Inputs: every joint angle relative to the drawn pose (rad), the root bone's angle
    relative to its start (rad), its height above its start (m), its velocity (vx, vy in m/s)
    and angular velocity (rad/s), a clock (sin, cos of 2 pi ``clock_hz`` t; 1 Hz by default,
    0 for the paper's network without it), and a constant 1 (bias). One hidden tanh layer as wide as the output. Outputs:
    tanh, times ``motor_max_speed_rad_s``: the desired joint speeds (``motor_control: speed``, the
    paper's); or, with ``motor_control: angle`` (the default), target joint angles as a share of
    each joint's span, which the motor turns towards at ``angle_gain_per_s`` x the angle still to
    go, up to ``motor_max_speed_rad_s``. Joints whose child is on the trunk (no limb, see
    :mod:`doodlewalk.body_parts`) get ``trunk_joint_range_rad``, not ``joint_range_rad``.
    Velocities are finite differences of positions between steps (exact for Box2D's symplectic Euler positions,
    and they save Python calls into Box2D).

Fitness (metres)
    ``fitness = |dx| * exp(-pose_weight * D)`` where ``dx`` is the horizontal displacement
    of the creature's centre of mass (m) between the start and the end of the run, and
    ``D`` is the mean, over the simulated steps, of ``|root angle - start| + mean over joints
    of |joint angle|`` (radians; the root term wrapped to [-pi, pi]). Either walking direction
    counts. ``exp(-pose_weight * D)`` favours motions that keep close to the drawn pose.

Early ends (checked after every step)
    * ``flip``: the root turned more than ``flip_limit_rad`` from its start. The run ends and
      scores its fitness at that moment times the fraction of the time it lasted
      (``t_end / seconds``), so falling over early is worse than late, and a dive forward
      does not pay.
    * ``jitter``: a joint's rotation direction changes too often (the paper's guard against
      exploiting numerical errors of the physics engine): per joint, each reversal of its
      rotation (the joint has turned back by ``direction_hysteresis_rad`` from its last
      extreme angle, so the wobble of a joint resting at its limit does not count) adds
      1 to a counter that decays with a time constant of 1 s; more than
      ``max_direction_changes_per_s`` ends the run.
    * ``speed``: a point of a part moves faster than ``max_speed_m_s``. A part's fastest
      point moves at ``|v| + |omega| * length / 2``: checked every step for the root's
      ``|v|`` and every part's ``|omega| * length / 2`` (omega from the angles' differences),
      and in full (every part's ``v`` read from Box2D) every ``check_every`` steps. A speed, not a raw angular-speed limit,
      so that a 3 cm part turning at 60 rad/s (its tip at 1 m/s) is motion, not an exploit.
    * ``height``: the root rose more than ``max_rise_heights`` times the creature's drawn
      height above where it started.
    * ``touch``: a carried part (trunk, head, raised arm) came within ``touch_height_fraction``
      of the height of the ground (parts touching it as drawn are exempt); ``crouch``: the top of
      the part drawn highest sank below ``min_stature_fraction`` of its drawn height. Both are
      checked every ``touch_every`` steps on the parts' capsule shapes and score like a flip.
    * With a clock and ``rhythm_floor`` < 1, the fitness is also scaled by ``rhythm_floor + (1 -
      rhythm_floor) x rhythm`` (:func:`rhythm_of`).
    A ``jitter`` run scores like a ``flip`` (fitness at the end times the fraction of time it
    lasted): random first-generation networks chatter, and a score that grows with the time
    spent without chattering gives the evolution a way out. ``speed`` and ``height`` are
    exploits of the simulation, not motion: such a run scores ``failure_score`` (0 m: as if
    it had not moved).

Reproducibility
    Every individual is simulated in its own Box2D world, all stepped in lock-step (one
    ``Step`` call per world per step). Box2D's floating-point results depend on a body's
    position and on the order in which the broadphase finds contacts; with one world each,
    an individual's world is the same bytes whatever else is in the batch, so its fitness
    does not depend on the batch, its place in it, or the split across processes. Batches may
    be pooled (:func:`simulate`'s ``take``): a genome starts when another's run ends, and
    each individual counts its own steps, so when it started changes nothing either.
"""

from __future__ import annotations

import json
import math
from collections import deque
from dataclasses import dataclass, field
from itertools import repeat
from typing import Any, Callable, Mapping

import numpy as np
import Box2D
from Box2D import _Box2D

from doodlewalk.skeleton import body_parts

# Unbound SWIG functions: calling them through ``map`` avoids a Python-level property lookup
# per joint and per body in the inner loop (the bottleneck, not Box2D itself).
_BODY_ANGLE = _Box2D.b2Body___GetAngle
_BODY_POSITION = _Box2D.b2Body___GetPosition
_BODY_CENTER = _Box2D.b2Body___GetWorldCenter
_BODY_VELOCITY = _Box2D.b2Body___GetLinearVelocity
_BODY_OMEGA = _Box2D.b2Body___GetAngularVelocity
_BODY_TORQUE = _Box2D.b2Body_ApplyTorque
_VEC_X = _Box2D.b2Vec2_x_get
_VEC_Y = _Box2D.b2Vec2_y_get
_SET_SPEED = _Box2D.b2RevoluteJoint___SetMotorSpeed
_STEP = _Box2D.b2World_Step
_CREATE_BODY = _Box2D.b2World___CreateBody
_CREATE_FIXTURE = _Box2D.b2Body___CreateFixture
_CREATE_JOINT = _Box2D.b2World___CreateJoint
_POLYGON_RADIUS = Box2D.b2_polygonRadius

CAUSES = ("completed", "flip", "jitter", "speed", "height", "touch", "crouch")
"""Names of how a run ended, indexed by the codes in :class:`Evaluation`.cause."""
COMPLETED, FLIP, JITTER, SPEED, HEIGHT, TOUCH, CROUCH = range(len(CAUSES))

DEFAULT_PHYSICS: dict[str, Any] = {
    "steps_per_second": 60,
    "gravity_m_s2": 9.81,
    "velocity_iterations": 8,
    "position_iterations": 3,
    "density_kg_m2": 1.0,
    "friction": 0.8,
    "ground_friction": 0.8,
    "restitution": 0.0,
    "min_part_m": 0.02,
    "min_inertia_fraction": 0.1,
    "self_collision": False,
    "joint_range_rad": 0.5,
    "trunk_joint_range_rad": 0.1,
    "motor_max_speed_rad_s": 3.0,
    "motor_control": "angle",
    "angle_gain_per_s": 10.0,
    "motor_torque": 1.0,
    "blob_gain": 5.0,
}
"""Physics settings (the config's ``physics`` section); see :func:`physics_settings`."""

DEFAULT_EVOLUTION: dict[str, Any] = {
    "optimizer": "GA",
    "population": 100,
    "generations": 40,
    "seconds": 15.0,
    "control_every": 1,
    "clock_hz": 1.0,
    "pose_weight": 0.5,
    "flip_limit_rad": 0.8,
    "max_direction_changes_per_s": 10.0,
    "direction_hysteresis_rad": 0.05,
    "max_speed_m_s": 10.0,
    "max_rise_heights": 1.0,
    "touch_height_fraction": 0.02,
    "min_stature_fraction": 0.75,
    "rhythm_floor": 1.0,
    "touch_every": 4,
    "check_every": 15,
    "failure_score": 0.0,
    "ga_tournament": 3,
    "ga_elite": 1,
    "ga_crossover_probability": 0.7,
    "ga_blx_alpha": 0.1,
    "ga_mutation_sigma": 0.1,
    "ga_mutation_probability": None,
}
"""Evolution settings (the config's ``evolution`` section); see :func:`evolution_settings`."""


def _fill(defaults: Mapping[str, Any], given: Mapping[str, Any] | None, section: str) -> dict[str, Any]:
    given = dict(given or {})
    unknown = sorted(set(given) - set(defaults))
    if unknown:
        raise KeyError(f"unknown {section} setting(s): {', '.join(unknown)}")
    merged = dict(defaults)
    merged.update(given)
    return merged


def physics_settings(given: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """The ``physics`` settings with defaults filled in; an unknown key raises KeyError naming it."""
    return _fill(DEFAULT_PHYSICS, given, "physics")


def evolution_settings(given: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """The ``evolution`` settings with defaults filled in; an unknown key raises KeyError naming it."""
    return _fill(DEFAULT_EVOLUTION, given, "evolution")


# Settings added after genomes were first written, with the values that give the behaviour from
# before they existed: a genome stored without them replays as it was evolved.
BEFORE_ADDED: dict[str, dict[str, Any]] = {
    "physics": {"trunk_joint_range_rad": None, "motor_control": "speed", "angle_gain_per_s": 10.0},
    "evolution": {"touch_height_fraction": 0.0, "min_stature_fraction": 0.0, "rhythm_floor": 1.0,
                  "touch_every": 4},
}


def stored_settings(stored: Mapping[str, Any] | str | np.ndarray) -> dict[str, dict[str, Any]]:
    """The full settings a genome was evolved with, from its stored JSON: a key it lacks because
    it was added later takes the value that behaves as before it existed (the trunk's span is
    then the joints' span), not today's default."""
    if isinstance(stored, (str, np.ndarray)):
        stored = json.loads(str(stored))
    stored = {section: dict(values) for section, values in dict(stored or {}).items()}
    for section, added in BEFORE_ADDED.items():
        values = stored.setdefault(section, {})
        for key, value in added.items():
            if key not in values:
                values[key] = value
    physics = stored["physics"]
    if physics["trunk_joint_range_rad"] is None:
        physics["trunk_joint_range_rad"] = physics.get("joint_range_rad", DEFAULT_PHYSICS["joint_range_rad"])
    return full_settings(stored)


def full_settings(settings: Mapping[str, Any] | None = None) -> dict[str, dict[str, Any]]:
    """``{"physics": ..., "evolution": ...}`` with defaults filled in (also from a genome file's JSON string)."""
    if isinstance(settings, (str, np.ndarray)):
        settings = json.loads(str(settings))
    settings = dict(settings or {})
    unknown = sorted(set(settings) - {"physics", "evolution"})
    if unknown:
        raise KeyError(f"unknown settings section(s): {', '.join(unknown)}")
    return {
        "physics": physics_settings(settings.get("physics")),
        "evolution": evolution_settings(settings.get("evolution")),
    }


# --------------------------------------------------------------------------------------
# The body plan: pure geometry from the skeleton
# --------------------------------------------------------------------------------------


@dataclass
class Plan:
    """A skeleton turned into world geometry (metres, radians, y up), ready to build in Box2D.

    ``centres`` (B, 2) and ``angles`` (B,) are each bone's body position (its midpoint) and
    direction (proximal to distal) at the start; ``polygons`` (B, 8, 2) are the part shapes in
    body coordinates. Joint ``k`` connects ``joint_parent[k]`` (body A) to ``joint_child[k]``
    (body B) at ``anchors[k]``. World = ((x_px - origin_px[0]) / ppm, (origin_px[1] - y_px) / ppm).
    """

    drawing: str
    pixels_per_metre: float
    origin_px: np.ndarray
    centres: np.ndarray
    angles: np.ndarray
    lengths: np.ndarray
    widths: np.ndarray
    polygons: np.ndarray
    root: int
    joint_parent: np.ndarray
    joint_child: np.ndarray
    anchors: np.ndarray
    height_m: float
    body_length_m: float
    masses: np.ndarray = field(default_factory=lambda: np.zeros(0))
    carried: np.ndarray = field(default_factory=lambda: np.zeros(0, bool))
    trunk: np.ndarray = field(default_factory=lambda: np.zeros(0, bool))

    @property
    def n_bones(self) -> int:
        return len(self.lengths)

    @property
    def n_joints(self) -> int:
        return len(self.joint_child)

    @property
    def is_blob(self) -> bool:
        return self.n_joints == 0


def _part_polygon(length: float, width: float) -> np.ndarray:
    """An octagon approximating a capsule of total ``length`` and ``width`` (m), along local x.

    A part that is about as wide as it is long (or wider) has no straight middle:
    it becomes an octagon inscribed in the ellipse of those axes, so no two
    vertices coincide (Box2D rejects polygons with zero-length edges).
    """
    half_l, half_w = length / 2.0, width / 2.0
    if half_l - half_w < 0.1 * half_w:
        angles = np.radians(22.5 + 45.0 * np.arange(8))
        return np.stack([half_l * np.cos(angles), half_w * np.sin(angles)], axis=1)
    cap = half_w
    points = []
    for sign in (1.0, -1.0):
        centre = sign * (half_l - cap)
        for degrees in (90.0, 30.0, -30.0, -90.0):
            a = math.radians(degrees)
            points.append((centre + sign * cap * math.cos(a), sign * half_w * math.sin(a)))
    return np.asarray(points, dtype=float)


def _roles(skeleton: Mapping[str, Any], min_part_m: float) -> tuple[np.ndarray, np.ndarray]:
    """Per bone: carried (the skeleton's stored ``role``, else :func:`body_parts.body_parts`'s) and trunk."""
    parts = body_parts.body_parts(skeleton, min_part_m)
    stored = [b.get("role") for b in skeleton["bones"]]
    roles = stored if all(stored) else parts.roles()
    return np.array([r == body_parts.CARRIED for r in roles], bool), parts.trunk.copy()


def plan_creature(skeleton: Mapping[str, Any], physics: Mapping[str, Any] | None = None) -> Plan:
    """Turn a skeleton document (pixels, y down) into a :class:`Plan` (metres, y up) on the ground."""
    physics = physics_settings(physics)
    ppm = float(skeleton["pixels_per_metre"])
    joints = {j["id"]: (float(j["x"]), float(j["y"])) for j in skeleton["joints"]}
    bones = skeleton["bones"]
    min_part = float(physics["min_part_m"])
    px = np.array([[joints[b["joints"][0]], joints[b["joints"][1]]] for b in bones])  # (B, 2, 2)
    world = np.stack([px[..., 0] / ppm, -px[..., 1] / ppm], axis=-1)
    start, end = world[:, 0], world[:, 1]
    centres = (start + end) / 2.0
    direction = end - start
    angles = np.arctan2(direction[:, 1], direction[:, 0])
    lengths = np.maximum(np.hypot(direction[:, 0], direction[:, 1]), min_part)
    widths = np.maximum(np.array([float(b["width"]) for b in bones]) / ppm, min_part)
    polygons = np.stack([_part_polygon(l, w) for l, w in zip(lengths, widths)])
    cos, sin = np.cos(angles)[:, None], np.sin(angles)[:, None]
    world_vertices = np.stack(
        [centres[:, None, 0] + cos * polygons[..., 0] - sin * polygons[..., 1],
         centres[:, None, 1] + sin * polygons[..., 0] + cos * polygons[..., 1]], axis=-1)
    areas = lengths * widths
    com_x = float(np.sum(areas * centres[:, 0]) / np.sum(areas))
    # Box2D polygons carry a skin of b2_polygonRadius: the skin, not the vertex, touches.
    shift = np.array([-com_x, -world_vertices[..., 1].min() + _POLYGON_RADIUS])
    centres = centres + shift
    world_vertices = world_vertices + shift
    root = int(skeleton["root_bone"])
    children = [b["id"] for b in bones if b["parent"] is not None]
    joint_parent = np.array([bones[c]["parent"] for c in children], dtype=int)
    joint_child = np.array(children, dtype=int)
    anchors = (start[joint_child] + shift) if children else np.zeros((0, 2))
    origin_px = np.array([-shift[0] * ppm, shift[1] * ppm])  # pixel that maps to world (0, 0)
    carried, trunk = _roles(skeleton, min_part)
    extent = world_vertices.reshape(-1, 2)
    return Plan(
        drawing=str(skeleton.get("drawing", "")),
        pixels_per_metre=ppm,
        origin_px=origin_px,
        centres=centres,
        angles=angles,
        lengths=lengths,
        widths=widths,
        polygons=polygons,
        root=root,
        joint_parent=joint_parent,
        joint_child=joint_child,
        anchors=np.asarray(anchors, dtype=float).reshape(-1, 2),
        height_m=float(extent[:, 1].max() - extent[:, 1].min()),
        body_length_m=float(extent[:, 0].max() - extent[:, 0].min()),
        masses=areas * float(physics["density_kg_m2"]),
        carried=carried,
        trunk=trunk,
    )


# --------------------------------------------------------------------------------------
# The controller network
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Layout:
    """The controller network's shape: inputs (without bias), hidden units, outputs."""

    n_inputs: int
    n_hidden: int
    n_outputs: int

    @property
    def n_weights(self) -> int:
        return (self.n_inputs + 1) * self.n_hidden + (self.n_hidden + 1) * self.n_outputs

    def as_dict(self) -> dict[str, int]:
        return {"n_inputs": self.n_inputs, "n_hidden": self.n_hidden, "n_outputs": self.n_outputs}


POSE_INPUTS = 5  # root angle, root height, root vx, root vy, root angular velocity


def network_layout(plan: Plan, evolution: Mapping[str, Any] | None = None) -> Layout:
    """The layout of ``plan``'s controller: J joint angles + 5 pose inputs (+2 clock) -> J -> J."""
    evolution = evolution_settings(evolution)
    n_out = max(plan.n_joints, 1)
    n_in = plan.n_joints + POSE_INPUTS + (2 if evolution["clock_hz"] > 0 else 0)
    return Layout(n_in, n_out, n_out)


def unpack_genomes(genomes: np.ndarray, layout: Layout) -> tuple[np.ndarray, np.ndarray]:
    """Split genomes (N, n_weights) into W1 (N, n_inputs+1, hidden) and W2 (N, hidden+1, outputs).

    The last row of each matrix multiplies the constant 1 (the bias).
    """
    genomes = np.asarray(genomes, dtype=float)
    if genomes.ndim == 1:
        genomes = genomes[None]
    if genomes.shape[1] != layout.n_weights:
        raise ValueError(f"genome has {genomes.shape[1]} weights, layout needs {layout.n_weights}")
    n1 = (layout.n_inputs + 1) * layout.n_hidden
    w1 = genomes[:, :n1].reshape(-1, layout.n_inputs + 1, layout.n_hidden)
    w2 = genomes[:, n1:].reshape(-1, layout.n_hidden + 1, layout.n_outputs)
    return w1, w2


def network_outputs(inputs: np.ndarray, w1: np.ndarray, w2: np.ndarray) -> np.ndarray:
    """Evaluate the whole population's networks at once: inputs (N, I) -> outputs in [-1, 1] (N, O)."""
    hidden = np.tanh(np.matmul(inputs[:, None, :], w1[:, :-1])[:, 0] + w1[:, -1])
    return np.tanh(np.matmul(hidden[:, None, :], w2[:, :-1])[:, 0] + w2[:, -1])


# --------------------------------------------------------------------------------------
# Box2D worlds
# --------------------------------------------------------------------------------------


@dataclass
class Built:
    """One individual's Box2D world with its bodies (bone order) and joints (plan order)."""

    world: Any
    bodies: list
    joints: list


def build_world(plan: Plan, physics: Mapping[str, Any] | None = None) -> Built:
    """Create a fresh Box2D world holding the ground and ``plan``'s creature, as drawn."""
    return Blueprint(plan, physics).build()


def build_worlds(plan: Plan, physics: Mapping[str, Any] | None = None, n: int = 1) -> list[Built]:
    """Create ``n`` fresh, identical Box2D worlds, each holding the ground and ``plan``'s creature."""
    blueprint = Blueprint(plan, physics)
    return [blueprint.build() for _ in range(n)]


class Blueprint:
    """Box2D definitions of ``plan``'s world, made once and reused for every world built.

    Box2D copies a definition when it creates a body, fixture or joint, so reusing them makes
    building a world about twice as fast as with keyword arguments, and every world is the
    same as one built alone.
    """

    def __init__(self, plan: Plan, physics: Mapping[str, Any] | None = None) -> None:
        physics = physics_settings(physics)
        self.plan = plan
        self.gravity = (0.0, -float(physics["gravity_m_s2"]))
        self.ground_def = Box2D.b2BodyDef(type=Box2D.b2_staticBody, position=(0.0, 0.0))
        self._ground_shape = Box2D.b2EdgeShape(vertices=[(-1000.0, 0.0), (1000.0, 0.0)])
        self.ground_fixture = Box2D.b2FixtureDef(shape=self._ground_shape, friction=float(physics["ground_friction"]))
        self_collide = bool(physics["self_collision"])
        self.body_defs, self._shapes, self.fixture_defs = [], [], []
        for b in range(plan.n_bones):
            self.body_defs.append(Box2D.b2BodyDef(type=Box2D.b2_dynamicBody, position=tuple(plan.centres[b]),
                                                  angle=float(plan.angles[b])))
            self._shapes.append(Box2D.b2PolygonShape(vertices=[tuple(v) for v in plan.polygons[b]]))
            fixture = Box2D.b2FixtureDef(shape=self._shapes[-1], density=float(physics["density_kg_m2"]),
                                         friction=float(physics["friction"]),
                                         restitution=float(physics["restitution"]))
            # A negative shared group never collides within itself; the ground's group is 0.
            fixture.filter.groupIndex = 0 if self_collide else -1
            self.fixture_defs.append(fixture)
        self.parents = [int(p) for p in plan.joint_parent]
        self.children = [int(c) for c in plan.joint_child]
        self.joint_defs: list = []
        self._physics = physics
        # Rotational inertia floor (see the module docstring, Body): Box2D's solver does not
        # converge on a tree of parts whose inertias differ by 1000:1, and a tiny part jointed
        # to a heavy one then spins at 50-100 rad/s with its motors holding still.
        self._inertia_floor = None
        fraction = float(physics["min_inertia_fraction"])
        if fraction > 0 and plan.n_bones > 1:
            probe = Box2D.b2World(gravity=self.gravity, doSleep=False)
            parts = [_CREATE_BODY(probe, d) for d in self.body_defs]
            deque(map(_CREATE_FIXTURE, parts, self.fixture_defs), maxlen=0)
            inertias = [part.massData.I for part in parts]  # about the body origin, its centre
            floor = fraction * max(inertias)
            if min(inertias) < floor:
                self._inertia_floor = floor

    def build(self) -> Built:
        """A fresh world with the ground and the creature as drawn."""
        world = Box2D.b2World(gravity=self.gravity, doSleep=False)
        _CREATE_FIXTURE(_CREATE_BODY(world, self.ground_def), self.ground_fixture)
        bodies = [_CREATE_BODY(world, d) for d in self.body_defs]
        deque(map(_CREATE_FIXTURE, bodies, self.fixture_defs), maxlen=0)
        if self._inertia_floor is not None:
            for body in bodies:
                data = body.massData
                if data.I < self._inertia_floor:
                    data.I = self._inertia_floor
                    body.massData = data
        if not self.joint_defs and self.children:
            physics = self._physics
            weight = sum(body.mass for body in bodies) * float(physics["gravity_m_s2"])
            for parent, child in zip(self.parents, self.children):
                # A joint inside the trunk (its child on no limb) keeps the body's drawn shape.
                span = float(physics["trunk_joint_range_rad" if self.plan.trunk[child] else "joint_range_rad"])
                self.joint_defs.append(Box2D.b2RevoluteJointDef(
                    bodyA=bodies[parent], bodyB=bodies[child], anchor=tuple(self.plan.anchors[len(self.joint_defs)]),
                    collideConnected=False, enableLimit=True,
                    lowerAngle=-span, upperAngle=span,
                    enableMotor=True, motorSpeed=0.0,
                    maxMotorTorque=float(physics["motor_torque"]) * weight * float(self.plan.lengths[child])))
        joints = []
        for joint_def, parent, child in zip(self.joint_defs, self.parents, self.children):
            # Same local anchors and reference angle in every world: only the bodies change.
            joint_def.bodyA, joint_def.bodyB = bodies[parent], bodies[child]
            joints.append(_CREATE_JOINT(world, joint_def))
        return Built(world, bodies, joints)


def creature_weight(plan: Plan, physics: Mapping[str, Any] | None = None) -> float:
    """The creature's weight in newtons as Box2D computes it (polygon areas x density x g)."""
    built = build_world(plan, physics)
    return sum(b.mass for b in built.bodies) * float(physics_settings(physics)["gravity_m_s2"])


# --------------------------------------------------------------------------------------
# The batched simulation
# --------------------------------------------------------------------------------------


@dataclass
class Evaluation:
    """What became of each individual of a batch (arrays of length N).

    ``fitness`` (m, see the module docstring), ``distance`` (signed centre-of-mass
    displacement, m), ``pose_factor`` (in (0, 1]), ``cause`` (index into :data:`CAUSES`),
    ``end_time`` (s at which the run ended; ``seconds`` if it completed), ``steps``
    (physics steps simulated).
    """

    fitness: np.ndarray
    distance: np.ndarray
    pose_factor: np.ndarray
    cause: np.ndarray
    end_time: np.ndarray
    steps: np.ndarray

    FIELDS = ("fitness", "distance", "pose_factor", "cause", "end_time", "steps")

    @staticmethod
    def concatenate(parts: list["Evaluation"]) -> "Evaluation":
        return Evaluation(*(np.concatenate([getattr(p, f) for p in parts]) for f in Evaluation.FIELDS))


def _wrap(angle: np.ndarray) -> np.ndarray:
    return (angle + np.pi) % (2.0 * np.pi) - np.pi


def simulate(
    plan: Plan,
    genomes: np.ndarray,
    settings: Mapping[str, Any] | None = None,
    seconds: float | None = None,
    *,
    stop_on_early_end: bool = True,
    record_every: int = 0,
    motors: bool = True,
    command_log: list | None = None,
    take: Callable[[], int | None] | None = None,
    pool_size: int | None = None,
) -> tuple[Evaluation, dict[str, np.ndarray] | None]:
    """Simulate a batch of genomes (N, n_weights) on ``plan``, one Box2D world each, in lock-step.

    ``settings`` is ``{"physics": ..., "evolution": ...}``; ``seconds`` defaults to
    ``evolution.seconds``. Returns the :class:`Evaluation` and, if ``record_every`` > 0, a
    recording of every ``record_every``-th step (including step 0): ``time`` (F,) s,
    ``positions`` (F, N, B, 2) m and ``angles`` (F, N, B) rad of every bone's body. With
    ``stop_on_early_end=False`` ended individuals keep moving (for replays); their score is
    still the one at the moment they ended. ``motors=False`` gives the joints no torque
    (a passive body), for tests. A ``command_log`` list receives, per step, the step number,
    the indices of the individuals whose motors were written and the speeds written (rad/s,
    one row each), so a benchmark can replay the same physics without the controller.

    Pooling: by default every genome starts at step 0. With ``take`` (a callable giving the
    index of the next genome to start, or None once there is none), at most ``pool_size``
    individuals are simulated at a time, and whenever some end, genomes taken next start in
    their places, so the batch stays full while there is work; only the genomes taken are
    simulated (the others' rows have ``steps`` -1). An individual's result does not depend
    on when it started or what it shared a batch with (each has its own world and its own
    step count), so pooling changes no fitness.

    Per step, the whole batch's state is read from Box2D with one ``map`` per quantity
    (body angles, root positions), the networks run as one batched numpy product, the
    motor speeds are written with one ``map``, and every world still running is stepped.
    Individuals that ended are no longer stepped.
    """
    settings = full_settings(settings)
    physics, evolution = settings["physics"], settings["evolution"]
    seconds = float(evolution["seconds"] if seconds is None else seconds)
    layout = network_layout(plan, evolution)
    all_w1, all_w2 = unpack_genomes(genomes, layout)
    n = len(all_w1)
    dt = 1.0 / float(physics["steps_per_second"])
    n_steps = int(round(seconds * float(physics["steps_per_second"])))
    vel_iter, pos_iter = int(physics["velocity_iterations"]), int(physics["position_iterations"])
    control_every = max(int(evolution["control_every"]), 1)
    check_every = max(int(evolution["check_every"]), 1)
    clock = float(evolution["clock_hz"])
    max_speed = float(evolution["max_speed_m_s"])
    max_speed2 = max_speed * max_speed
    # A part's fastest point moves at |v| + |omega| * (half its length): the rotation's share,
    # checked every step from the angles, is |turn per step| * half length against max_speed * dt.
    half_lengths = 0.5 * plan.lengths
    max_tip_step = max_speed * dt
    n_b, n_j, root = plan.n_bones, plan.n_joints, plan.root
    max_rise = float(evolution["max_rise_heights"]) * plan.height_m
    flip_limit = math.inf if plan.is_blob else float(evolution["flip_limit_rad"])
    max_changes = float(evolution["max_direction_changes_per_s"])
    hysteresis = float(evolution["direction_hysteresis_rad"])
    decay = math.exp(-dt / 1.0)
    motor_speed = float(physics["motor_max_speed_rad_s"])
    angle_control = physics["motor_control"] == "angle" and n_j > 0
    angle_gain = float(physics["angle_gain_per_s"])
    spans = np.where(plan.trunk[plan.joint_child], float(physics["trunk_joint_range_rad"]),
                     float(physics["joint_range_rad"])) if n_j else np.zeros(0)
    # Touch: a carried part (trunk, head, raised arm) comes within this height of the ground. Parts
    # that touch it as drawn (a bug's belly, a snake) are exempt: the rule is for getting down.
    touch_height = float(evolution["touch_height_fraction"]) * plan.height_m
    touch_every = max(int(evolution["touch_every"]), 1)
    reach0, _ = body_parts.part_extents(plan.lengths, plan.widths / 2, plan.angles)  # as drawn
    touch_parts = np.zeros(0, dtype=int)
    if touch_height > 0 and not plan.is_blob:
        low0 = plan.centres[:, 1] - reach0 - _POLYGON_RADIUS
        touch_parts = np.flatnonzero(plan.carried & (low0 > touch_height))
    touch_lengths, touch_half_widths = plan.lengths[touch_parts], plan.widths[touch_parts] / 2
    touch_floor = touch_height + _POLYGON_RADIUS
    # Stature: the part drawn highest must keep its top above a share of its drawn height.
    min_stature = 0.0 if plan.is_blob else float(evolution["min_stature_fraction"])
    top_part = int(np.argmax(plan.centres[:, 1] + reach0))
    min_top = min_stature * float(plan.centres[top_part, 1] + reach0[top_part])
    # Only these parts' positions are read for the posture rules (columns: touch parts, then the top).
    posture_parts = np.concatenate([touch_parts, [top_part] if min_stature > 0 else []]).astype(int)
    if take is None:
        order = iter(range(n))
        take = lambda: next(order, None)  # noqa: E731
        pool_size = n
    elif record_every > 0:
        raise ValueError("recording needs every individual to start at step 0 (no take)")
    pool_size = max(int(n if pool_size is None else pool_size), 1)

    blueprint = Blueprint(plan, physics)
    probe = blueprint.build()
    masses = np.array([b.mass for b in probe.bodies])
    weight = float(masses.sum()) * float(physics["gravity_m_s2"])
    blob_tau = float(physics["motor_torque"]) * weight * float(plan.lengths[root]) if motors else 0.0
    blob_gain = float(physics["blob_gain"]) * weight * float(plan.lengths[root])
    builts: list = [None] * n

    # Features from body angles: the joint angles (child - parent) and the root's angle, each
    # minus its value as drawn. Elementwise only (no BLAS product, whose rounding may depend
    # on the batch size), so an individual's numbers do not depend on its batch.
    child_of = np.append(plan.joint_child, root)
    parent_of = plan.joint_parent
    feature_rest = plan.angles[child_of].copy()
    feature_rest[:n_j] -= plan.angles[parent_of]
    y0 = float(plan.centres[root, 1])
    c_rise, c_vx, c_vy, c_turn = n_j + 1, n_j + 2, n_j + 3, n_j + 4

    com0 = np.zeros((n, 2))
    cause = np.full(n, COMPLETED)
    end_step = np.full(n, -1)
    end_com = np.zeros((n, 2))
    deviation_total = np.zeros((n, n_j + 1))
    # Rhythm (with a clock): how closely the pose repeats one clock period later. Per individual:
    # the summed squared repeat error, the number of steps counted, and each feature's sum and
    # sum of squares (for its variance); a ring buffer holds the last period's features.
    rhythm_floor = float(evolution["rhythm_floor"])
    period_steps = int(round(float(physics["steps_per_second"]) / clock)) if clock > 0 else 0
    use_rhythm = period_steps > 0 and rhythm_floor < 1.0 and n_j > 0
    n_f = n_j + 1
    warm_steps = max(period_steps, int(round(float(physics["steps_per_second"]))))
    rhythm_total = np.zeros((n, 1 + 3 * n_f))

    # State of the individuals being stepped (rows follow `ids`; `age` is each one's step).
    # The network's inputs are computed in place, in their columns of `inputs` (features,
    # rise, vx, vy, root turn rate, clock, 1), and per-step buffers are reused: the inner
    # loop's cost is numpy's per-call overhead, so fewer calls and no allocations count.
    ids = np.zeros(0, dtype=int)
    age = np.zeros(0, dtype=int)
    scored = np.ones(0, dtype=bool)
    all_scored = True
    prev_angles, prev_x, prev_y = np.zeros((0, n_b)), np.zeros(0), np.zeros(0)
    direction, extreme, changes = np.zeros((0, n_j)), np.zeros((0, n_j)), np.zeros((0, n_j))
    deviation = np.zeros((0, n_j + 1))
    rhythm = np.zeros((0, 1 + 3 * n_f))
    history = np.zeros((0, max(period_steps, 1) if use_rhythm else 1, n_f))
    w1, w2 = all_w1[:0], all_w2[:0]
    inputs = np.ones((0, layout.n_inputs + 1))
    hidden = np.ones((0, layout.n_hidden + 1))
    motor_out = np.zeros((0, layout.n_outputs))

    recording = None
    if record_every > 0:
        n_frames = n_steps // record_every + 1
        recording = {"time": np.arange(n_frames) * record_every * dt,
                     "positions": np.zeros((n_frames, n, n_b, 2)), "angles": np.zeros((n_frames, n, n_b))}

    def record(k):
        if recording is not None and k % record_every == 0:
            vectors = [b for i in ids for b in builts[i].bodies]
            recording["angles"][k // record_every, ids] = np.fromiter(
                map(_BODY_ANGLE, vectors), float, len(vectors)).reshape(len(ids), n_b)
            recording["positions"][k // record_every, ids] = _body_positions(builts, ids, n_b)

    def flat_lists():
        return ([builts[i].world for i in ids], [b for i in ids for b in builts[i].bodies],
                [builts[i].bodies[root] for i in ids], [j for i in ids for j in builts[i].joints])

    def buffers(m):
        return (np.empty((m, n_b)), np.empty((m, n_j + 1)), np.empty((m, n_j)), np.empty((m, n_j), dtype=bool),
                np.empty((m, n_j), dtype=bool), np.empty((m, n_j), dtype=bool), np.empty((m, n_j), dtype=bool),
                np.empty(m))

    def observe(bodies, roots, m, prev_angles, prev_x, prev_y, inputs, turn):
        """Read the batch's state from Box2D and compute the network's inputs in place."""
        angles = np.fromiter(map(_BODY_ANGLE, bodies), float, m * n_b).reshape(m, n_b)
        positions = list(map(_BODY_POSITION, roots))
        root_x = np.fromiter(map(_VEC_X, positions), float, m)
        root_y = np.fromiter(map(_VEC_Y, positions), float, m)
        features = inputs[:, :n_j + 1]  # joint angles, root turn (a view)
        np.take(angles, child_of, axis=1, out=features, mode="clip")
        if n_j:
            features[:, :n_j] -= angles[:, parent_of]
        features -= feature_rest
        np.subtract(angles, prev_angles, out=turn)
        vx = inputs[:, c_vx]
        np.subtract(root_x, prev_x, out=vx)
        vx /= dt
        vy = inputs[:, c_vy]
        np.subtract(root_y, prev_y, out=vy)
        vy /= dt
        np.divide(turn[:, root], dt, out=inputs[:, c_turn])
        np.subtract(root_y, y0, out=inputs[:, c_rise])
        return angles, root_x, root_y

    worlds, bodies, roots, joints = flat_lists()
    m = 0
    turn, absolute, shifted, pos, neg, down, up, speed2 = buffers(m)
    pending = n > 0
    aligned = True  # every individual started at step 0 (so all ages equal k)
    k = 0
    while True:
        if m:
            angles, root_x, root_y = observe(bodies, roots, m, prev_angles, prev_x, prev_y, inputs, turn)
            prev_angles, prev_x, prev_y = angles, root_x, root_y
            record(k)
            features = inputs[:, :n_j + 1]
            if n_j:
                q = features[:, :n_j]
                # Direction reversals with hysteresis: a joint has turned back once it has moved
                # back by `hysteresis` from its last extreme (a joint resting at a limit wobbles
                # by less than that and does not count).
                np.greater(direction, 0.0, out=pos)
                np.less(direction, 0.0, out=neg)
                np.maximum(extreme, q, out=extreme, where=pos)
                np.minimum(extreme, q, out=extreme, where=neg)
                np.subtract(extreme, hysteresis, out=shifted)
                np.less(q, shifted, out=down)
                np.add(extreme, hysteresis, out=shifted)
                np.greater(q, shifted, out=up)
                down &= ~neg
                up &= ~pos
                pos &= down
                neg &= up
                pos |= neg  # reversals
                changes *= decay
                changes += pos
                np.copyto(direction, -1.0, where=down)
                np.copyto(direction, 1.0, where=up)
                down |= up
                np.copyto(extreme, q, where=down)
                # Summed per column over time; averaged over joints per individual at the end.
                np.abs(features, out=absolute)
                if not all_scored:
                    absolute *= scored[:, None]
                deviation += absolute
            else:
                deviation[:, 0] += np.abs(_wrap(features[:, 0])) * scored
            if use_rhythm:
                slot = age % period_steps
                rows_all = np.arange(m)
                counted = (age >= warm_steps) & scored
                if counted.any():
                    past = history[rows_all, slot]
                    here = features[counted]
                    # Elementwise only (no sum across features, whose rounding could depend on the
                    # batch), like the pose deviation: combined per individual at the end.
                    rhythm[counted, 0] += 1.0
                    rhythm[counted, 1:1 + n_f] += (here - past[counted]) ** 2
                    rhythm[counted, 1 + n_f:1 + 2 * n_f] += here
                    rhythm[counted, 1 + 2 * n_f:] += here * here
                history[rows_all, slot] = features

            vx, vy = inputs[:, c_vx], inputs[:, c_vy]
            np.multiply(vx, vx, out=speed2)
            speed2 += vy * vy
            np.abs(turn, out=turn)
            turn *= half_lengths
            fast = (speed2 > max_speed2) | (turn.max(axis=1) > max_tip_step)
            # `turn` is now |omega| * dt * half length per part (angles are exact symplectic Euler).
            if aligned:
                if k % check_every == 0:
                    fast |= _max_body_speed(builts, ids, turn, dt) > max_tip_step
            else:
                full = np.flatnonzero(age % check_every == 0)
                if len(full):
                    fast[full] |= _max_body_speed(builts, ids[full], turn[full], dt) > max_tip_step
            flipped = np.abs(features[:, n_j]) > flip_limit
            high = inputs[:, c_rise] > max_rise
            jittery = changes.max(axis=1) > max_changes if n_j else np.zeros(m, dtype=bool)
            touched = np.zeros(m, dtype=bool)
            crouched = np.zeros(m, dtype=bool)
            if len(posture_parts):
                rows = np.arange(m) if aligned and k % touch_every == 0 else (
                    np.zeros(0, int) if aligned else np.flatnonzero(age % touch_every == 0))
                if len(rows):
                    vectors = [_BODY_POSITION(builts[i].bodies[p]) for i in ids[rows] for p in posture_parts]
                    heights = np.fromiter(map(_VEC_Y, vectors), float, len(vectors)).reshape(len(rows), -1)
                    n_t = len(touch_parts)
                    if n_t:
                        reach, _ = body_parts.part_extents(touch_lengths, touch_half_widths,
                                                           angles[rows][:, touch_parts])
                        touched[rows] = ((heights[:, :n_t] - reach) <= touch_floor).any(axis=1)
                    if min_stature > 0:
                        reach, _ = body_parts.part_extents(plan.lengths[top_part], plan.widths[top_part] / 2,
                                                           angles[rows][:, top_part])
                        crouched[rows] = heights[:, n_t] + reach < min_top
            bad = fast | flipped | high | jittery | touched | crouched
            if not all_scored:
                bad &= scored
            done = age >= n_steps
            if bad.any():
                rule = np.select([fast, high, jittery, flipped, touched], [SPEED, HEIGHT, JITTER, FLIP, TOUCH], CROUCH)
                rows = np.flatnonzero(bad)
                who = ids[rows]
                cause[who] = rule[rows]
                end_step[who] = age[rows]
                end_com[who] = _centres_of_mass(builts, who, masses)
                deviation_total[who] = deviation[rows]
                rhythm_total[who] = rhythm[rows]
                scored[rows] = False
                all_scored = False
            if done.any():
                rows = np.flatnonzero(done & scored)
                who = ids[rows]
                end_step[who] = n_steps
                end_com[who] = _centres_of_mass(builts, who, masses)
                deviation_total[who] = deviation[rows]
                rhythm_total[who] = rhythm[rows]
            leaving = done | ~scored if stop_on_early_end else done
            if leaving.any():
                keep = ~leaving
                for i in ids[leaving]:
                    builts[i] = None  # free the world
                (ids, age, scored, prev_angles, prev_x, prev_y, direction, extreme, changes, deviation, rhythm,
                 history, w1, w2, inputs, hidden, motor_out) = (
                    a[keep] for a in (ids, age, scored, prev_angles, prev_x, prev_y, direction, extreme, changes,
                                      deviation, rhythm, history, w1, w2, inputs, hidden, motor_out))
                all_scored = bool(scored.all())
                m = len(ids)
                worlds, bodies, roots, joints = flat_lists()
                turn, absolute, shifted, pos, neg, down, up, speed2 = buffers(m)

        if pending and m < pool_size:
            new = []
            while m + len(new) < pool_size:
                i = take()
                if i is None:
                    pending = False
                    break
                new.append(int(i))
            if new:
                aligned = aligned and k == 0
                for i in new:
                    builts[i] = blueprint.build()
                    if not motors:
                        for joint in builts[i].joints:
                            joint.maxMotorTorque = 0.0
                new = np.array(new, dtype=int)
                com0[new] = _centres_of_mass(builts, new, masses)
                c = len(new)
                new_bodies = [b for i in new for b in builts[i].bodies]
                new_roots = [builts[i].bodies[root] for i in new]
                new_prev = np.repeat(plan.angles[None, :], c, 0)
                new_inputs = np.ones((c, inputs.shape[1]))
                new_angles, new_x, new_y = observe(new_bodies, new_roots, c, new_prev,
                                                   np.full(c, plan.centres[root, 0]),
                                                   np.full(c, plan.centres[root, 1]), new_inputs, np.empty((c, n_b)))
                zeros = np.zeros((c, n_j))
                ids, age, scored = np.concatenate([ids, new]), np.concatenate([age, np.zeros(c, int)]), \
                    np.concatenate([scored, np.ones(c, bool)])
                prev_angles = np.concatenate([prev_angles, new_angles])
                prev_x, prev_y = np.concatenate([prev_x, new_x]), np.concatenate([prev_y, new_y])
                direction, extreme, changes = (np.concatenate([a, zeros]) for a in (direction, extreme, changes))
                deviation = np.concatenate([deviation, np.zeros((c, n_j + 1))])
                rhythm = np.concatenate([rhythm, np.zeros((c, rhythm.shape[1]))])
                history = np.concatenate([history, np.zeros((c,) + history.shape[1:])])
                w1, w2 = np.concatenate([w1, all_w1[new]]), np.concatenate([w2, all_w2[new]])
                inputs = np.concatenate([inputs, new_inputs])
                hidden = np.concatenate([hidden, np.ones((c, hidden.shape[1]))])
                motor_out = np.concatenate([motor_out, np.zeros((c, motor_out.shape[1]))])
                m = len(ids)
                worlds, bodies, roots, joints = flat_lists()
                turn, absolute, shifted, pos, neg, down, up, speed2 = buffers(m)
                if k == 0:
                    record(0)
                if n_steps == 0:
                    end_step[new] = 0
                    end_com[new] = com0[new]
                    ids = ids[:0]
                    m = 0
        if m == 0:
            if pending:
                continue
            break

        control = None if control_every == 1 else (age % control_every == 0)
        if control is None or control.any():
            if clock > 0:
                phases = [2.0 * math.pi * clock * int(a) * dt for a in age]
                inputs[:, n_j + 5] = [math.sin(p) for p in phases]
                inputs[:, n_j + 6] = [math.cos(p) for p in phases]
            np.tanh(np.matmul(inputs[:, None, :], w1)[:, 0], out=hidden[:, :-1])
            out = np.tanh(np.matmul(hidden[:, None, :], w2)[:, 0])
            if angle_control:
                # The outputs are target joint angles (a share of each joint's span); the motor
                # turns towards the target, at up to its maximum speed.
                out *= spans
                out -= inputs[:, :n_j]
                out *= angle_gain
                np.clip(out, -motor_speed, motor_speed, out=out)
            else:
                out *= motor_speed
            if control is None:
                motor_out = out
            else:
                motor_out[control] = out[control]
            if n_j:
                deque(map(_SET_SPEED, joints, motor_out.ravel().tolist()), maxlen=0)
            if command_log is not None:
                command_log.append((k, ids.copy(), motor_out.copy()))
        if not n_j:
            actual = np.fromiter(map(_BODY_OMEGA, roots), float, m)
            torque = np.clip(blob_gain * (motor_out[:, 0] - actual), -blob_tau, blob_tau)
            deque(map(_BODY_TORQUE, roots, torque.tolist(), repeat(True, m)), maxlen=0)
        deque(map(_STEP, worlds, repeat(dt, m), repeat(vel_iter, m), repeat(pos_iter, m)), maxlen=0)
        age += 1
        k += 1

    del probe
    distance = end_com[:, 0] - com0[:, 0]
    per_step = deviation_total / np.maximum(end_step, 1)[:, None]
    mean_dev = np.array([float(np.mean(row[:n_j])) if n_j else 0.0 for row in per_step]) + per_step[:, n_j]
    pose_factor = np.exp(-float(evolution["pose_weight"]) * mean_dev)
    fitness = np.abs(distance) * pose_factor
    if use_rhythm:
        fitness *= rhythm_floor + (1.0 - rhythm_floor) * rhythm_of(rhythm_total, n_f)
    partial = (cause == FLIP) | (cause == JITTER) | (cause == TOUCH) | (cause == CROUCH)
    fitness[partial] *= end_step[partial] / max(n_steps, 1)
    failed = (cause == SPEED) | (cause == HEIGHT)
    fitness[failed] = float(evolution["failure_score"])
    evaluation = Evaluation(fitness, distance, pose_factor, cause, end_step * dt, end_step.copy())
    return evaluation, recording


def rhythm_of(totals: np.ndarray, n_features: int) -> np.ndarray:
    """Rhythm in [0, 1] per individual from its summed repeat statistics (see :func:`simulate`).

    ``1 - mean repeat error / (2 x total variance)``: 1 when the pose repeats exactly one clock
    period later, about 0 for a motion unrelated to its past one period ago, and 0 at rest.
    """
    out = np.zeros(len(totals))
    for i, row in enumerate(np.asarray(totals, float)):
        count = row[0]
        if count <= 0:
            continue
        sums, squares = row[1 + n_features:1 + 2 * n_features], row[1 + 2 * n_features:]
        variance = math.fsum(max(q / count - (s / count) ** 2, 0.0) for s, q in zip(sums, squares))
        error = math.fsum(row[1:1 + n_features]) / count
        if variance > 1e-8:
            out[i] = min(max(1.0 - error / (2.0 * variance), 0.0), 1.0)
    return out


def _centres_of_mass(builts: list[Built], members, masses: np.ndarray) -> np.ndarray:
    """Centre of mass (m) of each listed individual's creature, (len(members), 2)."""
    members = list(members)
    out = np.zeros((len(members), 2))
    for row, i in enumerate(members):
        centres = np.array([tuple(_BODY_CENTER(b)) for b in builts[i].bodies])
        out[row] = masses @ centres / masses.sum()
    return out


def _body_positions(builts: list[Built], members, n_b: int) -> np.ndarray:
    vectors = [_BODY_POSITION(b) for i in members for b in builts[i].bodies]
    x = np.fromiter(map(_VEC_X, vectors), float, len(vectors))
    y = np.fromiter(map(_VEC_Y, vectors), float, len(vectors))
    return np.stack([x, y], axis=1).reshape(len(members), n_b, 2)


def _max_body_speed(builts: list[Built], members, tip_turn: np.ndarray, dt: float) -> np.ndarray:
    """Per listed individual, the largest over its parts of (|v| * dt + ``tip_turn``) (m per step).

    ``tip_turn`` (len(members), B) is each part's |omega| * dt * half its length, so the result
    is its fastest point's speed times dt (``|v| + |omega| * length / 2``, see ``speed``).
    """
    members = list(members)
    vectors = [_BODY_VELOCITY(b) for i in members for b in builts[i].bodies]
    x = np.fromiter(map(_VEC_X, vectors), float, len(vectors))
    y = np.fromiter(map(_VEC_Y, vectors), float, len(vectors))
    return (np.hypot(x, y).reshape(len(members), -1) * dt + tip_turn).max(axis=1)


def evaluate(plan: Plan, genomes: np.ndarray, settings: Mapping[str, Any] | None = None,
             seconds: float | None = None) -> Evaluation:
    """Fitness and early ends of a batch of genomes (see :func:`simulate`)."""
    return simulate(plan, genomes, settings, seconds)[0]


def replay(
    skeleton: Mapping[str, Any],
    genome: np.ndarray,
    settings: Mapping[str, Any] | None = None,
    seconds: float | None = None,
    fps: float = 30.0,
) -> dict[str, Any]:
    """Replay one genome and return each bone's transform per frame.

    Frames are taken every ``steps_per_second / fps`` physics steps (which must be a whole
    number; 60 steps/s allows fps 60, 30, 20, 15, 12, 10, ...). The replay ends where the
    evolution's run of this genome ended (``end_time`` and ``cause`` say when and why): frames
    after an early end were never scored, so none is returned (the last frame is the last one
    at or before the end). Returns a dict:

    * ``time`` (F,) s; ``positions`` (F, B, 2) m, each bone's midpoint in the world (y up);
      ``angles`` (F, B) rad, each bone's direction (proximal to distal, counter-clockwise);
    * ``positions_px`` (F, B, 2) and ``angles_px`` (F, B): the same in the drawing's pixel frame
      (y down; ``angles_px`` clockwise as seen on screen), so a bone's pixels move by the rigid
      motion taking (``positions_px[0]``, ``angles_px[0]``) to frame f's;
    * ``fitness``, ``distance`` (m), ``cause`` (name), ``end_time`` (s), ``pixels_per_metre``,
      ``origin_px`` (the pixel at world (0, 0)), ``ground_y_px`` (the ground's row).
    """
    settings = full_settings(settings)
    plan = plan_creature(skeleton, settings["physics"])
    steps_per_frame = float(settings["physics"]["steps_per_second"]) / float(fps)
    if abs(steps_per_frame - round(steps_per_frame)) > 1e-9 or steps_per_frame < 1:
        raise ValueError(f"fps {fps} does not divide steps_per_second {settings['physics']['steps_per_second']}")
    every = int(round(steps_per_frame))
    evaluation, recording = simulate(plan, np.asarray(genome, float)[None], settings, seconds,
                                     record_every=every)
    frames = int(evaluation.steps[0]) // every + 1
    positions = recording["positions"][:frames, 0]
    angles = recording["angles"][:frames, 0]
    ppm = plan.pixels_per_metre
    positions_px = np.stack([plan.origin_px[0] + positions[..., 0] * ppm,
                             plan.origin_px[1] - positions[..., 1] * ppm], axis=-1)
    return {
        "time": recording["time"][:frames],
        "positions": positions,
        "angles": angles,
        "positions_px": positions_px,
        "angles_px": -angles,
        "fitness": float(evaluation.fitness[0]),
        "distance": float(evaluation.distance[0]),
        "cause": CAUSES[int(evaluation.cause[0])],
        "end_time": float(evaluation.end_time[0]),
        "pixels_per_metre": ppm,
        "origin_px": plan.origin_px.copy(),
        "ground_y_px": float(plan.origin_px[1]),
    }


def settings_json(settings: Mapping[str, Any]) -> str:
    """The full settings as canonical JSON (sorted keys), as stored in genome files."""
    return json.dumps(full_settings(settings), sort_keys=True, separators=(",", ":"))


# --------------------------------------------------------------------------------------
# Example creatures (for tests, benchmarks and demos; real ones come from skeletonize_drawing)
# --------------------------------------------------------------------------------------


def skeleton_from_points(drawing: str, points: list[tuple[float, float]], edges: list[tuple[int, int]],
                         root_edge: int, widths: list[float] | float = 12.0,
                         character_height_m: float = 1.0, height_px: float | None = None) -> dict[str, Any]:
    """A skeleton document from joint pixels (x right, y down) and undirected bones.

    Bones are oriented away from ``edges[root_edge]`` (whose first point counts as the one
    nearer the centre); ``pixels_per_metre`` makes the points' height ``character_height_m``.
    """
    widths = [float(widths)] * len(edges) if np.isscalar(widths) else [float(w) for w in widths]
    xs, ys = [p[0] for p in points], [p[1] for p in points]
    if height_px is None:
        height_px = max(max(ys) - min(ys), 1.0)
    oriented: dict[int, tuple[int, int, int | None]] = {root_edge: (*edges[root_edge], None)}
    frontier = [root_edge]
    while frontier:
        current = frontier.pop(0)
        a, b, _ = oriented[current]
        for e, (u, v) in enumerate(edges):
            if e in oriented:
                continue
            for shared in (a, b):
                if shared in (u, v):
                    other = v if u == shared else u
                    oriented[e] = (shared, other, current)
                    frontier.append(e)
                    break
    bones = []
    for e in range(len(edges)):
        a, b, parent = oriented[e]
        length = math.hypot(points[b][0] - points[a][0], points[b][1] - points[a][1])
        bones.append({"id": e, "joints": [a, b], "parent": parent, "length": length, "width": widths[e]})
    degree = [sum(i in edge for edge in edges) for i in range(len(points))]
    return {
        "format": "doodlewalk.skeleton/1",
        "drawing": drawing,
        "image": {"width": int(max(xs) + 40), "height": int(max(ys) + 40)},
        "pixels_per_metre": height_px / character_height_m,
        "character_height_m": character_height_m,
        "joints": [{"id": i, "x": float(x), "y": float(y), "degree": degree[i]} for i, (x, y) in enumerate(points)],
        "bones": bones,
        "root_bone": root_edge,
    }


def example_skeleton(kind: str) -> dict[str, Any]:
    """A small drawn creature: ``stick`` (8 bones), ``quadruped`` (6), ``twelve`` (12), ``blob`` (1)."""
    if kind == "stick":
        points = [(100, 130), (100, 60), (100, 20), (85, 180), (115, 180), (80, 230), (122, 230),
                  (65, 110), (135, 110)]
        edges = [(0, 1), (1, 2), (0, 3), (3, 5), (0, 4), (4, 6), (1, 7), (1, 8)]
        return skeleton_from_points("stick", points, edges, 0, [20, 24, 12, 10, 12, 10, 8, 8])
    if kind == "quadruped":
        points = [(60, 80), (160, 80), (185, 55), (65, 140), (90, 140), (135, 140), (160, 140)]
        edges = [(0, 1), (1, 2), (0, 3), (0, 4), (1, 5), (1, 6)]
        return skeleton_from_points("quadruped", points, edges, 0, [30, 20, 12, 12, 12, 12])
    if kind == "twelve":
        points = [(60, 90), (160, 90), (180, 65), (200, 55), (30, 75),
                  (55, 125), (50, 160), (75, 125), (80, 160), (150, 125), (145, 160), (170, 125), (178, 160)]
        edges = [(0, 1), (1, 2), (2, 3), (0, 4), (0, 5), (5, 6), (0, 7), (7, 8),
                 (1, 9), (9, 10), (1, 11), (11, 12)]
        return skeleton_from_points("twelve", points, edges, 0, [28, 14, 18, 8, 11, 9, 11, 9, 11, 9, 11, 9])
    if kind == "blob":
        return skeleton_from_points("blob", [(60, 70), (140, 80)], [(0, 1)], 0, [70], height_px=100.0)
    raise ValueError(f"unknown example creature {kind!r}")
