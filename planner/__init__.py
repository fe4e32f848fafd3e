"""The AMAPF-LA planners of the paper: original (separation 4) and relaxed (separation 2√3)."""
