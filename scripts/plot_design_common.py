"""Shared helpers of the plot_design_* scripts: read a design file, build F, parse arguments."""

import argparse
import json
import os

import numpy as np

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DESIGNS = os.path.join(REPO, "design", "designs")


def load(path):
    with open(path) as f:
        return json.load(f)


def directions(design):
    v = np.array([r["direction"] for r in design["rotors"]], float)
    return v / np.linalg.norm(v, axis=1)[:, None]


def positions(design):
    return np.array([r["position"] for r in design["rotors"]], float)


def limits(design):
    return (
        np.array([r["thrust_min"] for r in design["rotors"]], float),
        np.array([r["thrust_max"] for r in design["rotors"]], float),
    )


def parser(description, default_name):
    p = argparse.ArgumentParser(description=description)
    p.add_argument(
        "--out",
        default=os.path.join("results", "design", default_name),
        help="output PNG (default results/design/%s)" % default_name,
    )
    return p


def ensure_dir(path):
    d = os.path.dirname(os.path.abspath(path))
    os.makedirs(d, exist_ok=True)
