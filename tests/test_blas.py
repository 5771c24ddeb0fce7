"""tidyscene.blas: a wrapped function runs on one BLAS thread, and the limit is lifted after."""

from threadpoolctl import threadpool_info

from tidyscene.blas import one_blas_thread


def _blas_threads() -> list[int]:
    return [p["num_threads"] for p in threadpool_info() if p["user_api"] == "blas"]


def test_one_thread_inside_and_restored_after():
    import numpy as np  # noqa: F401  (loads numpy's OpenBLAS)

    before = _blas_threads()
    assert before

    @one_blas_thread
    def inside(x: int) -> tuple[int, list[int]]:
        return x + 1, _blas_threads()

    got, threads = inside(1)
    assert got == 2 and set(threads) == {1}
    assert _blas_threads() == before
    assert inside.__name__ == "inside"
