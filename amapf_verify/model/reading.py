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
