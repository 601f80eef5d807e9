"""``treemission bench``: how reliable and how fast a plan is, side by side with peers.

:mod:`.rows` says what a run is and what it measured; :mod:`.campaign` which runs a
benchmark makes; :mod:`.worker` runs one; :mod:`.executors` send them to processes or a
Dask cluster; :mod:`.ompl_peer` runs OMPL on the same problem; :mod:`.report` and
:mod:`.plots` turn the rows into tables, CSV, JSON and figures.
"""
