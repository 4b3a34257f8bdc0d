"""The motion: the best seed of a drawing chosen, replayed, and the loop cut from it; its gait measured.

The paper's authors chose, by eye, the evolved controller (of five seeds) that went far, moved
periodically and kept the drawn pose. This stage does it with a documented score, replays the
chosen genome with :mod:`doodlewalk.physics` at ``motion.fps`` and cuts a seamless loop of whole
cycles from it. Output: ``results/{drawing}/motion.json`` (``doodlewalk.motion/1``, schema
``workflow/schemas/motion.schema.yaml``).

The pose signal
    Per frame: every joint angle relative to its drawn angle (rad), the root bone's turn from
    its drawn angle (rad) and the root's height above its start in creature heights (a 1 m
    tall creature rising 5 cm: 0.05). The root's horizontal advance is root motion, not
    pose: it is left out.

Score (per seed; the seed with the highest wins)
    ``score = distance ** weight_distance * rhythm ** weight_periodicity
    * pose ** weight_pose * lasted`` where ``rhythm = periodicity_floor + (1 - periodicity_floor) *
    periodicity`` (so a motion with no period still ranks by its distance and pose, at
    ``periodicity_floor`` of a perfectly periodic one's score) and

    * ``distance`` = |the centre of mass's horizontal displacement| over the replay (to the
      run's early end, if it has one, as the fitness measures it) / the creature's body
      length (its drawn horizontal extent): body lengths;
    * ``periodicity`` in [0, 1]: the peak of the normalised autocorrelation of the pose signal
      (joint angles, cos and sin of the root turn, root height; linear trend removed) after
      the transient, at lags between ``min_period_s`` and ``max_period_s``; 0 when the
      autocorrelation has no peak there or the body is at rest (RMS motion under
      ``min_motion_rad``);
    * ``lasted`` in (0, 1]: the share of the replay before its early end (1 if it completed),
      as the fitness scales an early-ended run, so a dive that falls at once does not beat a walk;
    * ``pose`` in (0, 1]: the fitness's pose factor ``exp(-k D)`` over the whole replay:
      ``D`` the mean over frames of |root turn| + the mean |joint angle| (rad), ``k`` the
      evolution's ``pose_weight``.

    A product: halving any criterion halves the score (with weights 1); a weight of 0 ignores
    its criterion. A seed whose run ended by an exploit rule (``speed``, ``height``,
    ``jitter``) ranks after every seed that did not, whatever its score. Ties go to the
    farther seed, then the lower seed number.

The loop
    1. Transient: at least ``min_transient_s`` is dropped (the creature settles from its drawn
       pose and starts its gait). The period P comes from the autocorrelation's peak (the
       shortest lag whose peak is within 10 % of the highest, refined to a fraction of a frame
       by a parabola). The periodic part starts at the first frame s from which, for a whole
       period, every frame repeats one period later to within ``floor +
       transient_tolerance * amplitude`` (RMS over the pose coordinates; ``floor`` the 25th
       percentile over the replay of that worst-in-a-period repeat error, the best repeat the
       motion achieves; ``amplitude`` the pose signal's RMS), and no later than
       ``max_transient_fraction`` of the replay.
    2. Cut: start s anywhere in the periodic part and length L within 2 frames
       or 5 % (whichever is more; a real gait's cycles vary) of c * P for c = 1 ..
       ``max_cycles`` whole cycles; the loop's frames are s .. s + L - 1,
       so frame s + L (the frame after the last) is what playing the loop shows as frame s.
       The seam error is ``sqrt(mean over pose coordinates of (pose[s+L] - pose[s])**2 +
       ((velocity[s+L] - velocity[s]) / omega)**2)`` with ``omega = 2 pi / P`` (rad/s) so that
       a sine's position and velocity count alike (joint angles and root turn in radians, root
       height in creature heights). Of the cuts whose seam error is within a fifth of one
       frame's RMS pose change of the smallest (a difference nobody sees), the earliest start,
       then the fewest cycles, then the length nearest c * P wins.
    3. A motion that never becomes periodic (no autocorrelation peak, periodicity under
       ``min_periodicity``, or at rest) still gets a loop: one "cycle" of any length between
       ``aperiodic_loop_s`` and ``max_period_s`` (the seam of a short stretch always matches
       well, but a fraction of a second of an irregular motion, looped, looks like a
       twitch), cut by the same seam criterion from
       ``min_transient_s`` on (of equally good seams, the earliest start and then the longest
       stretch, to show as much of the motion as a seamless loop can); the reason says so.

Gait
    :mod:`doodlewalk.motion.gait` measures a chosen motion (``motion.json`` and
    ``skeleton.json``): does the drawn character stand, and does it walk?

Modules: ``settings`` (:class:`~doodlewalk.motion.settings.MotionSettings`), ``pose`` (the pose
signal), ``loops`` (the period, the transient and the loop), ``seeds`` (each seed's replay,
measures, score and the choice), ``choose`` (the motion document, and the stage from skeleton
and genome files to ``motion.json``) and ``gait`` (the gait measures).
"""
