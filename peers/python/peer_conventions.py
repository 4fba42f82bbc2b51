"""What ominus declares for each function of the Python peers: its sequence
(scipy's names), the slots of its 6-vector [x y z a1 a2 a3], radians."""

SLOTS = {
    "xyz": ("x", "y", "z", "roll", "pitch", "yaw"),
    "ZYX": ("x", "y", "z", "yaw", "pitch", "roll"),
    "zyz": ("x", "y", "z", "a1", "a2", "a3"),
    "ZYZ": ("x", "y", "z", "a1", "a2", "a3"),
}


def conventions(functions):
    """name -> (function, convention) for pairs (function, sequence)."""
    return {f.__name__: (f, {"sequence": seq, "slots": SLOTS[seq], "unit": "radians"}) for f, seq in functions}
