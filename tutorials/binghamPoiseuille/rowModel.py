#!/usr/bin/python3
"""Row model of the viscoplastic channel of tests/sph/testSedimentRheology.C.

The engine's lattice sums for a 2-D lattice channel whose rows keep a uniform velocity u_x(z) (the
lattice stays a lattice in a plane Poiseuille flow, periodic along x): fluid rows at z = (k + 1/2)
dp, k = 0..N-1, between three wall rows on each side, Wendland C2 with h = 1.5 dp, and per fluid
row
  - the SPH strain rate sum_j V_j (u_j - u_i) F_ij (z_i - z_j) (the wall rows included),
  - the Bingham law (or Herschel-Bulkley-Papanastasiou, m = 100 s) capped at muMax,
  - the Morris et al. (1997) pair term of src/sph/physics/ApparentViscosityTerm.H with its guard
    (r^2 + eta^2, or the Series floor max(r^2, eta^2)) and pair mean (harmonic or series; a wall
    pair takes mu_i),
  - the wall rows' no-slip velocity -u_g, u_g interpolated at the ghost node mirrored across the
    wall surface, with the corrected (value + normal gradient) interpolation of
    src/sph/boundaries/ModifiedDynamicBoundary.H or its Shepard fallback (what the dimensional
    ghost system gives in the first wall layer below dp = 1.6 mm).
Steady state: a damped Picard iteration on mu (a linear solve for u per iteration). Transient: the
engine's explicit step 0.125 h^2 rho / muMax with the viscosity of the previous step, from the
closed form.  docs/sedimentModel.md, "Bingham xi = 0.5 (session 7)", compares both with the
engine's runs (the transients agree to 0.02% of u_max).

    /usr/bin/python3 rowModel.py --across 40 --xi 0.5 --wall corrected --guard floor --mean series
    /usr/bin/python3 rowModel.py --across 30 --xi 0.5 --times 0.02 0.06
"""
import argparse

import numpy as np

HALF_WIDTH, RHO, K, G = 0.01, 1000.0, 1.0, 200.0  # the test's channel (SI units)
WALL_LAYERS = 3


def exact(y, xi, n):
    """Closed form (analytic_formulas.md section 4) at |y| from the axis."""
    y0, e = xi * HALF_WIDTH, (n + 1) / n
    c = n / (n + 1) * (G / K) ** (1 / n)
    return c * ((HALF_WIDTH - y0) ** e - np.maximum(np.abs(y) - y0, 0) ** e)


