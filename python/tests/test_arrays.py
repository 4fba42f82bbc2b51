# ominus.inverse and ominus.compose: bit for bit C++'s results, every shape,
# broadcasting, dtypes, outputs given, and the input the contract refuses.
import numpy as np
import pytest

import ominus
from conftest import SEQUENCES_TESTED, poses_in


def floats(rows, first, count):
    return np.array([[float(v) for v in row[first:first + count]] for row in rows])


def same_bits(a, b):
    return a.shape == b.shape and np.array_equal(a.view(np.uint64), b.view(np.uint64))


@pytest.mark.parametrize("sequence", SEQUENCES_TESTED)
def test_inverse_is_the_cpp_inverse_bit_for_bit(tool, sequence):
    t = poses_in(sequence, 400)
    names, rows = tool("--impl", "analytic", "--jacobian", rows=t, sequence=sequence)
    r = ominus.inverse(t, jacobian=True, sequence=sequence)
    assert same_bits(r.pose, floats(rows, 6, 6))
    assert same_bits(r.jacobian, floats(rows, 12, 36).reshape(-1, 6, 6))
    assert [ominus.Status(s).name for s in r.status] == [row[48] for row in rows]
    assert same_bits(r.cos_pitch, floats(rows, 49, 1)[:, 0])
    assert r.cos_pitch.min() < 1e-12  # the poses reach next to the output's lock


@pytest.mark.parametrize("sequence", SEQUENCES_TESTED)
def test_compose_is_the_cpp_compose_bit_for_bit(tool, sequence):
    t1, t2 = poses_in(sequence, 300, seed=2), poses_in(sequence, 300, seed=3)
    names, rows = tool("--impl", "analytic", "--op", "compose", rows=np.hstack([t1, t2]), sequence=sequence)
    r = ominus.compose(t1, t2, jacobians=True, sequence=sequence)
    assert same_bits(r.pose, floats(rows, 12, 6))
    assert same_bits(r.jacobian_1, floats(rows, 18, 36).reshape(-1, 6, 6))
    assert same_bits(r.jacobian_2, floats(rows, 54, 36).reshape(-1, 6, 6))
    assert [ominus.Status(s).name for s in r.status] == [row[90] for row in rows]


def test_without_jacobian_the_pose_is_the_same():
    t = poses_in("xyz", 100)
    with_J, without = ominus.inverse(t, jacobian=True), ominus.inverse(t)
    assert without.jacobian is None and same_bits(with_J.pose, without.pose)
    c = ominus.compose(t, t[::-1])
    assert c.jacobian_1 is None and c.jacobian_2 is None


def test_one_pose_gives_python_values():
    r = ominus.inverse([1.0, 2.0, 3.0, 0.1, 0.2, 0.3], jacobian=True)
    assert r.pose.shape == (6,) and r.jacobian.shape == (6, 6)
    assert r.status is ominus.Status.ok and isinstance(r.cos_pitch, float)


@pytest.mark.parametrize("shape", [(0,), (5,), (2, 3), (2, 1, 4)])
def test_any_leading_shape(shape):
    t = poses_in("xyz", int(np.prod(shape)) or 1)[: int(np.prod(shape))].reshape(*shape, 6)
    r = ominus.inverse(t, jacobian=True)
    assert r.pose.shape == (*shape, 6) and r.status.shape == shape and r.cos_pitch.shape == shape
    assert r.jacobian.shape == (*shape, 6, 6)
    flat = ominus.inverse(t.reshape(-1, 6), jacobian=True)
    assert same_bits(r.jacobian.reshape(-1, 6, 6), flat.jacobian)


def test_compose_broadcasts_like_numpy():
    a, b = poses_in("xyz", 5, seed=4).reshape(5, 1, 6), poses_in("xyz", 3, seed=5)
    r = ominus.compose(a, b, jacobians=True)
    assert r.pose.shape == (5, 3, 6) and r.jacobian_2.shape == (5, 3, 6, 6)
    for i in range(5):
        for j in range(3):
            one = ominus.compose(a[i, 0], b[j], jacobians=True)
            assert same_bits(r.pose[i, j], one.pose) and same_bits(r.jacobian_1[i, j], one.jacobian_1)
    with pytest.raises(ValueError, match=r"\(4, 6\) and \(3, 6\) do not broadcast"):
        ominus.compose(poses_in("xyz", 4), b)


def test_strided_input_is_read_through_its_strides():
    t = poses_in("xyz", 40)
    wide = np.zeros((40, 9))
    wide[:, 2:8] = t
    for view, copy in [(t[::3], t[::3].copy()), (wide[:, 2:8], t), (np.asfortranarray(t), t)]:
        assert same_bits(ominus.inverse(view, jacobian=True).jacobian, ominus.inverse(copy, jacobian=True).jacobian)


def test_narrower_floats_are_converted_exactly_and_others_refused():
    t32 = poses_in("xyz", 20).astype(np.float32)
    assert same_bits(ominus.inverse(t32).pose, ominus.inverse(t32.astype(np.float64)).pose)
    assert same_bits(ominus.inverse(t32.astype(np.float16)).pose,
                     ominus.inverse(t32.astype(np.float16).astype(np.float64)).pose)
    for dtype in (np.int64, np.complex128, np.longdouble, np.bool_):
        with pytest.raises(TypeError, match="t has dtype .*float32 and float16 are converted exactly"):
            ominus.inverse(np.zeros((2, 6), dtype=dtype))
    with pytest.raises(TypeError, match="t2 has dtype int32"):
        ominus.compose(np.zeros(6), np.zeros(6, dtype=np.int32))


