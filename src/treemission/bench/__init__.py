"""``treemission bench``: how reliable and how fast a plan is, planner by planner (any
of :data:`treemission.planning.PLANNERS`, OMPL's among them).

:mod:`.rows` says what a run is and what it measured; :mod:`.campaign` which runs a
benchmark makes; :mod:`.worker` runs one through the workflow's ``plan``;
:mod:`.executors` send them to processes or a Dask cluster; :mod:`.report` and
:mod:`.plots` turn the rows into tables, CSV, JSON and figures.
"""
