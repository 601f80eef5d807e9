"""A search tree on a preallocated node array, with vectorised nearest neighbour."""

from __future__ import annotations

import numpy as np

from .protocol import Array, StateSpace


class Tree:
    """Nodes (capacity, dim) and parent indices; the root has parent -1.

    Storage doubles when full, so adding a node is amortised O(1).
    """

    def __init__(self, root: Array, capacity: int = 1024) -> None:
        root = np.asarray(root, dtype=np.float64)
        self._nodes = np.empty((max(capacity, 1), root.shape[0]))
        self._parents = np.empty(max(capacity, 1), dtype=np.int64)
        self._removed = np.zeros(max(capacity, 1), dtype=bool)
        self._checked = np.zeros(max(capacity, 1), dtype=bool)
        self._nodes[0], self._parents[0] = root, -1
        self._checked[0] = True
        self.size = 1
        self.removed_count = 0

    @property
    def nodes(self) -> Array:
        """The nodes added so far, (size, dim) (a view)."""
        return self._nodes[: self.size]

    @property
    def parents(self) -> np.ndarray:
        """Parent index of each node, (size,); -1 for the root (a view)."""
        return self._parents[: self.size]

    def add(self, q: Array, parent: int, checked: bool = True) -> int:
        """Append ``q`` with parent index ``parent``; returns the new node's index.
        ``checked``: whether the motion from the parent has been checked."""
        if self.size == self._nodes.shape[0]:
            self._nodes = np.concatenate([self._nodes, np.empty_like(self._nodes)])
            self._parents = np.concatenate([self._parents, np.empty_like(self._parents)])
            self._removed = np.concatenate([self._removed, np.zeros_like(self._removed)])
            self._checked = np.concatenate([self._checked, np.zeros_like(self._checked)])
        i = self.size
        self._nodes[i], self._parents[i] = q, parent
        self._removed[i], self._checked[i] = False, checked
        self.size += 1
        return i

    def edge_checked(self, i: int) -> bool:
        """Whether the motion from node ``i``'s parent to it has been checked (the root: True)."""
        return bool(self._checked[i])

    def mark_checked(self, i: int) -> None:
        """Record that the motion from node ``i``'s parent to it is free."""
        self._checked[i] = True

    def remove_subtree(self, i: int) -> int:
        """Remove node ``i`` (not the root) and everything grown from it; returns how
        many nodes went. Removed nodes stay in the arrays but are never nearest again."""
        if i == 0:
            raise ValueError("the root of a tree cannot be removed")
        n = self.size
        gone = np.zeros(n, dtype=bool)
        gone[i] = True
        parents = self._parents[:n]
        for j in range(i + 1, n):  # a child is always added after its parent
            gone[j] = gone[parents[j]]
        fresh = gone & ~self._removed[:n]
        self._removed[:n] |= gone
        count = int(np.count_nonzero(fresh))
        self.removed_count += count
        return count

    @property
    def live(self) -> int:
        """Nodes not removed."""
        return self.size - self.removed_count

    def nearest(self, space: StateSpace, q: Array) -> tuple[int, float]:
        """Index of the live node nearest to ``q`` and its distance (one vectorised pass)."""
        d = space.distances(self.nodes, q)
        if self.removed_count:
            d = np.where(self._removed[: self.size], np.inf, d)
        i = int(np.argmin(d))
        return i, float(d[i])

    def path_to_root(self, i: int) -> Array:
        """States from node ``i`` back to the root, (k, dim)."""
        idx = []
        while i >= 0:
            idx.append(i)
            i = int(self._parents[i])
        return self._nodes[idx].copy()
