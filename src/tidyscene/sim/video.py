"""The run as an MP4: a top-down view of the house beside a camera that follows the robot.

Frames are rendered offscreen by MuJoCo (EGL; Mesa's software renderer where there is no GPU)
and piped to the ffmpeg binary that the ``imageio-ffmpeg`` wheel ships, as H.264 in yuv420p so
browsers play it. A caption line names the move in progress.

The file is written under a temporary name beside the target and renamed over it only when
ffmpeg has finished (:func:`tidyscene.outputs.atomic_path`), so a run that is killed or fails
never leaves a torn or empty video, and the previous video survives until a new one is whole.
"""

from __future__ import annotations

from contextlib import ExitStack, suppress
from pathlib import Path
from typing import Any

import numpy as np


class Recorder:
    """Collects frames during a run; ``close()`` finishes the file and returns its path."""

    def __init__(self, world: Any, path: str | Path, *, fps: int = 15,
                 size: tuple[int, int] = (320, 240)):
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.size = size
        self.fps = fps
        self.caption = ""
        self._renderer = None
        self._writer = None
        self.frames = 0
        self._stack: ExitStack | None = None

    def _open(self, model: Any) -> None:
        import imageio_ffmpeg
        import mujoco

        from tidyscene.outputs import atomic_path

        w, h = self.size
        self._renderer = mujoco.Renderer(model, h, w)
        self._stack = ExitStack()
        tmp = self._stack.enter_context(atomic_path(self.path, suffix=".tmp.mp4"))
        self._writer = imageio_ffmpeg.write_frames(
            str(tmp), (2 * w, h + 20), fps=self.fps, codec="libx264",
            pix_fmt_out="yuv420p", macro_block_size=4, quality=7,
            output_params=["-movflags", "+faststart"])
        self._writer.send(None)

    def frame(self, model: Any, data: Any) -> None:
        if self._renderer is None:
            self._open(model)
        r = self._renderer
        r.update_scene(data, camera="top")
        top = r.render()
        r.update_scene(data, camera="follow")
        follow = r.render()
        w, h = self.size
        img = np.full((h + 20, 2 * w, 3), 24, np.uint8)
        img[20:, :w] = top
        img[20:, w:] = follow
        img[:20] = _caption(self.caption, 2 * w)
        self._writer.send(np.ascontiguousarray(img))
        self.frames += 1

    def close(self) -> str | None:
        """Finish the MP4 and move it into place; None when no frame was recorded."""
        if self._writer is None:
            return None
        self._writer.close()
        self._renderer.close()
        self._writer = self._renderer = None
        stack, self._stack = self._stack, None
        stack.close()  # the rename: the finished file replaces any earlier one
        return str(self.path)

    def abort(self) -> None:
        """Stop recording after a failure: the partial file is deleted, ``path`` untouched."""
        if self._writer is None:
            return
        with suppress(Exception):  # ffmpeg may already be gone; the file is discarded anyway
            self._writer.close()
        self._renderer.close()
        self._writer = self._renderer = None
        stack, self._stack = self._stack, None
        stack.__exit__(RuntimeError, RuntimeError("run aborted"), None)


def _caption(text: str, width: int) -> np.ndarray:
    from PIL import Image, ImageDraw

    im = Image.new("RGB", (width, 20), (24, 24, 24))
    ImageDraw.Draw(im).text((6, 4), text, fill=(235, 235, 235))
    return np.asarray(im)
