"""The model folder's README.md for any assembly, written from the assembly and the
compiled model (deterministic text)."""

from __future__ import annotations

import math
from collections.abc import Mapping
from importlib import resources

import mujoco
import numpy as np

from ...geometry.pieces import decomposition_errors, part_pieces
from ...limits import MAX_DRIVE_SPEED
from ...model.assembly import Assembly, MovingPart, Placement, StaticPart
from ...units import mm_to_m
from .contact import drop_test
from .driver import DRIVER, LAG_BOUND_S, driver_name, tracking_bound_mm
from .scene import (
    DRIVEN_SCENE_FILE,
    INTEGRATOR_OPTION,
    MJX_OPTION,
    MJX_SCENE_FILE,
    NO_FLOOR_OPTION,
    SCENE_FILE,
    model_file,
    scene_cameras,
)
from .spec import (
    COLLISION_GROUP,
    CONTACT_SOLREF,
    GOAL_BOX_SUFFIX,
    MESHDIR,
    MJX_FACE_VERTICES,
    MJX_TOLERANCE,
    SITE_GROUP,
    STATIC_DENSITY,
    STATIC_MATERIAL,
    VISUAL_GROUP,
    class_names,
    free_joint_name,
    key_name,
    model_pieces,
    piece_errors,
    static_densities,
)
from .thumbnail import THUMBNAIL_KEY, thumbnail_file

MUJOCO_NEEDED = "3.3.6"
"""The oldest MuJoCo the folder is written for: the project's own lower bound (pyproject),
which ``tests/mujoco_lowest.py`` loads and steps every committed XML with. The README
states it beside the version that wrote the folder (``mujoco.__version__`` at export)."""



def _data(name: str) -> str:
    """A text file of the package's ``data`` folder."""
    return (resources.files(__package__) / "data" / name).read_text(encoding="utf-8")


def license_text() -> str:
    """The folder's LICENSE: MIT, as the treemission project (``data/LICENSE``)."""
    return _data("LICENSE")


def changelog_text() -> str:
    """The folder's CHANGELOG.md: the folder format's changes (``data/CHANGELOG.md``)."""
    return _data("CHANGELOG.md")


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
    return (f"within {_g(pieces.error_mm, 3)} mm (a rigorous bound of the two-sided Hausdorff distance between "
            f"the pieces and the mesh)")


def _keyframe_lines(assembly: Assembly, keyframes: Mapping[str, Placement]) -> list[str]:
    lines = []
    for name, placement in keyframes.items():
        line = f"- `{key_name(assembly, name)}`: {_placement_text(placement)}"
        note = assembly.note(name)
        if note:
            line += f". {note[0].upper()}{note[1:]}"
        if placement == assembly.start:
            line += ". It is also the body's pose in the XML (qpos0)"
        lines.append(line + ".")
    return lines or ["None."]


def _pair_count(model: mujoco.MjModel, body: str) -> int:
    """Candidate geom pairs between ``body`` and every other body: the explicit pairs
    when the model has them, else the colliding geoms (contype/conaffinity) of the body
    times those of other bodies that pass the bit test (static bodies welded together
    never pair with each other, so only the moving body's pairs are left)."""
    if model.npair:
        return int(model.npair)
    bid = model.body(body).id
    mine = [g for g in range(model.ngeom) if model.geom_bodyid[g] == bid]
    others = [g for g in range(model.ngeom) if model.geom_bodyid[g] != bid]
    ct, ca = model.geom_contype, model.geom_conaffinity
    return sum(1 for a in mine for b in others if (ct[a] & ca[b]) or (ct[b] & ca[a]))


def _static_mass_lines(model: mujoco.MjModel, assembly: Assembly,
                       densities: Mapping[str, float] | None) -> list[str]:
    given = set(densities or {})
    lines = []
    for part, density in zip(assembly.static, static_densities(assembly, densities).values(), strict=True):
        body = model.body(part.name)
        source = ("stated by the caller" if part.name in given else "the problem's" if part.density is not None
                  else f"{STATIC_MATERIAL}, the default")
        lines.append(f"- `{part.name}`: {_g(body.mass[0])} kg ({_g(density)} kg/m^3, {source}), principal moments "
                     f"{_vec(body.inertia)} kg m^2.")
    return lines


