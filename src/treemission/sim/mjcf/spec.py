r"""An assembly as a :class:`mujoco.MjSpec` (what ``{assembly.name}.xml`` holds).

Layout follows the MuJoCo Menagerie: compiler, default classes, assets, worldbody,
keyframes. SI units: every length is converted from the assembly's mm with
:mod:`treemission.units`.

Composable: the default classes are nested under one class named as the model
(``{name}`` > ``{name}_visual``, ``{name}_collision``), so they clash with no other
model's ``visual`` or ``collision``; mesh files are named ``assets/{mesh}.stl`` with no
``meshdir`` (MuJoCo resolves an included file's paths from that file's folder, but drops
its meshdir), so ``{name}.xml`` loads when ``<include>``\ d from any folder and when
attached through MjSpec; no ``<size nkey>`` is written (it warns on every attach).

Bodies (names other modules rely on), all in one root frame named as the assembly, at the
identity (a free joint must be a child of the world, so the root is a frame, not a body;
moving the frame, or the frame the model is attached to, places the whole model):

- one static body per :class:`~treemission.model.assembly.StaticPart`, named as the
  part, a child of the world without joints, at the part's placement, with the explicit
  inertial of its collision solid at a density (:data:`STATIC_DENSITY` unless stated),
  so that a user who frees it gets a body MuJoCo can move;
- the moving part's body, named ``assembly.moving.name``, with a free joint named
  ``f"{moving.name}_free"`` and the part's mass properties as an explicit inertial,
  placed at the assembly's start (so qpos0 is the start).

Every body frame is its part's frame. Each part has one visual geom
``{part.name}_visual`` (class ``{name}_visual``, group 2, no contacts, no mass; the part's
visual mesh, or its collision mesh) and one collision geom per convex piece of its
decomposition (class ``{name}_collision``, group 3), named as the piece: a box geom for a
box piece (turned by a ``quat`` when not axis-aligned), a mesh geom otherwise.

The MJX variant (``mjx=True``, ``{name}_mjx.xml``) has the same bodies, keyframes and
visual geoms; its collision geoms are each part's pieces merged within
:data:`MJX_TOLERANCE` (:func:`treemission.geometry.pieces.merge_pieces`), they collide
through no contype/conaffinity bits, and an explicit ``<pair>`` joins each collision geom
of the moving part to each of every static part (the scene adds the floor's pairs). Parts that bring no pieces are
decomposed here (:func:`treemission.geometry.pieces.part_pieces`). The floor is not
part of this file: the scene adds it (:mod:`.scene`).

The driven variant (``driven=True``, ``{name}_driven.xml``) is the model plus the
driver of :mod:`.driver`: a mocap body ``{name}_driver`` welded to the moving part, and
keyframes that put the mocap body where they put the part.

Keyframes are passed in by name (``{"start": assembly.start, "goal": ...}``), each a
placement of the moving part, and written as ``{name}_{key}`` (:func:`key_name`), so two
models' keyframes never clash; each has a sphere site of the same name in the root frame
at that placement, and a goal region's box is the box site ``{name}_goal_box`` (sites in
group :data:`SITE_GROUP`). Mesh geometry is carried in ``spec.assets`` (file name ->
binary STL bytes), so the spec compiles in memory and :mod:`.export` writes the same
bytes.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass

import mujoco
import numpy as np
import trimesh

from ...assemblies.meshes import mass_properties
from ...errors import InputError
from ...geometry.pieces import fills_box, merge_pieces, part_pieces, simplify_pieces
from ...limits import OFFSCREEN_HEIGHT, OFFSCREEN_WIDTH
from ...model.assembly import (
    Assembly,
    ConvexPiece,
    Decomposition,
    MassProperties,
    MovingPart,
    OutsideBox,
    Placement,
    StaticPart,
)
from ...units import STEEL_DENSITY, mm_to_m
from .driver import DRIVEN_SUFFIX, DRIVER, driver_name
from .meshes import stl_bytes

MESHDIR = "assets"
"""The folder of the mesh files, named in each mesh's file path (no compiler meshdir)."""
VISUAL_CLASS = "visual"
"""Suffix of the visual class: ``f"{assembly.name}_{VISUAL_CLASS}"``."""
COLLISION_CLASS = "collision"
"""Suffix of the collision class: ``f"{assembly.name}_{COLLISION_CLASS}"``."""
MJX_PREFIX = "mjx_"
"""Prefix of the MJX variant's merged collision pieces (and their meshes)."""
MJX_SUFFIX = "_mjx"
"""The MJX variant's model is ``f"{assembly.name}{MJX_SUFFIX}"`` (file ``NAME_mjx.xml``, Menagerie's name)."""
STATIC_DENSITY = STEEL_DENSITY
"""kg/m^3 of a static part whose density the caller does not state (steel): its mass and
inertia are its collision mesh's at this density, so a user who frees it gets a body MuJoCo
can move."""
STATIC_MATERIAL = "steel"
"""What :data:`STATIC_DENSITY` is the density of."""
SITE_GROUP = 4
"""Group of the keyframe and goal-region sites (hidden by default in MuJoCo's viewer)."""
SITE_RGBA = (0.95, 0.85, 0.1, 0.4)
"""Yellow, for when site group 4 is switched on."""
MARKER_RADIUS_MM = 5.0
"""Radius (mm) of the sphere site that marks a keyframe's part-frame origin."""
GOAL_BOX_SUFFIX = "_goal_box"
"""The goal region's box site is ``f"{assembly.name}{GOAL_BOX_SUFFIX}"``."""
MJX_TOLERANCE = 2.0
"""mm a merged collision piece of the MJX variant may reach outside its part's collision
mesh (:func:`treemission.geometry.pieces.merge_pieces`)."""
MJX_FACE_ANGLE = 2.0 * np.pi / 16.0
"""rad between the face normals the MJX variant's pieces keep
(:func:`treemission.geometry.pieces.simplify_pieces`): a 64-gon prism becomes the
16-gon prism around it, within MJX's 20 vertices per face."""
MJX_FACE_VERTICES = 20
"""The most vertices a planar face of an MJX piece may have unsimplified (MJX warns above)."""
CONTACT_SOLREF = (0.004, 1.0)
"""Collision class solref (time constant s, damping ratio): stiffer than MuJoCo's
default (0.02, 1), twice the default 2 ms timestep, so a part dropped onto another sinks
far less into it (the README gives a measured drop)."""
VISUAL_GROUP = 2
COLLISION_GROUP = 3
VISUAL_SUFFIX = "_visual"
FREE_JOINT_SUFFIX = "_free"
FLOOR_GEOM = "floor"
"""The scene's floor plane (in ``scene.xml``, not in the model file)."""
FLOOR_MATERIAL = "groundplane"
"""The floor's material and texture, Menagerie's name."""
COLLISION_RGBA = (0.3, 0.8, 0.35, 0.5)
"""Green, for when group 3 is switched on."""

