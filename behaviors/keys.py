"""Blackboard keys of the executive (absolute names) and who may read or write them.

=========================  ===========================  ==============================
key                        written by                   read by
=========================  ===========================  ==============================
``/percept/observation``   Perceive                     Update belief
``/percept/seen``          Perceive                     (log, display)
``/percept/grasp_points``  Perceive                     motion leaves
``/belief/vector``         Update belief (runner init)  Goal guard, Plan
``/belief/note``           Update belief                (log)
``/plan/action``           Plan (runner init: None)     Update belief, dispatch guards,
                                                        motion leaves
``/plan/steps``            Plan (runner init: 0)        Budget guard
``/episode/outcome``       guards, motion leaves,       (runner)
                           Score removal
``/episode/reason``        same                         (runner)
``/truth/basket_before``   Count basket                 Score removal
``/truth/removed``         Score removal                (log)
=========================  ===========================  ==============================

``/truth/*`` is ground truth: no planner-side behaviour (Perceive, Update
belief, guards, Plan) registers it, so py_trees refuses them access.
"""

OBSERVATION = "/percept/observation"
SEEN = "/percept/seen"
GRASP_POINTS = "/percept/grasp_points"
BELIEF = "/belief/vector"
BELIEF_NOTE = "/belief/note"
ACTION = "/plan/action"
PLAN_STEPS = "/plan/steps"
OUTCOME = "/episode/outcome"
REASON = "/episode/reason"
BASKET_BEFORE = "/truth/basket_before"
REMOVED = "/truth/removed"

ALL = (
    OBSERVATION,
    SEEN,
    GRASP_POINTS,
    BELIEF,
    BELIEF_NOTE,
    ACTION,
    PLAN_STEPS,
    OUTCOME,
    REASON,
    BASKET_BEFORE,
    REMOVED,
)