def _driver_section(assembly: Assembly, keyframes: Mapping[str, Placement]) -> str:
    """The README's section on the driven variant (:mod:`.driver`)."""
    driver, moving = driver_name(assembly), assembly.moving.name
    key = key_name(assembly, next(iter(keyframes))) if keyframes else None
    reset = (f'mujoco.mj_resetDataKeyframe(model, data, model.key("{key}").id)  # part and driver at {key}\n'
             if key else "")
    tau, ratio = DRIVER.solref
    return f"""## Driver

`{DRIVEN_SCENE_FILE}` includes `{model_file(assembly, driven=True)}`: the model plus a mocap body `{driver}`
(no geoms, so no mass and no contacts) and a weld of the same name that holds the frame of
`{moving}` on the mocap body's frame (relpose the identity, solref ({_g(tau)}, {_g(ratio)}), solimp
{_vec(DRIVER.solimp)}). The scene's timestep is {_g(DRIVER.timestep * 1e3)} ms, so the weld's time constant is
twice it, the stiffest MuJoCo allows. Every keyframe puts the mocap body where it puts
the part, so a keyframe holds the part still. To make the part follow a motion, against
gravity and contacts, set the mocap pose (world frame: metres, quaternion w, x, y, z) each step:

```python
import mujoco

model = mujoco.MjModel.from_xml_path("{DRIVEN_SCENE_FILE}")
data = mujoco.MjData(model)
{reset}driver = model.body("{driver}").mocapid[0]
for pos, quat in poses:  # the part frame's commanded pose, one per step
    data.mocap_pos[driver] = pos
    data.mocap_quat[driver] = quat
    mujoco.mj_step(model, data)
```

A mocap body has no velocity, so the weld's damping holds the part back: it lags the
command by a few milliseconds of motion. Stated error, which treemission's tests hold the
driver to on planned paths: while the command moves no point of the part faster than v mm/s
(up to {_g(MAX_DRIVE_SPEED)}), no point of the part
lies farther than {_g(LAG_BOUND_S * 1e3)} ms x v + {_g(tracking_bound_mm(0.0))} mm from where the command puts it
({_g(tracking_bound_mm(100.0))} mm at 100 mm/s), from a start at rest at the first commanded pose.
`treemission drive` plays a planned path this way and reports the largest tracking error and the
deepest penetration. In another scene, keep the timestep at {_g(DRIVER.timestep * 1e3)} ms or less: at a larger
one MuJoCo raises the weld's time constant to twice the timestep, and the part lags more.
"""


def readme_text(model: mujoco.MjModel, mjx_model: mujoco.MjModel, assembly: Assembly,
                keyframes: Mapping[str, Placement], densities: Mapping[str, float] | None = None) -> str:
    """README.md for the folder holding ``{assembly.name}.xml``, ``scene.xml``, their MJX
    variants and ``assets/``; ``model`` and ``mjx_model`` are the two scenes compiled.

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
    key_snippet = (f'mujoco.mj_resetDataKeyframe(model, data, model.key("{key_name(assembly, first_key)}").id)\n'
                   if first_key else "")
    last_key = list(keyframes)[-1] if keyframes else None
    example_key = key_name(assembly, last_key) if last_key else None
    description = assembly.description.strip() or f"The {assembly.name} assembly."
    note = assembly.note("model")
    model_note = f"\n{note.strip()}\n" if note else ""
    lo, hi = assembly.volume.lower, assembly.volume.upper
    top, visual_class, collision_class = class_names(assembly)
    name, thumb = assembly.name, thumbnail_file(assembly.name)
    mjx_rows = [f"| `{part.name}` | {len(part_pieces(part).pieces)} | {len(model_pieces(part, True).pieces)} |"
                for part in parts]
    moving_pieces = model_pieces(moving, True).pieces[0].name.rsplit("_", 1)[0] + "_"
    mjx_error = max(piece_errors(assembly, mjx=True).values())
    mesh_pieces = [g for g in range(mjx_model.ngeom) if mjx_model.geom_group[g] == COLLISION_GROUP
                   and mjx_model.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH]
    mjx_pieces, mjx_meshes = len(mesh_pieces), len({int(mjx_model.geom_dataid[g]) for g in mesh_pieces})
    drop = drop_test(assembly)
    mjx_file = model_file(assembly, True)
    at_start = ", ".join(f"`{key_name(assembly, k)}`" for k, v in keyframes.items() if v == assembly.start) or "none"
    elsewhere = ", ".join(f"`{key_name(assembly, k)}`" for k, v in keyframes.items() if v != assembly.start) or "none"
    gravity = ("" if assembly.floor is not None else
               f"\nThere is no floor, so `{SCENE_FILE}` and `{MJX_SCENE_FILE}` switch gravity off "
               f"(`<option {NO_FLOOR_OPTION}/>`): nothing holds the free part up.\n")
    goal_box = (f" and the box site `{name}{GOAL_BOX_SUFFIX}`, the goal region's box the part must end wholly outside"
                if f"{name}{GOAL_BOX_SUFFIX}" in {model.site(i).name for i in range(model.nsite)} else "")
    site_recipe = ("" if example_key is None else f"""
