"""The cylinder pre-check never changes a verdict: "apart" and "surely touching" are
certain, and everything else is left to FCL. Proven against FCL on primitives and on the
SM-465 at many poses near contact, and by identical planned paths."""

from __future__ import annotations

import itertools

import fcl
import numpy as np
import pytest
import trimesh

from treemission.collision import AssemblyChecker, CollisionSettings
from treemission.collision.cylinders import CylinderStack, enclosing_stack
from treemission.collision.separation import APART, MAY, SURE, PieceSet
from treemission.geometry.solids import MeshSolid
from treemission.geometry.sphere import rotation_from_axis
from treemission.workflow import Problem, plan


def _random_unit(rng: np.random.Generator) -> np.ndarray:
    v = rng.normal(size=3)
    return v / np.linalg.norm(v)


def test_the_stack_encloses_the_mesh_and_its_inner_cylinders_lie_inside(sm465):
    part = sm465.moving
    rng = np.random.default_rng(0)
    for margin in (0.0, 1.0, 2.5):
        mesh = part.collision if margin == 0 else part.grow(margin)
        stack = enclosing_stack(mesh, np.asarray(part.axis))
        points = np.vstack([mesh.vertices, trimesh.sample.sample_surface(mesh, 20_000, seed=1)[0]])
        z = points @ stack.axis
        r = np.linalg.norm(points - z[:, None] * stack.axis, axis=1)
        inside = np.zeros(len(points), dtype=bool)
        for z0, z1, rad in zip(stack.z0, stack.z1, stack.radius, strict=True):
            inside |= (z >= z0 - 1e-9) & (z <= z1 + 1e-9) & (r <= rad + 1e-9)
        assert inside.all(), f"{(~inside).sum()} points of the mesh (margin {margin}) outside the stack"
        # Points drawn inside the inner cylinders lie inside the solid.
        interior = MeshSolid.from_mesh(mesh)
        checked = 0
        for z0, z1, ri in zip(stack.z0, stack.z1, stack.inner, strict=True):
            if ri <= 0:
                continue
            for _ in range(60):
                h = z0 + (z1 - z0) * rng.uniform(0.001, 0.999)
                a = rng.uniform(0, 2 * np.pi)
                rr = ri * np.sqrt(rng.uniform(0, 0.998))
                p = np.array([rr * np.cos(a), rr * np.sin(a), h])
                assert interior.contains(p[None, :])[0], (z0, z1, ri, p)
                checked += 1
        assert checked > 300


def _box_piece(rng: np.random.Generator) -> trimesh.Trimesh:
    extents = rng.uniform(5, 60, size=3)
    tf = trimesh.transformations.random_rotation_matrix(rng.random(3))
    tf[:3, 3] = rng.uniform(-40, 40, size=3)
    return trimesh.creation.box(extents=extents, transform=tf)


def test_cylinder_against_convex_pieces_agrees_with_fcl():
    """APART only where FCL finds the solids apart, SURE only where it finds them touching."""
    rng = np.random.default_rng(7)
    seen = {APART: 0, MAY: 0, SURE: 0}
    for _ in range(1500):
        piece = _box_piece(rng) if rng.random() < 0.6 else trimesh.creation.cylinder(
            radius=rng.uniform(5, 40), height=rng.uniform(5, 60), sections=24,
            transform=trimesh.transformations.random_rotation_matrix(rng.random(3)))
        pieces = PieceSet({"thing": [piece]})
        radius, length = rng.uniform(3, 40), rng.uniform(5, 120)
        stack = CylinderStack(np.array([0.0, 0.0, 1.0]), np.array([-length / 2]), np.array([length / 2]),
                              np.array([radius]), np.array([radius]))
        axis = _random_unit(rng)
        position = rng.uniform(-70, 70, size=3)
        rotation = rotation_from_axis(axis)
        answer = int(pieces.classify(stack, rotation, position)[0])
        seen[answer] += 1
        cyl = fcl.CollisionObject(fcl.Cylinder(radius, length), fcl.Transform(rotation, position))
        obj = fcl.CollisionObject(fcl.Convex(np.asarray(piece.vertices), len(piece.faces),
                                             np.column_stack([np.full(len(piece.faces), 3), piece.faces]).ravel()))
        dist = fcl.distance(cyl, obj, fcl.DistanceRequest(), fcl.DistanceResult())
        if answer == APART:
            assert dist > -1e-6, "said apart, FCL says they overlap"
        if answer == SURE:
            assert dist < 1e-6, "said touching, FCL says they are apart"
    assert min(seen.values()) > 10, seen  # every answer occurs


