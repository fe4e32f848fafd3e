"""The data model: instances and plans with exact numbers, and their JSON formats."""

from .instance import Instance, Shape, load_instance
from .plan import Arc, Line, Move, Path, Plan, Wait, load_plan, plan_output_json, snap_durations, snap_to_exact
from .validation import ValidationResult, Violation, validate

__all__ = ["Arc", "Instance", "Line", "Shape", "Move", "Path", "Plan", "load_instance", "load_plan", "plan_output_json", "snap_durations", "snap_to_exact", "Wait"]
