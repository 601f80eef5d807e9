"""Frozen records of a removal problem, no I/O: the assembly, its parts and placements,
goals, volume, floor, cameras (:mod:`.assembly`)."""
