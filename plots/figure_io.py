"""Shared figure plumbing: the Agg backend, one color per group across all figures, PNG + PDF output."""

import os

import matplotlib

matplotlib.use("Agg")  # files only; never a display
import matplotlib.pyplot as plt  # noqa: E402

# Axis labels for the ablation keys the paper sweeps; other keys are shown by name.
KEY_LABELS = {
    "seq.pose_noise_sigma": "pose noise σ (m)",
    "psl.obs": "observation (camera view or state analogue)",
    "psl.stage_termination": "stage termination",
}

SUCCESS_LABEL = "success rate"
EPISODES_LABEL = "training episodes (trials)"


def key_label(key):
    return KEY_LABELS.get(key, key)


def group_colors(labels):
    """A stable color for each group label (sorted, so every figure of a grid agrees)."""
    cmap = plt.get_cmap("tab10")
    return {label: cmap(i % 10) for i, label in enumerate(sorted(labels))}


def save(fig, out_dir, name):
    """Writes out_dir/name.png and out_dir/name.pdf, closes the figure and returns both paths."""
    os.makedirs(out_dir, exist_ok=True)
    paths = []
    for ext in ("png", "pdf"):
        path = os.path.join(out_dir, f"{name}.{ext}")
        fig.savefig(path, dpi=110, bbox_inches="tight")
        paths.append(path)
    plt.close(fig)
    return paths
