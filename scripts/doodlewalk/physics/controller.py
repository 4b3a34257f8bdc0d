"""The controller network (see :mod:`doodlewalk.physics`, Controller): its layout and its weights."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping

import numpy as np

from doodlewalk.physics.body import Plan
from doodlewalk.physics.settings import evolution_settings


@dataclass(frozen=True)
class Layout:
    """The controller network's shape: inputs (without bias), hidden units, outputs."""

    n_inputs: int
    n_hidden: int
    n_outputs: int

    @property
    def n_weights(self) -> int:
        return (self.n_inputs + 1) * self.n_hidden + (self.n_hidden + 1) * self.n_outputs

    def as_dict(self) -> dict[str, int]:
        return {"n_inputs": self.n_inputs, "n_hidden": self.n_hidden, "n_outputs": self.n_outputs}


POSE_INPUTS = 5  # root angle, root height, root vx, root vy, root angular velocity


def network_layout(plan: Plan, evolution: Mapping[str, Any] | None = None) -> Layout:
    """The layout of ``plan``'s controller: J joint angles + 5 pose inputs (+2 clock) -> J -> J."""
    evolution = evolution_settings(evolution)
    n_out = max(plan.n_joints, 1)
    n_in = plan.n_joints + POSE_INPUTS + (2 if evolution["clock_hz"] > 0 else 0)
    return Layout(n_in, n_out, n_out)


def unpack_genomes(genomes: np.ndarray, layout: Layout) -> tuple[np.ndarray, np.ndarray]:
    """Split genomes (N, n_weights) into W1 (N, n_inputs+1, hidden) and W2 (N, hidden+1, outputs).

    The last row of each matrix multiplies the constant 1 (the bias).
    """
    genomes = np.asarray(genomes, dtype=float)
    if genomes.ndim == 1:
        genomes = genomes[None]
    if genomes.shape[1] != layout.n_weights:
        raise ValueError(f"genome has {genomes.shape[1]} weights, layout needs {layout.n_weights}")
    n1 = (layout.n_inputs + 1) * layout.n_hidden
    w1 = genomes[:, :n1].reshape(-1, layout.n_inputs + 1, layout.n_hidden)
    w2 = genomes[:, n1:].reshape(-1, layout.n_hidden + 1, layout.n_outputs)
    return w1, w2


def network_outputs(inputs: np.ndarray, w1: np.ndarray, w2: np.ndarray) -> np.ndarray:
    """Evaluate the whole population's networks at once: inputs (N, I) -> outputs in [-1, 1] (N, O)."""
    hidden = np.tanh(np.matmul(inputs[:, None, :], w1[:, :-1])[:, 0] + w1[:, -1])
    return np.tanh(np.matmul(hidden[:, None, :], w2[:, :-1])[:, 0] + w2[:, -1])

