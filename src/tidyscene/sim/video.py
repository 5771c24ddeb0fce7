"""The run as an MP4: a top-down view of the house beside a camera that follows the robot.

Frames are rendered offscreen by MuJoCo (EGL; Mesa's software renderer where there is no GPU)
and piped to the ffmpeg binary that the ``imageio-ffmpeg`` wheel ships, as H.264 in yuv420p so
browsers play it. A caption line names the move in progress.

:class:`FfmpegWriter` owns the ffmpeg child: the video goes to a temporary file in the target's
folder (named with this process's id) and is renamed over the target only when ffmpeg has
exited with status 0 -- so a full disk, a killed ffmpeg or a killed run never replaces a good
video with a torn one. ffmpeg's own messages go to a file, not the terminal; the last of them
is quoted when it fails. Aborting (an error, Ctrl-C, SIGTERM) kills the child and deletes the
temporary file; the child is also asked to die with its parent (Linux), so a SIGKILL of the run
leaves no encoder behind. Temporary files left by runs that were killed outright are swept at
the next run into the same folder (:func:`sweep_stale`).
"""

from __future__ import annotations

import contextlib
import os
import re
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import IO, Any

import numpy as np

from tidyscene.errors import InputError

#: A temporary video whose writer's process id is unknown is left alone for this long (s) since
#: its last change before it is taken for a leftover.
STALE_SECONDS = 3600.0


def _temp_pattern(name: str) -> re.Pattern[str]:
    """Temporary videos for ``name``: ``.NAME.RANDOM.PID.tmp.mp4`` (this writer's) or
    ``.NAME.RANDOM.tmp.mp4`` (no process id: older runs)."""
    return re.compile(rf"^\.{re.escape(name)}\.[^.]+(?:\.(\d+))?\.tmp\.mp4$")


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # someone else's process: alive
        return True
    return True


def sweep_stale(path: str | Path, now: float | None = None) -> list[Path]:
    """Delete the temporary videos beside ``path`` that no running writer owns: those whose
    writer's process is gone, and those without a process id unchanged for ``STALE_SECONDS``.
    Returns what was deleted."""
    p = Path(path)
    pattern = _temp_pattern(p.name)
    now = time.time() if now is None else now
    gone = []
    try:
        entries = list(p.parent.iterdir())
    except OSError:
        return gone
    for f in entries:
        m = pattern.match(f.name)
        if m is None or not f.is_file() or f.is_symlink():
            continue
        pid = int(m.group(1)) if m.group(1) else None
        try:
            stale = (not _alive(pid)) if pid is not None and pid != os.getpid() else (
                pid is None and now - f.stat().st_mtime > STALE_SECONDS)
            if stale:
                f.unlink()
                gone.append(f)
        except OSError:
            continue
    return gone


def _death_signal() -> Any:
    """A function for the child, between fork and exec, that asks Linux to SIGKILL it when its
    parent dies (prctl PR_SET_PDEATHSIG); looked up here, in the parent, so the child only
    calls it. None where there is no prctl."""
    if not sys.platform.startswith("linux"):
        return None
    try:
        import ctypes

        prctl = ctypes.CDLL(None, use_errno=True).prctl
    except (OSError, AttributeError):
        return None
    return lambda: prctl(1, int(signal.SIGKILL))


