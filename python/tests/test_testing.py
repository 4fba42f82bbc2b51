# ominus.testing: the C++ catalogue on Python functions, in their own
# conventions; a right one passes, wrong ones fail with a counterexample
# that replays.
import os
import subprocess
import sys

import numpy as np
import pytest

import ominus
import ominus.testing
from ominus.conventions import YAW_PITCH_ROLL, ROTATION_FIRST, Convention


def ours(t, sequence="xyz"):
    return ominus.inverse(t, sequence=sequence).pose


def test_value_only_function_passes_every_property_that_applies():
    outcomes = ominus.testing.check(ours)
    assert [o.property for o in outcomes] == ominus.testing.properties()
    assert all(o.passed and o.successes > 0 for o in outcomes)
    assert "inverse_matches_oracle" in ominus.testing.properties()
    assert "first_order_taylor" not in ominus.testing.properties()  # J properties need J
    assert "first_order_taylor" in ominus.testing.properties(jacobian=True)


def test_a_function_in_degrees_and_yaw_pitch_roll_is_judged_in_its_convention():
    def yaw_pitch_roll_degrees(t):
        ours_in = np.concatenate([t[:3], np.radians(t[5:2:-1])])
        out = ominus.inverse(ours_in).pose
        return np.concatenate([out[:3], np.degrees(out[5:2:-1])])

    convention = Convention(pose=YAW_PITCH_ROLL, unit="degrees")
    degrees_claim = ominus.AccuracyClaim(64, 1, 64, 1, 1e-7)  # a degree conversion costs ~u rad
    ominus.testing.check(yaw_pitch_roll_degrees, convention=convention, claim=degrees_claim)
    with pytest.raises(AssertionError):  # the same function declared in radians is wrong
        ominus.testing.check(yaw_pitch_roll_degrees, convention=Convention(pose=YAW_PITCH_ROLL),
                             properties=["inverse_matches_oracle"])


def test_a_function_with_its_jacobian_rotation_first_and_transposed():
    order = np.array(ROTATION_FIRST)

    def rotation_first(t):
        mine = np.empty(6)
        mine[order] = t
        r = ominus.inverse(mine, jacobian=True)
        return r.pose[order], r.jacobian[np.ix_(order, order)].T

    convention = Convention(pose=ROTATION_FIRST, layout="rows_are_inputs")
    outcomes = ominus.testing.check(rotation_first, convention=convention, jacobian=True)
    assert "first_order_taylor" in [o.property for o in outcomes]
    # Declared without the transpose, the same J is wrong.
    with pytest.raises(ominus.testing.CatalogueFailure, match="first_order_taylor|inverse_matches_oracle"):
        ominus.testing.check(rotation_first, convention=Convention(pose=ROTATION_FIRST), jacobian=True)


@pytest.mark.parametrize("sequence", ["ZYZ", "yxz"])
def test_a_function_in_another_sequence(sequence):
    ominus.testing.check(lambda t: ours(t, sequence), convention=Convention(sequence=sequence))
    wrong = "zyz" if sequence == "ZYZ" else "YXZ"  # intrinsic and extrinsic swapped
    with pytest.raises(ominus.testing.CatalogueFailure):
        ominus.testing.check(lambda t: ours(t, wrong), convention=Convention(sequence=sequence),
                             properties=["inverse_matches_oracle"])


def test_a_quaternion_function():
    def quaternion_inverse(q):  # [x y z qw qx qy qz]
        w, v = q[3], -q[4:]
        p = q[:3]
        with np.errstate(all="ignore"):  # the catalogue's extreme translations overflow, as they may
            # -R^T p with R^T the rotation of the conjugate quaternion.
            t = 2 * np.cross(v, p)
            rotated = p + w * t + np.cross(v, t)
        return np.concatenate([-rotated, [w], v])

    ominus.testing.check(quaternion_inverse, convention=Convention(quaternion="wxyz"))
    with pytest.raises(ominus.testing.CatalogueFailure):
        ominus.testing.check(quaternion_inverse, convention=Convention(quaternion="xyzw"),
                             properties=["inverse_matches_oracle"])


def wrong_translation(t):
    r = ominus.inverse(t).pose
    r[:3] = -t[:3]  # forgets to rotate the translation
    return r


def test_a_wrong_function_fails_with_claim_counterexample_and_replay():
    with pytest.raises(ominus.testing.CatalogueFailure) as failure:
        ominus.testing.check(wrong_translation, properties=["inverse_matches_oracle"], seed=11)
    text = str(failure.value)
    assert "wrong_translation fails 1 of the 1 properties" in text
    assert "agree with the oracle" in text  # the property's claim
    assert "Falsifiable after" in text and "RC_ASSERT(translation" in text  # the assertion that failed
    assert 'RC_PARAMS="reproduce=' in text
    outcome = failure.value.outcomes[0]
    # The counterexample is printed with 17 significant digits: it round-trips.
    pose = outcome.counterexample.split("] = [")[1].split("]")[0]
    assert all(len(v.strip().lstrip("-").replace(".", "").lstrip("0")) in (0, 1, 17) or "e" in v
               for v in pose.split(","))


def test_the_replay_string_reproduces_the_counterexample():
    with pytest.raises(ominus.testing.CatalogueFailure) as failure:
        ominus.testing.check(wrong_translation, properties=["inverse_matches_oracle"], seed=12)
    outcome = failure.value.outcomes[0]
    script = ("import ominus.testing, test_testing\n"
              "try:\n"
              "    ominus.testing.check(test_testing.wrong_translation, properties=['inverse_matches_oracle'])\n"
              "except ominus.testing.CatalogueFailure as f:\n"
              "    print(f.outcomes[0].counterexample)\n")
    env = dict(os.environ, RC_PARAMS=outcome.replay)
    replayed = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True, text=True,
                              cwd=os.path.dirname(__file__), check=True).stdout
    assert replayed.strip() == outcome.counterexample.strip()


def test_a_function_that_returns_the_wrong_thing_is_told_so_at_once():
    with pytest.raises(TypeError, match="must return the pose of 6 floats"):
        ominus.testing.check(lambda t: t[:3])
    with pytest.raises(TypeError, match=r"must return \(pose, J\)"):
        ominus.testing.check(lambda t: (t, t, t), jacobian=True)
    with pytest.raises(ValueError, match="no property named"):
        ominus.testing.check(ours, properties=["no_such_property"])


def test_an_exception_in_the_function_is_a_failure_with_its_message():
    def fails_near_lock(t):
        if abs(np.cos(t[4])) < 1e-3:
            raise ZeroDivisionError("too close to lock")
        return ours(t)

    with pytest.raises(ominus.testing.CatalogueFailure, match="too close to lock"):
        ominus.testing.check(fails_near_lock, properties=["inverse_matches_oracle"])
