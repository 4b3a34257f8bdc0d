"""The physics: a skeleton made physical, its controller network, and how well it walks.

One package serves the evolution (:mod:`doodlewalk.evolution`) and every later replay
(:mod:`doodlewalk.motion`), so that a genome moves the same way wherever it is simulated.
It reads no file and writes none: its input is a skeleton document (``skeleton.json``, see
:mod:`doodlewalk.formats.skeleton_json`) with the ``physics`` and ``evolution`` settings and a
batch of genomes (controller weights); its outputs are each genome's fitness and early end
(:class:`~doodlewalk.physics.simulation.Evaluation`) and, for a replay, every bone's
transform per frame.

Modules: ``settings`` (the ``physics`` and ``evolution`` settings, their defaults and the
settings stored in genome files), ``body`` (the body plan from the skeleton and the Box2D
worlds built from it), ``controller`` (the network's layout and weights), ``simulation``
(the batched simulation, early ends and fitness), ``replay`` (one genome's frames) and
``engine`` (Box2D's unbound functions, called in the inner loops).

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
    or the cost of a step. It is not enough alone: with Box2D's suggested 8 velocity
    iterations a chain of light limbs on a heavy trunk still sags though every motor holds,
    and most figures fall over from their drawn pose, so the solver runs
    ``physics.velocity_iterations`` (50) per step, for 25 % more time per step
    (``tests/benchmarks/bench_standing.py``).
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
    are the same for every limb joint, as in the paper; the trunk's joints get their own span.

Blob
    A one-bone creature has no joint. It gets one *virtual* joint instead: a motor between the
    body and a virtual pivot fixed in the world (implemented as a torque on the body,
    ``tau = clip(gain * (omega_wanted - omega), +-tau_max)`` with ``tau_max`` as for a joint
    of that bone's length), so it can roll and rock along the ground. The flip rule does
    not apply to a blob (rolling is its way of walking); the pose term uses its root angle
    wrapped to [-pi, pi].

Controller (after the paper's network)
    A feed-forward network evaluated every ``control_every`` physics steps (1: every step).
    Inputs: every joint angle relative to the drawn pose (rad), the root bone's angle
    relative to its start (rad), its height above its start (m), its velocity (vx, vy in m/s)
    and angular velocity (rad/s), a clock (sin, cos of 2 pi ``clock_hz`` t; 1 Hz by default,
    0 for none, as the paper's network has none), and a constant 1 (bias); the paper's inputs are
    the joint angles and the body's pose, the height and velocities are doodlewalk's. One hidden
    layer as wide as the output, tanh (the paper names no activation). Outputs:
    tanh, times ``motor_max_speed_rad_s``: the desired joint speeds (``motor_control: speed``, the
    paper's); or, with ``motor_control: angle`` (the default), target joint angles as a share of
    each joint's span, which the motor turns towards at ``angle_gain_per_s`` x the angle still to
    go, up to ``motor_max_speed_rad_s``. Joints whose child is on the trunk (no limb, see
    :mod:`doodlewalk.skeleton.body_parts`) get ``trunk_joint_range_rad``, not ``joint_range_rad``.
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
    * ``rest``: the root advanced less than ``rest_distance_fraction`` of the body's size over
      the last ``rest_seconds`` (checked at each multiple of it; by default 0.15 in 3 s, a fifth
      of a walking pace): the body stands, sways or creeps, its distance is about what it will
      be, so the run ends there, scored as it stands (no penalty).
    * ``lag``: at ``lag_checks`` times spread evenly over the run, the root had advanced less
      than the previous generation's ``lag_quantile`` of the advance at that time (the
      evolution passes these thresholds; the first generation and a replay have none). Scored
      like a flip. The median stopping rule of hyperparameter search (Google Vizier): a run so
      far behind most likely ranks in the lower part of its generation, so its last steps are
      not simulated; the evolution's best is never such a run.
    * With a clock and ``rhythm_floor`` < 1, the fitness is also scaled by ``rhythm_floor + (1 -
      rhythm_floor) x rhythm`` (:func:`~doodlewalk.physics.simulation.rhythm_of`).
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
    be pooled (:func:`~doodlewalk.physics.simulation.simulate`'s ``take``): a genome starts
    when another's run ends, and each individual counts its own steps, so when it started
    changes nothing either.
"""
