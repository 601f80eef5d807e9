"""``scene.xml``: an assembly's model plus floor, lights and cameras, Menagerie style.

The scene is small text around an ``<include file="{assembly.name}.xml"/>``
(``scene_mjx.xml`` the same around ``{assembly.name}_mjx.xml``, with the floor's contact
pairs and solver settings for MJX); its numbers
follow from the assembly: the floor plane ``floor`` at the floor's height (without a
floor, no plane and gravity off, so the free part stays where a keyframe puts it), the
cameras (:func:`scene_cameras`), and the view statistics and lights from
the working volume. :func:`build_model` compiles the scene in memory from exactly the
texts and bytes that :mod:`.export` writes, so the in-memory model and the one loaded
from the folder are the same model.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import mujoco
import numpy as np

from ...errors import InputError
from ...model.assembly import Assembly, Camera, Placement
from ...units import mm_to_m
from .driver import DRIVEN_SUFFIX, DRIVER
from .spec import FLOOR_GEOM, FLOOR_MATERIAL, MJX_SUFFIX, build_spec, class_names, model_pieces, spec_xml

SCENE_FILE = "scene.xml"
MJX_SCENE_FILE = f"scene{MJX_SUFFIX}.xml"
"""``scene_mjx.xml``, Menagerie's name for the MJX scene."""
DRIVEN_SCENE_FILE = f"scene{DRIVEN_SUFFIX}.xml"
"""``scene_driven.xml``: the scene of the driven variant (:mod:`.driver`), at the driver's timestep."""
LEGACY_MJX_PREFIX = "mjx_"
"""Folder formats 2 and 3 named the MJX files ``mjx_scene.xml`` and ``mjx_{name}.xml``."""
NO_FLOOR_OPTION = 'gravity="0 0 0"'
"""The scene option of an assembly with no floor: nothing to rest on, so no gravity."""
INTEGRATOR_OPTION = 'integrator="implicitfast"'
"""Both scenes' integrator (Menagerie's choice). It is in the scenes, not the model file:
an attached model's options are ignored, and MuJoCo 3.3.6 warns of the conflict."""
MJX_OPTION = 'iterations="4" ls_iterations="8"'
"""The MJX scene's solver settings (fewer iterations than MuJoCo's defaults of 100 and
50, as Menagerie's MJX scenes have)."""
DEFAULT_CAMERA = "overview"
"""Name of the camera a scene gets when its assembly names none."""
_VIEW_DIRECTION = (0.6, -0.8, 0.55)
"""Where the default camera looks from, relative to the working volume's centre."""
_LIGHTS = (
    # (direction, extra attributes)
    ((-0.2, 0.33, -1.0), 'directional="true"'),
    ((0.5, -0.5, -0.7), 'diffuse="0.3 0.3 0.3" castshadow="false"'),
)


def model_file(assembly: Assembly, mjx: bool = False, driven: bool = False) -> str:
    """The model file's name, ``{assembly.name}.xml`` (``{assembly.name}_mjx.xml``,
    ``{assembly.name}_driven.xml``)."""
    if assembly.name == "scene" or f"{assembly.name}.xml" in (MJX_SCENE_FILE, DRIVEN_SCENE_FILE):
        raise InputError(f"an assembly may not be named {assembly.name!r}: its model files would clash with the "
                         f"scene files")
    return f"{assembly.name}{MJX_SUFFIX if mjx else DRIVEN_SUFFIX if driven else ''}.xml"


def scene_file(mjx: bool = False, driven: bool = False) -> str:
    """``scene.xml``, ``scene_mjx.xml`` or ``scene_driven.xml``."""
    return MJX_SCENE_FILE if mjx else DRIVEN_SCENE_FILE if driven else SCENE_FILE


def default_keyframes(assembly: Assembly) -> dict[str, Placement]:
    """``{"start": assembly.start}``, and ``"goal"`` when the goal is a placement."""
    keys = {"start": assembly.start}
    if isinstance(assembly.goal, Placement):
        keys["goal"] = assembly.goal
    return keys


def _fmt(values: object) -> str:
    """Numbers as MJCF text, 4 decimals, no negative zero."""
    return " ".join(f"{v + 0.0:.4f}".rstrip("0").rstrip(".") for v in np.asarray(values, dtype=float))


def xyaxes(position: np.ndarray, target: np.ndarray) -> np.ndarray:
    """A camera's right and up axes (6,) looking from ``position`` at ``target`` with z
    up (MuJoCo cameras look along their -z); straight up or down, right is +x."""
    forward = np.subtract(target, position).astype(np.float64)
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, (0.0, 0.0, 1.0))
    if np.linalg.norm(right) < 1e-9:
        right = np.array([1.0, 0.0, 0.0])
    right /= np.linalg.norm(right)
    axes: np.ndarray = np.concatenate([right, np.cross(right, forward)])
    return axes