After moving the root, put the part at a keyframe's pose from that keyframe's site:

```python
mujoco.mj_kinematics(model, data)  # the sites' world poses
site = data.site("{example_key}")
qpos = np.concatenate([site.xpos, np.zeros(4)])
mujoco.mju_mat2Quat(qpos[3:], site.xmat)
data.joint("{free}").qpos = qpos  # with a prefix: data.joint("a_{free}"), data.site("a_{example_key}")
```
""")
    return f"""# {assembly.name}: MuJoCo model

![{assembly.name}, start]({thumb})

{description}

MuJoCo model of a removal problem: {len(assembly.static)} static part(s) welded to the world and
the moving part `{moving.name}` on a free joint, for proving a plan that takes it out.

Generated by `uv run treemission export` (`treemission.sim.mjcf.export_model`, built with
`mujoco.MjSpec`); do not edit by hand, regenerate.

## Files

- `{model_file(assembly)}`: the assembly (compiler, default classes, assets, worldbody, keyframes).
- `{SCENE_FILE}`: includes `{model_file(assembly)}`; adds {"the floor, " if assembly.floor else ""}lights \
and the cameras {", ".join(f"`{c.name}`" for c in cameras)}.
- `{mjx_file}`, `{MJX_SCENE_FILE}`: the variant for MJX and MuJoCo Warp (below).
- `{model_file(assembly, driven=True)}`, `{DRIVEN_SCENE_FILE}`: the driven variant, whose mocap body moves the
  part (below).
- `{MESHDIR}/`: binary STL meshes of the variants, in metres.
- `{thumb}`: offscreen render of the `{THUMBNAIL_KEY}` keyframe from `{cameras[0].name}`.
- `LICENSE`, `CHANGELOG.md`.

Tested with MuJoCo {mujoco.__version__} (the version that wrote this folder). Lowest supported:
MuJoCo {MUJOCO_NEEDED} (treemission's own lower bound; its tests load and step every XML of the
committed folder with it).

## Loading

```python
import mujoco

model = mujoco.MjModel.from_xml_path("{SCENE_FILE}")
data = mujoco.MjData(model)
{key_snippet}mujoco.mj_forward(model, data)
```

or look at it with `python -m mujoco.viewer --mjcf={SCENE_FILE}` (collision geoms are group
{COLLISION_GROUP}: press {COLLISION_GROUP} to show them).

## Using it in another scene

