"""A search tree on a preallocated node array, with vectorised nearest neighbour."""

from __future__ import annotations

import numpy as np

from .interfaces import Array, StateSpace


class Tree:
    """Nodes (capacity, dim) and parent indices; the root has parent -1.

    Storage doubles when full, so adding a node is amortised O(1).
    """

    def __init__(self, root: Array, capacity: int = 1024) -> None:
        root = np.asarray(root, dtype=np.float64)
        self._nodes = np.empty((max(capacity, 1), root.shape[0]))
        self._parents = np.empty(max(capacity, 1), dtype=np.int64)
        self._nodes[0], self._parents[0] = root, -1
        self.size = 1

    @property
    def nodes(self) -> Array:
        """The nodes added so far, (size, dim) (a view)."""
        return self._nodes[: self.size]

    @property
    def parents(self) -> np.ndarray:
        """Parent index of each node, (size,); -1 for the root (a view)."""
        return self._parents[: self.size]

    def add(self, q: Array, parent: int) -> int:
        """Append ``q`` with parent index ``parent``; returns the new node's index."""
        if self.size == self._nodes.shape[0]:
            self._nodes = np.concatenate([self._nodes, np.empty_like(self._nodes)])
            self._parents = np.concatenate([self._parents, np.empty_like(self._parents)])
        self._nodes[self.size], self._parents[self.size] = q, parent
        self.size += 1
        return self.size - 1

    def nearest(self, space: StateSpace, q: Array) -> tuple[int, float]:
        """Index of the node nearest to ``q`` and its distance (one vectorised pass)."""
        d = space.distances(self.nodes, q)
        i = int(np.argmin(d))
        return i, float(d[i])

    def path_to_root(self, i: int) -> Array:
        """States from node ``i`` back to the root, (k, dim)."""
        idx = []
        while i >= 0:
            idx.append(i)
            i = int(self._parents[i])
        return self._nodes[idx].copy()
