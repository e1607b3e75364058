"""A video of the iCub's head as it turned: ``--video FILE`` (``.mp4``, ``.gif``).

The plant films while the trial runs only what it must (the yaw's angle and the target at
25 frames a simulated second); the frames are drawn afterwards, in a process of their
own, so that OpenGL's platform (EGL, else OSMesa) is chosen there and nothing of it stays
in the caller's. Each frame is the iCub seen from the front, a red marker in the
direction of the target, and beside it the target and the head's position plotted up to
the frame's time. MP4 is written by the ffmpeg that imageio-ffmpeg ships; GIF by Pillow.
The file is written whole or not at all.

``python -m relnet.plants.icub_video FRAMES.npz FILE`` draws a film kept in FRAMES.npz.
"""

from __future__ import annotations

import math
import os
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any, Iterator, List, Sequence, Tuple

import numpy as np

from relnet.errors import SimulationError, UsageError
from relnet.plants.icub_model import MARKER, VISUAL_GROUP, YAW, scene_model

#: The scene's frame and the plot's, side by side (pixels).
SIZE = (240, 320)
#: OpenGL without a display, in the order tried: MuJoCo's MUJOCO_GL names.
BACKENDS = ("egl", "osmesa")
#: Where the target's marker is: metres from the yaw's axis, and above the head's frame.
_MARKER_RADIUS_M, _MARKER_HEIGHT_M = 0.35, 0.07
_FPS = 25
#: The scene's effects a frame goes without (mjtRndFlag's), each costly to a software
#: renderer and of nothing to see here.
_NO_EFFECTS = ("mjRND_SHADOW", "mjRND_REFLECTION", "mjRND_SKYBOX")


@dataclass(frozen=True)
class Film:
    """What the plant filmed: model ``model``'s yaw ``frames`` of (t s, angle rad,
    target rad), the joint's range ``low`` to ``high`` (rad)."""

    model: str
    frames: Sequence[Tuple[float, float, float]]
    low: float
    high: float


def _environment(backend: str) -> dict:
    return {**os.environ, "MUJOCO_GL": backend, "PYOPENGL_PLATFORM": backend}


@lru_cache(maxsize=1)
def renderer_backend() -> str:
    """The first of :data:`BACKENDS` that makes an OpenGL context here (the user's
    ``MUJOCO_GL`` if set), or a UsageError saying what to install."""
    chosen = os.environ.get("MUJOCO_GL")
    for backend in (chosen,) if chosen else BACKENDS:
        probe = subprocess.run([sys.executable, "-m", __name__, "--probe"],
                               env=_environment(backend), capture_output=True, timeout=60)
        if probe.returncode == 0:
            return backend
    raise UsageError("--video: no OpenGL without a display here: install Mesa's EGL "
                     "(apt-get install libegl1 libgl1-mesa-dri) or OSMesa (apt-get install "
                     "libosmesa6)")


def write_video(film: Film, path: Path) -> None:
    """Draw ``film`` into ``path`` (its suffix says MP4 or GIF), in a process of its own."""
    backend = renderer_backend()
    path.parent.mkdir(parents=True, exist_ok=True)
    print(f"relnet: filming {len(film.frames)} frames of the iCub into {path} "
          f"(OpenGL by {backend})", file=sys.stderr, flush=True)
    with tempfile.TemporaryDirectory() as folder:
        kept = Path(folder) / "film.npz"
        np.savez(kept, frames=np.asarray(film.frames, dtype=float), model=film.model,
                 low=film.low, high=film.high)
        done = subprocess.run([sys.executable, "-m", __name__, str(kept), str(path)],
                              env=_environment(backend), stdout=subprocess.DEVNULL)
    if done.returncode != 0:
        raise SimulationError(f"--video {path}: drawing the frames failed (exit "
                              f"{done.returncode})")


def _camera(mujoco: Any, data: Any) -> Any:
    """The free camera in front of the head (the iCub looks along -x)."""
    camera = mujoco.MjvCamera()
    camera.lookat[:] = data.body("head").xpos + np.array([0.0, 0.0, 0.0])
    camera.distance, camera.azimuth, camera.elevation = 0.7, 0.0, -10.0
    return camera


