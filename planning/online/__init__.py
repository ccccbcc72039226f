"""Online planning with pomdp-py: POMCP and POUCT searching the model at each decision.

- :mod:`planning.online.settings`: the per-decision search budget (no pomdp-py
  import: scenarios are validated without it);
- :mod:`planning.online.generative`: a POMDP's tables as pomdp-py's models;
- :mod:`planning.online.seeding`: Python's global ``random`` (which pomdp-py
  draws from) seeded from a numpy stream for the duration of a call;
- :mod:`planning.online.planner`: :class:`~planning.online.planner.OnlinePlanner`,
  the belief, the search, the tree kept from one decision to the next.

Importing pomdp-py takes about 1.5 s (it imports ``scipy.stats``): only the
last three modules do.
"""