WELD_IDENTITY = np.array([0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0])
"""A weld's data holding the second body's frame on the first's: anchor (3), relpose
position (3) and quaternion (4), torquescale, unused (MuJoCo's layout; the XML writes
``relpose="0 0 0 1 0 0 0"``)."""

NAME = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.-]*")
"""What a model, body, geom or mesh name may be: it also names a file."""

REFERENCE_GRID_MM = 0.1
"""Mesh files are written relative to a reference point on this grid (mm), near the
mesh's centre: the geom's ``pos`` then prints exactly in the XML, and MuJoCo's own
recentring of the mesh adds no rounding noise to the written model."""


def key_name(assembly: Assembly, key: str) -> str:
    """A keyframe's (and its site's) name in the model: ``f"{assembly.name}_{key}"``, so two
    models' keyframes never clash (``sm465_start``)."""
    return f"{assembly.name}_{key}"


def free_joint_name(assembly: Assembly) -> str:
    """The moving body's free joint: ``f"{assembly.moving.name}_free"``."""
    return f"{assembly.moving.name}{FREE_JOINT_SUFFIX}"


@dataclass(frozen=True)
class _Classes:
    """The two default classes, for adding geoms to them."""

    visual: mujoco.MjsDefault
    collision: mujoco.MjsDefault


def class_names(assembly: Assembly) -> tuple[str, str, str]:
    """The model class and its two children: ``(name, name_visual, name_collision)``."""
    name = assembly.name
    return name, f"{name}_{VISUAL_CLASS}", f"{name}_{COLLISION_CLASS}"


