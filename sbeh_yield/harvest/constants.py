"""Choices and limits of the harvest that the command line needs without loading the kernel."""

from sbeh_yield.bounds import MIN_SPEED_MPS  # the kernel's speed floor, a bound of its inputs

#: The generator drives the kernel has: the paper's mechanical motion rectifier, or a rigid rack.
DRIVES = ("mmr", "rigid")

#: The tire contact models: the paper's point follower, or a contact patch that envelops the profile.
TIRES = ("point", "enveloping")

DEFAULT_STEP_PER_OMEGA = 0.3
"""RK4 step x stiffest natural frequency; the tests check the kernel against the reference at this value."""


__all__ = ["DRIVES", "TIRES", "DEFAULT_STEP_PER_OMEGA", "MIN_SPEED_MPS"]
