"""The model folder's README.md for any assembly, written from the assembly and the
compiled model (deterministic text)."""

from __future__ import annotations

import math
from collections.abc import Mapping

import mujoco
import numpy as np

from ..assembly.decompose import SAMPLES, decomposition_errors, part_pieces
from ..assembly.record import Assembly, MovingPart, Placement, StaticPart
from ..units import mm_to_m
from .scene import SCENE_FILE, model_file, scene_cameras
from .spec import COLLISION_GROUP, MESHDIR, VISUAL_GROUP, free_joint_name
from .thumbnail import THUMBNAIL_FILE, THUMBNAIL_KEY


def _g(value: float, digits: int = 6) -> str:
    """A number as short text, no negative zero."""
    return f"{float(value) + 0.0:.{digits}g}"


def _vec(values: object, digits: int = 6) -> str:
    return "(" + ", ".join(_g(v, digits) for v in np.asarray(values, dtype=float).ravel()) + ")"


def _geom_counts(model: mujoco.MjModel, body: str) -> tuple[int, int, int, int]:
    """(visual, collision, collision boxes, collision meshes) geoms of a body."""
    ids = np.flatnonzero(model.geom_bodyid == model.body(body).id)
    visual = int(np.sum(model.geom_group[ids] == VISUAL_GROUP))
    coll = ids[model.geom_group[ids] == COLLISION_GROUP]
    boxes = int(np.sum(model.geom_type[coll] == mujoco.mjtGeom.mjGEOM_BOX))
    meshes = int(np.sum(model.geom_type[coll] == mujoco.mjtGeom.mjGEOM_MESH))
    return visual, len(coll), boxes, meshes


def _turn_text(quat: tuple[float, float, float, float]) -> str:
    """The rotation of a unit quaternion as 'turned A deg about (x, y, z)'."""
    q = np.asarray(quat, dtype=float) / np.linalg.norm(quat)
    q = -q if q[0] < 0 else q
    angle = 2.0 * math.atan2(float(np.linalg.norm(q[1:])), float(q[0]))
    if angle < 1e-12:
        return "not turned"
    return f"turned {_g(math.degrees(angle), 4)} deg about {_vec(q[1:] / np.linalg.norm(q[1:]), 4)}"


def _placement_text(placement: Placement) -> str:
    return (f"origin {_vec(placement.position)} mm, quaternion {_vec(placement.quat)} "
            f"({_turn_text(placement.quat)})")


def _fidelity(part: StaticPart | MovingPart) -> str:
    pieces = part_pieces(part)
    if pieces.exact:
        return "exact: the pieces' union is the collision mesh's solid"
    return (f"CoACD, within {_g(pieces.error_mm, 3)} mm (estimated two-sided Hausdorff distance, "
            f"{SAMPLES} samples per surface)")


def _keyframe_lines(assembly: Assembly, keyframes: Mapping[str, Placement]) -> list[str]:
    lines = []
    for name, placement in keyframes.items():
        line = f"- `{name}`: {_placement_text(placement)}"
        note = assembly.note(name)
        if note:
            line += f". {note[0].upper()}{note[1:]}"
        if placement == assembly.start:
            line += ". It is also the body's pose in the XML (qpos0)"
        lines.append(line + ".")
    return lines or ["None."]