class FfmpegWriter:
    """RGB frames of one size piped to an ffmpeg child that encodes ``path`` (H.264, MP4).

    ``close()`` waits for ffmpeg, checks its exit status and only then renames the temporary
    file over ``path``; any failure is an :class:`InputError` naming ``path`` with ffmpeg's last
    message, the temporary file deleted and ``path`` untouched. ``abort()`` kills the child.
    """

    def __init__(self, path: str | Path, size: tuple[int, int], fps: int):
        import imageio_ffmpeg

        from tidyscene.outputs import atomic_path

        self.path = Path(path)
        self.size = size
        # the shared atomic writer: a temporary file beside ``path`` (named with this process's
        # id, for :func:`sweep_stale`), renamed over it on success, deleted on any failure
        self._stack = contextlib.ExitStack()
        self.tmp = self._stack.enter_context(
            atomic_path(self.path, suffix=f".{os.getpid()}.tmp.mp4"))
        try:
            # ffmpeg's messages: kept for the error line; it lives as long as the writer
            self._log: IO[bytes] = tempfile.TemporaryFile()  # noqa: SIM115
        except OSError as e:
            self._discard()
            raise InputError(f"cannot write: {e.strerror or e}", file=str(self.path)) from None
        w, h = size
        cmd = [imageio_ffmpeg.get_ffmpeg_exe(), "-y", "-hide_banner", "-nostdin",
               "-f", "rawvideo", "-vcodec", "rawvideo", "-s", f"{w}x{h}", "-pix_fmt", "rgb24",
               "-r", str(fps), "-i", "-", "-an", "-vcodec", "libx264", "-pix_fmt", "yuv420p",
               "-crf", "15", "-movflags", "+faststart", "-f", "mp4", "-v", "error",
               str(self.tmp)]
        try:
            # its own process group: a Ctrl-C at the terminal reaches the run, which kills it,
            # rather than ffmpeg, which would finish a partial file on its own
            self._proc: subprocess.Popen | None = subprocess.Popen(
                cmd, stdin=subprocess.PIPE, stdout=subprocess.DEVNULL, stderr=self._log,
                bufsize=0, preexec_fn=_death_signal(), process_group=0)
        except OSError as e:
            self._discard()
            raise InputError(f"cannot start ffmpeg: {e.strerror or e}",
                             file=str(self.path)) from None

    def write(self, frame: np.ndarray) -> None:
        """One frame, (h, w, 3) uint8."""
        assert self._proc is not None and self._proc.stdin is not None
        try:
            self._proc.stdin.write(np.ascontiguousarray(frame, np.uint8).tobytes())
        except OSError:  # ffmpeg is gone (a full disk, killed): say why
            with contextlib.suppress(Exception):
                self._proc.wait(timeout=10)
            err = self._failure()
            self.abort()
            raise err from None

    def close(self) -> Path:
        """Finish: wait for ffmpeg, check it succeeded, rename the file into place."""
        proc = self._proc
        assert proc is not None and proc.stdin is not None
        with contextlib.suppress(OSError):
            proc.stdin.close()
        try:
            code = proc.wait()
        except BaseException:
            self.abort()
            raise
        self._proc = None
        if code != 0 or not self.tmp.is_file() or self.tmp.stat().st_size == 0:
            err = self._failure(code)
            self._discard()
            raise err
        self._log.close()
        self._stack.close()  # the rename (an OS error there is an InputError naming path)
        return self.path

    def abort(self) -> None:
        """Kill ffmpeg (if running) and delete the temporary file; ``path`` is untouched."""
        proc, self._proc = self._proc, None
        if proc is not None:
            with contextlib.suppress(OSError):
                proc.kill()
            with contextlib.suppress(Exception):
                proc.wait(timeout=10)
            with contextlib.suppress(OSError):
                if proc.stdin is not None:
                    proc.stdin.close()
        self._discard()

    def _discard(self) -> None:
        """The temporary file goes (the atomic writer's failure path), ``path`` stays."""
        with contextlib.suppress(Exception):
            self._stack.__exit__(RuntimeError, RuntimeError("video discarded"), None)
        if hasattr(self, "_log"):
            with contextlib.suppress(OSError):
                self._log.close()

    def _failure(self, code: int | None = None) -> InputError:
        """ffmpeg's last message (its log is kept from the terminal) as one error line."""
        if code is None and self._proc is not None:
            code = self._proc.poll()
        last = ""
        with contextlib.suppress(OSError, ValueError):
            self._log.seek(0)
            lines = [x.strip() for x in self._log.read().decode("utf-8", "replace").splitlines()]
            last = next((x for x in reversed(lines) if x), "")
        how = (f"killed by signal {-code}" if code is not None and code < 0
               else f"exit status {code}" if code is not None else "it stopped reading")
        return InputError(f"cannot write the video: ffmpeg failed ({how})"
                          + (f": {last}" if last else ""), file=str(self.path))


class Recorder:
    """Collects frames during a run; ``close()`` finishes the file and returns its path.

    The captions are also written beside the video as WebVTT (``run.vtt`` for ``run.mp4``),
    with the times at which each was shown, so players can show them as subtitles and they can
    be read without decoding a frame.
    """

    def __init__(self, world: Any, path: str | Path, *, fps: int = 15,
                 size: tuple[int, int] = (320, 240)):
        self.path = Path(path)
        self.size = size
        self.fps = fps
        self.caption = ""
        self._renderer = None
        self._writer: FfmpegWriter | None = None
        self.frames = 0
        #: (first frame, caption) each time the caption changed
        self.cues: list[tuple[int, str]] = []

    def _open(self, model: Any) -> None:
        import mujoco

        w, h = self.size
        sweep_stale(self.path)
        self._renderer = mujoco.Renderer(model, h, w)
        self._writer = FfmpegWriter(self.path, (2 * w, h + 20), self.fps)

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
        self._writer.write(img)
        if not self.cues or self.cues[-1][1] != self.caption:
            self.cues.append((self.frames, self.caption))
        self.frames += 1

    def close(self) -> str | None:
        """Finish the MP4 and move it into place; None when no frame was recorded."""
        if self._writer is None:
            return None
        writer, self._writer = self._writer, None
        self._renderer.close()
        self._renderer = None
        writer.close()  # the rename: the finished file replaces any earlier one
        from tidyscene.outputs import write_text

        write_text(self.captions_path, self.webvtt())
        return str(self.path)

    @property
    def captions_path(self) -> Path:
        return self.path.with_suffix(".vtt")

    def webvtt(self) -> str:
        """The captions as WebVTT cues, timed by the frames that showed them."""
        def stamp(frame: int) -> str:
            ms = round(frame * 1000 / self.fps)
            return f"{ms // 3_600_000:02d}:{ms // 60_000 % 60:02d}:{ms // 1000 % 60:02d}." \
                   f"{ms % 1000:03d}"

        out = ["WEBVTT", ""]
        ends = [f for f, _ in self.cues[1:]] + [self.frames]
        for (start, text), end in zip(self.cues, ends, strict=True):
            if text.strip():
                out += [f"{stamp(start)} --> {stamp(end)}", text.replace("-->", "->"), ""]
        return "\n".join(out)

    def abort(self) -> None:
        """Stop recording after a failure: the partial file is deleted, ``path`` untouched."""
        if self._writer is None:
            return
        writer, self._writer = self._writer, None
        writer.abort()
        self._renderer.close()
        self._renderer = None


def _caption(text: str, width: int) -> np.ndarray:
    from PIL import Image, ImageDraw

    im = Image.new("RGB", (width, 20), (24, 24, 24))
    ImageDraw.Draw(im).text((6, 4), text, fill=(235, 235, 235))
    return np.asarray(im)
