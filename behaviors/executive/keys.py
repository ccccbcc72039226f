"""Blackboard keys of the executive (absolute names) and who may read or write them.

=========================  ===========================  ==============================
key                        written by                   read by
=========================  ===========================  ==============================
``/percept/observation``   Perceive                     Update belief
``/percept/seen``          Perceive                     (log, display)
``/percept/grasp_points``  Perceive                     motion leaves
``/percept/stray``         Perceive                     (log)
``/percept/failed_grasps`` Perceive                     Perceive (``regrasp``)
``/percept/cloth_centres`` Perceive                     the leave leaf
``/belief/vector``         Update belief (runner init)  Goal guard, Plan
``/belief/note``           Update belief                (log)
``/plan/action``           Plan (runner init: None)     Update belief, dispatch guards,
                                                        motion leaves
``/plan/steps``            Plan (runner init: 0)        Budget guard
``/episode/outcome``       guards, motion leaves;       (runner)
                           the runner (scoring)
``/episode/reason``        same                         (runner)
=========================  ===========================  ==============================

Ground truth is not on the blackboard at all: only the episode runner (the
referee, ``behaviors.episodes.episode``) reads the twin's truth, after each planning
step, to score it; no behaviour of the tree calls ``ground_truth``.
"""

OBSERVATION = "/percept/observation"
SEEN = "/percept/seen"
GRASP_POINTS = "/percept/grasp_points"
#: ``(stray_seen, stray_area_m2)``: cloth on the table outside both areas.
STRAY = "/percept/stray"
#: area → xy (metres) of the grasps there after which no count changed.
FAILED_GRASPS = "/percept/failed_grasps"
#: area → xy (metres) of the centre of the cloth counted there.
CLOTH_CENTRES = "/percept/cloth_centres"
BELIEF = "/belief/vector"
BELIEF_NOTE = "/belief/note"
ACTION = "/plan/action"
PLAN_STEPS = "/plan/steps"
OUTCOME = "/episode/outcome"
REASON = "/episode/reason"

ALL = (
    OBSERVATION,
    SEEN,
    GRASP_POINTS,
    STRAY,
    FAILED_GRASPS,
    CLOTH_CENTRES,
    BELIEF,
    BELIEF_NOTE,
    ACTION,
    PLAN_STEPS,
    OUTCOME,
    REASON,
)
