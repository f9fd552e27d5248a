"""The two plants as the simulation builds them (:func:`sims.pictures.plants.render`), labelled:
the grip, the force sensor's x and y axes, and the motion the experimenter makes (Setup A: between
the two markers; Setup B: round the square, +x, +y, −x, −y)."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from analysis import style

_AXES = {"sensor x": "#d62728", "sensor y": "#2ca02c"}


def _arrow(ax, a, b, color, text=None) -> None:
    ax.annotate("", xy=b, xytext=a, arrowprops={"arrowstyle": "-|>", "color": color, "lw": 1.4})
    if text:
        ax.text(*b, f" {text}", color=color, fontsize=7, va="center")


def _cropped(rgb: np.ndarray, points: dict, pad: int = 30) -> tuple[np.ndarray, dict]:
    """The image cut to what is drawn (and every labelled point), ``pad`` pixels round it."""
    rows, cols = np.nonzero((rgb < 250).any(axis=2))
    us, vs = [u for u, _ in points.values()], [v for _, v in points.values()]
    top = max(int(min(rows.min(), *vs)) - pad, 0)
    left = max(int(min(cols.min(), *us)) - pad, 0)
    bottom = min(int(max(rows.max(), *vs)) + pad, rgb.shape[0])
    right = min(int(max(cols.max(), *us)) + pad, rgb.shape[1])
    moved = {k: (u - left, v - top) for k, (u, v) in points.items()}
    return rgb[top:bottom, left:right], moved


def draw(pictures: dict, png: str, pdf: str | None = None) -> None:
    """``pictures`` maps "A" and "B" to a :class:`sims.pictures.plants.Picture`."""
    style.use()
    fig, axes = plt.subplots(1, 2, figsize=(9.0, 3.6))
    titles = {
        "A": "Setup A: servomotor, timing belt, ball-screw carriage",
        "B": "Setup B: the first three joints of an HP3J-like arm",
    }
    for ax, (setup, picture) in zip(axes, pictures.items(), strict=True):
        rgb, p = _cropped(picture.rgb, picture.points)
        ax.imshow(rgb, interpolation="none")
        for axis, color in _AXES.items():
            _arrow(ax, p["grip"], p[axis], color, axis.split()[1])
        ax.text(*p["grip"], "grip and\nforce sensor ", fontsize=7, ha="right", va="top")
        if setup == "A":
            _arrow(ax, p["marker 0"], p["marker 1"], "k", "stroke between the markers")
            ax.text(*p["motor side"], "motor side\n(reflected rotor)", fontsize=7, ha="right")
        else:
            corners = np.array([p[f"corner {k}"] for k in range(4)])
            centre = corners.mean(axis=0)
            for k, label in enumerate(("+x", "+y", "−x", "−y")):
                mid = (corners[k] + corners[(k + 1) % 4]) / 2
                at = centre + 1.6 * (mid - centre)  # outside the square, beside its side
                ax.text(*at, label, fontsize=7, color="#1a7f37", ha="center", va="center")
            for joint in ("S", "L", "U"):
                key = next(k for k in p if k.startswith(f"joint {joint}"))
                ax.text(*p[key], f" {joint}", fontsize=7, fontweight="bold")
        ax.set_title(titles[setup], fontsize=8)
        ax.set_axis_off()
    fig.suptitle(
        "The plants as simulated (PyBullet's TinyRenderer; shapes added at the links' frames)",
        fontsize=8,
    )
    style.save(fig, png, pdf)
