"""Scene graphs: the data model, file I/O, importers, geometry and hierarchy."""

from tidyscene.scene.io import load_scene, save_scene, scene_from_data
from tidyscene.scene.model import (
    Affordance,
    Area,
    Box,
    Provenance,
    Relation,
    Room,
    SceneGraph,
    SceneObject,
)

__all__ = [
    "Affordance",
    "Area",
    "Box",
    "Provenance",
    "Relation",
    "Room",
    "SceneGraph",
    "SceneObject",
    "load_scene",
    "save_scene",
    "scene_from_data",
]
