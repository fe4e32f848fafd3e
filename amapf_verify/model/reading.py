"""Reading an instance argument the one way every command (and the pipeline's suite folders) does."""

from __future__ import annotations


def read_instance(spec: str):
    """The one way a command reads an instance argument: a JSON file (or ``embedded:NAME``, a shipped instance —
    a name, never a path), then the exact well-formedness check ``validate`` makes, with the same message, so no
    command accepts an instance ``validate`` calls malformed."""
    from ..numbers import get_kernel
    from . import load_instance
    from .validation import check_well_formed

    if spec.startswith("embedded:"):
        from . import embedded

        instance = embedded.load(spec[len("embedded:"):])
    else:
        instance = load_instance(spec)
    check_well_formed(get_kernel("exact"), instance, spec)
    return instance


def read_instance_and_plan(instance_spec: str, plan_spec: str) -> tuple:
    """(instance, plan) of a command taking ``INSTANCE PLAN``; when the two files are given the other way round,
    one line says so (rather than "unknown field 'kind'")."""
    from ..errors import MalformedInput
    from . import load_plan

    try:
        instance = read_instance(instance_spec)
        plan = load_plan(plan_spec)
    except MalformedInput:
        if _shape_of(instance_spec) == "plan" and _shape_of(plan_spec) == "instance":
            raise MalformedInput(f"INSTANCE and PLAN are swapped: {instance_spec} is a plan and {plan_spec} an "
                                 "instance; give the instance first", "arguments") from None
        raise
    return instance, plan


def _shape_of(spec: str) -> "str | None":
    """"plan" or "instance" when the file reads as a JSON object with that format's key, else None."""
    from ..errors import MalformedInput
    from ..jsonio import load_exact

    if spec.startswith("embedded:"):
        return "instance"
    try:
        obj = load_exact(spec)
    except MalformedInput:
        return None
    if not isinstance(obj, dict):
        return None
    if "moves" in obj:
        return "plan"
    return "instance" if "starts" in obj or obj.get("type") == "FeatureCollection" else None
