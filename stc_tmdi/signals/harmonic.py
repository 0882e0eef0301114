"""Sums of sinusoids with exact derivatives: the one implementation for generators and cases."""
import numpy as np


class HarmonicSum:
    """q_j(t) = Re sum_n C[n, j] exp(i w_n t) for M signals j, with exact 1st and 2nd derivatives.

    ``omega`` (N,) rad/s, ``coef`` (N, M) complex.  Calling it with times (n,) returns
    (q, qd, qdd), each (n, M).  Work is chunked (memory bounded by ~``chunk`` points at a time).
    """

    BLOCK = 2048            # chosen: times per angle-addition block (its table of e^{iwjh} stays small)

    def __init__(self, omega, coef, chunk=2 ** 18):       # chunk chosen: ~256 k points of memory
        self.omega = np.asarray(omega, dtype=float).reshape(-1)
        coef = np.asarray(coef, dtype=complex)
        self.coef = coef.reshape(len(self.omega), -1)
        self.chunk = int(chunk)
        w = self.omega[:, None]
        # derivative coefficients: d/dt e^{iwt} = i w e^{iwt}
        self._d = np.concatenate([self.coef, 1j * w * self.coef, -(w ** 2) * self.coef], axis=1)
        self._table = None

    @property
    def n_signals(self):
        return self.coef.shape[1]

    def variance(self):
        """Time-average variance of each signal, sum |C|^2 / 2 (distinct frequencies)."""
        return 0.5 * np.sum(np.abs(self.coef) ** 2, axis=0)

    def __call__(self, times, fast=True):
        t = np.asarray(times, dtype=float).reshape(-1)
        n, m = len(t), self.n_signals
        out = np.empty((n, 3 * m))
        if n == 0:
            return out[:, :m], out[:, m:2 * m], out[:, 2 * m:]
        h = self._uniform_step(t) if fast else None
        if h is not None:
            self._fast(t, h, out)
        else:
            self._direct(t, out)
        return out[:, :m], out[:, m:2 * m], out[:, 2 * m:]

    def _uniform_step(self, t):
        """The step h when t is uniform so that e^{iw j h} may stand for e^{iw (t_j - t_0)}."""
        if len(t) < 2 * self.BLOCK:
            return None
        h = (t[-1] - t[0]) / (len(t) - 1)
        if not h > 0:
            return None
        if self._table is not None and abs(self._table[0] - h) <= 1e-12 * h:     # chosen: round-off of a step
            h = self._table[0]       # the cached table's step (chunks of one grid differ by rounding)
        dev = np.max(np.abs(t - (t[0] + h * np.arange(len(t)))))
        # phase error of the angle addition below: w_max * 2 dev (rad); keep it below 1e-10
        if np.max(np.abs(self.omega)) * 2.0 * dev > 1e-10:
            return None
        return h

    def _direct(self, t, out):
        step = max(1, 2 ** 21 // max(1, len(self.omega)))    # chosen: ~2 M angles (16 MB) per pass
        d = self._d
        w_cs = np.concatenate([d.real, -d.imag], axis=0)           # Re(D e^{iθ}) = cos θ D_r - sin θ D_i
        for s in range(0, len(t), step):
            th = np.multiply.outer(t[s:s + step], self.omega)
            out[s:s + step] = np.concatenate([np.cos(th), np.sin(th)], axis=1) @ w_cs

    def _fast(self, t, h, out):
        L = self.BLOCK
        if self._table is None or self._table[0] != h:
            e = np.exp(1j * np.multiply.outer(h * np.arange(L), self.omega))  # e^{i w j h}
            self._table = (h, np.ascontiguousarray(e.real), np.ascontiguousarray(e.imag))
        _, er, ei = self._table
        n = len(t)
        nm = self._d.shape[1]
        per = max(1, self.chunk // L)          # blocks per matrix product
        starts = np.arange(0, n, L)
        for g0 in range(0, len(starts), per):
            sb = starts[g0:g0 + per]
            # block coefficients D e^{i w t_b}, (N, K, 3M) -> (N, K*3M)
            rot = np.exp(1j * np.multiply.outer(self.omega, t[sb]))
            b = (self._d[:, None, :] * rot[:, :, None]).reshape(len(self.omega), -1)
            res = (er @ b.real - ei @ b.imag).reshape(L, len(sb), nm)
            for k, s in enumerate(sb):
                e = min(n, s + L)
                out[s:e] = res[:e - s, k, :]