def _view(assembly: Assembly) -> tuple[np.ndarray, float]:
    """Centre (m) and half diagonal (m) of the working volume."""
    lo, hi = mm_to_m(assembly.volume.lower), mm_to_m(assembly.volume.upper)
    return (lo + hi) / 2.0, float(np.linalg.norm(hi - lo) / 2.0)


def _placed(vertices: np.ndarray, placement: Placement) -> np.ndarray:
    """Part-frame points (n, 3) placed in the world (mm)."""
    points: np.ndarray = np.asarray(vertices, dtype=np.float64) @ placement.rotation().T
    placed: np.ndarray = points + np.asarray(placement.position, dtype=np.float64)
    return placed


def scene_cameras(assembly: Assembly) -> tuple[Camera, ...]:
    """The assembly's cameras, or when it has none one ``overview`` camera (fovy 45)
    from the front right, above, that sees every static part and the moving part at
    its start."""
    if assembly.cameras:
        return assembly.cameras
    points = np.vstack([_placed(p.collision.vertices, p.placement) for p in assembly.static]
                       + [_placed(assembly.moving.collision.vertices, assembly.start)])
    lo, hi = points.min(axis=0), points.max(axis=0)
    centre, radius = (lo + hi) / 2.0, max(float(np.linalg.norm(hi - lo) / 2.0), 1.0)
    fovy = 45.0
    direction = np.asarray(_VIEW_DIRECTION) / np.linalg.norm(_VIEW_DIRECTION)
    position = centre + direction * radius / math.sin(math.radians(fovy) / 2.0)
    return (Camera(DEFAULT_CAMERA, _vec3(position), _vec3(centre), fovy),)


def _vec3(v: np.ndarray) -> tuple[float, float, float]:
    return (float(v[0]), float(v[1]), float(v[2]))


def _camera_xml(camera: Camera) -> str:
    pos, target = mm_to_m(camera.position), mm_to_m(camera.target)
    if np.linalg.norm(target - pos) <= 0.0:
        raise InputError(f"camera {camera.name!r} looks at its own position")
    return (f'<camera name="{camera.name}" pos="{_fmt(pos)}" xyaxes="{_fmt(xyaxes(pos, target))}" '
            f'fovy="{_fmt([camera.fovy])}"/>')


def _floor_pairs(assembly: Assembly) -> str:
    """The MJX scene's contact pairs between the floor and the moving part's pieces, of
    the model's collision class (its solref, solimp and friction)."""
    if assembly.floor is None:
        return ""
    collision = class_names(assembly)[2]
    pairs = "\n".join(f'    <pair name="{FLOOR_GEOM}-{p.name}" class="{collision}" geom1="{FLOOR_GEOM}" '
                      f'geom2="{p.name}"/>'
                      for p in model_pieces(assembly.moving, True).pieces)
    return f"\n  <contact>\n{pairs}\n  </contact>\n"


def scene_xml(assembly: Assembly, mjx: bool = False, driven: bool = False) -> str:
    """Text of ``scene.xml`` (``scene_mjx.xml``, ``scene_driven.xml``): includes the
    model file, adds floor, lights and cameras (for MJX the floor's contact pairs and
    solver settings, for the driven scene the driver's timestep)."""
    centre, extent = _view(assembly)
    lights = "\n".join(
        f'    <light pos="{_fmt(centre - np.asarray(d) * 3.0 * extent)}" dir="{_fmt(d)}" {extra}/>'
        for d, extra in _LIGHTS)
    floor = ""
    if assembly.floor is not None:
        z = float(mm_to_m(assembly.floor.height))
        bits = ' contype="0" conaffinity="0"' if mjx else ""
        floor = (f'    <geom name="{FLOOR_GEOM}" pos="0 0 {_fmt([z])}" size="0 0 0.05" type="plane" '
                 f'material="{FLOOR_MATERIAL}"{bits}/>\n')
    cameras = "\n".join(f"    {_camera_xml(cam)}" for cam in scene_cameras(assembly))
    repeat = _fmt([max(1, round(2.0 / extent))] * 2)
    options = [INTEGRATOR_OPTION, *([MJX_OPTION] if mjx else []),
               *([f'timestep="{DRIVER.timestep:g}"'] if driven else []),
               *([NO_FLOOR_OPTION] if assembly.floor is None else [])]
    option = f"\n  <option {' '.join(options)}/>\n"
    contact = _floor_pairs(assembly) if mjx else ""
    suffix = MJX_SUFFIX if mjx else DRIVEN_SUFFIX if driven else ""
    return f"""<mujoco model="{assembly.name}{suffix} scene">
  <include file="{model_file(assembly, mjx, driven)}"/>
{option}
  <statistic center="{_fmt(centre)}" extent="{_fmt([extent])}"/>

  <visual>
    <headlight diffuse="0.6 0.6 0.6" ambient="0.3 0.3 0.3" specular="0 0 0"/>
    <rgba haze="0.15 0.25 0.35 1"/>
    <global azimuth="-50" elevation="-25"/>
    <quality shadowsize="4096"/>
  </visual>

  <asset>
    <texture type="skybox" builtin="gradient" rgb1="0.3 0.5 0.7" rgb2="0 0 0" width="512" height="3072"/>
    <texture type="2d" name="{FLOOR_MATERIAL}" builtin="checker" mark="edge" rgb1="0.2 0.3 0.4"
      rgb2="0.1 0.2 0.3" markrgb="0.8 0.8 0.8" width="300" height="300"/>
    <material name="{FLOOR_MATERIAL}" texture="{FLOOR_MATERIAL}" texuniform="true" texrepeat="{repeat}" \
reflectance="0"/>
  </asset>

  <worldbody>
{lights}
{floor}{cameras}
  </worldbody>
{contact}</mujoco>
"""