def _defaults(spec: mujoco.MjSpec, assembly: Assembly, mjx: bool) -> _Classes:
    """The model class, and under it the visual class (no contacts, no mass, group 2)
    and the collision class (group 3, margin 0, stiff contacts (solref); no contype/conaffinity
    bits in the MJX variant, whose contacts are explicit pairs)."""
    top_name, visual_name, collision_name = class_names(assembly)
    top = spec.add_default(top_name, spec.default)
    visual = spec.add_default(visual_name, top)
    visual.geom.contype = 0
    visual.geom.conaffinity = 0
    visual.geom.group = VISUAL_GROUP
    visual.geom.density = 0.0
    collision = spec.add_default(collision_name, top)
    collision.geom.group = COLLISION_GROUP
    collision.geom.solref = CONTACT_SOLREF
    if mjx:
        collision.geom.contype = 0
        collision.geom.conaffinity = 0
    collision.geom.margin = 0.0
    collision.geom.gap = 0.0
    collision.geom.density = 0.0
    collision.geom.rgba = COLLISION_RGBA
    _pair_defaults(collision)
    return _Classes(visual, collision)


def _pair_defaults(collision: mujoco.MjsDefault) -> None:
    """The collision class's settings for explicit ``<pair>``s, which take none from
    their geoms: the geoms' solref, solimp, friction (sliding, torsional and rolling, each
    for both directions), margin and gap. The MJX variant's pairs (and its scene's floor
    pairs) are of this class."""
    geom = collision.geom
    collision.pair.solref = geom.solref
    collision.pair.solimp = geom.solimp
    sliding, torsional, rolling = (float(f) for f in geom.friction)
    collision.pair.friction = (sliding, sliding, torsional, rolling, rolling)
    collision.pair.margin = geom.margin
    collision.pair.gap = geom.gap


def _reference_point(mesh_mm: trimesh.Trimesh) -> np.ndarray:
    """Bounding-box centre of a mesh rounded to REFERENCE_GRID_MM; (3,) mm."""
    centre = mesh_mm.bounds.mean(axis=0)
    point: np.ndarray = np.round(centre / REFERENCE_GRID_MM) * REFERENCE_GRID_MM + 0.0
    return point


def _mesh_geom(spec: mujoco.MjSpec, body: mujoco.MjsBody, cls: mujoco.MjsDefault, name: str,
               mesh_mm: trimesh.Trimesh, **kwargs: object) -> None:
    """Add mesh asset ``name`` (STL bytes in ``spec.assets``, vertices relative to the
    reference point) and a geom of the same name placed at the reference point.

    ``mesh_mm`` is in the body frame, mm. A mesh that is not closed (a visual mesh may
    be open) gets shell inertia, which MuJoCo can compute for any surface.
    """
    ref = _reference_point(mesh_mm)
    local = trimesh.Trimesh(vertices=mesh_mm.vertices - ref, faces=mesh_mm.faces, process=False)
    file = f"{MESHDIR}/{name}.stl"
    mesh = spec.add_mesh(name=name, file=file)
    if not mesh_mm.is_watertight:
        mesh.inertia = mujoco.mjtMeshInertia.mjMESH_INERTIA_SHELL
    spec.assets = {**spec.assets, file: stl_bytes(local)}
    body.add_geom(cls, name=name, type=mujoco.mjtGeom.mjGEOM_MESH, meshname=name,
                  pos=mm_to_m(ref), **kwargs)


def _piece_geom(spec: mujoco.MjSpec, body: mujoco.MjsBody, cls: mujoco.MjsDefault, piece: ConvexPiece) -> None:
    """One collision geom for a convex piece: a box geom for a box (turned with a
    ``quat`` unless axis-aligned), else a mesh geom."""
    if not piece.is_box:
        _mesh_geom(spec, body, cls, piece.name, piece.mesh)
        return
    pos, size, quat = box_frame(piece.mesh)
    if np.allclose(quat, (1.0, 0.0, 0.0, 0.0), rtol=0.0, atol=1e-12):
        body.add_geom(cls, name=piece.name, type=mujoco.mjtGeom.mjGEOM_BOX, pos=mm_to_m(pos), size=mm_to_m(size))
    else:
        body.add_geom(cls, name=piece.name, type=mujoco.mjtGeom.mjGEOM_BOX, pos=mm_to_m(pos), size=mm_to_m(size),
                      quat=quat)