class _Plot:
    """The plot beside the scene: drawn twice, empty and whole; each frame shows the
    whole one up to its time."""

    def __init__(self, film: Film, duration: float) -> None:
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure
        frames = np.asarray(film.frames)
        figure = Figure(figsize=(SIZE[1] / 100, SIZE[0] / 100), dpi=100)
        FigureCanvasAgg(figure)
        axes = figure.add_axes((0.2, 0.18, 0.75, 0.74))
        axes.set(xlim=(0, duration), ylim=np.degrees([film.low, film.high]),
                 xlabel="time (s)", ylabel="yaw (deg)")
        # the legend in both: the lines drawn empty first, then whole
        target, = axes.plot([], [], "--", color="tab:red", lw=1.2, label="target")
        head, = axes.plot([], [], color="tab:blue", lw=1.5, label="head")
        axes.legend(loc="upper left", fontsize=7, frameon=False)
        self.empty = self._drawn(figure)
        target.set_data(frames[:, 0], np.degrees(frames[:, 2]))
        head.set_data(frames[:, 0], np.degrees(frames[:, 1]))
        self.whole = self._drawn(figure)
        self.x0, self.x1 = axes.transData.transform([(0, 0), (duration, 0)])[:, 0]
        box = axes.get_window_extent()
        self.rows = slice(int(SIZE[0] - box.y1), int(SIZE[0] - box.y0))
        self.duration = duration

    @staticmethod
    def _drawn(figure: Any) -> np.ndarray:
        figure.canvas.draw()
        return np.asarray(figure.canvas.buffer_rgba())[..., :3].copy()

    def at(self, t: float) -> np.ndarray:
        x = int(round(self.x0 + (self.x1 - self.x0) * t / self.duration))
        panel = self.empty.copy()
        panel[:, :x] = self.whole[:, :x]
        panel[self.rows, min(x, SIZE[1] - 1)] = 160
        return panel


def _frames(film: Film) -> Iterator[np.ndarray]:
    """Each frame of ``film``: the scene beside the plot."""
    import mujoco
    model = scene_model(film.model)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    camera, options = _camera(mujoco, data), mujoco.MjvOption()
    options.geomgroup[:] = 0
    options.geomgroup[VISUAL_GROUP] = 1
    centre = data.body("head").xpos.copy()
    frames = np.asarray(film.frames)
    plot = _Plot(film, float(frames[-1, 0]))
    qpos, marker = model.joint(YAW).qposadr[0], model.body(MARKER).mocapid[0]
    with mujoco.Renderer(model, height=SIZE[0], width=SIZE[1]) as renderer:
        for t, angle, target in frames:
            data.qpos[qpos] = angle
            data.mocap_pos[marker] = centre + [-_MARKER_RADIUS_M * math.cos(target),
                                               -_MARKER_RADIUS_M * math.sin(target),
                                               _MARKER_HEIGHT_M]
            mujoco.mj_kinematics(model, data)
            renderer.update_scene(data, camera, scene_option=options)
            for flag in _NO_EFFECTS:
                renderer.scene.flags[getattr(mujoco.mjtRndFlag, flag)] = False
            yield np.hstack([renderer.render(), plot.at(t)])


def _write(frames: Iterator[np.ndarray], count: int, path: Path) -> None:
    """The frames into ``path``'s temporary twin, then renamed: whole or not at all."""
    from tqdm import tqdm
    partial = path.with_name(f".{path.name}.partial{path.suffix}")
    frames = tqdm(frames, total=count, desc="filming", unit="frame", leave=False)
    try:
        if path.suffix.lower() == ".gif":
            _write_gif(frames, partial)
        else:
            _write_mp4(frames, partial)
        os.replace(partial, path)
    finally:
        partial.unlink(missing_ok=True)


def _write_mp4(frames: Iterator[np.ndarray], path: Path) -> None:
    import imageio_ffmpeg
    writer = imageio_ffmpeg.write_frames(str(path), (2 * SIZE[1], SIZE[0]), fps=_FPS,
                                         codec="libx264", pix_fmt_out="yuv420p",
                                         macro_block_size=16, quality=7)
    writer.send(None)
    try:
        for frame in frames:
            writer.send(np.ascontiguousarray(frame))
    finally:
        writer.close()


def _write_gif(frames: Iterator[np.ndarray], path: Path) -> None:
    from PIL import Image
    images: List[Any] = [Image.fromarray(frame).quantize(colors=128) for frame in frames]
    images[0].save(path, format="GIF", save_all=True, append_images=images[1:],
                   duration=1000 // _FPS, loop=0)


def _probe() -> int:
    """Exit 0 where an OpenGL context can be made (MUJOCO_GL chooses how)."""
    try:
        import mujoco
        context = mujoco.GLContext(8, 8)
        context.make_current()
        context.free()
    except Exception:           # any failure means: not this backend
        return 1
    return 0


def main(argv: Sequence[str]) -> int:
    """``--probe``, or draw the film kept in ``argv[0]`` into ``argv[1]``."""
    if list(argv) == ["--probe"]:
        return _probe()
    kept = np.load(argv[0])
    film = Film(model=str(kept["model"]), frames=[tuple(f) for f in kept["frames"]],
                low=float(kept["low"]), high=float(kept["high"]))
    _write(_frames(film), len(film.frames), Path(argv[1]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
