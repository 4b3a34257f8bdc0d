"""The body: a skeleton turned into a plan of parts and joints (pure geometry), and the Box2D
worlds built from it (see :mod:`doodlewalk.physics`, Body, Joints and Blob)."""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field
from typing import Any, Mapping

import numpy as np
import Box2D

from doodlewalk.skeleton import body_parts
from doodlewalk.physics.engine import CREATE_BODY, CREATE_FIXTURE, CREATE_JOINT, POLYGON_RADIUS
from doodlewalk.physics.settings import physics_settings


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
    shift = np.array([-com_x, -world_vertices[..., 1].min() + POLYGON_RADIUS])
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
        # Rotational inertia floor (see :mod:`doodlewalk.physics`, Body): Box2D's solver does not
        # converge on a tree of parts whose inertias differ by 1000:1, and a tiny part jointed
        # to a heavy one then spins at 50-100 rad/s with its motors holding still.
        self._inertia_floor = None
        fraction = float(physics["min_inertia_fraction"])
        if fraction > 0 and plan.n_bones > 1:
            probe = Box2D.b2World(gravity=self.gravity, doSleep=False)
            parts = [CREATE_BODY(probe, d) for d in self.body_defs]
            deque(map(CREATE_FIXTURE, parts, self.fixture_defs), maxlen=0)
            inertias = [part.massData.I for part in parts]  # about the body origin, its centre
            floor = fraction * max(inertias)
            if min(inertias) < floor:
                self._inertia_floor = floor

    def build(self) -> Built:
        """A fresh world with the ground and the creature as drawn."""
        world = Box2D.b2World(gravity=self.gravity, doSleep=False)
        CREATE_FIXTURE(CREATE_BODY(world, self.ground_def), self.ground_fixture)
        bodies = [CREATE_BODY(world, d) for d in self.body_defs]
        deque(map(CREATE_FIXTURE, bodies, self.fixture_defs), maxlen=0)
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
            joints.append(CREATE_JOINT(world, joint_def))
        return Built(world, bodies, joints)


def creature_weight(plan: Plan, physics: Mapping[str, Any] | None = None) -> float:
    """The creature's weight in newtons as Box2D computes it (polygon areas x density x g)."""
    built = build_world(plan, physics)
    return sum(b.mass for b in built.bodies) * float(physics_settings(physics)["gravity_m_s2"])

