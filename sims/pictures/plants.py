"""A picture of each plant as the simulation builds it, drawn by PyBullet's own CPU renderer
(TinyRenderer, DIRECT mode: no display).

The URDFs carry no visual shapes (nothing in the physics looks), so the picture adds them at the
frames the plant puts its links at: the device started as a session starts it
(:func:`sims.sessions.start_device`, Setup B at the square's first corner). Setup A is drawn as
its model is, two bodies on their own axes: the end-effector carriage with the grip on the x axis
(the markers' stroke) and the motor side, the reflected rotor, on the y axis, the belt between
them a spring; Setup B as its three links, the grip at the forearm's end.

Returned with the image: the pixel positions of the features a figure labels (the grip, the ends
of the force sensor's x and y axes, the markers or the square's corners), projected by the same
camera.
"""

from __future__ import annotations

import copy
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
import pybullet as pb

__all__ = ["Picture", "render"]

#: The colours of the added shapes (RGBA).
_STEEL, _BLUE, _GRIP, _RAIL = (
    (0.6, 0.62, 0.66, 1),
    (0.2, 0.4, 0.8, 1),
    (0.9, 0.5, 0.1, 1),
    (0.3,) * 3 + (1,),
)


@dataclass(frozen=True)
class Picture:
    """An RGB image (height × width × 3, uint8) and labelled points in its pixels (u right, v
    down)."""

    rgb: np.ndarray
    points: dict[str, tuple[float, float]]


def _shape(client, kind, color, position, orientation=(0, 0, 0, 1), **size) -> None:
    visual = pb.createVisualShape(kind, rgbaColor=color, physicsClientId=client, **size)
    pb.createMultiBody(
        baseMass=0,
        baseVisualShapeIndex=visual,
        basePosition=list(position),
        baseOrientation=list(orientation),
        physicsClientId=client,
    )