def test_a_wrong_shape_is_refused_by_name():
    with pytest.raises(ValueError, match=r"t must have shape \(..., 6\).*not \(3, 5\)"):
        ominus.inverse(np.zeros((3, 5)))
    with pytest.raises(ValueError, match=r"not \(\)"):
        ominus.inverse(1.0)
    with pytest.raises(ValueError, match=r"t1 must have shape"):
        ominus.compose(np.zeros(7), np.zeros(6))


def test_results_go_into_given_arrays():
    t = poses_in("zyz", 30)
    first = ominus.inverse(t, jacobian=True, sequence="zyz")
    out = ominus.inverse(t[::-1].copy(), jacobian=True, sequence="zyz")
    again = ominus.inverse(t, jacobian=True, sequence="zyz", out=out)
    assert all(a is b for a, b in zip(again, out))
    assert same_bits(out.jacobian, first.jacobian) and same_bits(out.pose, first.pose)
    c = ominus.compose(t, t, jacobians=True)
    c_out = ominus.compose(t, t[::-1].copy(), jacobians=True)
    assert ominus.compose(t, t, jacobians=True, out=c_out).jacobian_2 is c_out.jacobian_2
    assert same_bits(c_out.jacobian_2, c.jacobian_2)


def test_given_arrays_that_cannot_take_the_results_are_refused():
    t = poses_in("xyz", 8)
    good = ominus.inverse(t, jacobian=True)
    strided = good._replace(pose=np.zeros((8, 12))[:, ::2])
    with pytest.raises(ValueError, match="out.pose is not C-contiguous"):
        ominus.inverse(t, jacobian=True, out=strided)
    frozen = good.jacobian.copy()
    frozen.setflags(write=False)
    with pytest.raises(ValueError, match="out.jacobian is read-only"):
        ominus.inverse(t, jacobian=True, out=good._replace(jacobian=frozen))
    with pytest.raises(ValueError, match=r"out.cos_pitch has shape \(7,\), not \(8,\)"):
        ominus.inverse(t, out=good._replace(cos_pitch=np.zeros(7)))
    with pytest.raises(TypeError, match="out.status has dtype float64, not uint8"):
        ominus.inverse(t, out=good._replace(status=np.zeros(8)))


def test_non_finite_input_gives_nan_and_invalid_input():
    t = poses_in("xyz", 4)
    t[1, 4], t[2, 0], t[3, 5] = np.nan, np.inf, -np.inf
    r = ominus.inverse(t, jacobian=True)
    assert list(r.status) == [ominus.Status.ok] + [ominus.Status.invalid_input] * 3
    assert np.isnan(r.pose[1:]).all() and np.isnan(r.jacobian[1:]).all() and np.isnan(r.cos_pitch[1:]).all()
    c = ominus.compose(t, t[0], jacobians=True)
    assert list(c.status[1:]) == [ominus.Status.invalid_input] * 3 and np.isnan(c.jacobian_2[1:]).all()


def test_at_lock_the_jacobian_is_singular():
    t = np.array([1.0, 2.0, 3.0, 0.4, 0.0, -0.2])  # 'zyz' with a2 = 0: at lock exactly, and so is (-)t
    r = ominus.inverse(t, jacobian=True, sequence="zyz")
    assert r.status is ominus.Status.singular and r.cos_pitch == 0
    assert np.isfinite(r.pose).all() and np.isnan(r.jacobian[3:, 3:]).all()


def test_sequences_by_either_name():
    t = poses_in("ZYX", 20)
    assert same_bits(ominus.inverse(t, sequence="rzyx").pose, ominus.inverse(t, sequence="ZYX").pose)
    assert ominus.sequence_name("sxyz") == "xyz" and len(ominus.SEQUENCES) == 24
    with pytest.raises(ValueError, match="unknown sequence 'xxy'"):
        ominus.inverse(t, sequence="xxy")


def test_statuses():
    assert [(s.name, int(s)) for s in ominus.Status] == [("ok", 0), ("singular", 1), ("invalid_input", 2)]
    assert ominus.simd_level() in ("scalar", "avx2", "avx512")


def test_a_batch_past_the_caches_gives_the_same_bits():
    # 40000 poses with J are 13 MB of results: written past the caches.
    t = poses_in("xyz", 40000, seed=31)
    big = ominus.inverse(t, jacobian=True)
    pieces = [ominus.inverse(t[i:i + 1000], jacobian=True) for i in range(0, 40000, 1000)]
    assert same_bits(big.jacobian, np.concatenate([p.jacobian for p in pieces]))
    assert same_bits(big.pose, np.concatenate([p.pose for p in pieces]))
    c = ominus.compose(t, t[::-1], jacobians=True, sequence="ZYZ")
    assert same_bits(c.jacobian_2[:500], ominus.compose(t[:500], t[::-1][:500], jacobians=True, sequence="ZYZ").jacobian_2)