@pytest.fixture(scope="module")
def twin_checkers(sm465, sm465_space):
    """The same checker with and without the pre-check."""
    fast = AssemblyChecker(sm465, sm465_space, CollisionSettings())
    plain = fast.fresh()
    plain._pieces = None
    assert fast._pieces is not None and fast._probe(fast.settings.clearance).stack is not None
    return fast, plain


def _near_contact_states(sm465, space, checker, rng, n):
    """States near obstacles: random states and states near the start, each walked in
    small steps until the true part's verdict flips, so both sides of contact appear."""
    start = space.from_placement(sm465.start)
    out = []
    while len(out) < n:
        q = space.sample(rng) if rng.random() < 0.5 else start + np.r_[rng.normal(0, 25, 3), 0, 0, 0]
        q[3:6] = (start[3:6] + rng.normal(0, 0.3, 3)) if rng.random() < 0.7 else _random_unit(rng)
        q[3:6] /= np.linalg.norm(q[3:6])
        step = np.r_[rng.normal(0, 1.5, 3), rng.normal(0, 0.01, 3)]
        first = checker.is_free(q)
        for _ in range(40):
            nxt = q + step
            nxt[3:6] /= np.linalg.norm(nxt[3:6])
            out.append(nxt)
            if checker.is_free(nxt) != first:
                break
            q = nxt
    return out[:n]


def test_the_precheck_gives_the_verdicts_of_fcl_near_contact(sm465, sm465_space, twin_checkers):
    fast, plain = twin_checkers
    rng = np.random.default_rng(11)
    states = _near_contact_states(sm465, sm465_space, plain, rng, 1500)
    hits = 0
    for margin in (0.0, *fast.settings.levels()):
        for q in states:
            a = fast._hits(fast._probe(margin), q)
            b = plain._hits(plain._probe(margin), q)
            assert a == b, (margin, q)
            hits += a
    probes = 1 + len(fast.settings.levels())
    assert 0.1 * probes * len(states) < hits < 0.9 * probes * len(states)
    # The pre-check settled most of the queries: FCL judged the rest.
    assert fast.counters.exact < 0.5 * plain.counters.exact


def test_motion_checks_agree(sm465, sm465_space, twin_checkers):
    fast, plain = twin_checkers
    rng = np.random.default_rng(5)
    states = _near_contact_states(sm465, sm465_space, plain, rng, 300)
    for a, b in itertools.pairwise(states):
        assert fast.is_motion_valid(a, b) == plain.is_motion_valid(a, b)


def test_planned_paths_are_identical_with_and_without_the_precheck(sm465_problem: Problem, twin_checkers):
    fast, plain = twin_checkers
    for seed in (1, 2):
        a = plan(sm465_problem, seed, checker=fast.fresh())
        b = plan(sm465_problem, seed, checker=plain.fresh())
        assert np.array_equal(a.smoothed, b.smoothed) and np.array_equal(a.raw, b.raw)


@pytest.mark.parametrize("radius", ["34", "22"])
def test_every_bearing_variant_gets_the_precheck(radius: str):
    """Every exact piece of every static part of a bearing variant gets its hull."""
    from treemission.assemblies import builtin
    from treemission.spaces import space_for

    assembly = builtin("sm465", {"bearing_radius": radius})
    checker = AssemblyChecker(assembly, space_for(assembly))
    pieces = sum(len(part.pieces.pieces) for part in assembly.static if part.pieces is not None)
    assert pieces == 83 + 6  # the case's boxes and the countershaft's prisms
    assert checker._pieces is not None and checker._pieces.piece_count == pieces
    # Every piece's vertices lie inside its own planes.
    p = checker._pieces
    for j in range(p.piece_count):
        planes = p.planes[p.plane_start[j]:p.plane_start[j + 1]]
        verts = p.vertices[p.vertex_start[j]:p.vertex_start[j + 1]]
        assert np.all(verts @ planes[:, :3].T <= planes[:, 3] + 1e-9)
