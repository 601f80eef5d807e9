"""``scene.xml``: the transmission model plus floor, lights and cameras, Menagerie style.

The scene is small fixed text around an ``<include file="sm465.xml"/>``; its numbers
(floor height, camera poses) follow from the geometry. :func:`build_model` compiles the
scene in memory from exactly the texts and bytes that :mod:`.export` writes, so the
in-memory model and the one loaded from the folder are the same model.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from ..assemblies.sm465.geometry import Transmission
from ..units import mm_to_m
from .spec import MESHDIR, MODEL_NAME, build_spec

MODEL_FILE = f"{MODEL_NAME}.xml"
SCENE_FILE = "scene.xml"


@dataclass(frozen=True)
class Camera:
    """A fixed camera looking from ``pos`` at ``target`` (world, metres), z up."""

    name: str
    pos: tuple[float, float, float]
    target: tuple[float, float, float]

    def xyaxes(self) -> np.ndarray:
        """The camera's right and up axes (6,): MuJoCo cameras look along their -z."""
        forward = np.subtract(self.target, self.pos)
        forward /= np.linalg.norm(forward)
        right = np.cross(forward, (0.0, 0.0, 1.0))
        right /= np.linalg.norm(right)
        return np.concatenate([right, np.cross(right, forward)])

    def xml(self) -> str:
        """The ``<camera>`` element."""
        return (f'<camera name="{self.name}" pos="{_fmt(self.pos)}" '
                f'xyaxes="{_fmt(self.xyaxes())}" fovy="45"/>')


CAMERAS = (
    Camera("overview", pos=(0.62, -0.80, 0.55), target=(-0.02, 0.0, 0.29)),
    Camera("side", pos=(0.0, -1.1, 0.32), target=(0.0, 0.0, 0.3)),
)
"""``overview``: three-quarter view of the case; ``side``: from -y, square to the shafts,
framing the case and the space above it where the mainshaft comes out."""


def _fmt(values: object) -> str:
    """Numbers as MJCF text, 4 decimals, no negative zero."""
    return " ".join(f"{v + 0.0:.4f}".rstrip("0").rstrip(".") for v in np.asarray(values, dtype=float))


def scene_xml(transmission: Transmission | None = None) -> str:
    """Text of ``scene.xml``: includes ``sm465.xml``, adds floor, lights and cameras."""
    tr = Transmission() if transmission is None else transmission
    floor_z = float(mm_to_m(tr.spec.case.bottom))
    cameras = "\n".join(f"    {cam.xml()}" for cam in CAMERAS)
    return f"""<mujoco model="{MODEL_NAME} scene">
  <include file="{MODEL_FILE}"/>

  <statistic center="0 0 0.2" extent="0.5"/>

  <visual>
    <headlight diffuse="0.6 0.6 0.6" ambient="0.3 0.3 0.3" specular="0 0 0"/>
    <rgba haze="0.15 0.25 0.35 1"/>
    <global azimuth="-50" elevation="-25"/>
    <quality shadowsize="4096"/>
  </visual>

  <asset>
    <texture type="skybox" builtin="gradient" rgb1="0.3 0.5 0.7" rgb2="0 0 0" width="512" height="3072"/>
    <texture type="2d" name="groundplane" builtin="checker" mark="edge" rgb1="0.2 0.3 0.4"
      rgb2="0.1 0.2 0.3" markrgb="0.8 0.8 0.8" width="300" height="300"/>
    <material name="groundplane" texture="groundplane" texuniform="true" texrepeat="5 5" reflectance="0"/>
  </asset>

  <worldbody>
    <light pos="0.3 -0.5 1.5" dir="-0.2 0.33 -1" directional="true"/>
    <light pos="-0.6 0.6 1" dir="0.5 -0.5 -0.7" diffuse="0.3 0.3 0.3" castshadow="false"/>
    <geom name="floor" pos="0 0 {_fmt([floor_z])}" size="0 0 0.05" type="plane" material="groundplane"/>
{cameras}
  </worldbody>
</mujoco>
"""


@dataclass(frozen=True)
class ModelFiles:
    """Everything the model folder holds except README and thumbnail: relative path ->
    bytes (``sm465.xml``, ``scene.xml``, ``assets/*.stl``)."""

    files: dict[str, bytes]


def model_files(transmission: Transmission | None = None) -> ModelFiles:
    """Build the spec and render the model XML, the scene XML and the mesh files."""
    tr = Transmission() if transmission is None else transmission
    spec = build_spec(tr)
    files = {
        MODEL_FILE: spec.to_xml().encode("utf-8"),
        SCENE_FILE: scene_xml(tr).encode("utf-8"),
    }
    for name, data in sorted(spec.assets.items()):
        files[f"{MESHDIR}/{name}"] = bytes(data)
    return ModelFiles(files)


def compile_files(files: ModelFiles) -> mujoco.MjModel:
    """Compile ``scene.xml`` from in-memory files, as loading the folder would."""
    assets = {path: data for path, data in files.files.items() if path != SCENE_FILE}
    return mujoco.MjModel.from_xml_string(files.files[SCENE_FILE].decode("utf-8"), assets)


def build_model(transmission: Transmission | None = None) -> mujoco.MjModel:
    """The scene model (``scene.xml``) compiled in memory; equal to loading the folder."""
    return compile_files(model_files(transmission))
