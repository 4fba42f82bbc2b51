# Two Python threads at once: the batches release the GIL and give the same
# bits as one thread; catalogue runs wait for each other.
import threading

import numpy as np

import ominus
import ominus.testing
from conftest import poses_in
from test_arrays import same_bits


def run_in_threads(*jobs):
    results, errors = [None] * len(jobs), []

    def work(i, job):
        try:
            results[i] = job()
        except BaseException as e:  # reported by the main thread
            errors.append(e)

    threads = [threading.Thread(target=work, args=(i, job)) for i, job in enumerate(jobs)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert not errors, errors
    return results


def test_two_threads_compute_batches_at_once():
    t = poses_in("xyz", 20000, seed=21)
    alone_inverse = ominus.inverse(t, jacobian=True)
    alone_compose = ominus.compose(t, t[::-1], jacobians=True, sequence="zyz")
    for _ in range(3):
        inverse, composed = run_in_threads(lambda: ominus.inverse(t, jacobian=True),
                                           lambda: ominus.compose(t, t[::-1], jacobians=True, sequence="zyz"))
        assert same_bits(inverse.jacobian, alone_inverse.jacobian)
        assert same_bits(composed.jacobian_2, alone_compose.jacobian_2)


def test_two_threads_check_functions_at_once():
    def ours(t):
        return ominus.inverse(t).pose

    def wrong(t):
        r = ominus.inverse(t).pose
        r[0] += 1e-3
        return r

    def expect_failure():
        try:
            ominus.testing.check(wrong, properties=["inverse_matches_oracle"])
        except ominus.testing.CatalogueFailure:
            return "failed"
        return "passed"

    passed, failed = run_in_threads(lambda: ominus.testing.check(ours), expect_failure)
    assert all(o.passed for o in passed) and failed == "failed"
