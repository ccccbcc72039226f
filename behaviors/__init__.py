"""The py_trees executive and the composition root: nothing imports it."""
