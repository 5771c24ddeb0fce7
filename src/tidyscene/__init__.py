"""tidyscene: tidy a house from its 3D scene graph.

The scene graph (:class:`tidyscene.scene.SceneGraph`) is the one data model that flows through
every stage: import or build it, enhance it into an affordance-enhanced graph, detect misplaced
carriables, plan where they go, apply the plan, draw it.
"""

__version__ = "0.1.0"
