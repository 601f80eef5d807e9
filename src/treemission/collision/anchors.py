"""Lower bounds on a moving part's clearance along one motion, from states measured on it.

The clearance of a state (mm: the part's distance to the nearest obstacle) changes no
faster than the part's points move. On a motion a -> b along which no point moves more
than ``sweep`` mm in all (:func:`~treemission.spaces.sweep_bound`), and which moves at
constant speed in the motion parameter t in [0, 1] (linear in position, SLERP or a
great circle in orientation), no point moves more than ``sweep * |t - t'|`` between the
states at t and t'. So once the clearances ``c_k`` at some parameters ``t_k`` are known,
the state at t keeps at least ``max_k (c_k - sweep * |t - t_k|)``.

The checker asks this bound before it measures a sample against a margin: where the
bound already exceeds the margin, the measurement could only have said "passes", so it
is skipped. Where the bound is above 0, the part touches nothing on the stretch back to
the measured state, which lay inside nothing: so it lies inside nothing either, and
FCL's distance alone measures it. The verdicts are those of measuring every sample in
full; only the work is less.
"""

from __future__ import annotations

SLACK = 1e-9
"""Relative slack (of the margin and the sweep) a bound must exceed a margin by before a
sample counts as passing unmeasured: it covers the rounding of the measured distances."""


class Anchors:
    """The measured clearances along one motion (see the module docstring).

    ``sweep``: mm, the bound on any point's travel over the whole motion."""

    def __init__(self, sweep: float) -> None:
        self.sweep = sweep
        self._ts: list[float] = []
        self._cs: list[float] = []

    def add(self, t: float, clearance: float) -> None:
        """Record that the state at parameter ``t`` keeps ``clearance`` mm."""
        if clearance > 0.0:
            self._ts.append(t)
            self._cs.append(clearance)

    def bound(self, t: float) -> float:
        """mm: a lower bound on the clearance of the state at parameter ``t`` (-inf when
        nothing measured bounds it)."""
        best = -float("inf")
        sweep = self.sweep
        for tk, ck in zip(self._ts, self._cs, strict=True):
            low = ck - sweep * abs(t - tk)
            if low > best:
                best = low
        return best

    def proves(self, low: float, margin: float) -> bool:
        """True when a lower bound ``low`` (mm, from :meth:`bound`) proves a clearance
        of more than ``margin`` mm."""
        return low > margin + SLACK * (margin + self.sweep)

    def __len__(self) -> int:
        return len(self._ts)


__all__ = ["SLACK", "Anchors"]