def readme_text(model: mujoco.MjModel, assembly: Assembly, keyframes: Mapping[str, Placement]) -> str:
    """README.md for the folder holding ``{assembly.name}.xml``, ``scene.xml`` and ``assets/``.

    Prose comes from the assembly: its description, its note ``"model"`` (what the bodies
    and pieces are, under "Bodies and geoms") and the notes named as keyframes (why a
    keyframe is where it is)."""
    moving = assembly.moving
    free = free_joint_name(assembly)
    parts: list[StaticPart | MovingPart] = [*assembly.static, moving]
    rows = []
    for part in parts:
        what = f"free joint `{free}`" if part is moving else "static, welded to the world"
        vis, coll, boxes, meshes = _geom_counts(model, part.name)
        rows.append(f"| `{part.name}` | {what} | {vis} | {coll} ({boxes} boxes, {meshes} convex meshes) |")
    errors = decomposition_errors(assembly)
    worst = max(errors.values(), default=0.0)
    pieces_rows = [f"| `{part.name}` | {len(part_pieces(part).pieces)} | {_fidelity(part)} |"
                   for part in parts]
    overall = ("0 mm: every part's pieces are exact, so MuJoCo collides the very solids the planner\n"
               "checked with FCL." if worst == 0.0 else
               f"{_g(worst, 3)} mm (the largest over the parts): a contact MuJoCo reports, or misses,\n"
               "may be off by that much from the meshes the planner checked with FCL. The error of a\n"
               "CoACD decomposition is an estimate from surface samples; its true value can be larger\n"
               "by about the spacing of the samples.")
    cameras = scene_cameras(assembly)
    camera_lines = [f"- `{c.name}`: from {_vec(c.position, 5)} mm looking at {_vec(c.target, 5)} mm, "
                    f"fovy {_g(c.fovy, 4)} deg." for c in cameras]
    if not assembly.cameras:
        camera_lines[0] += " (The assembly names no camera; this one sees all its parts.)"
    floor = ("no floor" if assembly.floor is None else
             f"the floor is the plane z = {_g(float(mm_to_m(assembly.floor.height)))} m (geom `floor`, in "
             f"`{SCENE_FILE}`)")
    mass = moving.mass
    body = model.body(moving.name)
    first_key = next(iter(keyframes), None)
    key_snippet = (f'mujoco.mj_resetDataKeyframe(model, data, model.key("{first_key}").id)\n'
                   if first_key else "")
    description = assembly.description.strip() or f"The {assembly.name} assembly."
    note = assembly.note("model")
    model_note = f"\n{note.strip()}\n" if note else ""
    lo, hi = assembly.volume.lower, assembly.volume.upper
    return f"""# {assembly.name}: MuJoCo model

![{assembly.name}, start]({THUMBNAIL_FILE})

{description}

MuJoCo model of a removal problem: {len(assembly.static)} static part(s) welded to the world and
the moving part `{moving.name}` on a free joint, for proving a plan that takes it out.

Generated by `uv run treemission export` (`treemission.mjcf.export_model`, built with
`mujoco.MjSpec`); do not edit by hand, regenerate.

## Files

- `{model_file(assembly)}`: the assembly (compiler, default classes, assets, worldbody, keyframes).
- `{SCENE_FILE}`: includes `{model_file(assembly)}`; adds {"the floor, " if assembly.floor else ""}lights \
and the cameras {", ".join(f"`{c.name}`" for c in cameras)}.
- `{MESHDIR}/`: {model.nmesh} binary STL meshes, in metres.
- `{THUMBNAIL_FILE}`: offscreen render of the `{THUMBNAIL_KEY}` keyframe from `{cameras[0].name}`.

## Loading

```python
import mujoco

model = mujoco.MjModel.from_xml_path("{SCENE_FILE}")
data = mujoco.MjData(model)
{key_snippet}mujoco.mj_forward(model, data)
```

or look at it with `python -m mujoco.viewer --mjcf={SCENE_FILE}` (collision geoms are group
{COLLISION_GROUP}: press {COLLISION_GROUP} to show them).

## Units and frames

SI: metres, kilograms, seconds, radians (the planner works in mm; the conversion is
`treemission.units`; this README gives lengths in mm where it says so). World frame: z up;
{floor}. The working volume of the moving part's frame origin
is {_vec(lo)} to {_vec(hi)} mm.
Every body frame is its part's frame: a static body sits at its part's placement, and
the free joint's qpos is the moving part frame's origin (m) followed by its orientation
as a unit quaternion (w, x, y, z).

## Bodies and geoms

| body | joint | visual geoms | collision geoms |
|---|---|---|---|
{chr(10).join(rows)}

- Class `visual` (group {VISUAL_GROUP}): no contacts, no mass; one geom `<part>_visual` per body, the
  part's visual mesh.
- Class `collision` (group {COLLISION_GROUP}, hidden by default, margin 0): every geom is convex, since
  MuJoCo collides a mesh as its convex hull; each is one convex piece of the part's collision
  mesh (the mesh the planner checks with FCL), a box geom where the piece is a box.
{model_note}
Moving part `{moving.name}`: mass {_g(body.mass[0])} kg, centre of mass {_vec(mass.com)} mm in its frame,
principal moments {_vec(mass.inertia)} kg m^2 about axes at quaternion {_vec(mass.frame)}.
The static bodies carry no mass.

## Collision pieces and their fidelity

| part | pieces | fidelity |
|---|---|---|
{chr(10).join(pieces_rows)}

Decomposition error: {overall}

## Keyframes

The free joint's qpos per keyframe (placements of the moving part's frame, world):

{chr(10).join(_keyframe_lines(assembly, keyframes))}

## Cameras

{chr(10).join(camera_lines)}

## Licence

MIT, as the treemission project.
"""


__all__ = ["readme_text"]