@dataclass(frozen=True)
class ModelFiles:
    """Everything the model folder holds except README, thumbnail, LICENSE and CHANGELOG:
    relative path -> bytes (``{assembly.name}.xml``, ``scene.xml``, their MJX variants
    ``{assembly.name}_mjx.xml`` and ``scene_mjx.xml``, their driven variants
    ``{assembly.name}_driven.xml`` and ``scene_driven.xml``, ``assets/*.stl``)."""

    files: dict[str, bytes]


def model_files(assembly: Assembly, keyframes: Mapping[str, Placement], mjx: bool = True,
                densities: Mapping[str, float] | None = None, driven: bool = True) -> ModelFiles:
    """Build the specs and render the model XMLs, the scene XMLs and the mesh files
    (without ``mjx``, no MJX variant; without ``driven``, no driven variant);
    ``densities`` of the static parts as :func:`.spec.build_spec` takes them."""
    files: dict[str, bytes] = {}
    variants = [(False, False), *([(True, False)] if mjx else []), *([(False, True)] if driven else [])]
    for is_mjx, is_driven in variants:
        spec = build_spec(assembly, keyframes, mjx=is_mjx, densities=densities, driven=is_driven)
        files[model_file(assembly, is_mjx, is_driven)] = spec_xml(spec).encode("utf-8")
        files[scene_file(is_mjx, is_driven)] = scene_xml(assembly, is_mjx, is_driven).encode("utf-8")
        files.update((path, bytes(data)) for path, data in spec.assets.items())
    return ModelFiles(dict(sorted(files.items())))


def compile_files(files: ModelFiles, scene: str = SCENE_FILE) -> mujoco.MjModel:
    """Compile ``scene`` (``scene.xml`` or ``scene_mjx.xml``) from in-memory files, as
    loading the folder would."""
    assets = {path: data for path, data in files.files.items() if path != scene}
    return mujoco.MjModel.from_xml_string(files.files[scene].decode("utf-8"), assets)


def build_model(assembly: Assembly, keyframes: Mapping[str, Placement] | None = None,
                driven: bool = False, mjx: bool = False) -> mujoco.MjModel:
    """The scene model (``scene.xml``; with ``driven`` the driven scene
    ``scene_driven.xml``, with ``mjx`` the MJX variant's ``scene_mjx.xml``) compiled in
    memory; equal to loading the folder. ``keyframes`` default: :func:`default_keyframes`."""
    if driven and mjx:
        raise ValueError("a scene is the driven one or the MJX variant, not both")
    keys = default_keyframes(assembly) if keyframes is None else keyframes
    if not mjx:
        return compile_files(model_files(assembly, keys, mjx=False, driven=driven), scene_file(driven=driven))
    spec = build_spec(assembly, keys, mjx=True)
    files = {model_file(assembly, True): spec_xml(spec).encode("utf-8"),
             MJX_SCENE_FILE: scene_xml(assembly, True).encode("utf-8"),
             **{path: bytes(data) for path, data in spec.assets.items()}}
    return compile_files(ModelFiles(files), MJX_SCENE_FILE)


__all__ = [
    "DEFAULT_CAMERA",
    "DRIVEN_SCENE_FILE",
    "INTEGRATOR_OPTION",
    "LEGACY_MJX_PREFIX",
    "MJX_SCENE_FILE",
    "NO_FLOOR_OPTION",
    "SCENE_FILE",
    "ModelFiles",
    "build_model",
    "compile_files",
    "default_keyframes",
    "model_file",
    "scene_cameras",
    "scene_file",
    "scene_xml",
    "xyaxes",
]