def box_frame(mesh: trimesh.Trimesh) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A box mesh (mm) as its centre (3,), half sizes (3,) (mm) and unit quaternion (4,)
    (w, x, y, z) of its axes. An axis-aligned box gets the identity. Raises
    :class:`InputError` when the mesh does not fill the box found."""
    if fills_box(mesh):
        lo, hi = (np.asarray(b, dtype=np.float64) for b in mesh.bounds)
        return (lo + hi) / 2.0, (hi - lo) / 2.0, np.array([1.0, 0.0, 0.0, 0.0])
    volume = abs(float(mesh.volume))
    to_origin, extents = trimesh.bounds.oriented_bounds(mesh)
    extents = np.asarray(extents, dtype=np.float64)
    if abs(float(np.prod(extents)) - volume) > 1e-9 * volume:
        raise InputError(f"a collision piece marked as a box is not one ({volume:g} mm^3 in a "
                         f"{float(np.prod(extents)):g} mm^3 box)")
    frame = np.linalg.inv(to_origin)
    rotation = frame[:3, :3] / np.linalg.norm(frame[:3, :3], axis=0)
    if np.linalg.det(rotation) < 0:
        rotation[:, 2] *= -1.0
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, np.ascontiguousarray(rotation).ravel())
    return frame[:3, 3].copy(), extents / 2.0, quat


def _shape_key(mesh: trimesh.Trimesh) -> bytes:
    """A mesh's vertices relative to its bounding-box centre and its faces, as bytes: equal
    for two meshes that are one shape moved (not turned) and listed in the same order."""
    vertices = np.asarray(mesh.vertices, dtype=np.float64) - mesh.bounds.mean(axis=0)
    key: bytes = np.round(vertices, 9).tobytes() + np.asarray(mesh.faces, dtype=np.int64).tobytes()
    return key


def _part_geoms(spec: mujoco.MjSpec, body: mujoco.MjsBody, part: StaticPart | MovingPart,
                pieces: tuple[ConvexPiece, ...], classes: _Classes, share: bool = False) -> None:
    """The visual geom ``{name}_visual`` (material ``name``) and the collision pieces.
    With ``share`` (the MJX variant) a mesh piece that is an earlier piece's shape moved
    takes that piece's mesh, placed by its geom's ``pos``: MJX compiles a collision
    function per pair of distinct meshes, so every mesh shared is functions saved."""
    visual = part.visual if part.visual is not None else part.collision
    _mesh_geom(spec, body, classes.visual, f"{part.name}{VISUAL_SUFFIX}", visual, material=part.name)
    shapes: dict[bytes, tuple[str, np.ndarray]] = {}
    for piece in pieces:
        if not share or piece.is_box:
            _piece_geom(spec, body, classes.collision, piece)
            continue
        key, centre = _shape_key(piece.mesh), piece.mesh.bounds.mean(axis=0)
        if key not in shapes:
            shapes[key] = (piece.name, centre)
            _piece_geom(spec, body, classes.collision, piece)
            continue
        first, first_centre = shapes[key]
        pos = _reference_point(next(p.mesh for p in pieces if p.name == first)) + (centre - first_centre)
        body.add_geom(classes.collision, name=piece.name, type=mujoco.mjtGeom.mjGEOM_MESH, meshname=first,
                      pos=mm_to_m(pos))


def _placement_pos_quat(placement: Placement) -> tuple[np.ndarray, np.ndarray]:
    """A placement as a body ``pos`` (m) and unit ``quat`` (w, x, y, z)."""
    quat = np.asarray(placement.quat, dtype=np.float64)
    return mm_to_m(placement.position), quat / np.linalg.norm(quat)


def placement_qpos(placement: Placement) -> np.ndarray:
    """Free-joint qpos (7,) of a placement of the moving part: position (m), quaternion."""
    pos, quat = _placement_pos_quat(placement)
    return np.concatenate([pos, quat])


def model_pieces(part: StaticPart | MovingPart, mjx: bool = False) -> Decomposition:
    """The collision pieces a model gives ``part``: its own pieces (or CoACD's); for the
    MJX variant merged within :data:`MJX_TOLERANCE`, and those with a face of more than
    :data:`MJX_FACE_VERTICES` vertices simplified to face normals :data:`MJX_FACE_ANGLE`
    apart (the error adds up both). A part made of boxes keeps them in the MJX variant:
    MJX compiles one collision function per pair of distinct meshes, but one for every
    box against a given mesh."""
    pieces = part_pieces(part)
    if not mjx or all(p.is_box for p in pieces.pieces):
        return pieces
    merged = merge_pieces(part.collision, pieces, MJX_TOLERANCE, f"{MJX_PREFIX}{part.name}")
    return simplify_pieces(merged, MJX_FACE_ANGLE, MJX_FACE_VERTICES)


def piece_errors(assembly: Assembly, mjx: bool = False) -> dict[str, float]:
    """Each part's stated collision-piece error (mm; 0 for exact pieces) by part name, the
    moving part last: of the model's pieces, or with ``mjx`` of the MJX variant's
    (:func:`model_pieces`). A contact between two parts' pieces may therefore reach at
    most the sum of their two errors into the meshes' gap."""
    parts: list[StaticPart | MovingPart] = [*assembly.static, assembly.moving]
    return {part.name: (0.0 if d.exact else float(d.error_mm))
            for part, d in ((part, model_pieces(part, mjx)) for part in parts)}


def static_mass(part: StaticPart, density: float = STATIC_DENSITY) -> MassProperties:
    """A static part's mass properties: its collision mesh's solid at ``density`` (kg/m^3),
    or, when that encloses no volume MuJoCo can move, its convex hull's."""
    try:
        return mass_properties(part.collision, density=density)
    except InputError:
        try:
            return mass_properties(part.collision.convex_hull, density=density)
        except InputError as exc:
            raise InputError(f"static part {part.name!r} at {density:g} kg/m^3: {exc}") from None


def _set_inertial(body: mujoco.MjsBody, mass: MassProperties) -> None:
    body.explicitinertial = True
    body.mass = float(mass.mass)
    body.ipos = mm_to_m(mass.com)
    body.iquat = np.asarray(mass.frame, dtype=np.float64) / np.linalg.norm(mass.frame)
    body.inertia = np.asarray(mass.inertia, dtype=np.float64)


def _add_body(spec: mujoco.MjSpec, root: mujoco.MjsFrame, name: str, placement: Placement) -> mujoco.MjsBody:
    """A child of the world inside the root frame (a free joint must be top level)."""
    pos, quat = _placement_pos_quat(placement)
    body = spec.worldbody.add_body(name=name, pos=pos, quat=quat)
    body.set_frame(root)
    return body


def _add_static(spec: mujoco.MjSpec, root: mujoco.MjsFrame, part: StaticPart, classes: _Classes, mjx: bool,
                density: float) -> None:
    """A static body with the explicit inertia of its part at ``density`` (it is welded
    to the world, so the mass matters only to whoever frees it)."""
    body = _add_body(spec, root, part.name, part.placement)
    _set_inertial(body, static_mass(part, density))
    _part_geoms(spec, body, part, model_pieces(part, mjx).pieces, classes, share=mjx)


def _add_moving(spec: mujoco.MjSpec, root: mujoco.MjsFrame, assembly: Assembly, classes: _Classes,
                mjx: bool) -> None:
    """The moving body with its free joint and explicit inertia, placed at the start."""
    part = assembly.moving
    body = _add_body(spec, root, part.name, assembly.start)
    _set_inertial(body, part.mass)
    body.add_freejoint(name=free_joint_name(assembly))
    _part_geoms(spec, body, part, model_pieces(part, mjx).pieces, classes, share=mjx)


def _add_pairs(spec: mujoco.MjSpec, assembly: Assembly, classes: _Classes) -> None:
    """One explicit contact pair per (moving piece, static piece) of the MJX variant, of
    the collision class (its solref, solimp, friction, margin and gap)."""
    moving = [p.name for p in model_pieces(assembly.moving, True).pieces]
    for static in assembly.static:
        for other in model_pieces(static, True).pieces:
            for mine in moving:
                spec.add_pair(name=f"{mine}-{other.name}", geomname1=mine, geomname2=other.name,
                              default=classes.collision)


def _site_names(assembly: Assembly, keyframes: Mapping[str, Placement]) -> list[str]:
    names = [key_name(assembly, k) for k in keyframes]
    return names + ([f"{assembly.name}{GOAL_BOX_SUFFIX}"] if isinstance(assembly.goal, OutsideBox) else [])


def _check_names(assembly: Assembly, keyframes: Mapping[str, Placement], mjx: bool, driven: bool = False) -> None:
    """Every name the model will hold is a valid, unique MJCF/file name."""
    parts: list[StaticPart | MovingPart] = [*assembly.static, assembly.moving]
    bodies = [assembly.name, *(p.name for p in parts)]
    if driven and driver_name(assembly) in bodies:
        raise InputError(f"a part may not be named {driver_name(assembly)!r}: the driven model's driver has that name")
    geoms: list[str] = []
    for part in parts:
        geoms += [f"{part.name}{VISUAL_SUFFIX}", *(piece.name for piece in model_pieces(part, mjx).pieces)]
    for name in (*bodies, *geoms, *keyframes):
        if not NAME.fullmatch(name):
            raise InputError(f"{name!r} cannot name a part, piece or keyframe of a MuJoCo model: use letters, digits, "
                             "'_', '.' and '-' (not first)")
    for kind, names in (("geom", [*geoms, FLOOR_GEOM]), ("keyframe", list(keyframes)),
                        ("site", _site_names(assembly, keyframes)),
                        ("material", [*bodies[1:], FLOOR_MATERIAL])):
        seen: set[str] = set()
        for name in names:
            if name in seen:
                raise InputError(f"two {kind}s of the model would both be named {name!r}; rename a part or piece")
            seen.add(name)


def _add_keyframes(spec: mujoco.MjSpec, root: mujoco.MjsFrame, assembly: Assembly,
                   keyframes: Iterable[tuple[str, Placement]], driven: bool = False) -> None:
    """One keyframe ``{assembly.name}_{key}`` per placement, and a sphere site of the same
    name in the root frame at the placement (it moves with the root; the keyframe's qpos,
    a free joint's world pose, does not). In the driven variant the keyframe puts the
    driver's mocap body at the placement too."""
    for name, placement in keyframes:
        if not isinstance(placement, Placement):
            raise InputError(f"keyframe {name!r} must be a placement of the moving part, got "
                             f"{type(placement).__name__}")
        full = key_name(assembly, name)
        pos, quat = _placement_pos_quat(placement)
        if driven:
            spec.add_key(name=full, qpos=placement_qpos(placement), mpos=pos, mquat=quat)
        else:
            spec.add_key(name=full, qpos=placement_qpos(placement))
        site = spec.worldbody.add_site(name=full, pos=pos, quat=quat, size=[float(mm_to_m(MARKER_RADIUS_MM)), 0, 0],
                                       group=SITE_GROUP, rgba=SITE_RGBA)
        site.set_frame(root)


def _add_driver(spec: mujoco.MjSpec, root: mujoco.MjsFrame, assembly: Assembly) -> None:
    """The driven variant's mocap body ``{name}_driver`` at the start (no geoms, so no
    mass and no contacts) and the weld of the same name that holds the moving part's
    frame on it (:mod:`.driver`)."""
    name = driver_name(assembly)
    body = _add_body(spec, root, name, assembly.start)
    body.mocap = True
    spec.add_equality(name=name, type=mujoco.mjtEq.mjEQ_WELD, objtype=mujoco.mjtObj.mjOBJ_BODY,
                      name1=name, name2=assembly.moving.name, solref=DRIVER.solref, solimp=DRIVER.solimp,
                      data=WELD_IDENTITY.copy())


def _add_goal_box(spec: mujoco.MjSpec, root: mujoco.MjsFrame, assembly: Assembly) -> None:
    """A goal region's box as a box site ``{assembly.name}_goal_box`` in the root frame."""
    if not isinstance(assembly.goal, OutsideBox):
        return
    lo, hi = (np.asarray(v, dtype=np.float64) for v in (assembly.goal.box.lower, assembly.goal.box.upper))
    site = spec.worldbody.add_site(name=f"{assembly.name}{GOAL_BOX_SUFFIX}", type=mujoco.mjtGeom.mjGEOM_BOX,
                                   pos=mm_to_m((lo + hi) / 2.0), size=mm_to_m((hi - lo) / 2.0),
                                   group=SITE_GROUP, rgba=SITE_RGBA)
    site.set_frame(root)


def static_densities(assembly: Assembly, densities: Mapping[str, float] | None = None) -> dict[str, float]:
    """kg/m^3 per static part: ``densities[name]`` where given, else the part's own
    ``density``, else :data:`STATIC_DENSITY`.
    Raises :class:`InputError` for a name that is no static part or a density that is not
    a positive number."""
    given = dict(densities or {})
    names = [p.name for p in assembly.static]
    unknown = sorted(set(given) - set(names))
    if unknown:
        raise InputError(f"a density is given for {unknown[0]!r}, which is no static part of {assembly.name!r}")
    for name, value in given.items():
        if not (math.isfinite(value) and value > 0.0):
            raise InputError(f"the density of {name!r} must be a positive number of kg/m^3, got {value!r}")
    own = {p.name: p.density for p in assembly.static if p.density is not None}
    return {name: float(given.get(name, own.get(name, STATIC_DENSITY))) for name in names}


def build_spec(assembly: Assembly, keyframes: Mapping[str, Placement], mjx: bool = False,
               densities: Mapping[str, float] | None = None, driven: bool = False) -> mujoco.MjSpec:
    """The assembly's model (``{assembly.name}.xml``, or with ``mjx`` the MJX variant
    ``{assembly.name}_mjx.xml``) as an MjSpec, mesh bytes in ``spec.assets`` keyed by
    their file paths (``assets/{mesh}.stl``), with one keyframe ``{assembly.name}_{key}``
    per entry of ``keyframes`` (placements of the moving part, in order). Every body and
    site lies in one frame named as the assembly, at the identity: moving it places the
    whole model. Static parts weigh their collision solid at ``densities`` (kg/m^3 by part
    name; :func:`static_densities`). Raises :class:`InputError` for names MuJoCo or a file
    system cannot take. With ``driven`` (not with ``mjx``): the driven variant
    ``{assembly.name}_driven.xml``, which adds the driver (:mod:`.driver`)."""
    if mjx and driven:
        raise ValueError("the MJX variant has no driven variant")
    _check_names(assembly, keyframes, mjx, driven)
    density = static_densities(assembly, densities)
    spec = mujoco.MjSpec()
    suffix = MJX_SUFFIX if mjx else DRIVEN_SUFFIX if driven else ""
    spec.modelname = f"{assembly.name}{suffix}"
    spec.compiler.degree = False
    spec.compiler.autolimits = True
    spec.visual.global_.offwidth = OFFSCREEN_WIDTH
    spec.visual.global_.offheight = OFFSCREEN_HEIGHT
    classes = _defaults(spec, assembly, mjx)
    parts: list[StaticPart | MovingPart] = [*assembly.static, assembly.moving]
    for part in parts:
        spec.add_material(name=part.name, rgba=part.rgba, specular=0.5, shininess=0.6)
    root = spec.worldbody.add_frame(name=assembly.name)
    for static in assembly.static:
        _add_static(spec, root, static, classes, mjx, density[static.name])
    _add_moving(spec, root, assembly, classes, mjx)
    if driven:
        _add_driver(spec, root, assembly)
    _add_keyframes(spec, root, assembly, keyframes.items(), driven)
    _add_goal_box(spec, root, assembly)
    if mjx:
        _add_pairs(spec, assembly, classes)
    return spec


_SIZE_NKEY = re.compile(r"  <size nkey=\"\d+\"/>\n\n")


def spec_xml(spec: mujoco.MjSpec) -> str:
    """``spec.to_xml()`` without the ``<size nkey>`` element MjSpec writes for keyframes
    (MuJoCo counts the keyframes itself; the element warns when the model is attached)."""
    text: str = spec.to_xml()
    return _SIZE_NKEY.sub("", text, count=1)


__all__ = [
    "COLLISION_CLASS",
    "COLLISION_GROUP",
    "FLOOR_GEOM",
    "FLOOR_MATERIAL",
    "GOAL_BOX_SUFFIX",
    "MESHDIR",
    "MJX_PREFIX",
    "MJX_SUFFIX",
    "MJX_TOLERANCE",
    "SITE_GROUP",
    "STATIC_DENSITY",
    "STATIC_MATERIAL",
    "VISUAL_CLASS",
    "VISUAL_GROUP",
    "build_spec",
    "class_names",
    "free_joint_name",
    "key_name",
    "model_pieces",
    "piece_errors",
    "placement_qpos",
    "spec_xml",
    "static_densities",
    "static_mass",
]
