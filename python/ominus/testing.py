"""ominus's property catalogue on a Python implementation of (-)t: the C++
properties themselves, run on the Python function through the convention
adapters, against the 113-bit oracle.

    import ominus.testing
    from ominus.conventions import Convention, YAW_PITCH_ROLL

    def my_inverse(t):            # [x y z yaw pitch roll] -> the same, radians
        ...

    ominus.testing.check(my_inverse, convention=Convention(pose=YAW_PITCH_ROLL))

A failure raises CatalogueFailure (an AssertionError) with each failing
property's claim, the shrunk counterexample (17 significant digits) and the
RC_PARAMS that replays it.  One pytest test per property:

    @pytest.mark.parametrize("name", ominus.testing.properties())
    def test_my_inverse(name):
        ominus.testing.check(my_inverse, properties=[name])
"""

from dataclasses import dataclass
from typing import Callable, List, Optional, Sequence

from . import _ominus
from .conventions import CLOSED_FORM, AccuracyClaim, Convention

__all__ = ["check", "properties", "catalogue", "Outcome", "CatalogueFailure"]


@dataclass(frozen=True)
class Outcome:
    """One property's result on the function."""

    property: str
    claim: str
    passed: bool
    successes: int  # cases that passed (before the failure)
    message: str  # RapidCheck's account
    counterexample: str  # the shrunk counterexample, on failure
    replay: str  # on failure: the RC_PARAMS value that replays it


class CatalogueFailure(AssertionError):
    """Raised by check() when a property fails; .outcomes holds every outcome."""

    def __init__(self, message: str, outcomes: List[Outcome]):
        super().__init__(message)
        self.outcomes = outcomes


def catalogue(jacobian: bool = False, sequence: str = "xyz"):
    """Every property as (name, claim, why it does not apply or None) for a
    function that gives J (jacobian=True) or the value only, in the sequence."""
    return [tuple(entry) for entry in _ominus.catalogue(jacobian, sequence)]


def properties(jacobian: bool = False, sequence: str = "xyz") -> List[str]:
    """The names of the properties that check() runs on such a function."""
    return [name for name, _, why in catalogue(jacobian, sequence) if why is None]


def _report(name: str, failed: List[Outcome], ran: int) -> str:
    lines = [f"{name} fails {len(failed)} of the {ran} properties it was checked by"]
    for o in failed:
        lines += ["", f"{o.property}: {o.claim}", o.message.rstrip()]  # with the counterexample and its log
        lines.append(f'To replay: RC_PARAMS="{o.replay}" with properties=["{o.property}"]')
    return "\n".join(lines)


def check(fn: Callable, *, convention: Convention = Convention(), claim: AccuracyClaim = CLOSED_FORM,
          jacobian: bool = False, properties: Optional[Sequence[str]] = None, cases: Optional[int] = None,
          seed: Optional[int] = None, name: Optional[str] = None) -> List[Outcome]:
    """Runs the catalogue on fn, a (-)t in `convention`: fn(t) returns the
    pose, or (pose, J) with jacobian=True.  Judged under `claim` (the closed
    form's unless given).  properties: only these (names from properties());
    cases: the number of cases of each (RC_PARAMS's max_success otherwise,
    100 by default); seed: RapidCheck's (RC_PARAMS's, or a fresh one).
    Returns the outcomes; raises CatalogueFailure if any property fails."""
    if not callable(fn):
        raise TypeError(f"ominus.testing.check: fn must be callable, not {fn!r}")
    if properties is not None:
        known = {n for n, _, _ in catalogue(jacobian, convention.sequence)}
        unknown = [p for p in properties if p not in known]
        if unknown:
            raise ValueError(f"ominus.testing.check: no property named {unknown}; see ominus.testing.properties()")
    subject = name or getattr(fn, "__qualname__", None) or "python_function"
    outcomes = [Outcome(**o) for o in _ominus.run_catalogue(subject, fn, jacobian, convention._native(),
                                                            claim._native(), list(properties) if properties else None,
                                                            cases, seed)]
    failed = [o for o in outcomes if not o.passed]
    if failed:
        raise CatalogueFailure(_report(subject, failed, len(outcomes)), outcomes)
    return outcomes
