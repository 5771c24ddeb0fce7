"""Simulator tests render offscreen through EGL (Mesa's software renderer on CI)."""

import os

os.environ.setdefault("MUJOCO_GL", "egl")
os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
