#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
"""Which constants the figures draw the model with.

The fit to our DEM (dem_fit.params, written by fit_dem.py) once it exists; before that, the
placeholders it replaced (ness_sun_2016.params). No plotting modules are imported here, so that
Snakefiles can use it.
"""
import os

HERE = os.path.dirname(os.path.abspath(__file__))
FITTED = os.path.join(HERE, "dem_fit.params")
PLACEHOLDERS = os.path.join(HERE, "ness_sun_2016.params")


def figure_params():
    """The parameter file the figures default to: the fitted one, else the placeholders."""
    return FITTED if os.path.exists(FITTED) else PLACEHOLDERS
