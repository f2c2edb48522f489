"""The independent verifier: a plan replayed move by move with the whole probe assembly."""

from planner.verify.findings import MIN_STEP, Contact, Verification
from planner.verify.replay import verify_plan

__all__ = ["MIN_STEP", "Contact", "Verification", "verify_plan"]
