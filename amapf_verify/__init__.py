"""amapf-verify: exact-arithmetic verification for anonymous multi-agent path finding with large agents."""

__version__ = "0.1.0"
