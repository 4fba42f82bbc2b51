# The user's own pytest suite: ominus's property catalogue on their (-)t, one
# test per property (run: python3 -m pytest examples/python).
import pytest

import ominus.testing
from closed_form_inverse import inverse


# [properties]
@pytest.mark.parametrize("name", ominus.testing.properties())
def test_closed_form_inverse(name):
    ominus.testing.check(inverse, properties=[name])
# [properties]
