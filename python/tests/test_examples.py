# examples/python: a user's own pytest suite on their own (-)t, as
# docs/python.md tells them to write it; the right one passes, the wrong one
# fails with a shrunk counterexample.
import os
import subprocess
import sys

EXAMPLES = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "python")


def pytest_on(name):
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([EXAMPLES, os.environ.get("PYTHONPATH", "")]))
    return subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", name], cwd=EXAMPLES,
                          env=env, capture_output=True, text=True)


def test_the_users_inverse_passes_its_suite():
    run = pytest_on("test_closed_form_inverse.py")
    assert run.returncode == 0, run.stdout + run.stderr
    assert " passed" in run.stdout and "failed" not in run.stdout


def test_the_users_wrong_inverse_fails_with_a_counterexample():
    run = pytest_on("wrong_closed_form_inverse.py")
    assert run.returncode == 1, run.stdout + run.stderr
    assert "inverse_with_axes_reversed fails 1 of the 1 properties" in run.stdout
    assert "[x y z psi theta phi] = [" in run.stdout and 'RC_PARAMS="reproduce=' in run.stdout
