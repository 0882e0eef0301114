"""One BLAS thread inside the structure's computations, so their numbers do not depend on the
BLAS thread count, the scheduler or the worker count.

A threaded BLAS splits a product or a factorisation among its threads and sums the pieces in
another order than one thread does, so the last bits change with the thread count: through the FE
stick's eigen-solve (beam.modes), a sweep's std moved by 5e-12 relative between one and two
threads (1.6e-8 when that solve was the ill-conditioned K v = w^2 M v).  The matrices here are
small (tens of rows, by the number of samples at most), so one thread costs no time; a process
pool's workers run with one anyway.  The limit is process-wide (BLAS has one thread count per
process): it is set when the first decorated call starts and restored when the last one, of any
Python thread, ends.
"""
import functools
import threading

import numpy  # noqa: F401  (numpy's and scipy's BLAS loaded before the controller lists them)
import scipy.linalg  # noqa: F401
from threadpoolctl import ThreadpoolController

_lock = threading.Lock()
_depth = 0
_limit = None
_controller = None  # made once: listing the loaded libraries takes milliseconds, a limit 50 us


def _enter():
    global _depth, _limit, _controller
    with _lock:
        if _depth == 0:
            if _controller is None:
                _controller = ThreadpoolController()
            _limit = _controller.limit(limits=1, user_api="blas")
        _depth += 1


def _exit():
    global _depth, _limit
    with _lock:
        _depth -= 1
        if _depth == 0:
            _limit.restore_original_limits()
            _limit = None


def one_thread(func):
    """``func`` run with one BLAS thread (nested and concurrent calls share one limit)."""
    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        _enter()
        try:
            return func(*args, **kwargs)
        finally:
            _exit()
    return wrapper
