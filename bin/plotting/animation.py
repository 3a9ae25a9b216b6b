# Animation of the particle snapshots: matplotlib Agg frames piped to ffmpeg (MP4), else a GIF.
import shutil
import subprocess

import numpy as np

from .bedFigures import draw_snapshot, speed_norm
from .common import InputError, choose, fmt_t, rel
from .layout import bed_figure, frame
from .particles import import_h5py, read_particles

FPS = 10                   # frames (particle snapshots) per second of video


class FrameRenderer:
    """One bed figure, redrawn per snapshot; rgb() gives the frame as (h, w, 3) bytes."""

    def __init__(self, plt, case_name, s, norm, extend):
        self.fig, axes, cax = bed_figure(plt, s, 1, 6.0, 0.7)
        self.ax, self.s, self.norm, self.case_name = axes[0], s, norm, case_name
        self.cmap = plt.get_cmap("viridis")
        frame(self.ax, s)
        from matplotlib.cm import ScalarMappable
        cb = self.fig.colorbar(ScalarMappable(norm, self.cmap), cax=cax, extend=extend)
        cb.set_label("particle speed |v| [m/s]")
        self.coll = None

    def rgb(self, p):
        if self.coll is not None:
            self.coll.remove()
        self.coll = draw_snapshot(self.ax, p, self.cmap, self.norm)
        self.ax.set_title(f"{self.case_name}: t = {fmt_t(p['time'])} s", fontsize=11)
        self.fig.canvas.draw()
        return np.asarray(self.fig.canvas.buffer_rgba())[..., :3]


def _ffmpeg(ffmpeg, shape, out):
    h, w = shape[:2]
    cmd = [ffmpeg, "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgb24",
           "-s", f"{w}x{h}", "-r", str(FPS), "-i", "-",
           "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2:color=white",
           "-c:v", "libx264", "-pix_fmt", "yuv420p", out]
    return subprocess.Popen(cmd, stdin=subprocess.PIPE, stderr=subprocess.PIPE)


def _frames(case, files, renderer, h5py):
    for path in files:
        yield renderer.rgb(read_particles(path, rel(case, path), h5py))


def write_mp4(ffmpeg, frames, out):
    proc = None
    for rgb in frames:
        if proc is None:
            proc = _ffmpeg(ffmpeg, rgb.shape, out)
        proc.stdin.write(np.ascontiguousarray(rgb).tobytes())
    proc.stdin.close()
    err = proc.stderr.read().decode(errors="replace")
    if proc.wait() != 0:
        raise RuntimeError(f"ffmpeg failed: {err.strip()[-500:]}")


def write_gif(frames, out):
    from PIL import Image
    images = [Image.fromarray(rgb.copy()) for rgb in frames]
    images[0].save(out, save_all=True, append_images=images[1:], duration=int(1000 / FPS),
                   loop=0)


def animation_name(ffmpeg=None):
    """particles.mp4 with ffmpeg on PATH, particles.gif without."""
    return "particles.mp4" if (ffmpeg or shutil.which("ffmpeg")) else "particles.gif"


def write_animation(plt, case, case_name, s, files, out):
    """Every snapshot file a frame, FPS frames per second, colour scale of up to ten."""
    if not files:
        raise InputError("no particle snapshots to animate")
    h5py = import_h5py()
    sample = [read_particles(files[i], rel(case, files[i]), h5py)
              for i in choose(len(files), 10)]
    renderer = FrameRenderer(plt, case_name, s, *speed_norm(sample))
    frames = _frames(case, files, renderer, h5py)
    ffmpeg = shutil.which("ffmpeg")
    try:
        if out.endswith(".mp4"):
            write_mp4(ffmpeg, frames, out)
        else:
            write_gif(frames, out)
    finally:
        plt.close(renderer.fig)