class Channel:
    def __init__(self, across, xi, n, mu_max, wall, guard, mean):
        self.N, self.xi, self.n, self.mu_max, self.mean = across, xi, n, mu_max, mean
        dp = 2 * HALF_WIDTH / across
        h = 1.5 * dp
        self.dp, self.h = dp, h
        support, eta2 = 2 * h, 0.01 * h * h
        alpha = 7 / (4 * np.pi * h * h)
        def kernel(r):
            return np.where(r < support, alpha * (1 - r / (2 * h)) ** 4 * (2 * r / h + 1), 0.0)

        def gradF(r):  # (1/r) dW/dr
            return np.where(r < support, -5 * alpha * (1 - r / (2 * h)) ** 3 / (h * h), 0.0)

        volume, mass = dp * dp, RHO * dp * dp
        self.zf = (np.arange(across) + 0.5) * dp
        zb = -(np.arange(WALL_LAYERS) + 0.5) * dp
        zt = 2 * HALF_WIDTH + (np.arange(WALL_LAYERS) + 0.5) * dp
        dxs = np.arange(-int(np.ceil(support / dp)) - 1, int(np.ceil(support / dp)) + 2) * dp

        def ghost_weights(zg):
            # u_g = w . u over the fluid rows: the 2x2 (value, d/dz) system; x decouples.
            A, B = np.zeros((2, 2)), np.zeros((2, across))
            for k in range(across):
                dz = zg - self.zf[k]
                r = np.sqrt(dxs ** 2 + dz ** 2)
                r = r[r < support]
                t0, t1 = volume * kernel(r), volume * gradF(r) * dz
                A += [[t0.sum(), -(t0 * dz).sum()], [t1.sum(), -(t1 * dz).sum()]]
                B[0, k], B[1, k] = t0.sum(), t1.sum()
            return B[0] / A[0, 0] if wall == "shepard" else np.linalg.solve(A, B)[0]

        rows = WALL_LAYERS + across + WALL_LAYERS
        # T maps the fluid rows' u onto every row's u (walls: -u_g at their ghost nodes).
        self.T = np.zeros((rows, across))
        for k in range(WALL_LAYERS):
            self.T[k] = -ghost_weights(-zb[k])
            self.T[WALL_LAYERS + across + k] = -ghost_weights(2 * (2 * HALF_WIDTH) - zt[k])
        self.T[WALL_LAYERS:WALL_LAYERS + across] = np.eye(across)
        self.isWall = np.r_[np.ones(WALL_LAYERS), np.zeros(across), np.ones(WALL_LAYERS)] > 0
        allz = np.r_[zb, self.zf, zt]
        I, J, SM, SG = [], [], [], []
        for i in range(across):
            for j in range(rows):
                dz = self.zf[i] - allz[j]
                r = np.sqrt(dxs ** 2 + dz ** 2)
                keep = (r < support) & (r > 0)
                if not keep.any():
                    continue
                r = r[keep]
                den = r * r + eta2 if guard == "sum" else np.maximum(r * r, eta2)
                I.append(i)
                J.append(j)
                SM.append(np.sum(mass * 2 * gradF(r) * r * r / (RHO * RHO * den)))
                SG.append(np.sum(volume * gradF(r) * dz))
        self.I, self.J, self.SM, self.SG = map(np.array, (I, J, SM, SG))
        self.TJ = self.T[self.J]
        self.tauY = xi * G * HALF_WIDTH

    def viscosity(self, u):
        ua = self.T @ u
        gd = np.zeros(self.N)
        np.add.at(gd, self.I, self.SG * (ua[self.J] - u[self.I]))
        gd = np.maximum(np.abs(gd), 1e-300)
        if self.n == 1:
            mu = self.tauY / gd + K
        else:
            mg = 100 * gd
            plastic = np.where(mg > 1e-6, -np.expm1(-mg) / gd, 100 * (1 - 0.5 * mg))
            mu = self.tauY * plastic + K * gd ** (self.n - 1)
        return np.minimum(mu, self.mu_max), gd

    def pair_viscosity(self, mu):
        mui = mu[self.I]
        fluidJ = ~self.isWall[self.J]
        everyRow = np.r_[np.zeros(WALL_LAYERS), mu, np.zeros(WALL_LAYERS)]
        muj = np.where(fluidJ, everyRow[self.J], mui)
        if self.mean == "harmonic":
            return 2 * mui * muj / (mui + muj)
        x = np.log(muj / mui)
        small = np.abs(x) < 1e-3
        safe = np.where(small, 1.0, x)
        ratio = np.where(small, 1 - x * x / 24, 0.5 * safe / np.sinh(0.5 * safe))
        return np.sqrt(mui * muj) * ratio

    def steady(self, iterations=4000):
        u = exact(self.zf - HALF_WIDTH, self.xi, self.n)
        mu, _ = self.viscosity(u)
        for _ in range(iterations):
            new, gd = self.viscosity(u)
            mu = np.exp(0.7 * np.log(mu) + 0.3 * np.log(new))  # damped: the capped law is stiff
            c = self.SM * self.pair_viscosity(mu)
            A = np.zeros((self.N, self.N))
            np.add.at(A, (self.I, self.I), c)
            np.add.at(A, self.I, -c[:, None] * self.TJ)
            unew = np.linalg.solve(A, -np.full(self.N, G / RHO))
            change = np.max(np.abs(unew - u))
            u = unew
            if change < 1e-10 * exact(0, self.xi, self.n):
                break
        return u, self.viscosity(u)[1]

    def transient(self, times):
        u = exact(self.zf - HALF_WIDTH, self.xi, self.n)
        dt, t, out = 0.125 * self.h * self.h * RHO / self.mu_max, 0.0, []
        for end in times:
            while t < end - 1e-12:
                mu, _ = self.viscosity(u)
                acc = np.zeros(self.N)
                ua = self.T @ u
                pair = self.SM * self.pair_viscosity(mu)
                np.add.at(acc, self.I, pair * (u[self.I] - ua[self.J]))
                u, t = u + dt * (acc + G / RHO), t + dt
            out.append(u.copy())
        return out

    def errors(self, u, gd):
        y = self.zf - HALF_WIDTH
        umax = exact(0, self.xi, self.n)
        err = (u - exact(y, self.xi, self.n)) / umax
        # y0 as plugHalfWidth of the test: the zero of the line through gammaDot^n between 30%
        # and 90% of its largest row value.
        g = gd ** self.n
        sel = (g >= 0.3 * g.max()) & (g <= 0.9 * g.max())
        slope, intercept = np.polyfit(np.abs(y[sel]), g[sel], 1)
        return err, -intercept / slope / (self.xi * HALF_WIDTH) - 1


def main():
    a = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    a.add_argument("--across", type=int, default=30)
    a.add_argument("--xi", type=float, default=0.5)
    a.add_argument("--n", type=float, default=1.0)
    a.add_argument("--muMax", type=float, default=None, help="default: 100 K (xi = 0.5), 50 K")
    a.add_argument("--wall", choices=["shepard", "corrected"], default="shepard")
    a.add_argument("--guard", choices=["sum", "floor"], default="sum")
    a.add_argument("--mean", choices=["harmonic", "series"], default="harmonic")
    a.add_argument("--times", type=float, nargs="*", help="transient from the closed form [s]")
    a.add_argument("--rows", action="store_true", help="print the rows of the steady state")
    o = a.parse_args()
    mu_max = o.muMax if o.muMax else (100.0 if o.xi >= 0.5 else 50.0) * K
    c = Channel(o.across, o.xi, o.n, mu_max, o.wall, o.guard, o.mean)
    umax = exact(0, o.xi, o.n)
    for t, u in zip(o.times or [], c.transient(o.times or [])):
        err = (u - exact(c.zf - HALF_WIDTH, o.xi, o.n)) / umax
        print("t = %.4f s: profile error %.2f%%" % (t, 100 * np.max(np.abs(err))))
    u, gd = c.steady()
    err, y0 = c.errors(u, gd)
    if o.rows:
        for k in range(o.across // 2):
            y = (c.zf[k] - HALF_WIDTH) / HALF_WIDTH
            print("row %2d  y/h %+.4f  error %+.3f%%  gammaDot %.4f" % (k, y, 100 * err[k], gd[k]))
    print("steady state: profile error %.2f%%, y0 %+.1f%%" % (100 * np.max(np.abs(err)), 100 * y0))


if __name__ == "__main__":
    main()
