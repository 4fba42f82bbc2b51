# The same suite on the mix-up of the two axis orders: it must fail, with a
# shrunk counterexample (python/tests/test_examples.py runs it and reads why).
import ominus.testing
from closed_form_inverse import inverse_with_axes_reversed


def test_axes_reversed():
    ominus.testing.check(inverse_with_axes_reversed, properties=["inverse_matches_oracle"])