`{model_file(assembly)}` holds no floor, light, camera or global option (the scenes set
`<option {INTEGRATOR_OPTION}/>`, Menagerie's choice; an option in the model file would be
ignored when attached, with a warning on MuJoCo 3.3.6). Every body and site lies
in one frame `{name}` at the origin: moving that frame places the whole model.
Its default classes are `{top}` and, nested under it, `{visual_class}` and `{collision_class}`,
and its keyframes are named `{name}_...`, so two treemission models, or a robot, load together
without a clash. Mesh files are named `{MESHDIR}/...` relative to the model file with no compiler
`meshdir` (MuJoCo resolves an included file's paths from its own folder but ignores its meshdir).

- Include, in place (the folder's `{SCENE_FILE}` does this): `<include file="path/to/{model_file(assembly)}"/>`
  directly under `<mujoco>`. An include cannot move it; attach it to move it.
- Attach in XML, as many copies as wanted, each with its own prefix:

  ```xml
  <asset><model name="{name}" file="path/to/{model_file(assembly)}"/></asset>
  <worldbody>
    <frame pos="0.5 0 0.8" quat="0.7071068 0 0 0.7071068"><attach model="{name}" prefix="a_"/></frame>
  </worldbody>
  ```

- Attach through MjSpec:

  ```python
  spec = mujoco.MjSpec.from_file("robot.xml")
  frame = spec.worldbody.add_frame(pos=[0.5, 0, 0.8])
  spec.attach(mujoco.MjSpec.from_file("{model_file(assembly)}"), prefix="a_", frame=frame)
  model = spec.compile()
  ```

What holds after the root is moved (by the frame it is attached to, or by editing the
`{name}` frame): every static body and site moves with it, and so does the free part's
pose in the XML (qpos0, `mj_resetData`), which is the start. So does every keyframe at the
start ({at_start}): it is written without a qpos of its own, and MuJoCo fills
it with qpos0. Any other keyframe ({elsewhere}) holds the free joint's qpos,
which is the body's world pose, and MuJoCo copies keyframes unchanged when attaching
(prefixing their names): it puts the part where it would be with the root at the origin,
not relative to a moved root. Each keyframe therefore has a site of the same name (group
{SITE_GROUP}) at the pose it gives the part frame, which does move with the root.
{site_recipe}
## Units and frames

SI: metres, kilograms, seconds, radians (the planner works in mm; the conversion is
`treemission.units`; this README gives lengths in mm where it says so). World frame: z up;
{floor}. The working volume of the moving part's frame origin
is {_vec(lo)} to {_vec(hi)} mm.
{gravity}
Every body frame is its part's frame: a static body sits at its part's placement, and
the free joint's qpos is the moving part frame's origin (m) followed by its orientation
as a unit quaternion (w, x, y, z).

Every scene sets `<option {INTEGRATOR_OPTION}/>`.

## Bodies and geoms

| body | joint | visual geoms | collision geoms |
|---|---|---|---|
{chr(10).join(rows)}

- Class `{visual_class}` (group {VISUAL_GROUP}): no contacts, no mass; one geom `<part>_visual` per body, the
  part's visual mesh.
- Class `{collision_class}` (group {COLLISION_GROUP}, hidden by default, margin 0): every geom is convex, since
  MuJoCo collides a mesh as its convex hull; each is one convex piece of the part's collision
  mesh (the mesh the planner checks with FCL), a box geom where the piece is a box.
  {_pair_count(model, moving.name)} candidate geom pairs (the moving part's collision geoms against every other
  body's and the floor; the static bodies are welded together and never pair).
{model_note}
Moving part `{moving.name}`: mass {_g(body.mass[0])} kg, centre of mass {_vec(mass.com)} mm in its frame,
principal moments {_vec(mass.inertia)} kg m^2 about axes at quaternion {_vec(mass.frame)}.

The static bodies are welded to the world, so their mass moves nothing; it is there so that a
user who frees one (gives it a joint) gets a body MuJoCo can move. Each is its collision solid
at a uniform density (the problem's for each part, else {_g(STATIC_DENSITY)} kg/m^3, {STATIC_MATERIAL}):

{chr(10).join(_static_mass_lines(model, assembly, densities))}

## Collision pieces and their fidelity

| part | pieces | fidelity |
|---|---|---|
{chr(10).join(pieces_rows)}

Decomposition error: {overall}

## Contacts

The collision class sets solref {_vec(CONTACT_SOLREF)} (time constant s, damping ratio), stiffer than
MuJoCo's default (0.02, 1) and twice the default 2 ms timestep. Measured: the moving part,
dropped alone onto a floor plane at {_g(drop.speed, 3)} m/s in its start orientation, sinks
{_g(drop.sink_mm, 3)} mm into it (with MuJoCo's default solref: {_g(drop.default_sink_mm, 3)} mm; with these
settings and a {_g(drop.fine_timestep * 1e3, 3)} ms timestep: {_g(drop.fine_sink_mm, 3)} mm). That is for simulating
with the model. A clearance
check needs no contact settings at all: treemission's verification replays poses
kinematically and reads MuJoCo's signed distances and penetration depths, which solref,
solimp and the timestep do not change; margin and gap are 0 so every contact MuJoCo
reports is a real overlap of the convex pieces.

## MJX variant

`{MJX_SCENE_FILE}` includes `{mjx_file}`, for MJX and MuJoCo Warp, which pay for every
candidate geom pair: the same bodies, keyframes and visual geoms, but each part's
collision pieces merged (`treemission.geometry.pieces.merge_pieces`) while the merged hulls
stay within {_g(MJX_TOLERANCE)} mm of the part, then pieces with a planar face of more than
{MJX_FACE_VERTICES} vertices wrapped in fewer faces (`simplify_pieces`, whose exact overshoot
adds to the error): largest error {_g(mjx_error, 3)} mm. Each part's error is a rigorous upper
bound (its own pieces' error, plus the largest bound of a merged hull's surface outside the
union of the original pieces, plus the overshoot), measured as the two-sided surface distance
of the README's other errors (so a pocket enclosed inside the part that a merged hull filled
would not count). It is for simulation, not for proofs; a part made only of boxes
keeps them, since MJX compiles one collision function for every box against a given mesh,
and pieces of one part that are one shape moved share one mesh ({mjx_meshes} meshes for
{mjx_pieces} mesh pieces), since it compiles one for every pair of distinct meshes.
Its collision geoms have no contype/conaffinity bits; explicit `<pair>`s of class
`{collision_class}` join each collision geom of `{moving.name}` to each of every static part
and the floor ({int(mjx_model.npair)} pairs). A pair takes no setting from its geoms, so the class
gives its pairs the geoms' solref, solimp, friction, margin and gap. And `<option {MJX_OPTION}/>`.

| part | pieces | MJX pieces |
|---|---|---|
{chr(10).join(mjx_rows)}

```python
import mujoco
from mujoco import mjx

model = mujoco.MjModel.from_xml_path("{MJX_SCENE_FILE}")
mx = mjx.put_model(model)
```

Attached into another scene, `{mjx_file}` collides with nothing of the host: its pairs
name only its own geoms (and its scene's floor), and its bits are 0. Two ways to make
`{moving.name}` collide with the host (prefix `a_` as above):

- Pairs against named host geoms (MJX-friendly: only the pairs asked for), of the
  collision class so they carry its contact settings:

  ```python
  host = mujoco.MjSpec.from_file("robot.xml")  # holding a geom named "table"
  host.attach(mujoco.MjSpec.from_file("{mjx_file}"), prefix="a_", frame=host.worldbody.add_frame())
  collision = host.find_default("a_{collision_class}")
  for geom in host.geoms:
      if geom.name.startswith("a_{moving_pieces}"):
          host.add_pair(name=f"table-{{geom.name}}", geomname1="table", geomname2=geom.name,
                        default=collision)
  model = host.compile()
  ```

- Contact bits: give the class's geoms `conaffinity="1"` (in the loop above:
  `if geom.classname.name == "a_{collision_class}": geom.conaffinity = 1`). Every host geom
  with contype bit 1 (MuJoCo's default) then collides with every collision geom of the model;
  the model's geoms keep contype 0, so they still collide with each other only through their
  pairs, and the static bodies, welded to the world, never collide with the host's world
  geoms. MuJoCo then mixes the two geoms' solref and solimp (by solmix).

{_driver_section(assembly, keyframes)}
## Keyframes

The free joint's qpos per keyframe (placements of the moving part's frame, in world coordinates
with the root frame `{name}` at the origin: the free joint's qpos is the body's world pose).
Each has a sphere site of the same name (group {SITE_GROUP}, hidden by default) at that pose{goal_box}.

{chr(10).join(_keyframe_lines(assembly, keyframes))}

## Cameras

{chr(10).join(camera_lines)}

## Licence

MIT, as the treemission project.
"""


__all__ = ["MUJOCO_NEEDED", "changelog_text", "license_text", "readme_text"]