def _rod(client, a, b, radius, color) -> None:
    """A cylinder from point ``a`` to point ``b``."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    d = b - a
    length = float(np.linalg.norm(d))
    z = np.array([0.0, 0.0, 1.0])
    axis = np.cross(z, d / length)
    s = float(np.linalg.norm(axis))
    angle = float(np.arctan2(s, np.dot(z, d / length)))
    q = (0, 0, 0, 1) if s < 1e-12 else pb.getQuaternionFromAxisAngle(axis / s, angle)
    _shape(client, pb.GEOM_CYLINDER, color, (a + b) / 2, q, radius=radius, length=length)


def _camera(target, distance, yaw, pitch, width, height):
    view = pb.computeViewMatrixFromYawPitchRoll(list(target), distance, yaw, pitch, 0.0, 2)
    projection = pb.computeProjectionMatrixFOV(35.0, width / height, 0.05, 10.0)
    return view, projection


def _project(points: Mapping[str, np.ndarray], view, projection, width, height) -> dict:
    """World points to pixels by the camera's matrices (OpenGL's, column-major)."""
    m = np.asarray(projection).reshape(4, 4).T @ np.asarray(view).reshape(4, 4).T
    out = {}
    for name, p in points.items():
        clip = m @ np.array([*p, 1.0])
        ndc = clip[:3] / clip[3]
        out[name] = ((ndc[0] + 1) / 2 * width, (1 - ndc[1]) / 2 * height)
    return out


def render(config: Mapping, setup: str, width: int = 800, height: int = 600) -> Picture:
    """The plant of ``setup`` at the start of a Sec. 5 session, rendered (module docstring)."""
    from sims.sessions import start_device

    config = {**copy.deepcopy(dict(config)), "engine": "pybullet"}  # PyBullet's renderer
    device = start_device(config, setup)
    try:
        if setup == "A":
            adapter = device.plant.stage
            features, camera = _dress_a(adapter, config)
        else:
            adapter = device.plant.arm
            features, camera = _dress_b(adapter, config)
        view, projection = _camera(*camera, width, height)
        image = pb.getCameraImage(
            width,
            height,
            view,
            projection,
            renderer=pb.ER_TINY_RENDERER,
            lightDirection=[1.0, -2.0, 3.0],
            shadow=0,
            physicsClientId=adapter.client,
        )
        rgb = np.reshape(np.asarray(image[2], dtype=np.uint8), (height, width, 4))[:, :, :3]
        return Picture(rgb.copy(), _project(features, view, projection, width, height))
    finally:
        device.close()


def _dress_a(stage, config):
    xm, _, xe, _ = stage.state()
    cid = stage.client
    stroke = config["setup_a"]["experiment"]["stroke_m"]
    # the end-effector's axis (x): a rail over the stroke and beyond, the carriage, the grip
    _rod(cid, (-0.06, 0, -0.03), (stroke + 0.06, 0, -0.03), 0.008, _RAIL)
    _shape(cid, pb.GEOM_BOX, _STEEL, (xe, 0, 0), halfExtents=[0.03, 0.025, 0.015])
    _rod(cid, (xe, 0, 0.015), (xe, 0, 0.075), 0.008, _BLUE)  # the force sensor's post
    _rod(cid, (xe, -0.03, 0.085), (xe, 0.03, 0.085), 0.012, _GRIP)
    # the motor side on its own axis (y), the reflected rotor; the belt, a spring to the carriage
    motor = np.array([-0.1, 0.12 + xm, 0.0])
    _rod(cid, motor - (0, 0, 0.025), motor + np.array((0, 0, 0.025)), 0.025, _BLUE)
    _rod(cid, motor, (xe - 0.03, 0, 0), 0.003, (0.1, 0.1, 0.1, 1))
    grip = np.array([xe, 0.0, 0.085])
    features = {
        "grip": grip,
        "sensor x": grip + np.array((0.06, 0, 0)),
        "sensor y": grip + np.array((0, 0.06, 0)),
        "marker 0": np.array([0.0, 0, -0.03]),
        "marker 1": np.array([stroke, 0, -0.03]),
        "motor side": motor + np.array((0, 0, 0.04)),
    }
    return features, ((stroke / 2 - 0.03, 0.04, 0.02), 0.6, 15.0, -35.0)


def _dress_b(arm, config):
    cid, body = arm.client, arm.body
    frames = [np.zeros(3)]
    for link in (1, 2, 3):  # the upper arm's, the forearm's and the grip's frames
        state = pb.getLinkState(body, link, computeForwardKinematics=True, physicsClientId=cid)
        frames.append(np.asarray(state[4]))
    _shape(cid, pb.GEOM_CYLINDER, _RAIL, (0, 0, 0.02), radius=0.09, length=0.04)
    for k, radius in enumerate((0.06, 0.045, 0.035)):
        _rod(cid, frames[k], frames[k + 1], radius, _STEEL)
        if k < 2:  # the joints' drives (L, U); the grip ends the forearm
            _shape(cid, pb.GEOM_SPHERE, _BLUE, frames[k + 1], radius=radius * 1.1)
    grip = frames[-1]
    _shape(cid, pb.GEOM_SPHERE, _GRIP, grip, radius=0.045)  # wider than the forearm
    exp = config["setup_b"]["experiment"]
    corner = np.asarray(exp["first_corner_m"], dtype=float)
    side = exp["square_side_m"]
    square = corner + side * np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    for a, b in zip(square, np.roll(square, -1, axis=0), strict=True):
        _rod(cid, a, b, 0.002, (0.1, 0.6, 0.2, 1))
    features = {
        "grip": grip,
        "sensor x": grip + np.array((0.05, 0, 0)),
        "sensor y": grip + np.array((0, 0.05, 0)),
        **{f"corner {k}": p for k, p in enumerate(square)},
        "joint S (joint_0)": frames[0] + np.array((0, 0, 0.1)),
        "joint L (joint_1)": frames[1],
        "joint U (joint_2)": frames[2],
    }
    return features, ((0.25, 0.0, 0.3), 1.0, 25.0, -30.0)
